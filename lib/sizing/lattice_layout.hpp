// Where the coarse pass (paper section 3.1) puts its lattice points: the global lattice over
// the spacing nodes' bounding box, and the nested lattices that keep the paper's
// interpolation resolved near each clustering node.
//
// Global lattice. The interval h is
//   - the caller's coarse_interval when given (the pipeline passes 2 x the smallest spacing,
//     the deck's default of 8 fine intervals of a quarter spacing), else
//   - automatic: min(2 x the median node spacing, the longest box side / 16). Twice the median
//     spacing resolves the field as finely as a mesh of that spacing can show it; the
//     16 intervals along the longest side keep a field with few, coarse nodes from collapsing
//     to a handful of lattice points.
//   Every axis of positive extent gets at least 4 cells: on a thin axis (basin: 1000 x 600 x
//   20 m with h = 20 m) the interval along that axis becomes extent / 4, so the lattice is
//   neither one cell thick nor made fine everywhere to resolve the thickness. An automatic
//   lattice fits the box exactly (interval_a = extent_a / cells_a <= h); an explicit one keeps
//   h on the axes that have 4 cells or more and may end up to one interval past the box.
//   When the lattice would exceed max_points, h grows by 10 % steps until it fits (enlarged).
//
// Clustering lattices. For a clustering node c of spacing s below the global interval, level
// k = 0, 1, ... has interval min(s 2^k, h_a) on axis a and reaches half_cells intervals from c
// on each side (clipped to the global box, rounded outward to whole intervals), while
// s 2^k < h. The levels are centred on c, so c itself is a lattice point of every level and
// the levels' points nest (each level's points on its border are points of the next). The
// finest level containing p answers; outside all levels the global lattice does.
// Reach. With clustering_growth g > 0 the node's cap s + g d exceeds the largest spacing S the
// field can take (the largest node spacing, or the max clamp) beyond d = (S - s) / g: there the
// node cannot lower the field below what the interpolation gives anyway, and its levels stop.
// A level reaches min(half_cells, max(1, ceil(reach / interval))) intervals from c on each
// side; once a level holds the whole reach, no coarser level is built (it could never be the
// finest one containing a point). A node whose spacing is near S thus costs a few points,
// not (2 half_cells + 1)^3 per level. Cost: at most min(2 half_cells + 1,
// 2 ceil(reach / interval) + 1)^3 points per level, at most log2(h / s) + 1 levels per node.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "geom/vec3.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront {

struct LatticeLayout {
  Vec3 origin;
  std::array<std::size_t, 3> counts{1, 1, 1};
  Vec3 intervals{1.0, 1.0, 1.0};
  bool enlarged = false;  // the interval was enlarged to respect max_points

  std::size_t points() const { return counts[0] * counts[1] * counts[2]; }
  Vec3 far_corner() const {
    return {origin.x + static_cast<double>(counts[0] - 1) * intervals.x,
            origin.y + static_cast<double>(counts[1] - 1) * intervals.y,
            origin.z + static_cast<double>(counts[2] - 1) * intervals.z};
  }
};

// The global lattice over `box` (non-empty). `requested_interval` > 0 is the caller's h; 0
// asks for the automatic h from `median_spacing` (> 0). max_points >= 8.
LatticeLayout global_lattice_layout(const Box3& box, double requested_interval, double median_spacing,
                                    std::size_t max_points);

// The nested lattices around clustering node `node` inside the global lattice `global`
// (finest first; empty when the node's spacing is not below the global interval). At most
// `max_levels` levels, each reaching `half_cells` (>= 1) intervals from the node, and not more
// than one interval past `reach` (m; HUGE_VAL: no limit; see "Reach" above).
std::vector<LatticeLayout> cluster_lattice_layouts(const SpacingNode& node, const LatticeLayout& global,
                                                   std::size_t half_cells, std::size_t max_levels = 16,
                                                   double reach = HUGE_VAL);

// The distance from a clustering node of spacing `spacing` beyond which its growth cap
// spacing + growth d exceeds `largest` (the largest spacing the field can take): (largest -
// spacing) / growth, widened by 1e-9 relative; HUGE_VAL when growth is 0 (no cap: no limit).
double clustering_reach(double spacing, double growth, double largest);

}  // namespace tetfront
