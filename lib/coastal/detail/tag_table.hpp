// Tag names to Tag ids, numbered from 1 in order of first appearance (deterministic for a given
// input order).
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "mesh/ids.hpp"

namespace tetfront::coastal::detail {

class TagTable {
 public:
  Tag id_of(std::string_view name) {
    const auto found = ids_.find(std::string(name));
    if (found != ids_.end()) return found->second;
    const Tag id = static_cast<Tag>(ids_.size()) + 1;
    ids_.emplace(std::string(name), id);
    names_.emplace(id, std::string(name));
    return id;
  }
  const std::map<Tag, std::string>& names() const { return names_; }

 private:
  std::map<std::string, Tag> ids_;
  std::map<Tag, std::string> names_;
};

}  // namespace tetfront::coastal::detail
