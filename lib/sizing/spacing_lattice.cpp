#include "sizing/spacing_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace tetfront {

SpacingLattice::SpacingLattice(Vec3 origin, std::array<std::size_t, 3> counts, double interval)
    : origin_(origin), counts_(counts), interval_(interval), values_(counts[0] * counts[1] * counts[2], 0.0) {}

double SpacingLattice::interpolate(const Vec3& p) const {
  std::array<std::size_t, 3> lo{}, hi{};
  std::array<double, 3> t{};
  for (int a = 0; a < 3; ++a) {
    const double top = static_cast<double>(counts_[a] - 1);
    const double u = std::clamp((p[a] - origin_[a]) / interval_, 0.0, top);
    const double cell = std::min(std::floor(u), std::max(top - 1.0, 0.0));
    lo[a] = static_cast<std::size_t>(cell);
    hi[a] = std::min(lo[a] + 1, counts_[a] - 1);
    t[a] = std::clamp(u - cell, 0.0, 1.0);
  }
  // Weighted mean about the first corner (exact for constants), clamped to the corners' range.
  const double base = value(lo[0], lo[1], lo[2]);
  double lo_value = base, hi_value = base, sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const std::size_t i = corner & 1 ? hi[0] : lo[0];
    const std::size_t j = corner & 2 ? hi[1] : lo[1];
    const std::size_t k = corner & 4 ? hi[2] : lo[2];
    const double w = (corner & 1 ? t[0] : 1.0 - t[0]) * (corner & 2 ? t[1] : 1.0 - t[1]) *
                     (corner & 4 ? t[2] : 1.0 - t[2]);
    const double v = value(i, j, k);
    sum += w * (v - base);
    lo_value = std::min(lo_value, v);
    hi_value = std::max(hi_value, v);
  }
  return std::clamp(base + sum, lo_value, hi_value);
}

}  // namespace tetfront
