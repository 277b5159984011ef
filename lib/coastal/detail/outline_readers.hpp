// The two outline readers behind read_outline, and the ring clean-up they share.
#pragma once

#include <filesystem>
#include <string_view>

#include "coastal/detail/tag_table.hpp"
#include "coastal/read_outline.hpp"

namespace tetfront::coastal::detail {

Outline read_csv_outline(const std::filesystem::path& file, std::string_view default_tag);
Outline read_ogr_outline(const std::filesystem::path& file, std::string_view default_tag);

// Appends a vertex whose tag names the segment starting at it. A vertex equal to the previous
// one replaces it (keeping the later tag: the zero-length segment between them goes).
inline void append_vertex(plan::Ring& ring, plan::Vec2 p, Tag tag) {
  if (!ring.points.empty() && ring.points.back() == p) {
    ring.segment_tags.back() = tag;
    return;
  }
  ring.points.push_back(p);
  ring.segment_tags.push_back(tag);
}

// Drops an explicit closing vertex equal to the first (and any repeats of it).
inline void drop_closing_vertex(plan::Ring& ring) {
  while (ring.points.size() > 1 && ring.points.back() == ring.points.front()) {
    ring.points.pop_back();
    ring.segment_tags.pop_back();
  }
}

}  // namespace tetfront::coastal::detail
