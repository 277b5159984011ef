// Morton (Z-order) keys: points close in space get close keys, so that processing items in key
// order walks the domain region by region and keeps the working set (node coordinates, grid
// cells, the faces near the current one) in cache. Used for the order in which the front takes
// faces of one generation (front_state.hpp).
// Each coordinate is quantized to 21 bits over a box and the bits interleaved (x lowest), so a
// key is exact and deterministic for a given box; points outside the box clamp to its border.
// Cost O(1) per key (bit spreading by magic masks, no table).
#pragma once

#include <algorithm>
#include <cstdint>

#include "geom/vec3.hpp"

namespace tetfront::front_detail {

class MortonKeys {
 public:
  MortonKeys() = default;
  explicit MortonKeys(const Box3& box) : lo_(box.lo) {
    const Vec3 extent = box.hi - box.lo;
    const double side = std::max({extent.x, extent.y, extent.z, 1e-300});
    scale_ = static_cast<double>(kMax) / side;  // one scale for all axes: cells stay cubes
  }

  std::uint64_t key(const Vec3& p) const {
    return spread(quantize(p.x - lo_.x)) | spread(quantize(p.y - lo_.y)) << 1 | spread(quantize(p.z - lo_.z)) << 2;
  }

 private:
  static constexpr std::uint32_t kMax = (1u << 21) - 1;

  std::uint64_t quantize(double offset) const {
    const double q = offset * scale_;
    if (!(q > 0.0)) return 0;  // also NaN
    return q >= kMax ? kMax : static_cast<std::uint64_t>(q);
  }
  // Puts bit i of v (21 bits) at bit 3 i.
  static std::uint64_t spread(std::uint64_t v) {
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  }

  Vec3 lo_{};
  double scale_ = 1.0;
};

}  // namespace tetfront::front_detail
