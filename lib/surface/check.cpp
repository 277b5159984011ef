// Topology and zero-area checks; see check.hpp. The intersection checks are in
// self_intersect.cpp and the repairs in repair.cpp.
#include "surface/check.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "core/error.hpp"
#include "geom/predicates.hpp"
#include "mesh/adjacency.hpp"
#include "surface/detail/disjoint_sets.hpp"
#include "surface/detail/format.hpp"

namespace tetfront {

namespace {

std::string format_edge(const SurfaceMesh& m, const EdgeKey& e) {
  return fmt::format("{}-{} {}-{}", e[0], e[1], detail::format_point(m.points[e[0]]),
                     detail::format_point(m.points[e[1]]));
}

}  // namespace

bool is_zero_area(const SurfaceMesh& surface, Index facet) {
  const auto [a, b, c] = surface.corners(facet);
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d_projected(a, b, c, axis) != Orientation::Zero) return false;
  return true;
}

void check_edges(const SurfaceMesh& m, std::size_t max_listed) {
  const EdgeTriangles et = build_edge_triangles(m);
  std::vector<std::size_t> open, non_manifold;
  for (std::size_t k = 0; k < et.edge_count(); ++k) {
    if (et.degree(k) == 1) open.push_back(k);
    if (et.degree(k) > 2) non_manifold.push_back(k);
  }
  if (!open.empty()) {
    std::string list;
    for (std::size_t i = 0; i < std::min(open.size(), max_listed); ++i)
      list += fmt::format("{}edge {} of facet {}", i ? "; " : "", format_edge(m, et.edges[open[i]]),
                          et.triangles[et.offsets[open[i]]]);
    throw InputError(detail::at_element(et.triangles[et.offsets[open[0]]]),
                     fmt::format("the surface is not closed: {} open edges (holes): {}", open.size(), list),
                     "close the hole in the input, or set domain.repair.max_hole_edges");
  }
  if (!non_manifold.empty()) {
    std::string list;
    for (std::size_t i = 0; i < std::min(non_manifold.size(), max_listed); ++i) {
      const std::size_t k = non_manifold[i];
      std::string facets;
      for (Index j = et.offsets[k]; j < et.offsets[k + 1]; ++j) facets += fmt::format(" {}", et.triangles[j]);
      list += fmt::format("{}edge {} with facets{}", i ? "; " : "", format_edge(m, et.edges[k]), facets);
    }
    throw InputError(detail::at_element(et.triangles[et.offsets[non_manifold[0]]]),
                     fmt::format("{} non-manifold edges (shared by more than two facets): {}",
                                 non_manifold.size(), list),
                     "each edge of a closed surface must bound exactly two facets");
  }
}

void check_vertices(const SurfaceMesh& m, std::size_t max_listed) {
  // Corners (facet, local index) grouped by point; facets around a point joined when they share
  // an edge at that point. More than one group: the point is a pinch.
  const std::size_t np = m.points.size(), nt = m.triangles.size();
  std::vector<Index> offsets(np + 1, 0);
  for (const TriangleIds& f : m.triangles)
    for (Index v : f) ++offsets[v + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<Index> corner_facet(3 * nt);
  {
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index t = 0; t < nt; ++t)
      for (Index v : m.triangles[t]) corner_facet[fill[v]++] = t;
  }
  detail::DisjointSets sets(nt);
  std::vector<Index> pinched;
  std::vector<std::pair<Index, Index>> spokes;  // (other point, facet) around one point
  for (Index v = 0; v < np; ++v) {
    if (offsets[v + 1] - offsets[v] < 2) continue;
    spokes.clear();
    for (Index j = offsets[v]; j < offsets[v + 1]; ++j) {
      const Index t = corner_facet[j];
      for (Index w : m.triangles[t])
        if (w != v) spokes.push_back({w, t});
    }
    std::sort(spokes.begin(), spokes.end());
    for (std::size_t i = 1; i < spokes.size(); ++i)
      if (spokes[i].first == spokes[i - 1].first) sets.unite(spokes[i].second, spokes[i - 1].second);
    const Index root = sets.find(corner_facet[offsets[v]]);
    for (Index j = offsets[v]; j < offsets[v + 1]; ++j)
      if (sets.find(corner_facet[j]) != root) {
        pinched.push_back(v);
        break;
      }
    // Reset the sets of these facets for the next point.
    for (Index j = offsets[v]; j < offsets[v + 1]; ++j) sets.parent[corner_facet[j]] = corner_facet[j];
  }
  if (pinched.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < std::min(pinched.size(), max_listed); ++i)
    list += fmt::format("{}point {} at {}", i ? "; " : "", pinched[i], detail::format_point(m.points[pinched[i]]));
  throw InputError(detail::at_element(pinched[0]),
                   fmt::format("{} non-manifold vertices (the facets around them form more than one fan): {}",
                               pinched.size(), list),
                   "bodies touching at a point must be separated or merged");
}

void check_zero_area(const SurfaceMesh& m, std::size_t max_listed) {
  std::vector<Index> flat;
  for (Index t = 0; t < m.triangles.size(); ++t)
    if (is_zero_area(m, t)) flat.push_back(t);
  if (flat.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < std::min(flat.size(), max_listed); ++i)
    list += fmt::format("{}{}", i ? "; " : "", detail::format_facet(m, flat[i]));
  throw InputError(detail::at_element(flat[0]),
                   fmt::format("{} zero-area facets (collinear points): {}", flat.size(), list),
                   "set domain.repair.drop_zero_area_facets to remove them");
}

void check_surface(const SurfaceMesh& surface, const CheckOptions& options) {
  const std::size_t listed = std::max<std::size_t>(options.max_listed, 1);
  check_edges(surface, listed);
  check_vertices(surface, listed);
  check_zero_area(surface, listed);
  if (options.intersections) check_intersections(surface, listed);
}

}  // namespace tetfront
