#include "seed/facet_grid.hpp"

#include <algorithm>
#include <cmath>

namespace tetfront {

double squared_distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Voronoi regions of the triangle's vertices, edges and face, in turn.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return squared_norm(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return squared_norm(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return squared_distance(p, a + v * ab);
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return squared_norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return squared_distance(p, a + w * ac);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return squared_distance(p, b + w * (c - b));
  }
  const double denom = va + vb + vc;
  if (!(denom > 0.0)) {  // degenerate triangle: the nearest of its three edges' end points
    return std::min({squared_norm(ap), squared_norm(bp), squared_norm(cp)});
  }
  const double v = vb / denom, w = vc / denom;
  return squared_distance(p, a + v * ab + w * ac);
}

FacetGrid::FacetGrid(const SurfaceMesh& surface, double cell, std::size_t max_cells) : surface_(surface) {
  Box3 box;
  for (const TriangleIds& t : surface.triangles)
    for (Index v : t) box.add(surface.points[v]);
  if (box.empty()) return;
  layout_ = fit_grid(box, cell, max_cells);
  facets_ = CellLists(layout_.cell_count(), surface.size(), [&](std::size_t t, auto&& emit) {
    Box3 b;  // not stored: the boxes of a large surface would be the seed stage's peak
    for (const Vec3& p : surface.corners(static_cast<Index>(t))) b.add(p);
    layout_.for_each_cell(b.lo, b.hi, emit);
  });
}

bool FacetGrid::any_facet_within(const Vec3& p, double r) const {
  if (facets_.entry_count() == 0) return false;
  const double r2 = r * r;
  const CellRange range = layout_.range(p - Vec3{r, r, r}, p + Vec3{r, r, r});
  for (std::size_t k = range.lo[2]; k <= range.hi[2]; ++k)
    for (std::size_t j = range.lo[1]; j <= range.hi[1]; ++j)
      for (std::size_t i = range.lo[0]; i <= range.hi[0]; ++i)
        for (Index t : facets_.items(layout_.linear(i, j, k))) {
          const auto [a, b, c] = surface_.corners(t);
          if (squared_distance_to_triangle(p, a, b, c) < r2) return true;
        }
  return false;
}

}  // namespace tetfront
