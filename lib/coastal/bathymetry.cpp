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
