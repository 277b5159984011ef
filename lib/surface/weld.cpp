#include "surface/weld.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "surface/detail/format.hpp"

namespace tetfront {

namespace {

using CellKey = std::array<std::int64_t, 3>;

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : k) {
      h ^= static_cast<std::uint64_t>(v);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

// Representative (cluster) id for every point, by grid hashing; see the header for the rule.
std::vector<Index> cluster_points(const std::vector<Vec3>& points, double tolerance) {
  const std::size_t n = points.size();
  std::vector<Index> rep(n, kNoPoint);
  if (tolerance <= 0.0) {
    // Bit-identical points only: sort ids by coordinates, the lowest id of each run wins.
    std::vector<Index> order(n);
    for (Index i = 0; i < n; ++i) order[i] = i;
    auto less = [&](Index a, Index b) {
      const Vec3 &p = points[a], &q = points[b];
      if (p.x != q.x) return p.x < q.x;
      if (p.y != q.y) return p.y < q.y;
      if (p.z != q.z) return p.z < q.z;
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 0; i < n; ++i) {
      const Index id = order[i];
      rep[id] = (i > 0 && points[order[i - 1]] == points[id]) ? rep[order[i - 1]] : id;
    }
    return rep;
  }
  // Cell side = tolerance: a representative within the tolerance lies in one of the 27 cells.
  Box3 box;
  for (const Vec3& p : points) box.add(p);
  const double inv = 1.0 / tolerance;
  auto cell_of = [&](const Vec3& p) {
    return CellKey{static_cast<std::int64_t>(std::floor((p.x - box.lo.x) * inv)),
                   static_cast<std::int64_t>(std::floor((p.y - box.lo.y) * inv)),
                   static_cast<std::int64_t>(std::floor((p.z - box.lo.z) * inv))};
  };
  std::unordered_map<CellKey, std::vector<Index>, CellKeyHash> cells;  // look-ups only
  cells.reserve(n);
  const double tol2 = tolerance * tolerance;
  for (Index i = 0; i < n; ++i) {
    const CellKey c = cell_of(points[i]);
    Index best = kNoPoint;
    double best_d2 = 0.0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (Index r : it->second) {
            const double d2 = squared_distance(points[i], points[r]);
            if (d2 > tol2) continue;
            if (best == kNoPoint || d2 < best_d2 || (d2 == best_d2 && r < best)) {
              best = r;
              best_d2 = d2;
            }
          }
        }
    if (best == kNoPoint) {
      rep[i] = i;
      cells[c].push_back(i);
    } else {
      rep[i] = best;
    }
  }
  return rep;
}

}  // namespace

double weld_tolerance_from_relative(const SurfaceMesh& soup, double tolerance_rel) {
  Box3 box;
  for (const Vec3& p : soup.points) box.add(p);
  return tolerance_rel * box.diagonal();
}

SurfaceMesh weld_surface(const SurfaceMesh& soup, double tolerance_abs, WeldReport& report) {
  report = WeldReport{};
  report.points_in = soup.points.size();
  report.facets_in = soup.triangles.size();
  const std::size_t np = soup.points.size();
  for (Index t = 0; t < soup.triangles.size(); ++t)
    for (Index v : soup.triangles[t])
      if (v >= np)
        throw InputError(detail::at_element(t),
                         fmt::format("facet {} uses point {} but there are {} points", t, v, np));
  for (Index i = 0; i < np; ++i) {
    const Vec3& p = soup.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(detail::at_element(i), fmt::format("point {} has a non-finite coordinate", i));
  }
  if (!soup.tags.empty() && soup.tags.size() != soup.triangles.size())
    throw InputError({}, fmt::format("{} tags for {} facets", soup.tags.size(), soup.triangles.size()));
  if (!(tolerance_abs >= 0.0) || !std::isfinite(tolerance_abs))
    throw InputError({}, fmt::format("weld tolerance {} must be finite and >= 0", tolerance_abs));

  const std::vector<Index> rep = cluster_points(soup.points, tolerance_abs);
  for (Index i = 0; i < np; ++i)
    if (rep[i] != i) ++report.points_merged;

  // Welded facets, degenerate ones dropped.
  struct Facet {
    TriangleIds ids;
    Index input_id;
  };
  std::vector<Facet> facets;
  facets.reserve(soup.triangles.size());
  for (Index t = 0; t < soup.triangles.size(); ++t) {
    const TriangleIds& f = soup.triangles[t];
    const TriangleIds w{rep[f[0]], rep[f[1]], rep[f[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) {
      ++report.degenerate_facets_removed;
      continue;
    }
    facets.push_back({w, t});
  }

  // Group copies of one face: sort (face key, input id); the first of a group is kept.
  std::vector<std::pair<FaceKey, Index>> keyed(facets.size());
  for (Index k = 0; k < facets.size(); ++k) keyed[k] = {face_key(facets[k].ids), k};
  std::sort(keyed.begin(), keyed.end());
  std::vector<char> keep(facets.size(), 0);
  std::vector<Index> wall_candidates;  // kept copies of faces that occurred more than once
  for (std::size_t i = 0; i < keyed.size();) {
    std::size_t j = i;
    while (j < keyed.size() && keyed[j].first == keyed[i].first) ++j;
    keep[keyed[i].second] = 1;  // lowest input id of the group (facets are in input order)
    report.duplicate_facets_removed += j - i - 1;
    if (j - i > 1) wall_candidates.push_back(keyed[i].second);
    i = j;
  }

  if (!wall_candidates.empty()) {
    // Edge degrees over the distinct kept faces decide which candidates are walls.
    std::vector<std::pair<EdgeKey, Index>> edges;
    for (Index k = 0; k < facets.size(); ++k)
      if (keep[k])
        for (int e = 0; e < 3; ++e)
          edges.push_back({edge_key(facets[k].ids[e], facets[k].ids[(e + 1) % 3]), k});
    std::sort(edges.begin(), edges.end());
    auto degree = [&](EdgeKey key) {
      const auto lo = std::lower_bound(edges.begin(), edges.end(), std::make_pair(key, Index{0}));
      const auto hi = std::lower_bound(edges.begin(), edges.end(), std::make_pair(key, kNoIndex));
      return static_cast<std::size_t>(hi - lo);
    };
    std::vector<Index> walls;
    for (Index k : wall_candidates) {
      const TriangleIds& f = facets[k].ids;
      bool non_manifold = false;
      for (int e = 0; e < 3; ++e)
        if (degree(edge_key(f[e], f[(e + 1) % 3])) > 2) non_manifold = true;
      if (non_manifold) walls.push_back(k);
    }
    for (Index k : walls) {
      keep[k] = 0;
      ++report.wall_facets_removed;
    }
  }

  // Compact: points in increasing old id among the used ones.
  SurfaceMesh out;
  out.tag_names = soup.tag_names;
  std::vector<Index> new_id(np, kNoPoint);
  for (Index k = 0; k < facets.size(); ++k)
    if (keep[k])
      for (Index v : facets[k].ids) new_id[v] = 0;
  Index next = 0;
  for (Index i = 0; i < np; ++i)
    if (new_id[i] == 0) {
      new_id[i] = next++;
      out.points.push_back(soup.points[i]);
    }
  for (Index k = 0; k < facets.size(); ++k) {
    if (!keep[k]) continue;
    const TriangleIds& f = facets[k].ids;
    out.triangles.push_back({new_id[f[0]], new_id[f[1]], new_id[f[2]]});
    out.tags.push_back(soup.tags.empty() ? Tag{1} : soup.tags[facets[k].input_id]);
  }
  // Points that are neither merged away nor used by a kept facet.
  std::size_t representatives = np - report.points_merged;
  report.unused_points_removed = representatives - out.points.size();
  report.points_out = out.points.size();
  report.facets_out = out.triangles.size();
  return out;
}

}  // namespace tetfront
