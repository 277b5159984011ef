// SpacingLattice: the first ("coarse") pass of the paper's section 3.1. A regular lattice over
// a box holds the spacing interpolated at each lattice point; later queries are answered
// "locally" by trilinear interpolation of the 8 surrounding lattice values, O(1) each.
// The interval may differ per axis (a thin domain gets a finer interval across its thickness
// than along it). Points outside the lattice box are clamped onto it.
// Memory: 8 bytes per lattice point. interpolate(): ~20 floating-point operations, 8 loads,
// no allocation, no branch on the data beyond the clamps.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "geom/vec3.hpp"

namespace tetfront {

class SpacingLattice {
 public:
  SpacingLattice() = default;
  // A lattice with origin `origin`, `counts` points per axis (each >= 1) and `intervals`
  // (each > 0) between lattice points along x, y, z; values start at 0 and are set with set().
  SpacingLattice(Vec3 origin, std::array<std::size_t, 3> counts, Vec3 intervals);
  // The same interval on every axis.
  SpacingLattice(Vec3 origin, std::array<std::size_t, 3> counts, double interval)
      : SpacingLattice(origin, counts, Vec3{interval, interval, interval}) {}

  std::size_t size() const { return values_.size(); }
  const std::array<std::size_t, 3>& counts() const { return counts_; }
  const Vec3& intervals() const { return intervals_; }
  // The largest of the three intervals.
  double interval() const { return std::max(intervals_.x, std::max(intervals_.y, intervals_.z)); }
  const Vec3& origin() const { return origin_; }
  // The far corner: the lattice point (counts - 1) along every axis.
  Vec3 far_corner() const { return point(counts_[0] - 1, counts_[1] - 1, counts_[2] - 1); }
  Vec3 point(std::size_t i, std::size_t j, std::size_t k) const {
    return {origin_.x + static_cast<double>(i) * intervals_.x, origin_.y + static_cast<double>(j) * intervals_.y,
            origin_.z + static_cast<double>(k) * intervals_.z};
  }
  void set(std::size_t i, std::size_t j, std::size_t k, double value) { values_[index(i, j, k)] = value; }
  double value(std::size_t i, std::size_t j, std::size_t k) const { return values_[index(i, j, k)]; }
  const std::vector<double>& values() const { return values_; }

  // Trilinear interpolation at p (clamped into the lattice box). Exact for a constant lattice,
  // and always within [min, max] of the 8 values used.
  double interpolate(const Vec3& p) const;

  // The smallest value interpolate() can return at a point of the closed `box` (non-empty): the
  // minimum over the lattice points of the cells such a point falls in. O(those points).
  double minimum_over(const Box3& box) const;

 private:
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return (k * counts_[1] + j) * counts_[0] + i;
  }

  Vec3 origin_;
  std::array<std::size_t, 3> counts_{0, 0, 0};
  Vec3 intervals_{1.0, 1.0, 1.0};
  Vec3 inverse_{1.0, 1.0, 1.0};  // 1 / intervals_
  std::vector<double> values_;
};

}  // namespace tetfront
