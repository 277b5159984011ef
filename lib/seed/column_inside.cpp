#include "seed/column_inside.hpp"

#include <algorithm>
#include <cmath>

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

std::size_t cell_count(double extent, double cell) {
  return static_cast<std::size_t>(std::floor(extent / cell)) + 1;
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
  x0_ = box.lo.x;
  y0_ = box.lo.y;
  // Cells about the size of a projected facet, so that a cell holds a few facets; at most
  // ~4 cells per facet overall (a steep surface has small projections).
  const double extent_x = box.hi.x - box.lo.x, extent_y = box.hi.y - box.lo.y;
  const double mean_edge = edge_sum / (2.0 * static_cast<double>(surface.size()));
  const double area_cell = std::sqrt(std::max(extent_x * extent_y, 1e-300) / (4.0 * static_cast<double>(surface.size())));
  cell_ = std::max({mean_edge, area_cell, 1e-300});
  nx_ = cell_count(extent_x, cell_);
  ny_ = cell_count(extent_y, cell_);

  auto cell_range = [&](Index t, std::size_t& i0, std::size_t& i1, std::size_t& j0, std::size_t& j1) {
    const auto c = surface.corners(t);
    const double xmin = std::min({c[0].x, c[1].x, c[2].x}), xmax = std::max({c[0].x, c[1].x, c[2].x});
    const double ymin = std::min({c[0].y, c[1].y, c[2].y}), ymax = std::max({c[0].y, c[1].y, c[2].y});
    // floor((v - x0) / cell) is monotone in v, so a column at v in [xmin, xmax] falls in
    // one of the cells [i0, i1].
    i0 = std::min(nx_ - 1, static_cast<std::size_t>(std::floor((xmin - x0_) / cell_)));
    i1 = std::min(nx_ - 1, static_cast<std::size_t>(std::floor((xmax - x0_) / cell_)));
    j0 = std::min(ny_ - 1, static_cast<std::size_t>(std::floor((ymin - y0_) / cell_)));
    j1 = std::min(ny_ - 1, static_cast<std::size_t>(std::floor((ymax - y0_) / cell_)));
  };
  cell_start_.assign(nx_ * ny_ + 1, 0);
  for (Index t = 0; t < surface.size(); ++t) {
    std::size_t i0, i1, j0, j1;
    cell_range(t, i0, i1, j0, j1);
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) ++cell_start_[j * nx_ + i + 1];
  }
  for (std::size_t c = 0; c < nx_ * ny_; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_facets_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (Index t = 0; t < surface.size(); ++t) {
    std::size_t i0, i1, j0, j1;
    cell_range(t, i0, i1, j0, j1);
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) cell_facets_[fill[j * nx_ + i]++] = t;
  }
}

bool ColumnInsideTest::column_crosses(Index facet, double x, double y) const {
  const auto [a, b, c] = surface_.corners(facet);
  const int area = sign_of(orient2d_projected(a, b, c, 2));
  if (area == 0) return false;  // vertical facet: the perturbed column misses it
  const Vec3 q{x, y, 0.0};
  return perturbed_orient2d(a, b, q) == area && perturbed_orient2d(b, c, q) == area &&
         perturbed_orient2d(c, a, q) == area;
}

std::vector<Index> ColumnInsideTest::crossing_facets(double x, double y) const {
  std::vector<Index> result;
  if (nx_ == 0) return result;
  const double u = std::floor((x - x0_) / cell_), v = std::floor((y - y0_) / cell_);
  if (!(u >= 0.0 && v >= 0.0 && u < static_cast<double>(nx_) && v < static_cast<double>(ny_))) return result;
  const std::size_t c = static_cast<std::size_t>(v) * nx_ + static_cast<std::size_t>(u);
  for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
    if (column_crosses(cell_facets_[k], x, y)) result.push_back(cell_facets_[k]);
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
