// Improvement of a plan triangulation after the front: edge swaps that raise the smallest
// angle, and smoothing of the interior nodes, in alternating rounds.
//
// Swaps: an interior edge ab between (a, b, c) and (b, a, d) becomes cd when the quadrilateral
// is strictly convex at the new diagonal (exact orient2d of both new triangles) and the
// smallest angle of the pair grows (its cosine falls by more than 1e-12, so that passes
// terminate). Edges
// with one triangle (the boundary loops) are never swapped. Passes in triangle order until
// none swaps (at most max_swap_passes).
// Smoothing: each node with id >= fixed_count moves to the mean of its neighbours, kept only
// if every incident triangle stays positively oriented (exact orient2d) and the smallest
// incident angle does not fall below min(its old value, 30 degrees): quality never gets worse
// than it was or than 30 degrees, and no triangle ever inverts. Boundary nodes never move.
// Cost: O(n) per pass (adjacency built once per round in O(n log n)).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "mesh/ids.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

struct ImproveOptions {
  int rounds = 4;              // swap passes + one smoothing pass, this many times
  int smoothing_passes = 1;    // smoothing passes per round (0 = swaps only)
  int max_swap_passes = 20;
};

struct ImproveResult {
  std::size_t swaps = 0;
  std::size_t moves = 0;       // accepted node moves
};

// triangles: counter-clockwise, a valid triangulation; modified in place (same count).
ImproveResult improve_triangulation(std::vector<Vec2>& points, std::vector<std::array<Index, 3>>& triangles,
                                    std::size_t fixed_count, const ImproveOptions& options);

}  // namespace tetfront::plan::detail
