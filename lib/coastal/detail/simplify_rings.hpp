// Douglas-Peucker simplification of a set of rings that keeps the set's topology.
#pragma once

#include <vector>

#include "plan/plan_domain.hpp"

namespace tetfront::coastal::detail {

struct SimplifyReport {
  std::size_t vertices_before = 0, vertices_after = 0;
  std::size_t rounds = 0;         // conflict-check rounds (1 when the first answer was clean)
  std::size_t restored = 0;       // vertices put back to undo a crossing or a change of nesting
};

// Simplifies every ring with Douglas-Peucker at `tolerance` (distance to the shortcut
// segment), keeping every vertex where the segment tag changes (a ring with one tag keeps its
// first vertex and the vertex farthest from it). The rings must be simple and pairwise
// disjoint; so are the results, with each ring's orientation and every ring's nesting
// unchanged: a shortcut that crosses another segment (exact orient2d), that leaves the ring
// with the opposite orientation, or that sweeps over another ring's first vertex gets its
// farthest dropped vertex back, and the check repeats until nothing conflicts (it ends: the
// original rings conflict nowhere). tolerance <= 0 leaves the rings untouched.
// Cost: O(n log n) per DP pass plus O(n) per check round on a uniform bucket grid, for n
// vertices in all; usually 1 to 3 rounds.
SimplifyReport simplify_rings(std::vector<plan::Ring>& rings, double tolerance);

}  // namespace tetfront::coastal::detail
