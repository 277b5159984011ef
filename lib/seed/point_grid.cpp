#include "seed/point_grid.hpp"

#include <cmath>

namespace tetfront {

PointGrid::PointGrid(const Box3& box, double cell, std::size_t max_cells)
    : layout_(fit_grid(box, cell, max_cells)), lists_(layout_.cell_count()) {}

Index PointGrid::insert(const Vec3& p) {
  points_.push_back(p);
  return lists_.push(layout_.cell_of(p));
}

bool PointGrid::any_within(const Vec3& p, double r) const {
  Index hint = kNoIndex;
  return any_within(p, r, hint);
}

bool PointGrid::any_within(const Vec3& p, double r, Index& hint) const {
  const double r2 = r * r;
  if (hint < points_.size() && squared_distance(points_[hint], p) < r2) return true;
  const CellRange range = layout_.range(p - Vec3{r, r, r}, p + Vec3{r, r, r});
  for (std::size_t k = range.lo[2]; k <= range.hi[2]; ++k)
    for (std::size_t j = range.lo[1]; j <= range.hi[1]; ++j)
      for (std::size_t i = range.lo[0]; i <= range.hi[0]; ++i) {
        const Index found =
            lists_.find(layout_.linear(i, j, k), [&](Index q) { return squared_distance(points_[q], p) < r2; });
        if (found != LinkedCellLists::kNone) {
          hint = found;
          return true;
        }
      }
  return false;
}

Index PointGrid::nearest(const Vec3& p, Index exclude, double& squared_distance_out) const {
  const std::array<long, 3> c{static_cast<long>(layout_.coordinate(p.x, 0)), static_cast<long>(layout_.coordinate(p.y, 1)),
                              static_cast<long>(layout_.coordinate(p.z, 2))};
  Index best = kNoIndex;
  double best_d2 = HUGE_VAL;
  const long last = layout_.ring_reach(c);
  for (long ring = 0; ring <= last; ++ring) {
    layout_.for_each_cell_in_ring(c, ring, [&](std::size_t cell) {
      lists_.for_each(cell, [&](Index q) {
        if (q == exclude) return;
        const double d2 = squared_distance(points_[q], p);
        if (d2 < best_d2 || (d2 == best_d2 && q < best)) best = q, best_d2 = d2;
      });
    });
    // Every point not met yet lies at least the ring's clearance away (p lies in cell c, or in
    // its clamped slab).
    const double clearance = layout_.ring_clearance(p, c, ring);
    if (best != kNoIndex && clearance > 0.0 && best_d2 < clearance * clearance) break;
  }
  squared_distance_out = best_d2;
  return best;
}

}  // namespace tetfront
