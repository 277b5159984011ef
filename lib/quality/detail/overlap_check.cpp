#include "quality/detail/overlap_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geom/intersect.hpp"
#include "geom/predicates.hpp"

namespace tetfront::detail {
namespace {

struct Grid {
  Vec3 origin;
  double cell = 1.0;
  std::int64_t nx = 1, ny = 1, nz = 1;

  std::int64_t coord(double value, double lo, std::int64_t n) const {
    const auto c = static_cast<std::int64_t>(std::floor((value - lo) / cell));
    return std::clamp<std::int64_t>(c, 0, n - 1);
  }
  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    return {coord(p.x, origin.x, nx), coord(p.y, origin.y, ny), coord(p.z, origin.z, nz)};
  }
  std::int64_t index(std::int64_t i, std::int64_t j, std::int64_t k) const { return (k * ny + j) * nx + i; }
};

Box3 tet_box(const TetMesh& mesh, Index t) {
  Box3 box;
  for (Index v : mesh.tets[t]) box.add(mesh.points[v]);
  return box;
}

bool interiors_overlap(const Box3& a, const Box3& b) {
  return a.lo.x < b.hi.x && b.lo.x < a.hi.x && a.lo.y < b.hi.y && b.lo.y < a.hi.y && a.lo.z < b.hi.z && b.lo.z < a.hi.z;
}

int shared_vertices(const TetIds& a, const TetIds& b) {
  int shared = 0;
  for (Index v : a)
    for (Index w : b) shared += (v == w);
  return shared;
}

}  // namespace

std::size_t find_overlapping_tets(const TetMesh& mesh, const std::function<void(Index, Index)>& on_overlap) {
  const auto n = static_cast<Index>(mesh.tets.size());
  if (n < 2) return 0;
  std::vector<Box3> boxes(n);
  Box3 all;
  std::vector<double> extents(n);
  for (Index t = 0; t < n; ++t) {
    boxes[t] = tet_box(mesh, t);
    all.add(boxes[t].lo);
    all.add(boxes[t].hi);
    const Vec3 d = boxes[t].hi - boxes[t].lo;
    extents[t] = std::max({d.x, d.y, d.z});
  }
  std::nth_element(extents.begin(), extents.begin() + n / 2, extents.end());
  Grid grid;
  grid.origin = all.lo;
  const Vec3 span = all.hi - all.lo;
  const double max_span = std::max({span.x, span.y, span.z});
  // The median extent makes most boxes touch at most 8 cells; the cap keeps the grid within
  // a few cells per tet even when extents are tiny against the domain.
  const double min_cell = max_span / std::cbrt(8.0 * static_cast<double>(n));
  grid.cell = std::max({extents[n / 2], min_cell, 1e-300});
  grid.nx = std::max<std::int64_t>(1, static_cast<std::int64_t>(span.x / grid.cell) + 1);
  grid.ny = std::max<std::int64_t>(1, static_cast<std::int64_t>(span.y / grid.cell) + 1);
  grid.nz = std::max<std::int64_t>(1, static_cast<std::int64_t>(span.z / grid.cell) + 1);

  // Bucket the tets by cell in a compressed list (counting sort: deterministic).
  const std::int64_t cells = grid.nx * grid.ny * grid.nz;
  std::vector<Index> offsets(static_cast<std::size_t>(cells) + 1, 0);
  auto for_cells = [&](Index t, auto&& visit) {
    const auto lo = grid.cell_of(boxes[t].lo), hi = grid.cell_of(boxes[t].hi);
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i) visit(grid.index(i, j, k));
  };
  for (Index t = 0; t < n; ++t) for_cells(t, [&](std::int64_t c) { ++offsets[static_cast<std::size_t>(c) + 1]; });
  for (std::size_t c = 0; c < static_cast<std::size_t>(cells); ++c) offsets[c + 1] += offsets[c];
  std::vector<Index> members(offsets.back());
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (Index t = 0; t < n; ++t) for_cells(t, [&](std::int64_t c) { members[fill[static_cast<std::size_t>(c)]++] = t; });

  std::size_t tested = 0;
  for (std::int64_t c = 0; c < cells; ++c) {
    const Index begin = offsets[static_cast<std::size_t>(c)], end = offsets[static_cast<std::size_t>(c) + 1];
    for (Index a = begin; a < end; ++a) {
      const Index t = members[a];
      for (Index b = a + 1; b < end; ++b) {
        const Index u = members[b];
        // Tets whose interiors meet have boxes whose interiors meet: boxes that only touch (the
        // common case for neighbours sharing a vertex) are skipped.
        if (!interiors_overlap(boxes[t], boxes[u])) continue;
        // Test each pair once: in the cell holding the low corner of the boxes' intersection.
        const Vec3 low{std::max(boxes[t].lo.x, boxes[u].lo.x), std::max(boxes[t].lo.y, boxes[u].lo.y),
                       std::max(boxes[t].lo.z, boxes[u].lo.z)};
        const auto home = grid.cell_of(low);
        if (grid.index(home[0], home[1], home[2]) != c) continue;
        if (shared_vertices(mesh.tets[t], mesh.tets[u]) >= 3) continue;  // face neighbours: check 3
        ++tested;
        const auto ct = mesh.corners(t), cu = mesh.corners(u);
        if (orient3d(ct[0], ct[1], ct[2], ct[3]) != Orientation::Positive ||
            orient3d(cu[0], cu[1], cu[2], cu[3]) != Orientation::Positive)
          continue;
        if (tetrahedra_overlap(ct, cu)) on_overlap(std::min(t, u), std::max(t, u));
      }
    }
  }
  return tested;
}

}  // namespace tetfront::detail
