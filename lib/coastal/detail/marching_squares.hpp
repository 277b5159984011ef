// The water/land contour of a bathymetry grid by marching squares on the cell-centre lattice.
#pragma once

#include <vector>

#include "coastal/bathymetry.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::coastal::detail {

// Closed rings bounding the water, water on their LEFT (outer rings of water bodies run
// counter-clockwise, islands clockwise).
//   - Water is a valid cell centre with elevation < level; no-data cells are land.
//   - The lattice is padded by one ring of land nodes outside the grid; the crossing on an edge
//     to a pad node sits on the border cell centre itself, so where water reaches the border the
//     rings run along the border (the line through the outermost cell centres). Those segments
//     get `open_tag`, every other segment `land_tag`.
//   - Crossings on water-land edges are linearly interpolated (the parameter clamped to
//     [1e-3, 1 - 1e-3] so that two crossings never coincide); water-to-no-data crossings sit at
//     the edge midpoint.
//   - Saddle squares (water on one diagonal, land on the other): the water corners connect when
//     the mean of the four elevations is below level and no land corner is no data; otherwise
//     the land corners connect. Deterministic, and the same in every square.
// The rings are simple and pairwise disjoint: each segment lies in its own lattice square and
// a square's two saddle segments cut off opposite corners. Ring order: by the lattice edge of
// their first vertex (row-major); repeated vertices (grid corners) are dropped.
// Cost: O(cells) time, O(crossings) extra memory.
std::vector<plan::Ring> contour_water(const Bathymetry& grid, double level, Tag land_tag, Tag open_tag);

}  // namespace tetfront::coastal::detail
