#include "sizing/inverse_power.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geom/predicates.hpp"

namespace tetfront {

namespace {

// Closed enclosure of p by the tetrahedron (a, b, c, d), which must be non-degenerate.
bool tet_encloses(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Orientation s = orient3d(a, b, c, d);
  if (s == Orientation::Zero) return false;
  auto agrees = [s](Orientation o) { return o == s || o == Orientation::Zero; };
  return agrees(orient3d(p, b, c, d)) && agrees(orient3d(a, p, c, d)) &&
         agrees(orient3d(a, b, p, d)) && agrees(orient3d(a, b, c, p));
}

bool collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d_projected(a, b, c, axis) != Orientation::Zero) return false;
  return true;
}

}  // namespace

NodeSelection select_enclosing_nodes(const Vec3& p,
                                     std::span<const PointKdTree::Neighbour> candidates,
                                     std::span<const Vec3> positions) {
  NodeSelection result;
  if (candidates.empty()) return result;
  const Index first = candidates[0].id;
  if (candidates[0].squared_distance == 0.0) {
    result.outcome = SelectionOutcome::Coincident;
    result.ids[0] = first;
    result.count = 1;
    return result;
  }
  const std::size_t k = candidates.size();
  const Vec3 r1 = positions[first] - p;

  std::size_t second = k;
  for (std::size_t i = 1; i < k && second == k; ++i)
    if (dot(r1, positions[candidates[i].id] - p) <= 0.0) second = i;
  if (second == k) return result;

  const Vec3 a12 = normalized(r1) + normalized(positions[candidates[second].id] - p);
  std::size_t third = k;
  for (std::size_t i = 1; i < k && third == k; ++i) {
    if (i == second) continue;
    const Vec3 sum = a12 + normalized(positions[candidates[i].id] - p);
    if (squared_norm(sum) <= 1.0) third = i;
  }
  if (third == k) return result;

  const Vec3& a = positions[first];
  const Vec3& b = positions[candidates[second].id];
  const Vec3& c = positions[candidates[third].id];
  if (collinear(a, b, c)) return result;
  const bool coplanar = orient3d(a, b, c, p) == Orientation::Zero;

  // best[0]: the nearest enclosing fourth node (non-coplanar case, or the positive side);
  // best[1]: the negative side, used only in the coplanar case.
  std::size_t best[2] = {k, k};
  for (std::size_t i = 1; i < k; ++i) {
    if (i == second || i == third) continue;
    const Vec3& d = positions[candidates[i].id];
    const int side = coplanar && orient3d(a, b, c, d) == Orientation::Negative ? 1 : 0;
    if (best[side] != k) continue;
    if (tet_encloses(p, a, b, c, d)) best[side] = i;
    if (best[0] != k && (!coplanar || best[1] != k)) break;
  }
  std::size_t fourth = best[0];
  if (coplanar && best[1] != k) {
    // The two perturbations: keep the smaller tetrahedron, the nearer node on a tie.
    const double v1 = best[0] == k ? HUGE_VAL
                                   : std::fabs(orient3d_fast(a, b, c, positions[candidates[best[0]].id]));
    const double v2 = std::fabs(orient3d_fast(a, b, c, positions[candidates[best[1]].id]));
    if (v2 < v1 || (v2 == v1 && best[1] < best[0])) fourth = best[1];
  }
  if (fourth == k) return result;
  result.outcome = coplanar ? SelectionOutcome::EnclosingCoplanar : SelectionOutcome::Enclosing;
  result.ids = {first, candidates[second].id, candidates[third].id, candidates[fourth].id};
  result.count = 4;
  return result;
}

InversePowerInterpolator::InversePowerInterpolator(std::vector<SpacingNode> nodes,
                                                   InversePowerOptions options)
    : options_(options) {
  if (nodes.empty()) throw std::invalid_argument("inverse-power interpolation: no spacing nodes");
  if (options.power < 1 || options.power > 8)
    throw std::invalid_argument("inverse-power interpolation: power m must be in [1, 8]");
  if (options.points < 1 || options.points > 64)
    throw std::invalid_argument("inverse-power interpolation: points n must be in [1, 64]");
  if (options.candidates < 4 || options.candidates > 4096)
    throw std::invalid_argument("inverse-power interpolation: candidates must be in [4, 4096]");
  if (options.candidates < options.points)
    throw std::invalid_argument("inverse-power interpolation: candidates must be >= points n");
  positions_.reserve(nodes.size());
  spacing_.reserve(nodes.size());
  min_spacing_ = HUGE_VAL;
  max_spacing_ = 0.0;
  for (const SpacingNode& node : nodes) {
    if (!(std::isfinite(node.spacing) && node.spacing > 0.0))
      throw std::invalid_argument("inverse-power interpolation: spacing must be finite and > 0");
    positions_.push_back(node.position);
    spacing_.push_back(node.spacing);
    bounds_.add(node.position);
    min_spacing_ = std::min(min_spacing_, node.spacing);
    max_spacing_ = std::max(max_spacing_, node.spacing);
  }
  tree_ = PointKdTree(positions_);
}

NodeSelection InversePowerInterpolator::select_with(
    const Vec3& p, std::vector<PointKdTree::Neighbour>& candidates) const {
  std::size_t k = static_cast<std::size_t>(options_.candidates);
  NodeSelection s;
  for (int attempt = 0; attempt < 2; ++attempt, k *= 4) {
    tree_.nearest(p, k, candidates);
    s = select_enclosing_nodes(p, candidates, positions_);
    if (s.outcome != SelectionOutcome::Fallback || candidates.size() < k) break;
  }
  return s;
}

NodeSelection InversePowerInterpolator::select(const Vec3& p) const {
  std::vector<PointKdTree::Neighbour> candidates;
  return select_with(p, candidates);
}

double InversePowerInterpolator::weighted_mean(const Vec3& p, std::span<const Index> ids) const {
  double d2_min = HUGE_VAL;
  for (Index id : ids) d2_min = std::min(d2_min, squared_distance(p, positions_[id]));
  // Weights scaled by d_min^m so that they lie in (0, 1]: no overflow for close nodes. The
  // mean is taken about the first value so that a constant field comes out exact.
  const double reference = spacing_[ids[0]];
  double lo = reference, hi = reference, weight_sum = 0.0, weighted = 0.0;
  for (Index id : ids) {
    const double ratio = d2_min / squared_distance(p, positions_[id]);
    const double w = options_.power == 2 ? ratio : std::pow(ratio, 0.5 * options_.power);
    weight_sum += w;
    weighted += w * (spacing_[id] - reference);
    lo = std::min(lo, spacing_[id]);
    hi = std::max(hi, spacing_[id]);
  }
  return std::clamp(reference + weighted / weight_sum, lo, hi);
}

double InversePowerInterpolator::evaluate(const Vec3& p, SelectionOutcome* outcome) const {
  std::vector<PointKdTree::Neighbour> candidates;
  const NodeSelection s = select_with(p, candidates);
  if (outcome) *outcome = s.outcome;
  if (s.outcome == SelectionOutcome::Coincident) {
    double value = spacing_[s.ids[0]];
    for (const auto& n : candidates)
      if (n.squared_distance == 0.0) value = std::min(value, spacing_[n.id]);
    return value;
  }
  if (s.outcome != SelectionOutcome::Fallback)
    return weighted_mean(p, std::span<const Index>(s.ids.data(), 4));
  // Fallback: the n nearest (the candidate list is sorted and holds at least n entries, or
  // all the nodes when there are fewer).
  std::array<Index, 64> ids{};
  const std::size_t n = std::min(candidates.size(), static_cast<std::size_t>(options_.points));
  for (std::size_t i = 0; i < n; ++i) ids[i] = candidates[i].id;
  return weighted_mean(p, std::span<const Index>(ids.data(), n));
}

}  // namespace tetfront
