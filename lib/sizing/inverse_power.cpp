#include "sizing/inverse_power.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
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

// True unless the whole box lies strictly in {x : n . x > offset} by more than a rounding
// margin: a conservative prune for the region n . x <= offset.
bool box_meets_halfspace(const Box3& box, const Vec3& n, double offset) {
  double lowest = 0.0, scale = std::fabs(offset);
  for (int a = 0; a < 3; ++a) {
    lowest += n[a] * (n[a] > 0.0 ? box.lo[a] : box.hi[a]);
    scale += std::fabs(n[a]) * std::max(std::fabs(box.lo[a]), std::fabs(box.hi[a]));
  }
  return lowest <= offset + 1e-9 * scale;
}

// A circular cone with apex p, unit axis w and half-angle theta (radians), with theta's cosine
// and sine for box_meets_cone's quick decisions.
struct Cone {
  Vec3 p, w;
  double theta, cos_theta, sin_theta;
};

// True unless the box lies entirely outside the cone: conservative, through the box's
// bounding sphere (centre at angle phi from the axis, seen under the half-angle beta):
// phi <= theta + beta + 1e-9. The angles cost an acos and an asin; the same decision follows
// from cosines, cos phi against cos(theta + beta), wherever the two differ by more than
// kBand (far beyond the rounding of either form: cos is 1-Lipschitz, so a cosine gap of kBand
// is an angle gap of at least kBand, and both forms err by ~1e-15): only boxes within the band,
// or with theta + beta near pi, take the angles. Same decisions as the angles alone.
bool box_meets_cone(const Box3& box, const Cone& cone) {
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  const double radius = 0.5 * distance(box.lo, box.hi);
  const Vec3 v = centre - cone.p;
  const double length = norm(v);
  if (length <= radius) return true;
  const double cos_phi = std::clamp(dot(v, cone.w) / length, -1.0, 1.0);
  const double sin_beta = radius / length, cos_beta = std::sqrt(std::max(0.0, 1.0 - sin_beta * sin_beta));
  const double sin_sum = cone.sin_theta * cos_beta + cone.cos_theta * sin_beta;  // sin(theta + beta)
  constexpr double kBand = 1e-7;
  if (sin_sum > kBand) {  // theta + beta clearly below pi: cos is decreasing there
    const double cos_sum = cone.cos_theta * cos_beta - cone.sin_theta * sin_beta;
    if (cos_phi > cos_sum + kBand) return true;
    if (cos_phi < cos_sum - kBand) return false;
  }
  const double phi = std::acos(cos_phi);
  return phi <= cone.theta + std::asin(sin_beta) + 1e-9;
}

// Closed containment of p in the triangle abc, p on its plane: exact, in the projection that
// drops the normal's largest axis (the projection keeps the triangle non-degenerate).
bool triangle_contains_coplanar(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  int drop = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z)
                 ? 0
                 : (std::fabs(n.y) >= std::fabs(n.z) ? 1 : 2);
  Orientation s = orient2d_projected(a, b, c, drop);
  // Rounding may have picked a degenerate projection: take the first one that is not (the
  // triangle is not collinear, so one exists).
  for (int axis = 0; axis < 3 && s == Orientation::Zero; ++axis) s = orient2d_projected(a, b, c, drop = axis);
  auto agrees = [s](Orientation o) { return o == s || o == Orientation::Zero; };
  return agrees(orient2d_projected(a, b, p, drop)) && agrees(orient2d_projected(b, c, p, drop)) &&
         agrees(orient2d_projected(c, a, p, drop));
}

// The directions of the hull test: the 26 axis, edge and corner directions of a cube (exact
// for boxes and slabs) and a Fibonacci sphere of kSphereDirections (a point more than ~0.5 %
// of its distance from the centre outside a sphere's hull is caught).
constexpr int kSphereDirections = 230;

std::vector<Vec3> hull_directions() {
  std::vector<Vec3> directions;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) directions.push_back(normalized(Vec3{double(x), double(y), double(z)}));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSphereDirections; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kSphereDirections;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    directions.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return directions;
}

}  // namespace

NodeSelection select_enclosing_nodes(const Vec3& p, const PointKdTree& tree, std::size_t budget,
                                     PointKdTree::SearchCounters* counters) {
  NodeSelection result;
  if (tree.size() == 0) return result;

  // Fast path: the first accepted node of the sorted list of the kFastCandidates nearest is
  // the global answer (every nearer node is in the list). Only when the list has none does
  // the constrained search over the whole tree run.
  constexpr std::size_t kFastCandidates = 32;
  std::vector<PointKdTree::Neighbour> near;
  tree.nearest(p, kFastCandidates, near);
  const bool list_is_everything = near.size() == tree.size();
  auto find = [&](auto&& accept, auto&& may_contain) -> PointKdTree::Neighbour {
    for (const auto& n : near)
      if (accept(n.id)) return n;
    if (list_is_everything) return {kNoIndex, HUGE_VAL};
    return tree.nearest_if(p, accept, may_contain, budget, counters);
  };

  // Rule 1: the nearest node.
  const PointKdTree::Neighbour n1 = near[0];
  if (n1.squared_distance == 0.0) {
    result.outcome = SelectionOutcome::Coincident;
    result.ids[0] = n1.id;
    result.count = 1;
    return result;
  }
  const Vec3& a = tree.point(n1.id);
  const Vec3 r1 = a - p;

  // Rule 2: the nearest with r01 . r02 <= 0.
  const PointKdTree::Neighbour n2 =
      find([&](Index id) { return id != n1.id && dot(r1, tree.point(id) - p) <= 0.0; },
           [&](const Box3& box) { return box_meets_halfspace(box, r1, dot(r1, p)); });
  if (n2.id == kNoIndex) return result;
  const Vec3& b = tree.point(n2.id);

  // Rule 3: the nearest with |a01 + a02 + a03| <= 1. With A = a01 + a02 that is
  // A . a03 <= -|A|^2 / 2: the cone about -A of half-angle acos(|A| / 2), inside the
  // half-space A . (x - p) <= 0.
  const Vec3 sum12 = normalized(r1) + normalized(b - p);
  const double sum12_norm = norm(sum12);
  const Vec3 cone_axis = sum12_norm > 0.0 ? -sum12 / sum12_norm : Vec3{1, 0, 0};
  const double cone_angle = sum12_norm > 0.0 ? std::acos(std::min(1.0, 0.5 * sum12_norm)) : M_PI;
  const Cone cone{p, cone_axis, cone_angle, std::cos(cone_angle), std::sin(cone_angle)};
  const PointKdTree::Neighbour n3 = find(
      [&](Index id) {
        return id != n1.id && id != n2.id && squared_norm(sum12 + normalized(tree.point(id) - p)) <= 1.0;
      },
      [&](const Box3& box) {
        return box_meets_halfspace(box, sum12, dot(sum12, p)) && box_meets_cone(box, cone);
      });
  if (n3.id == kNoIndex) return result;
  const Vec3& c = tree.point(n3.id);
  if (collinear(a, b, c)) return result;
  auto selected = [&](Index id) { return id == n1.id || id == n2.id || id == n3.id; };

  PointKdTree::Neighbour n4{kNoIndex, HUGE_VAL};
  const bool coplanar = orient3d(a, b, c, p) == Orientation::Zero;
  if (!coplanar) {
    // Rule 4: the fourth node lies in the cone {p + sum_i l_i (p - n_i)}; prune by its three
    // face half-spaces.
    const Vec3 e[3] = {p - a, p - b, p - c};
    Vec3 face_normal[3];
    double face_offset[3];
    bool usable[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 m = cross(e[(k + 1) % 3], e[(k + 2) % 3]);
      const double side = dot(m, e[k]);  // the cone is on this side of the face through p
      usable[k] = side != 0.0;
      face_normal[k] = side > 0.0 ? -m : m;  // region: face_normal . x <= face_offset
      face_offset[k] = dot(face_normal[k], p);
    }
    n4 = find([&](Index id) { return !selected(id) && tet_encloses(p, a, b, c, tree.point(id)); },
              [&](const Box3& box) {
                for (int k = 0; k < 3; ++k)
                  if (usable[k] && !box_meets_halfspace(box, face_normal[k], face_offset[k])) return false;
                return true;
              });
    if (n4.id == kNoIndex) return result;
    result.outcome = SelectionOutcome::Enclosing;
  } else {
    // p on the plane of the first three: it must lie in their triangle, and the perturbation to
    // either side picks the nearest node on that side; the smaller tetrahedron wins.
    if (!triangle_contains_coplanar(p, a, b, c)) return result;
    const Vec3 normal = cross(b - a, c - a);
    PointKdTree::Neighbour side_best[2];
    for (int side = 0; side < 2; ++side) {
      const Orientation wanted = side == 0 ? Orientation::Positive : Orientation::Negative;
      const Vec3 n = side == 0 ? -normal : normal;  // region n . x <= n . a
      side_best[side] = find(
          [&](Index id) {
            return !selected(id) && orient3d(a, b, c, tree.point(id)) == wanted &&
                   tet_encloses(p, a, b, c, tree.point(id));
          },
          [&](const Box3& box) { return box_meets_halfspace(box, n, dot(n, a)); });
    }
    auto volume = [&](const PointKdTree::Neighbour& n) {
      return n.id == kNoIndex ? HUGE_VAL : std::fabs(orient3d_fast(a, b, c, tree.point(n.id)));
    };
    const double v0 = volume(side_best[0]), v1 = volume(side_best[1]);
    const bool take_second = v1 < v0 || (v1 == v0 && (side_best[1].squared_distance < side_best[0].squared_distance ||
                                                      (side_best[1].squared_distance == side_best[0].squared_distance &&
                                                       side_best[1].id < side_best[0].id)));
    n4 = take_second ? side_best[1] : side_best[0];
    if (n4.id == kNoIndex) return result;
    result.outcome = SelectionOutcome::EnclosingCoplanar;
  }
  result.ids = {n1.id, n2.id, n3.id, n4.id};
  result.count = 4;
  return result;
}

InversePowerInterpolator::InversePowerInterpolator(std::vector<SpacingNode> nodes,
                                                   InversePowerOptions options)
    : options_(options) {
  require_option(!nodes.empty(), "sizing", "spacing node count", 0.0, "[1, inf)");
  require_option(options.power >= 1 && options.power <= 8, "sizing", "interpolation power", options.power, "[1, 8]");
  require_option(options.points >= 1 && options.points <= 64, "sizing", "interpolation points", options.points, "[1, 64]");
  require_option(options.search_budget >= 16 && options.search_budget <= (1 << 30), "sizing",
                 "interpolation search_budget", options.search_budget, "[16, 2^30]");
  positions_.reserve(nodes.size());
  spacing_.reserve(nodes.size());
  min_spacing_ = HUGE_VAL;
  max_spacing_ = 0.0;
  for (const SpacingNode& node : nodes) {
    if (!(std::isfinite(node.spacing) && node.spacing > 0.0))
      throw InternalError(fmt::format("sizing: the spacing node at ({:.9g}, {:.9g}, {:.9g}) has spacing {}, not finite "
                                      "and > 0; the surface checks and the deck's should have made this impossible, "
                                      "so this is a bug in tetfront: please send the deck",
                                      node.position.x, node.position.y, node.position.z, node.spacing));
    positions_.push_back(node.position);
    spacing_.push_back(node.spacing);
    bounds_.add(node.position);
    min_spacing_ = std::min(min_spacing_, node.spacing);
    max_spacing_ = std::max(max_spacing_, node.spacing);
  }
  tree_ = PointKdTree(positions_);
  directions_ = hull_directions();
  support_.assign(directions_.size(), -HUGE_VAL);
  double largest = 0.0;
  for (const Vec3& x : positions_) {
    largest = std::max(largest, std::fabs(x.x) + std::fabs(x.y) + std::fabs(x.z));
    for (std::size_t d = 0; d < directions_.size(); ++d) support_[d] = std::max(support_[d], dot(directions_[d], x));
  }
  // Each dot product is within a few ulp of |u| (|x| + |y| + |z|): 1e-12 of that is far beyond.
  hull_margin_ = 1e-12 * largest;
}

bool InversePowerInterpolator::provably_outside_hull(const Vec3& p) const {
  const double margin = hull_margin_ + 1e-12 * (std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z));
  for (std::size_t d = 0; d < directions_.size(); ++d)
    if (dot(directions_[d], p) > support_[d] + margin) return true;
  return false;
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

double InversePowerInterpolator::coincident_value(const Vec3& p, Index nearest) const {
  // Several nodes may share the position: the smallest spacing among them.
  double value = spacing_[nearest];
  std::vector<PointKdTree::Neighbour> same;
  tree_.nearest(p, 8, same);
  for (const auto& n : same)
    if (n.squared_distance == 0.0) value = std::min(value, spacing_[n.id]);
  return value;
}

double InversePowerInterpolator::evaluate(const Vec3& p, std::size_t search_budget, SelectionOutcome* outcome,
                                          PointKdTree::SearchCounters* counters) const {
  // No tetrahedron of nodes encloses a point outside their hull: the selection would end in
  // the fallback (after its most expensive searches), so go there directly.
  if (provably_outside_hull(p)) {
    if (outcome) *outcome = SelectionOutcome::Fallback;
    return evaluate_nearest(p);
  }
  const NodeSelection s = select_enclosing_nodes(p, tree_, search_budget, counters);
  if (outcome) *outcome = s.outcome;
  if (s.outcome == SelectionOutcome::Coincident) return coincident_value(p, s.ids[0]);
  if (s.outcome != SelectionOutcome::Fallback) return weighted_mean(p, std::span<const Index>(s.ids.data(), 4));
  return evaluate_nearest(p);
}

double InversePowerInterpolator::evaluate_nearest(const Vec3& p) const {
  std::vector<PointKdTree::Neighbour> near;
  tree_.nearest(p, static_cast<std::size_t>(options_.points), near);
  if (near[0].squared_distance == 0.0) return coincident_value(p, near[0].id);
  std::array<Index, 64> ids{};
  for (std::size_t i = 0; i < near.size(); ++i) ids[i] = near[i].id;
  return weighted_mean(p, std::span<const Index>(ids.data(), near.size()));
}

}  // namespace tetfront
