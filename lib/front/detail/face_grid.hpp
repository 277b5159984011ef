// FaceGrid: the faces currently on the front, bucketed in a uniform grid by their bounding
// boxes, for the face-intersection test of a candidate tet. A face is listed in every cell its
// box meets, with its vertices and its box in floats rounded outwards, so that a query rejects
// the faces whose box misses the query box (about half the entries a candidate tet's query
// meets, measured on the corpus sphere) and reports the others without touching the face array
// (those reads were the front's main cache misses).
// Storage: each cell is a list of chunks of kChunk entries from one pool with a free list
// (all chunks full but the cell's first); a chunk goes back to the pool when it empties. So the
// grid holds the live front only, 4 bytes per cell plus ~42 bytes per live entry, however many
// faces pass through a cell (per-cell vectors would keep every cell's peak occupancy: ~60
// bytes per tet on the sphere), and it never calls the allocator once the pool has grown.
// Insert and erase cost O(cells of the box x cell occupancy). A query may report a face more
// than once (it spans several cells): the caller de-duplicates (FrontState's visit stamps).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "front/detail/uniform_grid.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront::front_detail {

class FaceGrid {
 public:
  explicit FaceGrid(const UniformGrid& grid) : grid_(grid), head_(grid.cell_count(), kNone) {}

  // `v`: the face's vertices as oriented on the front.
  void insert(Index face, const TriangleIds& v, const Vec3& lo, const Vec3& hi) {
    Entry e;
    e.face = face;
    e.v = v;
    for (int a = 0; a < 3; ++a) {
      e.lo[a] = round_down(lo[a]);
      e.hi[a] = round_up(hi[a]);
    }
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) {
      std::uint32_t h = head_[c];
      if (h == kNone || pool_[h].count == kChunk) {
        const std::uint32_t fresh = new_chunk();
        pool_[fresh].next = h;
        head_[c] = h = fresh;
      }
      Chunk& chunk = pool_[h];
      chunk.entries[chunk.count++] = e;
    });
  }
  // `lo`, `hi`: the box the face was inserted with.
  void erase(Index face, const Vec3& lo, const Vec3& hi) {
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) {
      const std::uint32_t h = head_[c];
      for (std::uint32_t k = h; k != kNone; k = pool_[k].next) {
        Chunk& chunk = pool_[k];
        for (std::uint32_t i = 0; i < chunk.count; ++i)
          if (chunk.entries[i].face == face) {
            Chunk& first = pool_[h];
            chunk.entries[i] = first.entries[--first.count];
            if (first.count == 0) {
              head_[c] = first.next;
              first.next = free_;
              free_ = h;
            }
            return;
          }
      }
    });
  }
  // Calls f(face, vertices) for every face whose box meets the closed box [lo, hi] (and maybe
  // for a few whose box lies within a float rounding of it). The query box is rounded outwards
  // to floats once, so the entries are compared in floats.
  template <class F>
  void for_each_near(const Vec3& lo, const Vec3& hi, F&& f) const {
    const float qlo[3] = {round_down(lo.x), round_down(lo.y), round_down(lo.z)};
    const float qhi[3] = {round_up(hi.x), round_up(hi.y), round_up(hi.z)};
    grid_.for_each_cell(grid_.range(lo, hi), [&](Index c) {
      for (std::uint32_t k = head_[c]; k != kNone; k = pool_[k].next) {
        const Chunk& chunk = pool_[k];
        for (std::uint32_t i = 0; i < chunk.count; ++i) {
          const Entry& e = chunk.entries[i];
          if (e.lo[0] <= qhi[0] && e.hi[0] >= qlo[0] && e.lo[1] <= qhi[1] && e.hi[1] >= qlo[1] &&
              e.lo[2] <= qhi[2] && e.hi[2] >= qlo[2])
            f(e.face, e.v);
        }
      }
    });
  }

  std::size_t memory_bytes() const {
    return head_.capacity() * sizeof(std::uint32_t) + pool_.capacity() * sizeof(Chunk);
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  static constexpr std::uint32_t kChunk = 6;
  struct Entry {
    Index face;
    TriangleIds v;  // so that a query needs not read the face array (a cache miss a face)
    float lo[3], hi[3];
  };
  struct Chunk {  // the list fields first: they share the first cache line with the entries
    std::uint32_t count = 0;
    std::uint32_t next = kNone;
    Entry entries[kChunk];
  };

  std::uint32_t new_chunk() {
    if (free_ != kNone) {
      const std::uint32_t k = free_;
      free_ = pool_[k].next;
      pool_[k].count = 0;
      return k;
    }
    pool_.emplace_back();
    return static_cast<std::uint32_t>(pool_.size() - 1);
  }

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

  UniformGrid grid_;
  std::vector<std::uint32_t> head_;  // first chunk of each cell, kNone when empty
  std::vector<Chunk> pool_;
  std::uint32_t free_ = kNone;       // free chunks, linked by `next`
};

}  // namespace tetfront::front_detail
