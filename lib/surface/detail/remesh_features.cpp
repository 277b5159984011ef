#include "surface/detail/remesh_features.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "surface/detail/disjoint_sets.hpp"
#include "surface/detail/format.hpp"

namespace tetfront::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

double corner_angle(const SurfaceMesh& m, Index h) {
  const Index f = h / 3, i = h % 3;
  const TriangleIds& t = m.triangles[f];
  const Vec3 v = m.points[t[i]];
  const Vec3 a = m.points[t[(i + 1) % 3]] - v, b = m.points[t[(i + 2) % 3]] - v;
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

// Pairs every half-edge with its opposite; throws on an edge that is not shared by exactly two
// facets in opposite directions.
void pair_halfedges(const SurfaceMesh& m, SurfaceFeatures& out) {
  const std::size_t n = 3 * m.triangles.size();
  std::vector<std::pair<EdgeKey, Index>> keyed(n);
  for (Index h = 0; h < n; ++h) {
    const TriangleIds& t = m.triangles[h / 3];
    keyed[h] = {edge_key(t[h % 3], t[(h % 3 + 1) % 3]), h};
  }
  std::sort(keyed.begin(), keyed.end());
  out.opposite.assign(n, kNoIndex);
  out.edge_of_halfedge.assign(n, kNoIndex);
  for (std::size_t k = 0; k < n;) {
    std::size_t end = k;
    while (end < n && keyed[end].first == keyed[k].first) ++end;
    const Index h = keyed[k].second;
    const auto origin = [&](Index x) { return m.triangles[x / 3][x % 3]; };
    if (end - k != 2 || origin(h) == origin(keyed[k + 1].second))
      throw InputError(at_element(h / 3),
                       fmt::format("remesh: edge ({}, {}) of {} is {}", keyed[k].first[0], keyed[k].first[1],
                                   format_facet(m, h / 3),
                                   end - k == 1   ? "open"
                                   : end - k == 2 ? "traversed twice in the same direction"
                                                  : "non-manifold"),
                       "remesh needs a welded, closed, oriented surface (run the order stage first)");
    const Index g = keyed[k + 1].second;
    out.opposite[h] = g;
    out.opposite[g] = h;
    const Index e = static_cast<Index>(out.edges.size());
    out.edges.push_back(keyed[k].first);
    out.edge_halfedge.push_back(std::min(h, g));
    out.edge_of_halfedge[h] = out.edge_of_halfedge[g] = e;
    k = end;
  }
}

// Sector normal at the corner of half-edge h (its origin): angle-weighted facet normals over the
// facets reached around the vertex without crossing a crease.
Vec3 sector_normal(const SurfaceMesh& m, const SurfaceFeatures& s, Index h) {
  const Index f = h / 3;
  Vec3 sum = corner_angle(m, h) * s.facet_normal[f];
  bool full_turn = false;
  for (Index out = h;;) {  // turning over the outgoing edge
    if (s.edge_crease[s.edge_of_halfedge[out]]) break;
    const Index in = s.opposite[out];
    if (in / 3 == f) {
      full_turn = true;
      break;
    }
    out = next_halfedge(in);
    sum += corner_angle(m, out) * s.facet_normal[out / 3];
  }
  if (!full_turn) {
    for (Index in = prev_halfedge(h);;) {  // turning over the incoming edge
      if (s.edge_crease[s.edge_of_halfedge[in]]) break;
      const Index out = s.opposite[in];
      if (out / 3 == f) break;
      sum += corner_angle(m, out) * s.facet_normal[out / 3];
      in = prev_halfedge(out);
    }
  }
  return normalized(sum);
}

}  // namespace

SurfaceFeatures analyse_features(const SurfaceMesh& m, double feature_angle_deg) {
  SurfaceFeatures s;
  const std::size_t nt = m.triangles.size(), np = m.points.size();
  s.facet_normal.resize(nt);
  for (Index f = 0; f < nt; ++f) {
    const auto [a, b, c] = m.corners(f);
    s.facet_normal[f] = normalized(cross(b - a, c - a));
  }
  pair_halfedges(m, s);
  const std::size_t ne = s.edges.size();
  const double cos_feature = std::cos(feature_angle_deg * kPi / 180.0);
  std::vector<std::uint8_t> feature(ne, 0);
  s.edge_crease.assign(ne, 0);
  for (Index h = 0; h < 3 * nt; ++h) {
    const Index g = s.opposite[h];
    if (g < h) continue;
    const Index e = s.edge_of_halfedge[h];
    const bool crease = dot(s.facet_normal[h / 3], s.facet_normal[g / 3]) < cos_feature;
    const bool tags_differ = !m.tags.empty() && m.tags[h / 3] != m.tags[g / 3];
    s.edge_crease[e] = crease;
    feature[e] = crease || tags_differ;
  }

  // Feature edges per vertex, in (vertex, edge) order.
  std::vector<std::pair<Index, Index>> incident;
  for (Index e = 0; e < ne; ++e)
    if (feature[e]) {
      incident.push_back({s.edges[e][0], e});
      incident.push_back({s.edges[e][1], e});
      ++s.feature_edge_count;
    }
  std::sort(incident.begin(), incident.end());
  s.vertex_kind.assign(np, NodeKind::Smooth);
  DisjointSets chains(ne);
  for (std::size_t k = 0; k < incident.size();) {
    std::size_t end = k;
    while (end < incident.size() && incident[end].first == incident[k].first) ++end;
    const Index v = incident[k].first;
    bool corner = end - k != 2;
    if (!corner) {
      const EdgeKey e0 = s.edges[incident[k].second], e1 = s.edges[incident[k + 1].second];
      const Index p = e0[0] == v ? e0[1] : e0[0], q = e1[0] == v ? e1[1] : e1[0];
      const Vec3 d0 = normalized(m.points[v] - m.points[p]), d1 = normalized(m.points[q] - m.points[v]);
      corner = dot(d0, d1) < cos_feature;
    }
    s.vertex_kind[v] = corner ? NodeKind::Corner : NodeKind::Feature;
    if (corner)
      ++s.corner_count;
    else
      chains.unite(incident[k].second, incident[k + 1].second);
    k = end;
  }
  s.edge_chain.assign(ne, kNoIndex);
  std::vector<Index> chain_of_root(ne, kNoIndex);
  for (Index e = 0; e < ne; ++e) {
    if (!feature[e]) continue;
    const Index root = chains.find(e);
    if (chain_of_root[root] == kNoIndex) chain_of_root[root] = static_cast<Index>(s.chain_count++);
    s.edge_chain[e] = chain_of_root[root];
  }
  s.vertex_chain.assign(np, kNoIndex);
  for (const auto& [v, e] : incident)
    if (s.vertex_kind[v] == NodeKind::Feature) s.vertex_chain[v] = s.edge_chain[e];

  DisjointSets regions(nt);
  for (Index h = 0; h < 3 * nt; ++h)
    if (!feature[s.edge_of_halfedge[h]]) regions.unite(h / 3, s.opposite[h] / 3);
  s.facet_region.assign(nt, kNoIndex);
  std::vector<Index> region_of_root(nt, kNoIndex);
  for (Index f = 0; f < nt; ++f) {
    const Index root = regions.find(f);
    if (region_of_root[root] == kNoIndex) region_of_root[root] = static_cast<Index>(s.region_count++);
    s.facet_region[f] = region_of_root[root];
  }

  s.corner_normal.resize(3 * nt);
  for (Index h = 0; h < 3 * nt; ++h) s.corner_normal[h] = sector_normal(m, s, h);
  return s;
}

}  // namespace tetfront::detail
