#include "quality/detail/overlap_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geom/box_pairs.hpp"
#include "geom/intersect.hpp"
#include "geom/predicates.hpp"

namespace tetfront::detail {
namespace {

Box3 tet_box(const TetMesh& mesh, Index t) {
  Box3 box;
  for (Index v : mesh.tets[t]) box.add(mesh.points[v]);
  return box;
}

struct InteriorsOverlap {
  bool operator()(const Box3& a, const Box3& b) const {
    return a.lo.x < b.hi.x && b.lo.x < a.hi.x && a.lo.y < b.hi.y && b.lo.y < a.hi.y && a.lo.z < b.hi.z &&
           b.lo.z < a.hi.z;
  }
};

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
  const Vec3 span = all.hi - all.lo;
  const double max_span = std::max({span.x, span.y, span.z});
  // The median extent makes most boxes touch at most 8 cells; the floor keeps the grid within
  // a few cells per tet even when extents are tiny against the domain (so no cell cap).
  const double min_cell = max_span / std::cbrt(8.0 * static_cast<double>(n));
  const GridLayout grid =
      fit_grid(all, std::max({extents[n / 2], min_cell, 1e-300}), std::numeric_limits<std::size_t>::max());

  std::size_t tested = 0;
  // Tets whose interiors meet have boxes whose interiors meet: boxes that only touch (the common
  // case for neighbours sharing a vertex) are skipped.
  for_each_box_pair(grid, boxes, [&](Index t, Index u) {
    if (shared_vertices(mesh.tets[t], mesh.tets[u]) >= 3) return;  // face neighbours: check 3
    ++tested;
    const auto ct = mesh.corners(t), cu = mesh.corners(u);
    if (orient3d(ct[0], ct[1], ct[2], ct[3]) != Orientation::Positive ||
        orient3d(cu[0], cu[1], cu[2], cu[3]) != Orientation::Positive)
      return;
    if (tetrahedra_overlap(ct, cu)) on_overlap(t, u);
  }, InteriorsOverlap{});
  return tested;
}

}  // namespace tetfront::detail
