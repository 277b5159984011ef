// Exact self-intersection and crossing-shell test; see check.hpp for the contract.
//
// A uniform grid over the facets' bounding boxes: cell side = the mean largest extent of a facet
// box (at most 512 cells along an axis). (cell, facet) pairs are sorted, not hashed, so the
// candidate order is deterministic. A candidate pair is tested once: in the cell that holds the
// low corner of the overlap of the two boxes. Each test is classify_triangles (exact), compared
// with the ids the two facets share.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "core/error.hpp"
#include "geom/intersect.hpp"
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

struct Grid {
  Vec3 origin;
  double inv_cell = 1.0;
  std::array<std::int64_t, 3> dims{1, 1, 1};

  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    std::array<std::int64_t, 3> c{};
    for (int i = 0; i < 3; ++i)
      c[i] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((p[i] - origin[i]) * inv_cell)), 0,
                                      dims[i] - 1);
    return c;
  }
  std::int64_t linear(const std::array<std::int64_t, 3>& c) const { return (c[0] * dims[1] + c[1]) * dims[2] + c[2]; }
};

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
  Grid grid;
  grid.origin = all.lo;
  double cell = extent_sum / static_cast<double>(nt);
  const Vec3 span = all.hi - all.lo;
  const double widest = std::max({span.x, span.y, span.z});
  cell = std::max({cell, widest / 512.0, 1e-300});
  grid.inv_cell = 1.0 / cell;
  for (int i = 0; i < 3; ++i) grid.dims[i] = std::max<std::int64_t>(1, static_cast<std::int64_t>(span[i] / cell) + 1);

  std::vector<std::pair<std::int64_t, Index>> entries;
  entries.reserve(4 * nt);
  for (Index t = 0; t < nt; ++t) {
    const auto lo = grid.cell_of(boxes[t].lo), hi = grid.cell_of(boxes[t].hi);
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) entries.push_back({grid.linear({i, j, k}), t});
  }
  std::sort(entries.begin(), entries.end());

  for (std::size_t begin = 0; begin < entries.size();) {
    std::size_t end = begin;
    while (end < entries.size() && entries[end].first == entries[begin].first) ++end;
    const std::int64_t cell_id = entries[begin].first;
    for (std::size_t a = begin; a < end; ++a)
      for (std::size_t b = a + 1; b < end; ++b) {
        const Index s = entries[a].second, t = entries[b].second;
        const Box3 &bs = boxes[s], &bt = boxes[t];
        if (!bs.overlaps(bt)) continue;
        const Vec3 low{std::max(bs.lo.x, bt.lo.x), std::max(bs.lo.y, bt.lo.y), std::max(bs.lo.z, bt.lo.z)};
        if (grid.linear(grid.cell_of(low)) != cell_id) continue;  // tested in another cell
        const Contact c = classify_triangles(m.corners(s), m.corners(t));
        if (!acceptable(c, shared_ids(m.triangles[s], m.triangles[t]))) bad.push_back({s, t});
      }
    begin = end;
  }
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
