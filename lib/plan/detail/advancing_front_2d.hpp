// The 2D advancing front (Lo 1985, Peraire et al. 1987; the surface stage of Chan &
// Anastasiou): triangulates one plan region, bounded by closed loops of boundary nodes whose
// edges have the region on their left, with interior nodes placed by the spacing function.
//
// One step takes the shortest live front edge ab (heap keyed by (length^2, edge id)), places
// the ideal apex p on its left at distance d = clamp(spacing, 0.55 L, 2 L) from a and b, and
// tries, in order: front nodes within node_exclusion d of p (nearest first), p itself (if no
// node is within node_exclusion d and no front edge within edge_exclusion d), then the other
// front nodes within 2 d of p (best smallest angle first; at the first attempt only those
// making a smallest angle >= 15 degrees). A candidate c is valid when orient(a, b, c) > 0, the
// new edges bc and ca neither cross nor touch any front edge (except along the edges they
// close, and at shared endpoints), and no front node lies in the closed triangle: all exact
// (detail/exact_2d.hpp), the edges and nodes near the triangle found through bucket grids.
// An edge without a valid candidate is deferred; when the heap runs dry the deferred edges are
// retried with the exclusion distances scaled by 0.6 and wider searches. After max_attempts,
// the fallback closes the edge with the valid front node of best smallest angle found in a
// search radius that doubles until the whole region is covered: an edge of a polygonal region
// always has such a node (the constrained Delaunay triangle on it), so the front always
// closes, adding no nodes. Fallback triangles are counted.
//
// Cost: O(1) expected per step for a spacing that varies smoothly relative to the grid cell
// (the mean boundary edge length); the fallback costs O(front nodes in its radius) per
// triangle, and is rare.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "mesh/ids.hpp"
#include "plan/discretize.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

struct Front2dOptions {
  double min_distance_ratio = 0.55;  // apex distance from a, b at least this x edge length
  double max_distance_ratio = 2.0;   // and at most this
  double node_exclusion = 0.7;       // a new node keeps this x d from every node
  double edge_exclusion = 0.45;      // and this x d from every front edge
  int max_attempts = 3;              // tries of an edge before the fallback closes it
};

struct FrontResult {
  std::vector<Vec2> points;                       // boundary nodes first (unchanged), then new ones
  std::vector<std::array<Index, 3>> triangles;    // counter-clockwise
  std::size_t fallback_triangles = 0;             // closed by the fallback
  std::size_t deferred_edges = 0;                 // times an edge was put back for later
};

// points: the boundary nodes; loops: closed index loops over them, edge k from loop[k] to
// loop[k + 1 mod n], the region on the left of every edge; loops pairwise disjoint and simple.
// Throws MeshingError only if the fallback finds no valid node, which the precondition rules
// out (an internal failure).
FrontResult advance_front(std::vector<Vec2> points, const std::vector<std::vector<Index>>& loops,
                          const PlanSpacing& spacing, const Front2dOptions& options);

}  // namespace tetfront::plan::detail
