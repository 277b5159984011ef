// The opt-in repairs of check.hpp: zero-area facets removed with their neighbour split at the
// middle point (no hole left behind), small holes closed by a fan. Each change is reported.
// Cost: O(T log T) per pass; zero-area removal runs at most a few passes (a split neighbour can
// itself be flat only when the input has chains of collinear facets).
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "geom/predicates.hpp"
#include "mesh/adjacency.hpp"
#include "surface/check.hpp"
#include "surface/detail/format.hpp"

namespace tetfront {

namespace {

// Of three collinear distinct points, the local index of the one between the other two: exact,
// by comparing coordinates along an axis on which the points are not all equal.
int middle_corner(const std::array<Vec3, 3>& p) {
  int axis = 0;
  for (int i = 0; i < 3; ++i)
    if (!(p[0][i] == p[1][i] && p[1][i] == p[2][i])) axis = i;
  for (int i = 0; i < 3; ++i) {
    const double a = p[(i + 1) % 3][axis], b = p[(i + 2) % 3][axis], x = p[i][axis];
    if ((a <= x && x <= b) || (b <= x && x <= a)) return i;
  }
  return 0;
}

// One pass: removes flat facets whose long edge has exactly one other facet, splitting it.
std::size_t remove_zero_area_pass(SurfaceMesh& m, RepairReport& report) {
  const EdgeTriangles et = build_edge_triangles(m);
  std::vector<char> removed(m.triangles.size(), 0), touched(m.triangles.size(), 0);
  std::vector<TriangleIds> added;
  std::vector<Tag> added_tags;
  std::size_t count = 0;
  for (Index t = 0; t < m.triangles.size(); ++t) {
    if (touched[t] || !is_zero_area(m, t)) continue;
    const TriangleIds f = m.triangles[t];
    const int mid = middle_corner(m.corners(t));
    const Index c = f[mid], u = f[(mid + 1) % 3], w = f[(mid + 2) % 3];
    const EdgeKey key = edge_key(u, w);
    const std::size_t k = std::lower_bound(et.edges.begin(), et.edges.end(), key) - et.edges.begin();
    Index g = kNoTriangle;
    if (k < et.edge_count() && et.edges[k] == key && et.degree(k) == 2)
      g = et.triangles[et.offsets[k]] == t ? et.triangles[et.offsets[k] + 1] : et.triangles[et.offsets[k]];
    if (g == kNoTriangle || touched[g]) continue;  // next pass, or left for the check to report
    // Split g = (p, q, x) with {p, q} = {u, w} at c, keeping g's orientation.
    const TriangleIds h = m.triangles[g];
    int i = 0;
    while (!((h[i] == u && h[(i + 1) % 3] == w) || (h[i] == w && h[(i + 1) % 3] == u))) ++i;
    const Index p = h[i], q = h[(i + 1) % 3], x = h[(i + 2) % 3];
    added.push_back({p, c, x});
    added.push_back({c, q, x});
    added_tags.insert(added_tags.end(), 2, m.tags[g]);
    removed[t] = removed[g] = 1;
    touched[t] = touched[g] = 1;
    ++count;
    ++report.zero_area_facets_removed;
    ++report.facets_split;
    report.changes.push_back(fmt::format("removed zero-area {}; split facet {} at point {}",
                                         detail::format_facet(m, t), g, c));
  }
  if (count == 0) return 0;
  SurfaceMesh next;
  next.points = m.points;
  next.tag_names = m.tag_names;
  for (Index t = 0; t < m.triangles.size(); ++t)
    if (!removed[t]) {
      next.triangles.push_back(m.triangles[t]);
      next.tags.push_back(m.tags[t]);
    }
  next.triangles.insert(next.triangles.end(), added.begin(), added.end());
  next.tags.insert(next.tags.end(), added_tags.begin(), added_tags.end());
  m = std::move(next);
  return count;
}

void close_holes(SurfaceMesh& m, std::size_t max_edges, RepairReport& report) {
  const EdgeTriangles et = build_edge_triangles(m);
  // Boundary edges, and for each boundary point its boundary neighbours.
  std::map<Index, std::vector<Index>> around;  // ordered: deterministic walk
  std::map<EdgeKey, Index> edge_facet;
  for (std::size_t k = 0; k < et.edge_count(); ++k)
    if (et.degree(k) == 1) {
      const EdgeKey e = et.edges[k];
      around[e[0]].push_back(e[1]);
      around[e[1]].push_back(e[0]);
      edge_facet[e] = et.triangles[et.offsets[k]];
    }
  std::map<Index, char> visited;
  for (const auto& [start, neighbours] : around) {
    if (visited[start]) continue;
    // Walk the loop from its lowest point, towards its lower neighbour.
    std::vector<Index> loop{start};
    bool simple = neighbours.size() == 2;
    visited[start] = 1;
    Index previous = start, current = simple ? std::min(neighbours[0], neighbours[1]) : kNoPoint;
    while (simple && current != start) {
      const std::vector<Index>& n = around[current];
      if (n.size() != 2 || visited[current]) {
        simple = false;
        break;
      }
      visited[current] = 1;
      loop.push_back(current);
      const Index next = n[0] == previous ? n[1] : n[0];
      previous = current;
      current = next;
    }
    if (!simple || loop.size() > max_edges) {
      ++report.holes_left_open;
      continue;
    }
    // Orient the fan against the facet along the first edge, so the result is consistent.
    const Index f0 = edge_facet[edge_key(loop[0], loop[1])];
    const TriangleIds& f = m.triangles[f0];
    bool facet_runs_forward = false;  // f traverses loop[0] -> loop[1]
    for (int i = 0; i < 3; ++i)
      if (f[i] == loop[0] && f[(i + 1) % 3] == loop[1]) facet_runs_forward = true;
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      TriangleIds t{loop[0], loop[i + 1], loop[i]};  // runs loop[1] -> loop[0] at i = 1
      if (!facet_runs_forward) std::swap(t[1], t[2]);
      m.triangles.push_back(t);
      m.tags.push_back(m.tags[f0]);
      ++report.facets_added;
    }
    ++report.holes_closed;
    report.changes.push_back(fmt::format("closed a hole of {} edges at point {} {} with {} facets", loop.size(),
                                         loop[0], detail::format_point(m.points[loop[0]]), loop.size() - 2));
  }
}

}  // namespace

SurfaceMesh repair_surface(const SurfaceMesh& surface, const RepairOptions& options, RepairReport& report) {
  report = RepairReport{};
  SurfaceMesh m = surface;
  if (m.tags.size() != m.triangles.size()) m.tags.resize(m.triangles.size(), Tag{1});
  if (options.drop_zero_area_facets)
    for (int pass = 0; pass < 8 && remove_zero_area_pass(m, report) > 0; ++pass) {
    }
  if (options.max_hole_edges >= 3) close_holes(m, options.max_hole_edges, report);
  return m;
}

}  // namespace tetfront
