// FaceGrid: the faces currently on the front, bucketed in a uniform grid by their bounding
// boxes, for the face-intersection test of a candidate tet. A face is listed in every cell its
// box meets; insert and erase cost O(cells of the box x cell occupancy) (erase is a linear
// search and a swap with the cell's last entry), so the grid holds only live faces and stays
// proportional to the front, not to the mesh. A query may report a face more than once (it
// spans several cells): the caller de-duplicates (FrontState keeps a visit stamp per face).
#pragma once

#include <vector>

#include "front/detail/uniform_grid.hpp"

namespace tetfront::front_detail {

class FaceGrid {
 public:
  explicit FaceGrid(const UniformGrid& grid) : grid_(grid), cells_(grid.cell_count()) {}

  void insert(Index face, const Vec3& lo, const Vec3& hi) {
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) { cells_[c].push_back(face); });
  }
  void erase(Index face, const Vec3& lo, const Vec3& hi) {
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) {
      std::vector<Index>& cell = cells_[c];
      for (std::size_t k = 0; k < cell.size(); ++k)
        if (cell[k] == face) {
          cell[k] = cell.back();
          cell.pop_back();
          break;
        }
    });
  }
  template <class F>
  void for_each_near(const Vec3& lo, const Vec3& hi, F&& f) const {
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) {
      for (Index face : cells_[c]) f(face);
    });
  }

  std::size_t memory_bytes() const {
    std::size_t bytes = cells_.capacity() * sizeof(std::vector<Index>);
    for (const auto& cell : cells_) bytes += cell.capacity() * sizeof(Index);
    return bytes;
  }

 private:
  UniformGrid grid_;
  std::vector<std::vector<Index>> cells_;
};

}  // namespace tetfront::front_detail
