#include "surface/detail/remesh_passes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "core/error.hpp"
#include "surface/detail/format.hpp"

namespace tetfront::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Shape floor of a created triangle: 2 sqrt(3) |n| / (sum of squared edges), 1 for equilateral;
// 1e-3 is a needle of ~0.03 degrees: only degenerate triangles are refused on that ground.
constexpr double kMinShape = 1e-3;

double shape(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double edges2 = squared_distance(a, b) + squared_distance(b, c) + squared_distance(c, a);
  return edges2 > 0.0 ? 2.0 * std::sqrt(3.0) * norm(cross(b - a, c - a)) / edges2 : 0.0;
}

// A triangle replacing one of unit normal `old_normal` is acceptable: not degenerate, turned
// by less than the guard angle and, for a height field, facing up or down as before. Each
// refusal is counted by the guard that made it (the report's guard_refusals_*), which tells
// why a surface could not be remeshed (a cliff of a height field: the z-sign guard).
bool acceptable(const RemeshContext& ctx, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& old_normal) {
  if (shape(a, b, c) < kMinShape) {
    ++ctx.report.guard_refusals_shape;
    return false;
  }
  const Vec3 normal = normalized(cross(b - a, c - a));
  if (ctx.keep_normal_z_sign && !(normal.z * old_normal.z > 0.0)) {
    ++ctx.report.guard_refusals_height_field;
    return false;
  }
  if (dot(normal, old_normal) >= ctx.cos_max_normal_change) return true;
  ++ctx.report.guard_refusals_fold;
  return false;
}

Vec3 unit_normal(const RemeshMesh& m, Index f) { return normalized(m.face_normal_unnormalized(f)); }

double angle_at(const Vec3& apex, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - apex, v = q - apex;
  return std::atan2(norm(cross(u, v)), dot(u, v));
}

double min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)});
}

bool alive_edge(const RemeshMesh& m, Index h) { return m.face_alive[h / 3] && m.opposite[h] > h; }

// Can the origin of h be collapsed into its target? Topology and feature rules first (cheap),
// then the edge-length rule, then the geometric guard (counted when it refuses).
bool collapse_allowed(RemeshContext& ctx, Index h) {
  RemeshMesh& m = ctx.mesh;
  const Index g = m.opposite[h];
  const Index a = m.origin[h], b = m.target(h);
  if (m.edge_frozen(h) || !m.movable(a)) return false;
  if (m.kind[a] == NodeKind::Feature && (!m.is_feature(h) || m.chain[h] != m.vertex_chain[a])) return false;
  const Index h1 = next_halfedge(h), h2 = prev_halfedge(h), g1 = next_halfedge(g), g2 = prev_halfedge(g);
  if ((m.is_feature(h1) && m.is_feature(h2)) || (m.is_feature(g1) && m.is_feature(g2))) return false;
  const Index c = m.origin[h2], d = m.origin[g2];
  if (c == d || m.valence(c) <= 3 || m.valence(d) <= 3) return false;
  // Link condition: a and b share exactly the neighbours c and d.
  std::size_t common = 0;
  m.for_each_outgoing(a, [&](Index x) {
    const Index y = m.target(x);
    if (y != b && m.find_halfedge(b, y) != kNoIndex) ++common;
  });
  if (common != 2) return false;
  const Vec3 pb = m.position[b];
  bool ok = true;
  m.for_each_outgoing(a, [&](Index x) {
    if (!ok) return;
    const Index y = m.target(x);
    if (y != b && distance(pb, m.position[y]) > 4.0 / 3.0 * ctx.spacing_at(0.5 * (pb + m.position[y]))) ok = false;
  });
  if (!ok) return false;
  m.for_each_outgoing(a, [&](Index x) {
    const Index f = x / 3;
    if (!ok || f == h / 3 || f == g / 3) return;
    const Vec3 p1 = m.position[m.target(x)], p2 = m.position[m.origin[prev_halfedge(x)]];
    if (!acceptable(ctx, pb, p1, p2, unit_normal(m, f))) ok = false;
  });
  if (!ok) ++ctx.report.rejected_collapses;
  return ok;
}

// The new vertex of a split of h, or false when the guard refuses the four new triangles.
bool split_edge(RemeshContext& ctx, Index h) {
  RemeshMesh& m = ctx.mesh;
  const Index g = m.opposite[h];
  const Index a = m.origin[h], b = m.target(h);
  const Index c = m.origin[prev_halfedge(h)], d = m.origin[prev_halfedge(g)];
  const Vec3 mid = 0.5 * (m.position[a] + m.position[b]);
  const bool feature = m.is_feature(h);
  const Vec3 p = feature ? ctx.project_to_chain(m.chain[h], mid) : ctx.project_to_region(m.face_region[h / 3], mid);
  const Vec3 pa = m.position[a], pb = m.position[b], pc = m.position[c], pd = m.position[d];
  const Vec3 n0 = unit_normal(m, h / 3), n1 = unit_normal(m, g / 3);
  if (!acceptable(ctx, pa, p, pc, n0) || !acceptable(ctx, p, pb, pc, n0) || !acceptable(ctx, pb, p, pd, n1) ||
      !acceptable(ctx, p, pa, pd, n1)) {
    ++ctx.report.rejected_splits;
    return false;
  }
  m.split(h, p, feature ? NodeKind::Feature : NodeKind::Smooth, feature ? m.chain[h] : kNoIndex);
  ++ctx.report.splits;
  return true;
}

// Checks shared by both kinds of flip: an interior, unfrozen, non-feature edge whose flip keeps
// the surface a simplicial manifold and passes the guard.
bool flip_allowed(RemeshContext& ctx, Index h) {
  RemeshMesh& m = ctx.mesh;
  if (m.is_feature(h) || m.edge_frozen(h)) return false;
  const Index g = m.opposite[h];
  const Index a = m.origin[h], b = m.target(h), c = m.origin[prev_halfedge(h)], d = m.origin[prev_halfedge(g)];
  if (c == d || m.valence(a) <= 3 || m.valence(b) <= 3 || m.find_halfedge(c, d) != kNoIndex) return false;
  const Vec3 pa = m.position[a], pb = m.position[b], pc = m.position[c], pd = m.position[d];
  const Vec3 n0 = unit_normal(m, h / 3), n1 = unit_normal(m, g / 3);
  const bool ok = acceptable(ctx, pa, pd, pc, n0) && acceptable(ctx, pa, pd, pc, n1) &&
                  acceptable(ctx, pd, pb, pc, n0) && acceptable(ctx, pd, pb, pc, n1);
  if (!ok) ++ctx.report.rejected_flips;
  return ok;
}

int valence_excess(std::size_t valence) { return std::abs(static_cast<int>(valence) - 6); }

}  // namespace

double RemeshContext::spacing_at(const Vec3& p) const {
  const double s = spacing(p);
  if (!(std::isfinite(s) && s > 0.0))
    throw InputError({}, fmt::format("remesh: the spacing at {} is {}, not a finite length > 0", format_point(p), s),
                     "check the surface spacing of the deck (default, min/max, clustering nodes)");
  return s;
}

Vec3 RemeshContext::project_to_region(Index region, const Vec3& q) const {
  const RemeshLocator::FacetHit hit = locator.nearest_facet(q, region);
  if (hit.facet == kNoTriangle) return q;
  if (exact.onto_surface) return exact.onto_surface(hit.facet, q);
  return surface.point_on_facet(hit.facet, hit.weights);
}

Vec3 RemeshContext::project_to_chain(Index chain, const Vec3& q) const {
  const RemeshLocator::EdgeHit hit = locator.nearest_feature_edge(q, chain);
  if (hit.edge == kNoIndex) return q;
  if (exact.onto_feature) {
    const Index h = features.edge_halfedge[hit.edge];
    return exact.onto_feature(h / 3, features.opposite[h] / 3, q);
  }
  return surface.point_on_edge(hit.edge, hit.t);
}

void split_long_edges(RemeshContext& ctx) {
  RemeshMesh& m = ctx.mesh;
  // Longest first (relative to the target), over the edges long at the start of the pass, so a
  // triangle is cut across its longest edge first (as in Rivara's bisection, which keeps the
  // shapes bounded); passes repeat until no edge is long, halving a long input edge each time.
  struct Long {
    double ratio;
    Index a, b;
  };
  std::vector<Long> queue;
  for (int pass = 0; pass < 64; ++pass) {
    queue.clear();
    for (Index h = 0; h < 3 * m.face_slots(); ++h) {
      if (!alive_edge(m, h) || m.edge_frozen(h)) continue;
      const Index a = m.origin[h], b = m.target(h);
      const double ratio = distance(m.position[a], m.position[b]) / ctx.target_length(a, b);
      if (ratio > 4.0 / 3.0) queue.push_back({ratio, std::min(a, b), std::max(a, b)});
    }
    std::sort(queue.begin(), queue.end(), [](const Long& x, const Long& y) {
      return x.ratio != y.ratio ? x.ratio > y.ratio : (x.a != y.a ? x.a < y.a : x.b < y.b);
    });
    std::size_t done = 0;
    for (const Long& e : queue) {
      const Index h = m.find_halfedge(e.a, e.b);
      if (h == kNoIndex) continue;  // cut already by an earlier split of this pass
      if (split_edge(ctx, h)) ++done;
    }
    if (done == 0) break;
  }
}

void collapse_short_edges(RemeshContext& ctx) {
  RemeshMesh& m = ctx.mesh;
  for (Index h = 0; h < 3 * m.face_slots(); ++h) {
    if (!alive_edge(m, h)) continue;
    const Index a = m.origin[h], b = m.target(h);
    if (distance(m.position[a], m.position[b]) >= 4.0 / 5.0 * ctx.target_length(a, b)) continue;
    // Prefer removing the less constrained end; ties: remove the origin of the lower half-edge.
    const Index g = m.opposite[h];
    const bool b_first = m.kind[a] != NodeKind::Smooth && m.kind[b] == NodeKind::Smooth;
    const Index first = b_first ? g : h, second = b_first ? h : g;
    for (const Index x : {first, second}) {
      if (collapse_allowed(ctx, x)) {
        m.collapse(x);
        ++ctx.report.collapses;
        break;
      }
    }
  }
}

void flip_for_valence(RemeshContext& ctx) {
  RemeshMesh& m = ctx.mesh;
  for (Index h = 0; h < 3 * m.face_slots(); ++h) {
    if (!alive_edge(m, h) || m.is_feature(h) || m.edge_frozen(h)) continue;
    const Index g = m.opposite[h];
    const Index a = m.origin[h], b = m.target(h), c = m.origin[prev_halfedge(h)], d = m.origin[prev_halfedge(g)];
    if (c == d) continue;
    const std::size_t va = m.valence(a), vb = m.valence(b), vc = m.valence(c), vd = m.valence(d);
    const int before = valence_excess(va) + valence_excess(vb) + valence_excess(vc) + valence_excess(vd);
    const int after = valence_excess(va - 1) + valence_excess(vb - 1) + valence_excess(vc + 1) + valence_excess(vd + 1);
    if (after >= before || !flip_allowed(ctx, h)) continue;
    m.flip(h);
    ++ctx.report.flips;
  }
}

std::size_t flip_for_angles(RemeshContext& ctx, int max_passes) {
  RemeshMesh& m = ctx.mesh;
  std::size_t total = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    std::size_t done = 0;
    for (Index h = 0; h < 3 * m.face_slots(); ++h) {
      if (!alive_edge(m, h) || m.is_feature(h) || m.edge_frozen(h)) continue;
      const Index g = m.opposite[h];
      const Index a = m.origin[h], b = m.target(h), c = m.origin[prev_halfedge(h)], d = m.origin[prev_halfedge(g)];
      const Vec3 pa = m.position[a], pb = m.position[b], pc = m.position[c], pd = m.position[d];
      if (angle_at(pc, pa, pb) + angle_at(pd, pa, pb) <= kPi + 1e-9) continue;
      const double before = std::min(min_angle(pa, pb, pc), min_angle(pb, pa, pd));
      const double after = std::min(min_angle(pa, pd, pc), min_angle(pd, pb, pc));
      if (after <= before + 1e-9 || !flip_allowed(ctx, h)) continue;
      m.flip(h);
      ++ctx.report.flips;
      ++done;
    }
    total += done;
    if (done == 0) break;
  }
  return total;
}

namespace {

// Smallest angle of the faces around v, skipping faces skip0 and skip1; with `moved`, v placed
// at *moved.
double star_min_angle(const RemeshMesh& m, Index v, Index skip0, Index skip1, const Vec3* moved) {
  double smallest = kPi;
  const Vec3 p = moved ? *moved : m.position[v];
  m.for_each_outgoing(v, [&](Index x) {
    const Index f = x / 3;
    if (f == skip0 || f == skip1) return;
    smallest = std::min(smallest, min_angle(p, m.position[m.target(x)], m.position[m.origin[prev_halfedge(x)]]));
  });
  return smallest;
}

}  // namespace

namespace {

// The directions in which a corner may move to repair an angle: 8 in its tangent plane (the
// plane of the summed normals of its faces) for a smooth vertex, the two along its feature line
// (the chord of its two feature neighbours) for a feature vertex; empty when it has none.
std::vector<Vec3> move_directions(const RemeshMesh& m, Index v) {
  std::vector<Vec3> out;
  if (m.kind[v] == NodeKind::Smooth) {
    Vec3 normal{0, 0, 0};
    m.for_each_outgoing(v, [&](Index x) { normal += m.face_normal_unnormalized(x / 3); });
    const Vec3 n = normalized(normal);
    const Vec3 seed = std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 t1 = normalized(cross(n, seed)), t2 = cross(n, t1);
    for (int k = 0; k < 8; ++k) out.push_back(std::cos(k * kPi / 4) * t1 + std::sin(k * kPi / 4) * t2);
    return out;
  }
  std::array<Index, 2> ends{kNoIndex, kNoIndex};
  int found = 0;
  m.for_each_outgoing(v, [&](Index x) {
    if (m.is_feature(x) && found < 2) ends[found++] = m.target(x);
  });
  if (found == 2) {
    const Vec3 t = normalized(m.position[ends[1]] - m.position[ends[0]]);
    out = {t, -1.0 * t};
  }
  return out;
}

// Moves the movable corners of face f, one at a time, by a compass search that maximises the
// smallest angle of the corner's star (steps of 0.3 x its shortest edge, halved when no
// direction helps, 12 steps at most), each step projected onto the surface and guarded. Returns
// true when a corner moved.
bool relocate_for_angle(RemeshContext& ctx, Index f) {
  RemeshMesh& m = ctx.mesh;
  bool moved = false;
  for (Index k = 3 * f; k < 3 * f + 3; ++k) {
    const Index v = m.origin[k];
    if (!m.movable(v)) continue;
    const std::vector<Vec3> directions = move_directions(m, v);
    if (directions.empty()) continue;
    const Index region = m.kind[v] == NodeKind::Smooth ? m.face_region[m.vertex_halfedge[v] / 3] : kNoIndex;
    double step = HUGE_VAL;
    m.for_each_outgoing(v, [&](Index x) { step = std::min(step, distance(m.position[v], m.position[m.target(x)])); });
    step *= 0.3;
    Vec3 best_position = m.position[v];
    double best = star_min_angle(m, v, kNoIndex, kNoIndex, nullptr);
    for (int iteration = 0; iteration < 12; ++iteration) {
      bool improved = false;
      for (const Vec3& d : directions) {
        const Vec3 q = best_position + step * d;
        const Vec3 candidate = region != kNoIndex ? ctx.project_to_region(region, q) : ctx.project_to_chain(m.vertex_chain[v], q);
        const double value = star_min_angle(m, v, kNoIndex, kNoIndex, &candidate);
        if (value <= best + 1e-9) continue;
        bool ok = true;
        m.for_each_outgoing(v, [&](Index x) {
          if (ok && !acceptable(ctx, candidate, m.position[m.target(x)], m.position[m.origin[prev_halfedge(x)]],
                                unit_normal(m, x / 3)))
            ok = false;
        });
        if (!ok) continue;
        best = value;
        best_position = candidate;
        improved = true;
      }
      if (!improved) step *= 0.5;
    }
    if (best_position == m.position[v]) continue;
    m.position[v] = best_position;
    ++ctx.report.moves;
    moved = true;
  }
  return moved;
}

}  // namespace

std::size_t improve_small_angles(RemeshContext& ctx, double min_angle_deg) {
  RemeshMesh& m = ctx.mesh;
  const double threshold = min_angle_deg * kPi / 180.0;
  std::size_t done = 0;
  const auto face_min_angle = [&](Index f) {
    return min_angle(m.position[m.origin[3 * f]], m.position[m.origin[3 * f + 1]], m.position[m.origin[3 * f + 2]]);
  };
  for (Index f = 0; f < m.face_slots(); ++f) {
    if (!m.face_alive[f] || m.face_frozen[f] || face_min_angle(f) >= threshold) continue;
    if (relocate_for_angle(ctx, f)) {
      ++done;
      if (face_min_angle(f) >= threshold) continue;
    }
    Index best = kNoIndex;
    double best_after = -1.0;
    for (Index e = 3 * f; e < 3 * f + 3; ++e)
      for (const Index h : {e, m.opposite[e]}) {
        const Index a = m.origin[h], b = m.target(h), g = m.opposite[h];
        const double before =
            std::min(star_min_angle(m, a, kNoIndex, kNoIndex, nullptr), star_min_angle(m, b, kNoIndex, kNoIndex, nullptr));
        const double after = std::min(star_min_angle(m, a, h / 3, g / 3, &m.position[b]),
                                      star_min_angle(m, b, h / 3, g / 3, nullptr));
        if (after <= before + 1e-9 || after <= best_after || !collapse_allowed(ctx, h)) continue;
        best = h;
        best_after = after;
      }
    if (best == kNoIndex) continue;
    m.collapse(best);
    ++ctx.report.collapses;
    ++done;
  }
  return done;
}

void smooth_tangentially(RemeshContext& ctx) {
  RemeshMesh& m = ctx.mesh;
  const std::size_t nv = m.vertex_slots();
  // Targets from the current positions (Jacobi), applied in id order, each guarded.
  std::vector<Vec3> target(nv);
  std::vector<std::uint8_t> has_target(nv, 0);
  for (Index v = 0; v < nv; ++v) {
    if (m.vertex_halfedge[v] == kNoIndex || !m.movable(v)) continue;
    const Vec3 p = m.position[v];
    if (m.kind[v] == NodeKind::Smooth) {
      Vec3 weighted{0, 0, 0}, normal{0, 0, 0};
      double area = 0.0;
      m.for_each_outgoing(v, [&](Index x) {
        const Vec3 n = m.face_normal_unnormalized(x / 3);
        const Vec3 q1 = m.position[m.target(x)], q2 = m.position[m.origin[prev_halfedge(x)]];
        const double w = norm(n);
        weighted += (w / 3.0) * (p + q1 + q2);
        area += w;
        normal += n;
      });
      if (!(area > 0.0)) continue;
      const Vec3 n = normalized(normal);
      const Vec3 move = weighted / area - p;
      target[v] = p + move - dot(move, n) * n;
    } else {
      // Along the feature line: the midpoint of the two feature neighbours, projected on their
      // chord direction.
      std::array<Index, 2> ends{kNoIndex, kNoIndex};
      int found = 0;
      m.for_each_outgoing(v, [&](Index x) {
        if (m.is_feature(x) && found < 2) ends[found++] = m.target(x);
      });
      if (found != 2) continue;
      const Vec3 e0 = m.position[ends[0]], e1 = m.position[ends[1]];
      const Vec3 t = normalized(e1 - e0);
      target[v] = p + dot(0.5 * (e0 + e1) - p, t) * t;
    }
    has_target[v] = 1;
  }
  for (Index v = 0; v < nv; ++v) {
    if (!has_target[v]) continue;
    const Vec3 p = m.kind[v] == NodeKind::Smooth
                       ? ctx.project_to_region(m.face_region[m.vertex_halfedge[v] / 3], target[v])
                       : ctx.project_to_chain(m.vertex_chain[v], target[v]);
    bool ok = true;
    m.for_each_outgoing(v, [&](Index x) {
      if (!ok) return;
      const Vec3 q1 = m.position[m.target(x)], q2 = m.position[m.origin[prev_halfedge(x)]];
      if (!acceptable(ctx, p, q1, q2, unit_normal(m, x / 3))) ok = false;
    });
    if (!ok) {
      ++ctx.report.rejected_moves;
      continue;
    }
    m.position[v] = p;
    ++ctx.report.moves;
  }
}

}  // namespace tetfront::detail
