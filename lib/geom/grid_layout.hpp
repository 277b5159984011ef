// The uniform grid of tetfront, one module in three headers that every spatial grid is built
// from (the front's node and face grids, the seed stage's point and facet grids, the broad
// phases of the tet-overlap and self-intersection checks, the remesher's closest-point grids,
// the plan's and the coastline simplifier's 2D grids):
//   grid_layout.hpp  the cells: the layout rule, the cell of a point, the cells of a box, and
//                    the cell walks (box, ball, Chebyshev ring, 2D segment);
//   cell_lists.hpp   the buckets: CellLists (items known up front, compressed: a counting sort
//                    into offsets and items), LinkedCellLists (points added one at a time) and
//                    ChunkedCellLists (insert and erase as a front moves);
//   box_pairs.hpp    the broad phase: every pair of boxes that meet, once.
// A 2D grid is a 3D one with a single layer of cells (z = 0 everywhere).
//
// GridLayout: an axis-aligned box cut into dims[0] x dims[1] x dims[2] cubes of side `cell`,
// numbered x fastest, then y, then z. Points outside the box are clamped into the border cells,
// so a query never misses an item, it only costs more. Coordinates are floor((v - origin) *
// inv_cell): one rounding rule for inserts and queries, monotone in v, so an item whose box
// meets a query box always shares a cell with it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "geom/vec3.hpp"

namespace tetfront {

struct CellRange {
  std::array<std::size_t, 3> lo{}, hi{};  // inclusive
};

struct GridLayout {
  Vec3 origin;                               // the box's low corner
  double cell = 1.0;                         // cell side
  double inv_cell = 1.0;                     // 1 / cell
  std::array<std::size_t, 3> dims{1, 1, 1};  // cells per axis, each >= 1

  std::size_t cell_count() const { return dims[0] * dims[1] * dims[2]; }

  // The clamped cell coordinate of `value` on `axis` (NaN: 0).
  std::size_t coordinate(double value, int axis) const {
    // Clamped in doubles, branch-free (maxsd, minsd): this runs for every pair of a broad phase.
    double u = std::floor((value - origin[axis]) * inv_cell);
    u = u > 0.0 ? u : 0.0;  // NaN too
    const double last = static_cast<double>(dims[axis] - 1);
    return static_cast<std::size_t>(u < last ? u : last);
  }
  // The unclamped coordinate, within +-1e9: a point outside the box lies outside [0, dims).
  long signed_coordinate(double value, int axis) const {
    const double u = std::floor((value - origin[axis]) * inv_cell);
    return static_cast<long>(std::clamp(u, -1e9, 1e9));
  }
  std::size_t linear(std::size_t i, std::size_t j, std::size_t k) const { return (k * dims[1] + j) * dims[0] + i; }
  std::size_t cell_of(const Vec3& p) const {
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

  // Calls f(cell) for every cell of the range, z, then y, then x (increasing cell numbers).
  template <class F>
  void for_each_cell(const CellRange& r, F&& f) const {
    for (std::size_t k = r.lo[2]; k <= r.hi[2]; ++k)
      for (std::size_t j = r.lo[1]; j <= r.hi[1]; ++j)
        for (std::size_t i = r.lo[0]; i <= r.hi[0]; ++i) f(linear(i, j, k));
  }
  template <class F>
  void for_each_cell(const Vec3& lo, const Vec3& hi, F&& f) const {
    for_each_cell(range(lo, hi), f);
  }

  // Squared distance from `value` to the slab of cells with coordinate `index` on `axis` (the
  // border slabs reach to infinity: points outside the box are clamped into them).
  double slab_gap2(double value, std::size_t index, int axis) const {
    const double lo = origin[axis] + static_cast<double>(index) * cell, hi = lo + cell;
    double gap = 0.0;
    if (value < lo && index > 0) gap = lo - value;
    else if (value > hi && index + 1 < dims[axis]) gap = value - hi;
    return gap * gap;
  }

  // Calls f(cell) for every cell that meets the closed ball (centre, radius), in the order of
  // for_each_cell.
  template <class F>
  void for_each_cell_in_ball(const Vec3& centre, double radius, F&& f) const {
    const Vec3 reach{radius, radius, radius};
    const CellRange r = range(centre - reach, centre + reach);
    const double radius2 = radius * radius;
    for (std::size_t k = r.lo[2]; k <= r.hi[2]; ++k) {
      const double gz = slab_gap2(centre.z, k, 2);
      if (gz > radius2) continue;
      for (std::size_t j = r.lo[1]; j <= r.hi[1]; ++j) {
        const double gyz = gz + slab_gap2(centre.y, j, 1);
        if (gyz > radius2) continue;
        for (std::size_t i = r.lo[0]; i <= r.hi[0]; ++i)
          if (gyz + slab_gap2(centre.x, i, 0) <= radius2) f(linear(i, j, k));
      }
    }
  }

  // The last ring around cell `c` (signed coordinates) that still holds cells of the grid.
  long ring_reach(const std::array<long, 3>& c) const {
    long reach = 0;
    for (int a = 0; a < 3; ++a) {
      const long n = static_cast<long>(dims[a]);
      reach = std::max({reach, std::abs(c[a]), std::abs(n - 1 - c[a])});
    }
    return reach;
  }
  // How far from q (a point of cell c) every item of the grid not yet met after rings 0..ring
  // lies, at least: the distance from q to the outside of the cube of cells within Chebyshev
  // distance `ring` of c, on each side of each axis where the grid has cells beyond the cube
  // (where it has none, nothing lies beyond). A nearest-item search can stop once its best
  // distance is below this; >= ring * cell, and usually a good part of a cell more (a query
  // near the surface then stops after ring 0 instead of searching the 26 cells of ring 1).
  // Lowered by 1e-7 cells for the rounding of the cell coordinates.
  double ring_clearance(const Vec3& q, const std::array<long, 3>& c, long ring) const {
    double clearance = HUGE_VAL;
    for (int a = 0; a < 3; ++a) {
      if (c[a] - ring > 0)
        clearance = std::min(clearance, q[a] - (origin[a] + static_cast<double>(c[a] - ring) * cell));
      if (c[a] + ring < static_cast<long>(dims[a]) - 1)
        clearance = std::min(clearance, origin[a] + static_cast<double>(c[a] + ring + 1) * cell - q[a]);
    }
    return clearance - 1e-7 * cell;
  }

  // Calls f(cell) for every cell of the grid at Chebyshev distance exactly `ring` from cell `c`
  // (signed coordinates, possibly outside the grid), z, then y, then x. A nearest-item search
  // walks rings 0, 1, ... and may stop after ring r once its best distance is below
  // ring_clearance (>= r * cell): any item of a farther ring lies farther from q.
  template <class F>
  void for_each_cell_in_ring(const std::array<long, 3>& c, long ring, F&& f) const {
    const long nx = static_cast<long>(dims[0]), ny = static_cast<long>(dims[1]), nz = static_cast<long>(dims[2]);
    for (long z = std::max(c[2] - ring, 0L); z <= std::min(c[2] + ring, nz - 1); ++z)
      for (long y = std::max(c[1] - ring, 0L); y <= std::min(c[1] + ring, ny - 1); ++y) {
        // On the ring's faces normal to y or z every x; elsewhere only the two end cells.
        const bool face_zy = std::abs(z - c[2]) == ring || std::abs(y - c[1]) == ring;
        const long step = face_zy ? 1 : std::max(2 * ring, 1L);
        for (long x = c[0] - ring; x <= c[0] + ring; x += step)
          if (x >= 0 && x < nx)
            f(linear(static_cast<std::size_t>(x), static_cast<std::size_t>(y), static_cast<std::size_t>(z)));
      }
  }

  // Calls f(cell) for every cell of the layer z = 0 that the segment ab (x and y; z ignored)
  // passes, row by row, and perhaps a few next to it: each row band and x-range is widened by a
  // margin that covers the rounding of the interpolated crossings, so two segments that meet
  // always share a cell.
  template <class F>
  void for_each_cell_on_segment(const Vec3& a, const Vec3& b, F&& f) const {
    const double far_x = origin.x + static_cast<double>(dims[0]) * cell;
    const double margin = 1e-7 * cell + 1e-12 * (std::fabs(origin.x) + std::fabs(far_x));
    const double y_min = std::min(a.y, b.y), y_max = std::max(a.y, b.y);
    const std::size_t j0 = coordinate(y_min - margin, 1), j1 = coordinate(y_max + margin, 1);
    for (std::size_t j = j0; j <= j1; ++j) {
      // The border rows reach to infinity (points beyond them are clamped into them).
      const double band_lo = j == 0 ? y_min : std::max(y_min, origin.y + static_cast<double>(j) * cell - margin);
      const double band_hi =
          j + 1 == dims[1] ? y_max : std::min(y_max, origin.y + static_cast<double>(j + 1) * cell + margin);
      double x_lo = std::min(a.x, b.x), x_hi = std::max(a.x, b.x);
      if (b.y != a.y && band_lo <= band_hi) {
        const double xa = a.x + (b.x - a.x) * ((band_lo - a.y) / (b.y - a.y));
        const double xb = a.x + (b.x - a.x) * ((band_hi - a.y) / (b.y - a.y));
        x_lo = std::max(x_lo, std::min(xa, xb));
        x_hi = std::min(x_hi, std::max(xa, xb));
      }
      const std::size_t i0 = coordinate(x_lo - margin, 0), i1 = coordinate(x_hi + margin, 0);
      for (std::size_t i = i0; i <= i1; ++i) f(linear(i, j, 0));
    }
  }
};

// The layout rule: the requested cell side, enlarged in steps of 1.25 until the grid has at
// most max_cells cells, and floor(extent / cell) + 1 cells per axis, so that the box's far
// faces fall inside the grid. Precondition: box not empty; a cell below 1e-300 is raised to it.
inline GridLayout fit_grid(const Box3& box, double cell, std::size_t max_cells) {
  GridLayout layout;
  layout.origin = box.lo;
  layout.cell = std::max(cell, 1e-300);
  const Vec3 extent = box.hi - box.lo;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double n = std::floor(extent[a] / layout.cell) + 1.0;
      layout.dims[a] = static_cast<std::size_t>(std::min(n, 1e15));
      total *= n;
    }
    if (total <= static_cast<double>(std::max<std::size_t>(max_cells, 1))) break;
    layout.cell *= 1.25;
  }
  layout.inv_cell = 1.0 / layout.cell;
  return layout;
}

}  // namespace tetfront
