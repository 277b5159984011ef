// The broad phase of the uniform grid (see grid_layout.hpp for the module): every pair of boxes
// that meet, for the pair tests of the tet-overlap check and the surface self-intersection
// check.
//
// The boxes are bucketed in every cell they meet (CellLists); the pairs of each cell whose
// closed boxes meet are reported in the one cell that holds the low corner of the boxes'
// intersection (that corner lies in both boxes, so its cell is one both are listed in). Pairs
// come in cell order, and within a cell in the order of the lists (a < b). Cost: O(entries +
// pairs sharing a cell); the cell side should be about the typical box extent.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "geom/cell_lists.hpp"

namespace tetfront {

// The default test of for_each_box_pair: the closed boxes meet (touching counts).
struct ClosedBoxesMeet {
  bool operator()(const Box3& a, const Box3& b) const { return a.overlaps(b); }
};

// Calls f(a, b), a < b, once for every pair of boxes for which meets(box a, box b) holds. `meets`
// must imply that the closed boxes meet (the interiors meet, say: the tet-overlap check skips
// the boxes that only touch before the cell test).
template <class F, class Meets = ClosedBoxesMeet>
void for_each_box_pair(const GridLayout& layout, const std::vector<Box3>& boxes, F&& f, Meets&& meets = {}) {
  const CellLists lists = bucket_boxes(layout, boxes);
  for (std::size_t c = 0; c < lists.cell_count(); ++c) {
    const auto items = lists.items(c);
    for (std::size_t u = 0; u < items.size(); ++u) {
      const Box3& bu = boxes[items[u]];
      for (std::size_t v = u + 1; v < items.size(); ++v) {
        const Box3& bv = boxes[items[v]];
        if (!meets(bu, bv)) continue;
        const Vec3 low{std::max(bu.lo.x, bv.lo.x), std::max(bu.lo.y, bv.lo.y), std::max(bu.lo.z, bv.lo.z)};
        if (layout.cell_of(low) != c) continue;  // reported in another cell
        f(items[u], items[v]);
      }
    }
  }
}

}  // namespace tetfront
