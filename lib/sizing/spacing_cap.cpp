// SpacingCap and the two-sweep gradation limiter (contract and references in the header).
#include "sizing/spacing_cap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tetfront {
namespace {

bool positive_finite(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

void limit_gradation(std::vector<double>& values, std::size_t nx, std::size_t ny, double dx, double dy,
                     double growth_per_length) {
  if (nx == 0 || ny == 0 || values.size() != nx * ny)
    throw std::invalid_argument("limit_gradation: values must hold nx x ny >= 1 entries");
  if (!positive_finite(dx) || !positive_finite(dy))
    throw std::invalid_argument("limit_gradation: dx and dy must be > 0 and finite");
  if (!(growth_per_length >= 0.0) || !std::isfinite(growth_per_length))
    throw std::invalid_argument("limit_gradation: the growth per length must be >= 0 and finite");
  // The largest rise allowed over one move along x, along y and along a diagonal.
  const double step_x = growth_per_length * dx;
  const double step_y = growth_per_length * dy;
  const double step_d = growth_per_length * std::hypot(dx, dy);
  double* v = values.data();
  const auto at = [v, nx](std::size_t i, std::size_t j) -> double& { return v[j * nx + i]; };

  // Forward: the neighbours already visited are west, south-west, south and south-east.
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      double s = at(i, j);
      if (i > 0) s = std::min(s, at(i - 1, j) + step_x);
      if (j > 0) {
        s = std::min(s, at(i, j - 1) + step_y);
        if (i > 0) s = std::min(s, at(i - 1, j - 1) + step_d);
        if (i + 1 < nx) s = std::min(s, at(i + 1, j - 1) + step_d);
      }
      at(i, j) = s;
    }
  // Backward: east, north-east, north and north-west.
  for (std::size_t j = ny; j-- > 0;)
    for (std::size_t i = nx; i-- > 0;) {
      double s = at(i, j);
      if (i + 1 < nx) s = std::min(s, at(i + 1, j) + step_x);
      if (j + 1 < ny) {
        s = std::min(s, at(i, j + 1) + step_y);
        if (i + 1 < nx) s = std::min(s, at(i + 1, j + 1) + step_d);
        if (i > 0) s = std::min(s, at(i - 1, j + 1) + step_d);
      }
      at(i, j) = s;
    }
}

SpacingCap::SpacingCap(double x0, double y0, double dx, double dy, std::size_t nx, std::size_t ny,
                       std::vector<double> values)
    : x0_(x0), y0_(y0), dx_(dx), dy_(dy), nx_(nx), ny_(ny), values_(std::move(values)) {
  if (nx_ == 0 || ny_ == 0 || values_.size() != nx_ * ny_)
    throw std::invalid_argument("SpacingCap: values must hold nx x ny >= 1 entries");
  if (!positive_finite(dx_) || !positive_finite(dy_) || !std::isfinite(x0_) || !std::isfinite(y0_))
    throw std::invalid_argument("SpacingCap: the origin must be finite and dx, dy > 0 and finite");
  if (!std::all_of(values_.begin(), values_.end(), positive_finite))
    throw std::invalid_argument("SpacingCap: every value must be > 0 and finite");
}

double SpacingCap::at(double x, double y) const {
  // Continuous raster coordinates, clamped onto [0, n - 1].
  const double u = std::clamp((x - x0_) / dx_, 0.0, static_cast<double>(nx_ - 1));
  const double w = std::clamp((y - y0_) / dy_, 0.0, static_cast<double>(ny_ - 1));
  const auto i = std::min(static_cast<std::size_t>(u), nx_ > 1 ? nx_ - 2 : 0);
  const auto j = std::min(static_cast<std::size_t>(w), ny_ > 1 ? ny_ - 2 : 0);
  const std::size_t i1 = std::min(i + 1, nx_ - 1), j1 = std::min(j + 1, ny_ - 1);
  const double fu = u - static_cast<double>(i), fw = w - static_cast<double>(j);
  const double south = (1.0 - fu) * value(i, j) + fu * value(i1, j);
  const double north = (1.0 - fu) * value(i, j1) + fu * value(i1, j1);
  return (1.0 - fw) * south + fw * north;
}

double SpacingCap::minimum() const { return *std::min_element(values_.begin(), values_.end()); }
double SpacingCap::maximum() const { return *std::max_element(values_.begin(), values_.end()); }

void SpacingCap::limit_gradation(double growth_per_length) {
  tetfront::limit_gradation(values_, nx_, ny_, dx_, dy_, growth_per_length);
}

}  // namespace tetfront
