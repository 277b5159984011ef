// PointGrid: points inserted one by one into a uniform grid over a fixed box (LinkedCellLists,
// geom/cell_lists.hpp: 4 bytes per cell and 28 per point), for the seeding's "is any point within r of p?" question and for
// nearest-neighbour statistics.
//
// Cost: insert O(1); any_within(p, r) visits the (2 ceil(r / cell) + 1)^3 cells of the query
// box, so the cell should be about the typical query radius; nearest() walks Chebyshev rings of
// cells. Answers do not depend on insertion order (exact distance comparisons, ties by smaller
// id). Points outside the box are clamped into its border cells, which keeps the answers right
// but slow if many points lie outside.
#pragma once

#include <cstddef>
#include <vector>

#include "geom/cell_lists.hpp"
#include "mesh/ids.hpp"

namespace tetfront {

class PointGrid {
 public:
  // `box` non-empty, `cell` > 0. The cell is enlarged when the grid would exceed `max_cells`.
  PointGrid(const Box3& box, double cell, std::size_t max_cells);

  Index insert(const Vec3& p);
  std::size_t size() const { return points_.size(); }
  const Vec3& point(Index id) const { return points_[id]; }
  double cell() const { return layout_.cell; }

  // True when some point q has |q - p| < r (strictly).
  bool any_within(const Vec3& p, double r) const;
  // The same answer, trying the point `hint` first (kNoIndex: none) and leaving in it the point
  // found: a sweep whose successive queries are close (the seeding's lattice) is mostly answered
  // by the previous query's witness, without visiting the cells.
  bool any_within(const Vec3& p, double r, Index& hint) const;

  // The nearest point other than `exclude` (kNoIndex: none excluded); kNoIndex if none.
  // `squared_distance_out` receives its squared distance.
  Index nearest(const Vec3& p, Index exclude, double& squared_distance_out) const;

 private:
  GridLayout layout_;
  LinkedCellLists lists_;
  std::vector<Vec3> points_;
};

}  // namespace tetfront
