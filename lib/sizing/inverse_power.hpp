// Inverse-power interpolation of node spacing (paper section 3.1) over the enclosing-tetrahedron
// selection of section 3.2.
//
//   f(p) = sum_i f_i d_i^-m / sum_i d_i^-m
//
// over four nodes chosen so that they surround p "evenly":
//   1. the nearest node n1;
//   2. the nearest n2 making an obtuse (or right) angle with n1 at p: r01 . r02 <= 0;
//   3. the nearest n3 in the back-extension region of n1, n2: |a01 + a02 + a03| <= 1, where
//      a0i are the unit vectors from p to the nodes (a floating-point test: it only steers
//      the choice, the enclosure below is exact);
//   4. the nearest n4 such that the tetrahedron n1 n2 n3 n4 is non-degenerate and encloses p
//      (closed: p may lie on a face), decided with the exact orient3d.
// The paper decides step 4 by "min(V1 V2, V1 V3, ..., V3 V4) >= 0" with V1 = PA.(PB x PC),
// V2 = PA.(PD x PC), V3 = PA.(PB x PD), V4 = PB.(PD x PC). As printed, V2 and V3 have the
// opposite orientation sense to V1 and V4 (at the centroid of the unit tetrahedron the signs
// are -, +, +, -), so the printed test rejects the points it should accept. We use the
// barycentric form instead: orient3d of (p,b,c,d), (a,p,c,d), (a,b,p,d), (a,b,c,p) each equal
// to orient3d(a,b,c,d) or zero.
// When p lies exactly on the plane of n1 n2 n3 (orient3d == 0), the paper perturbs p twice to
// opposite sides of the plane and selects a fourth node on each side; the one giving the
// smaller tetrahedron wins (ties: the nearer). Symbolically that is: among the nodes
// strictly on each side, the nearest that encloses p in the closed sense.
//
// Each "nearest node satisfying ..." is first looked for in the 32 nearest nodes (sorted, so
// the first match there is the global answer); when none of them qualifies, a constrained
// nearest search runs over ALL nodes
// (PointKdTree::nearest_if), with the kd boxes pruned by the rule's region: the half-space
// r01 . (x - p) <= 0 (rule 2), the half-space (a01 + a02) . (x - p) <= 0 that contains the
// cone of rule 3, and the cone {p + sum_i l_i (p - n_i), l_i >= 0} where a fourth node must lie
// for the tetrahedron to enclose p (rule 4; one side of the plane in the coplanar case).
// A fixed candidate list is not enough: with nodes only on the surface, the obtuse partner
// of an interior point lies across the domain. When no enclosing set exists (p outside the
// hull of the nodes, or too few nodes) the interpolation falls back to plain inverse-power
// weighting of the `points` nearest nodes; callers count these fallbacks (design.md). A query
// at a node's exact position returns that node's spacing (the smallest one if several nodes
// share the position).
//
// Cost per query: five constrained kd-tree searches, O(log N) each for well-spread nodes,
// more when many nodes lie just outside a rule's region or nearly equidistant from p; each
// search is capped at search_budget nodes examined (then: Fallback, never a wrong node).
// A point outside the nodes' convex hull can have no enclosing tetrahedron, and its searches
// are the most expensive (each one runs to the budget): evaluate() first tests p against the
// nodes' extent along a fixed set of directions (kHullDirections, O(1) per point; a
// separating plane found this way proves p outside the hull, with a rounding margin) and
// then goes straight to the fallback, the value and outcome the selection would have given.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "geom/vec3.hpp"
#include "sizing/kd_tree.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront {

struct InversePowerOptions {
  int power = 2;        // m: exponent of the inverse-distance weights; range [1, 8]; paper: 2
  int points = 4;       // n: nodes used by the fallback weighting; range [1, 64]; paper: 4
  int search_budget = 1024;  // nodes examined at most per rule search; when a search needs
                        //   more (many nodes nearly equidistant, e.g. deep inside a domain
                        //   whose only nodes are on its surface) the query falls back and
                        //   is counted as such; range [16, 2^30]
};

enum class SelectionOutcome {
  Coincident,         // p is at a node's position
  Enclosing,          // four nodes enclosing p, found by the rules 1-4
  EnclosingCoplanar,  // as Enclosing, through the two-sided perturbation of rule 4
  Fallback,           // no enclosing set exists for the rules: the n nearest
};

struct NodeSelection {
  SelectionOutcome outcome = SelectionOutcome::Fallback;
  std::array<Index, 4> ids{kNoIndex, kNoIndex, kNoIndex, kNoIndex};  // node ids, rules 1..4
  int count = 0;  // number of valid ids: 1 (Coincident), 4 (Enclosing*), 0 (Fallback)
};

// Rules 1-4 over the nodes held by `tree` (ids are the tree's). Returns Coincident when the
// nearest node is at distance 0, Fallback when the rules find no enclosing set. Pure function;
// the enclosure decisions are exact.
// `counters`, when given, receives the constrained searches run (those the fast list of nearest
// nodes did not answer), their steps and the ones that ran out of budget.
NodeSelection select_enclosing_nodes(const Vec3& p, const PointKdTree& tree,
                                     std::size_t search_budget = static_cast<std::size_t>(-1),
                                     PointKdTree::SearchCounters* counters = nullptr);

class InversePowerInterpolator {
 public:
  // Throws InternalError (core/error.hpp) when `nodes` is empty, a spacing is not finite and > 0, or an
  // option is out of range.
  InversePowerInterpolator(std::vector<SpacingNode> nodes, InversePowerOptions options);

  // The interpolated spacing at p; `outcome`, when given, receives how the nodes were chosen.
  // Always within [min, max] of the spacings of the nodes used. Const and thread-safe.
  double evaluate(const Vec3& p, SelectionOutcome* outcome = nullptr) const {
    return evaluate(p, static_cast<std::size_t>(options_.search_budget), outcome);
  }
  // As evaluate(p, outcome), with the rule searches capped at `search_budget` (>= 1) nodes
  // examined instead of the options' budget: a smaller budget falls back sooner. `counters`,
  // when given, receives the selection's searches (select_enclosing_nodes).
  double evaluate(const Vec3& p, std::size_t search_budget, SelectionOutcome* outcome,
                  PointKdTree::SearchCounters* counters = nullptr) const;

  // The fallback alone: inverse-power weighting of the `points` nearest nodes (no selection);
  // at a node's position, that node's spacing (the smallest if several share it).
  double evaluate_nearest(const Vec3& p) const;

  // The selection for p (select_enclosing_nodes over this interpolator's nodes).
  NodeSelection select(const Vec3& p) const {
    return select_enclosing_nodes(p, tree_, static_cast<std::size_t>(options_.search_budget));
  }

  std::size_t size() const { return spacing_.size(); }
  double min_spacing() const { return min_spacing_; }
  double max_spacing() const { return max_spacing_; }
  const Box3& bounds() const { return bounds_; }

 private:
  // True when a plane normal to one of the fixed directions separates p from every node
  // (so p is outside the nodes' convex hull); false says nothing.
  bool provably_outside_hull(const Vec3& p) const;
  double weighted_mean(const Vec3& p, std::span<const Index> ids) const;
  double coincident_value(const Vec3& p, Index nearest) const;

  InversePowerOptions options_;
  std::vector<Vec3> positions_;
  std::vector<double> spacing_;
  PointKdTree tree_;
  Box3 bounds_;
  std::vector<Vec3> directions_;  // unit directions u, and the nodes' extent max_i u . x_i
  std::vector<double> support_;
  double hull_margin_ = 0.0;      // rounding margin of the separation test
  double min_spacing_ = 0.0, max_spacing_ = 0.0;
};

}  // namespace tetfront
