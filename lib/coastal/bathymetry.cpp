// Bathymetry queries and the reader's dispatch by file extension.
#include "coastal/bathymetry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "coastal/detail/esri_ascii.hpp"
#include "coastal/detail/gdal_loader.hpp"
#include "coastal/detail/xyz_soundings.hpp"
#include "core/error.hpp"

namespace tetfront::coastal {
namespace {

// The lattice interval [k, k + 1] holding u in [0, n - 1] and the offset in it (0 for n == 1).
void locate(double u, std::size_t n, std::size_t& k, double& t) {
  if (n == 1) {
    k = 0, t = 0.0;
    return;
  }
  k = std::min(static_cast<std::size_t>(u), n - 2);
  t = u - static_cast<double>(k);
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

double Bathymetry::elevation_at(double x, double y) const {
  if (nx == 0 || ny == 0) return std::nan("");
  const double u = (x - x0) / dx, v = (y - y0) / dy;
  if (!(u >= 0.0 && v >= 0.0 && u <= static_cast<double>(nx - 1) && v <= static_cast<double>(ny - 1))) return std::nan("");
  std::size_t i = 0, j = 0;
  double s = 0.0, t = 0.0;
  locate(u, nx, i, s);
  locate(v, ny, j, t);
  const std::size_t i1 = std::min(i + 1, nx - 1), j1 = std::min(j + 1, ny - 1);
  const double corner[4] = {at(i, j), at(i1, j), at(i, j1), at(i1, j1)};
  const double weight[4] = {(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t};
  double weight_sum = 0.0, value_sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (std::isnan(corner[k]) || weight[k] == 0.0) continue;
    weight_sum += weight[k];
    value_sum += weight[k] * corner[k];
  }
  return weight_sum > 0.0 ? value_sum / weight_sum : std::nan("");
}

namespace {

// The ring of cell (i, j): 0 where it has data, else its Chebyshev distance to the nearest cell
// with data, reach + 1 when that is beyond `reach`.
int ring_of(const Bathymetry& grid, std::ptrdiff_t i, std::ptrdiff_t j, int reach) {
  const auto nx = static_cast<std::ptrdiff_t>(grid.nx), ny = static_cast<std::ptrdiff_t>(grid.ny);
  for (int r = 0; r <= reach; ++r)
    for (std::ptrdiff_t b = std::max<std::ptrdiff_t>(j - r, 0); b <= std::min<std::ptrdiff_t>(j + r, ny - 1); ++b)
      for (std::ptrdiff_t a = std::max<std::ptrdiff_t>(i - r, 0); a <= std::min<std::ptrdiff_t>(i + r, nx - 1); ++a)
        if (!std::isnan(grid.at(static_cast<std::size_t>(a), static_cast<std::size_t>(b)))) return r;
  return reach + 1;
}

// Cell (i, j)'s value in the grid extended over its data's edge (Bathymetry::elevation_near),
// given its ring: its own where it has data, else, within `reach` rings of the data, the mean of
// its 8 neighbours' values from the rings inside its own; NaN beyond. Recursive: reach is a few
// cells, so a value costs O(8^reach) reads at most.
double extended_value(const Bathymetry& grid, std::ptrdiff_t i, std::ptrdiff_t j, int ring, int reach) {
  if (ring == 0) return grid.at(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  if (ring > reach) return std::nan("");
  const auto nx = static_cast<std::ptrdiff_t>(grid.nx), ny = static_cast<std::ptrdiff_t>(grid.ny);
  double sum = 0.0;
  int count = 0;
  for (std::ptrdiff_t b = std::max<std::ptrdiff_t>(j - 1, 0); b <= std::min<std::ptrdiff_t>(j + 1, ny - 1); ++b)
    for (std::ptrdiff_t a = std::max<std::ptrdiff_t>(i - 1, 0); a <= std::min<std::ptrdiff_t>(i + 1, nx - 1); ++a) {
      if (a == i && b == j) continue;
      const int inner = ring_of(grid, a, b, ring - 1);
      if (inner >= ring) continue;
      sum += extended_value(grid, a, b, inner, reach);
      ++count;
    }
  return count > 0 ? sum / count : std::nan("");
}

}  // namespace

double Bathymetry::elevation_near(double x, double y, int reach_cells) const {
  if (nx == 0 || ny == 0) return std::nan("");
  double u = (x - x0) / dx, v = (y - y0) / dy;
  const double reach = static_cast<double>(reach_cells);
  if (u < -reach || v < -reach || u > static_cast<double>(nx - 1) + reach || v > static_cast<double>(ny - 1) + reach)
    return std::nan("");
  u = std::clamp(u, 0.0, static_cast<double>(nx - 1));
  v = std::clamp(v, 0.0, static_cast<double>(ny - 1));
  std::size_t i = 0, j = 0;
  double s = 0.0, t = 0.0;
  locate(u, nx, i, s);
  locate(v, ny, j, t);
  const std::size_t i1 = std::min(i + 1, nx - 1), j1 = std::min(j + 1, ny - 1);
  const std::size_t ci[4] = {i, i1, i, i1}, cj[4] = {j, j, j1, j1};
  const double weight[4] = {(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t};
  double weight_sum = 0.0, value_sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (weight[k] == 0.0) continue;
    const auto a = static_cast<std::ptrdiff_t>(ci[k]), b = static_cast<std::ptrdiff_t>(cj[k]);
    const double value = extended_value(*this, a, b, ring_of(*this, a, b, reach_cells), reach_cells);
    if (std::isnan(value)) continue;
    weight_sum += weight[k];
    value_sum += weight[k] * value;
  }
  return weight_sum > 0.0 ? value_sum / weight_sum : std::nan("");
}

Box2 Bathymetry::box() const {
  return {{x0, y0}, {x0 + static_cast<double>(nx ? nx - 1 : 0) * dx, y0 + static_cast<double>(ny ? ny - 1 : 0) * dy}};
}

std::size_t Bathymetry::nodata_count() const {
  return static_cast<std::size_t>(std::count_if(z.begin(), z.end(), [](double v) { return std::isnan(v); }));
}

double Bathymetry::min_elevation() const {
  double lo = std::nan("");
  for (double v : z)
    if (!std::isnan(v) && !(v >= lo)) lo = v;
  return lo;
}

double Bathymetry::max_elevation() const {
  double hi = std::nan("");
  for (double v : z)
    if (!std::isnan(v) && !(v <= hi)) hi = v;
  return hi;
}

double bed_slope_quantile(const Bathymetry& grid, double free_surface, double min_depth, double fraction) {
  const auto bed = [&](std::size_t i, std::size_t j) { return std::min(grid.at(i, j), free_surface - min_depth); };
  // The bed's derivative along one axis at (i, j): central where both neighbours have data,
  // one-sided where one has; NaN where neither has.
  const auto derivative = [&](std::size_t i, std::size_t j, bool along_x) {
    const std::size_t n = along_x ? grid.nx : grid.ny, k = along_x ? i : j;
    const double step = along_x ? grid.dx : grid.dy;
    const auto value = [&](std::size_t m) { return along_x ? grid.at(m, j) : grid.at(i, m); };
    const auto bed_at = [&](std::size_t m) { return along_x ? bed(m, j) : bed(i, m); };
    const bool before = k > 0 && !std::isnan(value(k - 1)), after = k + 1 < n && !std::isnan(value(k + 1));
    if (before && after) return (bed_at(k + 1) - bed_at(k - 1)) / (2.0 * step);
    if (after) return (bed_at(k + 1) - bed_at(k)) / step;
    if (before) return (bed_at(k) - bed_at(k - 1)) / step;
    return std::nan("");
  };
  std::vector<double> slopes;
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      if (!(grid.at(i, j) < free_surface)) continue;  // land, or no data
      const double gx = derivative(i, j, true), gy = derivative(i, j, false);
      if (std::isnan(gx) && std::isnan(gy)) continue;
      slopes.push_back(std::hypot(std::isnan(gx) ? 0.0 : gx, std::isnan(gy) ? 0.0 : gy));
    }
  if (slopes.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(slopes.size() - 1));
  std::nth_element(slopes.begin(), slopes.begin() + static_cast<std::ptrdiff_t>(rank), slopes.end());
  return slopes[rank];
}

Bathymetry read_bathymetry(const std::filesystem::path& file, BathymetrySign sign, std::optional<double> xyz_cell_size) {
  const std::string ext = lower_extension(file);
  Bathymetry grid;
  if (ext == ".xyz" || ext == ".txt" || ext == ".csv") {
    grid = detail::grid_soundings(detail::read_soundings(file), xyz_cell_size, file.string());
    grid.crs = sidecar_crs(file);
  } else if (ext == ".asc") {
    grid = detail::read_esri_ascii(file);
    grid.crs = sidecar_crs(file);
  } else {
    grid = detail::read_raster_with_gdal(file);
  }
  if (grid.z.empty() || grid.nodata_count() == grid.z.size()) {
    throw InputError(location_in(grid.source.empty() ? file.string() : grid.source), "every cell of the bathymetry is no data",
                     "check the file's NODATA value");
  }
  if (sign == BathymetrySign::Depth) {
    for (double& v : grid.z) v = -v;
  }
  return grid;
}

}  // namespace tetfront::coastal
