// BucketGrid2d: a uniform grid of id buckets over a box, for the front's node and edge
// look-ups. Ids are inserted by point or by box (an edge goes into every cell its bounding box
// overlaps) and never removed (callers skip dead ids). Queries visit the cells a box overlaps;
// positions outside the grid's box are clamped to the border cells, so every id inserted is
// found by any query box that contains its position. Cost: O(cells overlapped + ids found).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "mesh/ids.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

class BucketGrid2d {
 public:
  // cell > 0; the grid gets at most about max_cells cells (the cell grows by 1.25 until so).
  BucketGrid2d(Vec2 lo, Vec2 hi, double cell, std::size_t max_cells) : origin_(lo), cell_(cell) {
    const double width = std::max(hi.x - lo.x, 0.0), height = std::max(hi.y - lo.y, 0.0);
    for (;;) {
      nx_ = static_cast<std::size_t>(std::floor(width / cell_)) + 1;
      ny_ = static_cast<std::size_t>(std::floor(height / cell_)) + 1;
      if (static_cast<double>(nx_) * static_cast<double>(ny_) <= static_cast<double>(std::max<std::size_t>(max_cells, 1)))
        break;
      cell_ *= 1.25;
    }
    buckets_.resize(nx_ * ny_);
  }

  void insert(Index id, Vec2 lo, Vec2 hi) {
    const std::size_t i0 = column(lo.x), i1 = column(hi.x), j0 = row(lo.y), j1 = row(hi.y);
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) buckets_[j * nx_ + i].push_back(id);
  }
  void insert(Index id, Vec2 at) { insert(id, at, at); }

  // Calls visit(id) for every id in a cell the box [lo, hi] overlaps (an id inserted by box
  // may come more than once).
  template <class Visit>
  void for_each(Vec2 lo, Vec2 hi, Visit&& visit) const {
    const std::size_t i0 = column(lo.x), i1 = column(hi.x), j0 = row(lo.y), j1 = row(hi.y);
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i)
        for (Index id : buckets_[j * nx_ + i]) visit(id);
  }

  double cell() const { return cell_; }

 private:
  std::size_t column(double x) const { return index(x - origin_.x, nx_); }
  std::size_t row(double y) const { return index(y - origin_.y, ny_); }
  std::size_t index(double offset, std::size_t count) const {
    const double c = std::floor(offset / cell_);
    if (!(c > 0.0)) return 0;  // also NaN
    return std::min(static_cast<std::size_t>(std::min(c, 1e15)), count - 1);
  }

  Vec2 origin_;
  double cell_;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<std::vector<Index>> buckets_;
};

}  // namespace tetfront::plan::detail
