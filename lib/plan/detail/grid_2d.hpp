// BucketGrid2d: ids in a uniform 2D grid (a GridLayout with one layer of cells and
// ChunkedCellLists, geom/cell_lists.hpp), for the plan front's node and edge look-ups. Ids are
// inserted by point or by box (an edge goes into every cell its bounding box overlaps) and
// never removed (callers skip dead ids). Queries visit the cells a box overlaps; positions
// outside the grid's box are clamped to the border cells, so every id inserted is found by any
// query box that contains its position. Cost: O(cells overlapped + ids found).
#pragma once

#include <algorithm>
#include <cstddef>

#include "geom/cell_lists.hpp"
#include "mesh/ids.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

class BucketGrid2d {
 public:
  // cell > 0; the grid gets at most about max_cells cells (the cell grows by 1.25 until so).
  BucketGrid2d(Vec2 lo, Vec2 hi, double cell, std::size_t max_cells)
      : layout_(fit_grid(box(lo, hi), cell, max_cells)), lists_(layout_.cell_count()) {}

  void insert(Index id, Vec2 lo, Vec2 hi) {
    layout_.for_each_cell(at(lo), at(hi), [&](std::size_t c) { lists_.insert(c, id); });
  }
  void insert(Index id, Vec2 at) { insert(id, at, at); }

  // Calls visit(id) for every id in a cell the box [lo, hi] overlaps (an id inserted by box
  // may come more than once).
  template <class Visit>
  void for_each(Vec2 lo, Vec2 hi, Visit&& visit) const {
    layout_.for_each_cell(at(lo), at(hi), [&](std::size_t c) { lists_.for_each(c, visit); });
  }

  double cell() const { return layout_.cell; }

 private:
  static Vec3 at(Vec2 p) { return {p.x, p.y, 0.0}; }
  static Box3 box(Vec2 lo, Vec2 hi) {
    Box3 b;
    b.add(at(lo));
    b.add({std::max(hi.x, lo.x), std::max(hi.y, lo.y), 0.0});
    return b;
  }

  GridLayout layout_;
  ChunkedCellLists<Index, 7> lists_;
};

// A grid of n discs, disc(k) -> std::pair<Vec2 centre, double radius >= 0>, each inserted by
// its box as id k, with cells about the mean diameter: a point query visits the few discs whose
// box holds the point. For fields that are a max over discs of influence (a lift around raised
// wall feet, a spacing graded from seam edges).
template <class Disc>
BucketGrid2d grid_of_discs(std::size_t n, Disc disc) {
  if (n == 0) return BucketGrid2d({0.0, 0.0}, {1.0, 1.0}, 1.0, 1);
  Vec2 lo{disc(0).first}, hi{lo};
  double radius_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto [c, r] = disc(k);
    lo = {std::min(lo.x, c.x - r), std::min(lo.y, c.y - r)};
    hi = {std::max(hi.x, c.x + r), std::max(hi.y, c.y + r)};
    radius_sum += r;
  }
  const double cell = std::max(2.0 * radius_sum / static_cast<double>(n), 1e-9 * (hi.x - lo.x + hi.y - lo.y + 1.0));
  BucketGrid2d grid(lo, hi, cell, 16 * n + 16);
  for (std::size_t k = 0; k < n; ++k) {
    const auto [c, r] = disc(k);
    grid.insert(static_cast<Index>(k), {c.x - r, c.y - r}, {c.x + r, c.y + r});
  }
  return grid;
}

}  // namespace tetfront::plan::detail
