// UniformGrid: the cell geometry shared by the point grid and the face grid of the front. An
// axis-aligned box cut into nx * ny * nz cubes of side `cell`; points outside the box are
// clamped to the border cells, so queries never miss anything, they only cost more.
// Cost: O(1) per cell lookup. The cell side is chosen by the caller (about the local spacing).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "geom/grid_layout.hpp"
#include "geom/vec3.hpp"
#include "mesh/ids.hpp"

namespace tetfront::front_detail {

struct CellRange {
  std::array<int, 3> lo{}, hi{};  // inclusive
};

class UniformGrid {
 public:
  UniformGrid() = default;
  // Box `box` (non-empty), cells of about `cell` side, at most `max_cells` cells in all.
  UniformGrid(const Box3& box, double cell, std::size_t max_cells) {
    const GridLayout layout = fit_grid(box, cell, max_cells);
    lo_ = layout.origin;
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(layout.dims[a]);
    cell_ = layout.cell;
    inv_cell_ = 1.0 / layout.cell;
  }

  std::size_t cell_count() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
  const std::array<int, 3>& dims() const { return n_; }
  double cell_side() const { return cell_; }

  int coordinate(double value, int axis) const {
    const int c = static_cast<int>(std::floor((value - lo_[axis]) * inv_cell_));
    return std::clamp(c, 0, n_[axis] - 1);
  }
  Index cell_of(const Vec3& p) const {
    return linear(coordinate(p.x, 0), coordinate(p.y, 1), coordinate(p.z, 2));
  }
  CellRange range(const Vec3& lo, const Vec3& hi) const {
    CellRange r;
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = coordinate(lo[a], a);
      r.hi[a] = coordinate(hi[a], a);
    }
    return r;
  }
  Index linear(int i, int j, int k) const {
    return static_cast<Index>((static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i);
  }

  // Squared distance from `value` to the slab of cells with coordinate `index` on `axis` (the
  // border slabs reach to infinity: points outside the box are clamped into them).
  double slab_gap2(double value, int index, int axis) const {
    const double lo = lo_[axis] + index * cell_, hi = lo + cell_;
    double gap = 0.0;
    if (value < lo && index > 0) gap = lo - value;
    else if (value > hi && index < n_[axis] - 1) gap = value - hi;
    return gap * gap;
  }

  // Calls f(cell) for every cell that meets the closed ball (centre, radius), in the order of
  // for_each_cell.
  template <class F>
  void for_each_cell_in_ball(const Vec3& centre, double radius, F&& f) const {
    const Vec3 reach{radius, radius, radius};
    const CellRange r = range(centre - reach, centre + reach);
    const double radius2 = radius * radius;
    for (int k = r.lo[2]; k <= r.hi[2]; ++k) {
      const double gz = slab_gap2(centre.z, k, 2);
      if (gz > radius2) continue;
      for (int j = r.lo[1]; j <= r.hi[1]; ++j) {
        const double gyz = gz + slab_gap2(centre.y, j, 1);
        if (gyz > radius2) continue;
        for (int i = r.lo[0]; i <= r.hi[0]; ++i)
          if (gyz + slab_gap2(centre.x, i, 0) <= radius2) f(linear(i, j, k));
      }
    }
  }

  // Calls f(cell) for every cell of the range, in a fixed order (z, then y, then x).
  template <class F>
  void for_each_cell(const CellRange& r, F&& f) const {
    for (int k = r.lo[2]; k <= r.hi[2]; ++k)
      for (int j = r.lo[1]; j <= r.hi[1]; ++j)
        for (int i = r.lo[0]; i <= r.hi[0]; ++i) f(linear(i, j, k));
  }

 private:
  Vec3 lo_{};
  std::array<int, 3> n_{1, 1, 1};
  double cell_ = 1.0;
  double inv_cell_ = 1.0;
};

}  // namespace tetfront::front_detail
