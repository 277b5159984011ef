#include "seed/facet_grid.hpp"

#include "geom/grid_layout.hpp"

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

FacetGrid::FacetGrid(const SurfaceMesh& surface, double cell, std::size_t max_cells)
    : surface_(surface), cell_(cell) {
  Box3 box;
  for (const TriangleIds& t : surface.triangles)
    for (Index v : t) box.add(surface.points[v]);
  if (box.empty()) {
    start_.assign(2, 0);
    return;
  }
  const GridLayout layout = fit_grid(box, cell_, max_cells);
  origin_ = layout.origin;
  cell_ = layout.cell;
  for (int a = 0; a < 3; ++a) dims_[a] = layout.dims[a];
  const std::size_t cells = layout.cell_count();
  auto for_each_cell = [&](Index t, auto&& visit) {
    Box3 fb;
    for (const Vec3& p : surface.corners(t)) fb.add(p);
    const std::size_t i0 = axis_cell(fb.lo.x, 0), i1 = axis_cell(fb.hi.x, 0);
    const std::size_t j0 = axis_cell(fb.lo.y, 1), j1 = axis_cell(fb.hi.y, 1);
    const std::size_t k0 = axis_cell(fb.lo.z, 2), k1 = axis_cell(fb.hi.z, 2);
    for (std::size_t k = k0; k <= k1; ++k)
      for (std::size_t j = j0; j <= j1; ++j)
        for (std::size_t i = i0; i <= i1; ++i) visit((k * dims_[1] + j) * dims_[0] + i);
  };
  start_.assign(cells + 1, 0);
  for (Index t = 0; t < surface.size(); ++t) for_each_cell(t, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  facets_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (Index t = 0; t < surface.size(); ++t) for_each_cell(t, [&](std::size_t c) { facets_[fill[c]++] = t; });
}

std::size_t FacetGrid::axis_cell(double v, int axis) const {
  const double u = std::floor((v - origin_[axis]) / cell_);
  return u <= 0.0 ? 0 : std::min(dims_[axis] - 1, static_cast<std::size_t>(u));
}

bool FacetGrid::any_facet_within(const Vec3& p, double r) const {
  if (facets_.empty()) return false;
  const double r2 = r * r;
  const std::size_t i0 = axis_cell(p.x - r, 0), i1 = axis_cell(p.x + r, 0);
  const std::size_t j0 = axis_cell(p.y - r, 1), j1 = axis_cell(p.y + r, 1);
  const std::size_t k0 = axis_cell(p.z - r, 2), k1 = axis_cell(p.z + r, 2);
  for (std::size_t k = k0; k <= k1; ++k)
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) {
        const std::size_t c = (k * dims_[1] + j) * dims_[0] + i;
        for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e) {
          const auto [a, b, cc] = surface_.corners(facets_[e]);
          if (squared_distance_to_triangle(p, a, b, cc) < r2) return true;
        }
      }
  return false;
}

}  // namespace tetfront
