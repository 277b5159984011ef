// Exact self-intersection and crossing-shell test; see check.hpp for the contract.
//
// The broad phase is for_each_box_pair (geom/box_pairs.hpp) over the facets' bounding boxes:
// cell side = twice the mean largest extent of a facet box (twice: fewer cells per facet,
// measured fastest), at most 512 cells along an axis and 32 per facet (a dense grid's offsets
// stay within a few times the entries' memory on large surfaces). Each test is classify_triangles (exact), compared
// with the ids the two facets share, after cheap exact plane and edge-line separation tests
// (separated_by_a_plane) that settle almost every pair of a valid surface.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "core/error.hpp"
#include "geom/box_pairs.hpp"
#include "geom/intersect.hpp"
#include "geom/predicates.hpp"
#include "mesh/adjacency.hpp"
#include "surface/check.hpp"
#include "surface/detail/disjoint_sets.hpp"
#include "surface/detail/format.hpp"

namespace tetfront {

namespace {

int shared_ids(const TriangleIds& f, const TriangleIds& g) {
  int n = 0;
  for (Index a : f)
    for (Index b : g) n += a == b;
  return n;
}

// Whether the contact of two facets sharing `shared` point ids is what a conforming surface has.
bool acceptable(Contact c, int shared) {
  switch (shared) {
    case 0: return c == Contact::Disjoint;
    case 1: return c == Contact::SharedVertex;
    case 2: return c == Contact::SharedEdge;
    default: return false;  // the same face twice
  }
}

// Cheap exact answers for the common pairs, before the full classification: two facets of a
// smooth surface that share an edge or a vertex, or merely have overlapping boxes, are almost
// always separated by a plane through one of them. Returns true when the pair is certainly
// conforming; false means "classify it".
bool separated_by_a_plane(const SurfaceMesh& m, const TriangleIds& f, const TriangleIds& g, int shared) {
  auto strictly_one_side = [&](const TriangleIds& plane, const TriangleIds& other) {
    const Vec3 &a = m.points[plane[0]], &b = m.points[plane[1]], &c = m.points[plane[2]];
    int side = 0;
    for (Index v : other) {
      if (v == plane[0] || v == plane[1] || v == plane[2]) continue;  // a shared point: on the plane
      const int s = sign_of(orient3d(a, b, c, m.points[v]));
      if (s == 0 || (side != 0 && s != side)) return false;
      side = s;
    }
    return true;
  };
  // Sharing edge ab: unless coplanar, they meet exactly in ab. Sharing a vertex or nothing: the
  // other's free corners strictly on one side of a plane.
  auto plane_separates = [&] { return strictly_one_side(f, g) || (shared < 2 && strictly_one_side(g, f)); };
  // (Nearly) coplanar pairs, common on flat parts: a separating edge line in the projection
  // that drops f's dominant normal axis. The projection is injective on f's plane, so a
  // separation there (shared points lying on the line) proves the contact is the shared ids.
  // For them the plane test would mostly meet exact zeros (the slow exact stage), so the line
  // test goes first; the float normals only choose the order of two exact tests.
  const Vec3 n = cross(m.points[f[1]] - m.points[f[0]], m.points[f[2]] - m.points[f[0]]);
  const Vec3 ng = cross(m.points[g[1]] - m.points[g[0]], m.points[g[2]] - m.points[g[0]]);
  const bool parallel = squared_norm(cross(n, ng)) <= 1e-12 * squared_norm(n) * squared_norm(ng);
  if (!parallel && plane_separates()) return true;
  const int axis = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0
                   : std::fabs(n.y) >= std::fabs(n.z)                                   ? 1
                                                                                        : 2;
  auto orient2 = [&](Index a, Index b, Index c) {
    return sign_of(orient2d_projected(m.points[a], m.points[b], m.points[c], axis));
  };
  if (orient2(f[0], f[1], f[2]) == 0 || orient2(g[0], g[1], g[2]) == 0) return parallel && plane_separates();
  auto separating_edge = [&](const TriangleIds& t, const TriangleIds& other) {
    for (int e = 0; e < 3; ++e) {
      const Index p = t[e], q = t[(e + 1) % 3], r = t[(e + 2) % 3];
      const int side_r = orient2(p, q, r);
      bool separates = true;
      for (Index w : other) {
        if (w == p || w == q) continue;  // shared and on the line
        if (w == r || orient2(p, q, w) != -side_r) {
          separates = false;
          break;
        }
      }
      if (separates) return true;
    }
    return false;
  };
  if (separating_edge(f, g) || separating_edge(g, f)) return true;
  return parallel && plane_separates();
}

}  // namespace

std::vector<FacetPair> find_intersecting_pairs(const SurfaceMesh& m) {
  const std::size_t nt = m.triangles.size();
  std::vector<FacetPair> bad;
  if (nt < 2) return bad;
  std::vector<Box3> boxes(nt);
  Box3 all;
  double extent_sum = 0.0;
  for (Index t = 0; t < nt; ++t) {
    for (Index v : m.triangles[t]) boxes[t].add(m.points[v]);
    all.add(boxes[t].lo);
    all.add(boxes[t].hi);
    const Vec3 e = boxes[t].hi - boxes[t].lo;
    extent_sum += std::max({e.x, e.y, e.z});
  }
  double cell = 2.0 * extent_sum / static_cast<double>(nt);
  const Vec3 span = all.hi - all.lo;
  const double widest = std::max({span.x, span.y, span.z});
  cell = std::max({cell, widest / 512.0, 1e-300});
  const GridLayout grid = fit_grid(all, cell, 32 * nt + 1024);
  for_each_box_pair(grid, boxes, [&](Index s, Index t) {
    const int shared = shared_ids(m.triangles[s], m.triangles[t]);
    if (shared < 3 && separated_by_a_plane(m, m.triangles[s], m.triangles[t], shared)) return;
    const Contact c = classify_triangles(m.corners(s), m.corners(t));
    if (!acceptable(c, shared)) bad.push_back({s, t});
  });
  std::sort(bad.begin(), bad.end(), [](const FacetPair& x, const FacetPair& y) {
    return x.first != y.first ? x.first < y.first : x.second < y.second;
  });
  return bad;
}

void check_intersections(const SurfaceMesh& m, std::size_t max_listed) {
  const std::vector<FacetPair> bad = find_intersecting_pairs(m);
  if (bad.empty()) return;
  // Shells as connected components over shared edges, numbered by their lowest facet.
  detail::DisjointSets shells(m.triangles.size());
  const EdgeTriangles et = build_edge_triangles(m);
  for (std::size_t k = 0; k < et.edge_count(); ++k)
    for (Index j = et.offsets[k] + 1; j < et.offsets[k + 1]; ++j)
      shells.unite(et.triangles[et.offsets[k]], et.triangles[j]);
  std::vector<FacetPair> self, crossing;
  for (const FacetPair& p : bad) (shells.find(p.first) == shells.find(p.second) ? self : crossing).push_back(p);
  auto describe = [&](const FacetPair& p) {
    const Contact c = classify_triangles(m.corners(p.first), m.corners(p.second));
    return fmt::format("{} and {} ({})", detail::format_facet(m, p.first), detail::format_facet(m, p.second),
                       to_string(c));
  };
  // Crossing shells first: it is the coarser defect (a whole body placed wrongly).
  if (!crossing.empty()) {
    const FacetPair& p = crossing.front();
    throw InputError(detail::at_element(p.first),
                     fmt::format("the shell of facet {} crosses the shell of facet {}: {} facet pairs meet, first {}",
                                 shells.find(p.first), shells.find(p.second), crossing.size(), describe(p)),
                     "shells (bodies and cavities) must be disjoint");
  }
  std::string list;
  for (std::size_t i = 0; i < std::min(self.size(), max_listed); ++i) list += (i ? "; " : "") + describe(self[i]);
  throw InputError(detail::at_element(self.front().first),
                   fmt::format("the surface intersects itself: {} facet pairs: {}", self.size(), list),
                   "facets may meet only in shared edges and vertices");
}

}  // namespace tetfront
