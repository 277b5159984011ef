#include "seed/point_grid.hpp"

#include "geom/grid_layout.hpp"

#include <algorithm>
#include <cmath>

namespace tetfront {

PointGrid::PointGrid(const Box3& box, double cell, std::size_t max_cells) {
  const GridLayout layout = fit_grid(box, cell, max_cells);
  origin_ = layout.origin;
  cell_ = layout.cell;
  dims_ = layout.dims;
  head_.assign(layout.cell_count(), kNoIndex);
}

std::array<std::size_t, 3> PointGrid::cell_of(const Vec3& p) const {
  std::array<std::size_t, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double u = std::floor((p[a] - origin_[a]) / cell_);
    c[a] = u <= 0.0 ? 0 : std::min(dims_[a] - 1, static_cast<std::size_t>(u));
  }
  return c;
}

Index PointGrid::insert(const Vec3& p) {
  const Index id = static_cast<Index>(points_.size());
  const auto c = cell_of(p);
  const std::size_t f = flat(c[0], c[1], c[2]);
  points_.push_back(p);
  next_.push_back(head_[f]);
  head_[f] = id;
  return id;
}

bool PointGrid::any_within(const Vec3& p, double r) const {
  Index hint = kNoIndex;
  return any_within(p, r, hint);
}

bool PointGrid::any_within(const Vec3& p, double r, Index& hint) const {
  const double r2 = r * r;
  if (hint < points_.size() && squared_distance(points_[hint], p) < r2) return true;
  const auto lo = cell_of(p - Vec3{r, r, r});
  const auto hi = cell_of(p + Vec3{r, r, r});
  for (std::size_t k = lo[2]; k <= hi[2]; ++k)
    for (std::size_t j = lo[1]; j <= hi[1]; ++j)
      for (std::size_t i = lo[0]; i <= hi[0]; ++i)
        for (Index q = head_[flat(i, j, k)]; q != kNoIndex; q = next_[q])
          if (squared_distance(points_[q], p) < r2) {
            hint = q;
            return true;
          }
  return false;
}

Index PointGrid::nearest(const Vec3& p, Index exclude, double& squared_distance_out) const {
  const auto c = cell_of(p);
  Index best = kNoIndex;
  double best_d2 = HUGE_VAL;
  const std::size_t max_ring = std::max({dims_[0], dims_[1], dims_[2]});
  for (std::size_t ring = 0; ring <= max_ring; ++ring) {
    // Cells at Chebyshev distance exactly `ring` from c.
    const std::size_t i0 = c[0] >= ring ? c[0] - ring : 0, i1 = std::min(dims_[0] - 1, c[0] + ring);
    const std::size_t j0 = c[1] >= ring ? c[1] - ring : 0, j1 = std::min(dims_[1] - 1, c[1] + ring);
    const std::size_t k0 = c[2] >= ring ? c[2] - ring : 0, k1 = std::min(dims_[2] - 1, c[2] + ring);
    for (std::size_t k = k0; k <= k1; ++k)
      for (std::size_t j = j0; j <= j1; ++j)
        for (std::size_t i = i0; i <= i1; ++i) {
          const std::size_t ring_of = std::max({i > c[0] ? i - c[0] : c[0] - i, j > c[1] ? j - c[1] : c[1] - j,
                                                k > c[2] ? k - c[2] : c[2] - k});
          if (ring_of != ring) continue;
          for (Index q = head_[flat(i, j, k)]; q != kNoIndex; q = next_[q]) {
            if (q == exclude) continue;
            const double d2 = squared_distance(points_[q], p);
            if (d2 < best_d2 || (d2 == best_d2 && q < best)) best = q, best_d2 = d2;
          }
        }
    // Any point in a farther ring is at least ring * cell away (p lies in cell c).
    const double reach = static_cast<double>(ring) * cell_;
    if (best != kNoIndex && best_d2 <= reach * reach) break;
  }
  squared_distance_out = best_d2;
  return best;
}

}  // namespace tetfront
