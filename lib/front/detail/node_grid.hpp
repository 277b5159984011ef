// NodeGrid: the nodes of the front (surface, interior and Steiner points) bucketed in the front's
// grid, for the candidate search and the node-inside-tet test.
// The nodes given at construction are CellLists (geom/cell_lists.hpp); points added later
// (Steiner points, a handful per run) go to a short list that every query scans. Query cost:
// O(cells in the box + points in them + added points). Ids are visited in a fixed order (cell
// order, then id, then the added points).
#pragma once

#include <vector>

#include "geom/cell_lists.hpp"
#include "mesh/ids.hpp"

namespace tetfront::front_detail {

class NodeGrid {
 public:
  NodeGrid(const std::vector<Vec3>& points, const GridLayout& grid) : grid_(grid), lists_(bucket_points(grid, points)) {}

  void add_point(Index id) { added_.push_back(id); }
  void remove_last_added() { added_.pop_back(); }

  // Calls f(id) for every point whose cell meets the box [lo, hi] (a superset of the points
  // in the box: the caller filters by coordinates).
  template <class F>
  void for_each_near(const Vec3& lo, const Vec3& hi, F&& f) const {
    grid_.for_each_cell(lo, hi, [&](std::size_t c) {
      for (Index id : lists_.items(c)) f(id);
    });
    for (Index id : added_) f(id);
  }

  // Calls f(id) for every point whose cell meets the closed ball (a superset of the points in
  // it), in the order of for_each_near.
  template <class F>
  void for_each_in_ball(const Vec3& centre, double radius, F&& f) const {
    grid_.for_each_cell_in_ball(centre, radius, [&](std::size_t c) {
      for (Index id : lists_.items(c)) f(id);
    });
    for (Index id : added_) f(id);
  }

  std::size_t memory_bytes() const { return lists_.memory_bytes() + added_.capacity() * sizeof(Index); }

 private:
  GridLayout grid_;
  CellLists lists_;
  std::vector<Index> added_;
};

}  // namespace tetfront::front_detail
