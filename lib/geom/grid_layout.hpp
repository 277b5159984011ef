// GridLayout: the cells of a uniform grid over a box. One rule for every uniform grid of
// tetfront (the front's point and face grids, the seed stage's exclusion and facet grids): the
// requested cell side, enlarged in steps of 1.25 until the grid has at most max_cells cells, and
// floor(extent / cell) + 1 cells per axis, so that the box's far faces fall inside the grid.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "geom/vec3.hpp"

namespace tetfront {

struct GridLayout {
  Vec3 origin;                             // the box's low corner
  double cell = 1.0;                       // cell side
  std::array<std::size_t, 3> dims{1, 1, 1};  // cells per axis, each >= 1

  std::size_t cell_count() const { return dims[0] * dims[1] * dims[2]; }
};

// Precondition: box not empty, cell > 0 (a smaller one is raised to 1e-300).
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
  return layout;
}

}  // namespace tetfront
