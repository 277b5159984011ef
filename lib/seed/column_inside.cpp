#include "seed/column_inside.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.hpp"

namespace tetfront {

namespace {

// Sign of orient2d(u, v, q) in the xy-plane with q moved to (q.x + e, q.y + e^2), e -> 0+.
// The expansion is orient2d(u, v, q) + e (u.y - v.y) + e^2 (v.x - u.x).
int perturbed_orient2d(const Vec3& u, const Vec3& v, const Vec3& q) {
  const int exact = sign_of(orient2d_projected(u, v, q, 2));
  if (exact != 0) return exact;
  if (u.y != v.y) return u.y > v.y ? 1 : -1;
  if (v.x != u.x) return v.x > u.x ? 1 : -1;
  return 0;  // u and v project to the same point: a degenerate edge
}

}  // namespace

ColumnInsideTest::ColumnInsideTest(const SurfaceMesh& surface) : surface_(surface) {
  Box3 box;
  double edge_sum = 0.0;
  for (Index t = 0; t < surface.size(); ++t) {
    const auto c = surface.corners(t);
    for (const Vec3& p : c) box.add(p);
    edge_sum += std::hypot(c[1].x - c[0].x, c[1].y - c[0].y) + std::hypot(c[2].x - c[1].x, c[2].y - c[1].y);
  }
  if (box.empty()) return;
  // Cells about the size of a projected facet, so that a cell holds a few facets; at most
  // ~4 cells per facet overall (a steep surface has small projections).
  const double extent_x = box.hi.x - box.lo.x, extent_y = box.hi.y - box.lo.y;
  const double mean_edge = edge_sum / (2.0 * static_cast<double>(surface.size()));
  const double area_cell = std::sqrt(std::max(extent_x * extent_y, 1e-300) / (4.0 * static_cast<double>(surface.size())));
  box.lo.z = box.hi.z = 0.0;
  layout_ = fit_grid(box, std::max({mean_edge, area_cell, 1e-300}), std::numeric_limits<std::size_t>::max());
  // The coordinate rule is monotone in v, so a column at v in [xmin, xmax] falls in one of the
  // facet's cells.
  cell_facets_ = CellLists(layout_.cell_count(), surface.size(), [&](std::size_t t, auto&& emit) {
    const auto c = surface.corners(static_cast<Index>(t));
    const Vec3 lo{std::min({c[0].x, c[1].x, c[2].x}), std::min({c[0].y, c[1].y, c[2].y}), 0.0};
    const Vec3 hi{std::max({c[0].x, c[1].x, c[2].x}), std::max({c[0].y, c[1].y, c[2].y}), 0.0};
    layout_.for_each_cell(lo, hi, emit);
  });
}

bool ColumnInsideTest::column_crosses(Index facet, double x, double y) const {
  const auto [a, b, c] = surface_.corners(facet);
  const int area = sign_of(orient2d_projected(a, b, c, 2));
  if (area == 0) return false;  // vertical facet: the perturbed column misses it
  const Vec3 q{x, y, 0.0};
  return perturbed_orient2d(a, b, q) == area && perturbed_orient2d(b, c, q) == area &&
         perturbed_orient2d(c, a, q) == area;
}

bool ColumnInsideTest::may_cross(double x0, double y0, double x1, double y1) const {
  if (cell_facets_.entry_count() == 0) return false;
  // A crossing facet's closed projection holds the column (the perturbed column is
  // infinitesimally off it), so its closed bounding box meets the rectangle.
  bool found = false;
  layout_.for_each_cell(Vec3{x0, y0, 0.0}, Vec3{x1, y1, 0.0}, [&](std::size_t cell) {
    for (const Index t : cell_facets_.items(cell)) {
      if (found) return;
      const auto c = surface_.corners(t);
      found = std::max({c[0].x, c[1].x, c[2].x}) >= x0 && std::min({c[0].x, c[1].x, c[2].x}) <= x1 &&
              std::max({c[0].y, c[1].y, c[2].y}) >= y0 && std::min({c[0].y, c[1].y, c[2].y}) <= y1;
    }
  });
  return found;
}

std::vector<Index> ColumnInsideTest::crossing_facets(double x, double y) const {
  std::vector<Index> result;
  if (cell_facets_.entry_count() == 0) return result;
  const long i = layout_.signed_coordinate(x, 0), j = layout_.signed_coordinate(y, 1);
  if (i < 0 || j < 0 || i >= static_cast<long>(layout_.dims[0]) || j >= static_cast<long>(layout_.dims[1])) return result;
  for (const Index t : cell_facets_.items(layout_.linear(static_cast<std::size_t>(i), static_cast<std::size_t>(j), 0)))
    if (column_crosses(t, x, y)) result.push_back(t);
  return result;  // cells list facets in increasing id order
}

void ColumnInsideTest::classify_column(double x, double y, std::span<const double> z, std::span<Side> out) const {
  const std::size_t m = z.size();
  std::vector<std::uint32_t> below_starts(m + 1, 0);  // difference array of "facets below"
  std::vector<std::uint8_t> on_plane(m, 0);
  for (Index t : crossing_facets(x, y)) {
    const auto [a, b, c] = surface_.corners(t);
    const int up = sign_of(orient2d_projected(a, b, c, 2));
    // side(k) = sign of (z_k - plane height), monotone non-decreasing in k.
    auto side = [&](std::size_t k) { return up * sign_of(orient3d(a, b, c, {x, y, z[k]})); };
    // First k with side(k) >= 0, then the first with side(k) > 0: exact binary searches.
    std::size_t lo = 0, hi = m;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (side(mid) >= 0) hi = mid; else lo = mid + 1;
    }
    std::size_t first_on = lo;
    hi = m;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (side(mid) > 0) hi = mid; else lo = mid + 1;
    }
    for (std::size_t k = first_on; k < lo; ++k) on_plane[k] = 1;
    ++below_starts[lo];
  }
  std::uint32_t below = 0;
  for (std::size_t k = 0; k < m; ++k) {
    below += below_starts[k];
    out[k] = on_plane[k] ? Side::Boundary : (below % 2 == 1 ? Side::Inside : Side::Outside);
  }
}

Side ColumnInsideTest::classify(const Vec3& p) const {
  const double z[1] = {p.z};
  Side out[1] = {Side::Outside};
  classify_column(p.x, p.y, z, out);
  return out[0];
}

}  // namespace tetfront
