// NodeGrid: the nodes of the front (surface, interior and Steiner points) bucketed in a
// uniform grid, for the candidate search and the node-inside-tet test.
// The nodes given at construction are stored as a compressed cell -> ids list (two flat
// arrays, 4 bytes per node + 4 per cell); points added later (Steiner points, a handful per
// run) go to a short list that every query scans. Query cost: O(cells in the box + points in
// them + added points). Ids are visited in a fixed order (cell order, then id).
#pragma once

#include <vector>

#include "front/detail/uniform_grid.hpp"

namespace tetfront::front_detail {

class NodeGrid {
 public:
  NodeGrid(const std::vector<Vec3>& points, const UniformGrid& grid) : grid_(grid) {
    offsets_.assign(grid_.cell_count() + 1, 0);
    for (const Vec3& p : points) ++offsets_[grid_.cell_of(p) + 1];
    for (std::size_t c = 0; c + 1 < offsets_.size(); ++c) offsets_[c + 1] += offsets_[c];
    ids_.resize(points.size());
    std::vector<Index> fill(offsets_.begin(), offsets_.end() - 1);
    for (Index i = 0; i < points.size(); ++i) ids_[fill[grid_.cell_of(points[i])]++] = i;
  }

  void add_point(Index id) { added_.push_back(id); }
  void remove_last_added() { added_.pop_back(); }

  // Calls f(id) for every point whose cell meets the box [lo, hi] (a superset of the points
  // in the box: the caller filters by coordinates).
  template <class F>
  void for_each_near(const Vec3& lo, const Vec3& hi, F&& f) const {
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) {
      for (Index k = offsets_[c]; k < offsets_[c + 1]; ++k) f(ids_[k]);
    });
    for (Index id : added_) f(id);
  }

  // Calls f(id) for every point whose cell meets the closed ball (a superset of the points in
  // it), in the order of for_each_near.
  template <class F>
  void for_each_in_ball(const Vec3& centre, double radius, F&& f) const {
    grid_.for_each_cell_in_ball(centre, radius, [&](Index c) {
      for (Index k = offsets_[c]; k < offsets_[c + 1]; ++k) f(ids_[k]);
    });
    for (Index id : added_) f(id);
  }

  std::size_t memory_bytes() const {
    return (offsets_.capacity() + ids_.capacity() + added_.capacity()) * sizeof(Index);
  }

 private:
  UniformGrid grid_;
  std::vector<Index> offsets_;
  std::vector<Index> ids_;
  std::vector<Index> added_;
};

}  // namespace tetfront::front_detail
