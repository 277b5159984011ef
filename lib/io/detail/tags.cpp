#include "io/detail/tags.hpp"

#include <algorithm>

namespace tetfront::io_detail {

void normalize_tags(std::vector<Tag>& tags, TagNames& names) {
  Tag max_positive = 0;
  std::vector<Tag> non_positive;
  for (Tag t : tags) {
    if (t > 0) max_positive = std::max(max_positive, t);
    else non_positive.push_back(t);
  }
  for (const auto& [tag, name] : names)
    if (tag > 0) max_positive = std::max(max_positive, tag);
  std::sort(non_positive.begin(), non_positive.end());
  non_positive.erase(std::unique(non_positive.begin(), non_positive.end()), non_positive.end());

  // old tag -> new tag, in increasing old order (a sorted vector: deterministic, small).
  auto new_tag = [&](Tag old) {
    const auto it = std::lower_bound(non_positive.begin(), non_positive.end(), old);
    return max_positive + 1 + static_cast<Tag>(it - non_positive.begin());
  };
  TagNames renamed;
  for (auto& [tag, name] : names) {
    if (tag > 0) renamed.emplace(tag, std::move(name));
    else if (std::binary_search(non_positive.begin(), non_positive.end(), tag)) renamed.emplace(new_tag(tag), std::move(name));
  }
  names = std::move(renamed);
  if (non_positive.empty()) return;
  for (Tag& t : tags)
    if (t <= 0) t = new_tag(t);
}

}  // namespace tetfront::io_detail
