// Sharp corners where a traced shoreline meets the edge of the grid, cut off.
//
// Where the water's contour reaches the grid border at a small angle, the ring has a corner of
// that angle between a shoreline segment and an open-sea segment (the border): an artefact of
// where the grid ends, not a feature of the coast, and a corner under ~25 deg gives the plan
// mesh triangles under 25 deg whatever the mesher does. Such a corner M (a vertex where the
// tag changes between open_tag and another tag, with a water-side angle theta below
// min_angle_deg) is replaced by two vertices, one on each of its segments at the same distance
// c from M (an isosceles cut): both new corners have the angle 90 + theta / 2 deg, and the
// water removed is the tip of the wedge up to where it is `width` wide:
//     c = width / (2 sin(theta / 2)),  at most half of either segment.
// The chord takes the non-open tag (it is shore). A cut whose triangle would hold or touch a
// vertex of any ring is not made (the rings stay simple and disjoint), and counted.
// Only for traced shorelines: a user's outline file keeps its corners.
// Cost O(corners x vertices) (a corner is rare: only where shore and border meet).
#pragma once

#include <cstddef>
#include <vector>

#include "plan/plan_domain.hpp"

namespace tetfront::coastal::detail {

struct BorderCornerReport {
  std::size_t corners = 0;            // vertices between an open and another segment
  std::size_t cut = 0;                // sharp ones cut
  std::size_t left_sharp = 0;         // sharp ones that could not be cut
  double sharpest_before_deg = 180.0; // smallest water-side angle at such a vertex, before
  double sharpest_after_deg = 180.0;  //   and after the cuts (180 when there is none)
};

BorderCornerReport cut_sharp_border_corners(std::vector<plan::Ring>& rings, Tag open_tag, double width,
                                            double min_angle_deg = 30.0);

// The water-side (left) angle of `ring` at vertex k, in degrees, in (0, 360).
double water_side_angle_deg(const plan::Ring& ring, std::size_t k);

}  // namespace tetfront::coastal::detail
