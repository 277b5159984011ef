// Contacts between the segments of closed rings: any shared point between two segments, other
// than the common vertex of two consecutive segments of one ring, is a contact (a crossing, a
// touch, an overlap, a fold-back). Used by arrange_rings (input rings must be simple and
// disjoint) and by the plan mesher (the discretized rings must stay so).
//
// Algorithm: a uniform grid of about 2 cells per segment over the rings' bounding box; each
// segment is rasterized conservatively into the cells its span crosses (row by row, the x-range
// of the segment within the row, widened by a rounding margin), and every pair sharing a cell is
// tested exactly (detail/exact_2d.hpp). Expected O(n) for segments of similar length; a
// segment k cells long costs O(k). The grid only chooses which pairs to test: every decision is
// exact, and any two segments that meet share a cell.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

struct SegmentContact {
  std::size_t ring_a = 0, segment_a = 0;  // the first segment (lower ring, then lower segment)
  std::size_t ring_b = 0, segment_b = 0;  // the second one
  Vec2 where;                             // a shared point (rounded for crossings)
};

// Each ring: closed polygon, segment i from ring[i] to ring[(i + 1) % n], n >= 3, no two
// consecutive points equal. Returns the contact with the lowest (ring_a, segment_a, ring_b,
// segment_b), or nothing when the rings are simple and pairwise disjoint.
std::optional<SegmentContact> find_ring_contact(const std::vector<std::vector<Vec2>>& rings);

}  // namespace tetfront::plan::detail
