// FaceGrid: the faces currently on the front, bucketed in the front's grid by their bounding
// boxes, for the face-intersection test of a candidate tet. A face is listed in every cell its
// box meets, with its vertices and its box in floats rounded outwards, so that a query rejects
// the faces whose box misses the query box (about half the entries a candidate tet's query
// meets, measured on the corpus sphere) and reports the others without touching the face array
// (those reads were the front's main cache misses).
// Storage: ChunkedCellLists (geom/cell_lists.hpp) of 6 entries a chunk, ~42 bytes per live entry
// (per-cell vectors would keep every cell's peak occupancy: ~60 bytes per tet on the sphere).
// Insert and erase cost O(cells of the box x cell occupancy). A query may report a face more
// than once (it spans several cells): the caller de-duplicates (FrontState's visit stamps).
#pragma once

#include <cmath>
#include <limits>

#include "geom/cell_lists.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront::front_detail {

class FaceGrid {
 public:
  explicit FaceGrid(const GridLayout& grid) : grid_(grid), lists_(grid.cell_count()) {}

  // `v`: the face's vertices as oriented on the front.
  void insert(Index face, const TriangleIds& v, const Vec3& lo, const Vec3& hi) {
    Entry e;
    e.face = face;
    e.v = v;
    for (int a = 0; a < 3; ++a) {
      e.lo[a] = round_down(lo[a]);
      e.hi[a] = round_up(hi[a]);
    }
    grid_.for_each_cell(lo, hi, [&](std::size_t c) { lists_.insert(c, e); });
  }
  // `lo`, `hi`: the box the face was inserted with.
  void erase(Index face, const Vec3& lo, const Vec3& hi) {
    grid_.for_each_cell(lo, hi, [&](std::size_t c) { lists_.erase(c, [&](const Entry& e) { return e.face == face; }); });
  }
  // Calls f(face, vertices) for every face whose box meets the closed box [lo, hi] (and maybe
  // for a few whose box lies within a float rounding of it). The query box is rounded outwards
  // to floats once, so the entries are compared in floats.
  template <class F>
  void for_each_near(const Vec3& lo, const Vec3& hi, F&& f) const {
    const float qlo[3] = {round_down(lo.x), round_down(lo.y), round_down(lo.z)};
    const float qhi[3] = {round_up(hi.x), round_up(hi.y), round_up(hi.z)};
    grid_.for_each_cell(lo, hi, [&](std::size_t c) {
      lists_.for_each(c, [&](const Entry& e) {
        if (e.lo[0] <= qhi[0] && e.hi[0] >= qlo[0] && e.lo[1] <= qhi[1] && e.hi[1] >= qlo[1] && e.lo[2] <= qhi[2] &&
            e.hi[2] >= qlo[2])
          f(e.face, e.v);
      });
    });
  }

  std::size_t memory_bytes() const { return lists_.memory_bytes(); }

 private:
  struct Entry {
    Index face;
    TriangleIds v;  // so that a query needs not read the face array (a cache miss a face)
    float lo[3], hi[3];
  };

  // A float at or below / above a double. When the conversion rounded the wrong way, the step
  // |f| 2^-23 + 2^-126 is at least one float ulp, so the result lies at or beyond the next
  // float on the right side of v. Beyond the float range: the largest float or infinity.
  static float round_down(double v) {
    const float f = static_cast<float>(v);
    if (std::isinf(f)) return f > 0.0f ? std::numeric_limits<float>::max() : f;
    return static_cast<double>(f) > v ? f - (std::fabs(f) * 0x1p-23f + 0x1p-126f) : f;
  }
  static float round_up(double v) {
    const float f = static_cast<float>(v);
    if (std::isinf(f)) return f < 0.0f ? std::numeric_limits<float>::lowest() : f;
    return static_cast<double>(f) < v ? f + (std::fabs(f) * 0x1p-23f + 0x1p-126f) : f;
  }

  GridLayout grid_;
  ChunkedCellLists<Entry, 6> lists_;
};

}  // namespace tetfront::front_detail
