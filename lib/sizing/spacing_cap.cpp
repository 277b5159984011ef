// SpacingCap and the two-sweep gradation limiter (contract and references in the header).
#include "sizing/spacing_cap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"

namespace tetfront {
namespace {

bool positive_finite(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

void limit_gradation(std::vector<double>& values, std::size_t nx, std::size_t ny, double dx, double dy,
                     double growth_per_length) {
  require_option(nx > 0 && ny > 0 && values.size() == nx * ny, "sizing", "limit_gradation value count",
                 static_cast<double>(values.size()), "nx x ny >= 1");
  require_option(positive_finite(dx), "sizing", "limit_gradation dx", dx, "(0, inf)");
  require_option(positive_finite(dy), "sizing", "limit_gradation dy", dy, "(0, inf)");
  require_option(growth_per_length >= 0.0 && std::isfinite(growth_per_length), "sizing",
                 "limit_gradation growth per length", growth_per_length, "[0, inf)");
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
  require_option(nx_ > 0 && ny_ > 0 && values_.size() == nx_ * ny_, "sizing", "spacing cap value count",
                 static_cast<double>(values_.size()), "nx x ny >= 1");
  require_option(positive_finite(dx_), "sizing", "spacing cap dx", dx_, "(0, inf)");
  require_option(positive_finite(dy_), "sizing", "spacing cap dy", dy_, "(0, inf)");
  require_option(std::isfinite(x0_) && std::isfinite(y0_), "sizing", "spacing cap origin x", x0_, "finite x and y");
  for (std::size_t k = 0; k < values_.size(); ++k)
    require_option(positive_finite(values_[k]), "sizing", "spacing cap value", values_[k], "(0, inf)");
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
