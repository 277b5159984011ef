#include "sizing/spacing_lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tetfront {

SpacingLattice::SpacingLattice(Vec3 origin, std::array<std::size_t, 3> counts, Vec3 intervals)
    : origin_(origin),
      counts_(counts),
      intervals_(intervals),
      inverse_{1.0 / intervals.x, 1.0 / intervals.y, 1.0 / intervals.z},
      values_(counts[0] * counts[1] * counts[2], 0.0) {}

namespace {

// The cell of the lattice axis with `count` points that holds the (unclamped) lattice
// coordinate u, and the fraction across it: cell in [0, count - 2] (0 for a single point),
// fraction in [0, 1]. Points beyond either end are clamped onto the end point.
struct AxisCell {
  std::size_t cell;
  std::size_t step;  // 1, or 0 for an axis with a single point
  double fraction;
};

AxisCell locate(double u, std::size_t count) {
  if (count < 2) return {0, 0, 0.0};
  const double top = static_cast<double>(count - 1);
  u = std::clamp(u, 0.0, top);  // points outside the box: onto its nearest face
  const double cell = std::min(std::floor(u), top - 1.0);
  return {static_cast<std::size_t>(cell), 1, std::min(u - cell, 1.0)};
}

}  // namespace

double SpacingLattice::minimum_over(const Box3& box) const {
  // locate() is monotone in the coordinate (so are the rounded subtraction and product), so the
  // cells of the box's corners bound the cells of its points; interpolate() stays within the
  // values of its cell's corners.
  std::array<std::size_t, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    lo[a] = locate((box.lo[a] - origin_[a]) * inverse_[a], counts_[a]).cell;
    const AxisCell top = locate((box.hi[a] - origin_[a]) * inverse_[a], counts_[a]);
    hi[a] = top.cell + top.step;
  }
  double node_min = HUGE_VAL, node_max = 0.0;
  for (std::size_t k = lo[2]; k <= hi[2]; ++k)
    for (std::size_t j = lo[1]; j <= hi[1]; ++j)
      for (std::size_t i = lo[0]; i <= hi[0]; ++i)
        node_min = std::min(node_min, value(i, j, k)), node_max = std::max(node_max, value(i, j, k));
  // Tighter: the interpolation is trilinear in each cell, so over the part of a cell inside the
  // box it is smallest at a corner of that part. Those corners are the box's own (clamped into
  // the lattice box, as interpolate() clamps) and where the lattice planes cut it. A box over
  // many cells keeps the bound of the values.
  constexpr std::size_t kMaxCuts = 4;
  std::array<std::array<double, kMaxCuts>, 3> cuts{};
  std::array<std::size_t, 3> cut_count{};
  for (int a = 0; a < 3; ++a) {
    if (hi[a] - lo[a] > kMaxCuts - 1) return node_min;
    const double first = origin_[a], last = origin_[a] + static_cast<double>(counts_[a] - 1) * intervals_[a];
    const double from = std::clamp(box.lo[a], first, last), to = std::clamp(box.hi[a], first, last);
    std::size_t& n = cut_count[a];
    cuts[a][n++] = from;
    for (std::size_t c = lo[a] + 1; c < hi[a]; ++c) {
      const double plane = origin_[a] + static_cast<double>(c) * intervals_[a];
      if (plane > from && plane < to) cuts[a][n++] = plane;
    }
    if (to > from) cuts[a][n++] = to;
  }
  double corner_min = HUGE_VAL;
  for (std::size_t k = 0; k < cut_count[2]; ++k)
    for (std::size_t j = 0; j < cut_count[1]; ++j)
      for (std::size_t i = 0; i < cut_count[0]; ++i)
        corner_min = std::min(corner_min, interpolate({cuts[0][i], cuts[1][j], cuts[2][k]}));
  // The margin covers the rounding of interpolate() and of the planes' coordinates (a plane off
  // by an ulp of a large coordinate moves the value by the gradient times that ulp).
  return std::max(node_min, corner_min - 1e-9 * node_max);
}

double SpacingLattice::interpolate(const Vec3& p) const {
  const AxisCell x = locate((p.x - origin_.x) * inverse_.x, counts_[0]);
  const AxisCell y = locate((p.y - origin_.y) * inverse_.y, counts_[1]);
  const AxisCell z = locate((p.z - origin_.z) * inverse_.z, counts_[2]);
  const std::size_t row = counts_[0], plane = counts_[0] * counts_[1];
  const double* v = values_.data() + index(x.cell, y.cell, z.cell);
  const std::size_t dx = x.step, dy = y.step * row, dz = z.step * plane;
  const double v000 = v[0], v100 = v[dx], v010 = v[dy], v110 = v[dx + dy];
  const double v001 = v[dz], v101 = v[dx + dz], v011 = v[dy + dz], v111 = v[dx + dy + dz];
  // Differences from the first corner, so that a constant lattice comes out exact.
  const double a = v100 - v000, b = v010 - v000, c = v110 - v000, d = v001 - v000;
  const double e = v101 - v000, f = v011 - v000, g = v111 - v000;
  const double tx = x.fraction, ty = y.fraction, tz = z.fraction;
  const double low = (a * tx) + ty * (b + tx * (c - a - b));
  const double high = d + tx * (e - d) + ty * ((f - d) + tx * (g - e - f + d));
  const double value = v000 + low + tz * (high - low);
  const double lo_value = std::min(std::min(std::min(v000, v100), std::min(v010, v110)),
                                   std::min(std::min(v001, v101), std::min(v011, v111)));
  const double hi_value = std::max(std::max(std::max(v000, v100), std::max(v010, v110)),
                                   std::max(std::max(v001, v101), std::max(v011, v111)));
  return std::clamp(value, lo_value, hi_value);
}

}  // namespace tetfront
