// SpacingLattice: the first ("coarse") pass of the paper's section 3.1. A regular lattice over
// a box holds the spacing interpolated at each lattice point; later queries are answered
// "locally" by trilinear interpolation of the 8 surrounding lattice values, O(1) each.
// Points outside the box are clamped onto it. Memory: 8 bytes per lattice point.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "geom/vec3.hpp"

namespace tetfront {

class SpacingLattice {
 public:
  SpacingLattice() = default;
  // A lattice with origin `origin`, `counts` points per axis (each >= 1), spacing `interval`
  // (> 0) between lattice points; values start at 0 and are set with set().
  SpacingLattice(Vec3 origin, std::array<std::size_t, 3> counts, double interval);

  std::size_t size() const { return values_.size(); }
  const std::array<std::size_t, 3>& counts() const { return counts_; }
  double interval() const { return interval_; }
  Vec3 point(std::size_t i, std::size_t j, std::size_t k) const {
    return {origin_.x + static_cast<double>(i) * interval_, origin_.y + static_cast<double>(j) * interval_,
            origin_.z + static_cast<double>(k) * interval_};
  }
  void set(std::size_t i, std::size_t j, std::size_t k, double value) { values_[index(i, j, k)] = value; }
  double value(std::size_t i, std::size_t j, std::size_t k) const { return values_[index(i, j, k)]; }
  const std::vector<double>& values() const { return values_; }

  // Trilinear interpolation at p (clamped into the lattice box). Exact for a constant lattice,
  // and always within [min, max] of the 8 values used.
  double interpolate(const Vec3& p) const;

 private:
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return (k * counts_[1] + j) * counts_[0] + i;
  }

  Vec3 origin_;
  std::array<std::size_t, 3> counts_{0, 0, 0};
  double interval_ = 1.0;
  std::vector<double> values_;
};

}  // namespace tetfront
