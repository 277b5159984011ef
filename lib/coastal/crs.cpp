#include "coastal/crs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "coastal/detail/gdal_loader.hpp"
#include "core/error.hpp"

namespace tetfront::coastal {

std::string Crs::label() const {
  if (id.empty()) return name.empty() ? std::string("an unnamed CRS") : name;
  return name.empty() ? id : fmt::format("{} ({})", id, name);
}

std::optional<Crs> crs_from_text(const std::string& text, std::string& error) {
  return detail::crs_with_gdal(text, error);
}

bool same_crs(const Crs& a, const Crs& b) {
  if (a.wkt == b.wkt) return true;
  return detail::same_crs_with_gdal(a.wkt, b.wkt);
}

Crs utm_crs(double lon, double lat) {
  // Zone z spans [-180 + 6 (z - 1), -180 + 6 z); 180 itself belongs to zone 60.
  const int zone = std::clamp(static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1, 1, 60);
  const std::string code = fmt::format("EPSG:{}", (lat >= 0.0 ? 32600 : 32700) + zone);
  std::string error;
  std::optional<Crs> crs = crs_from_text(code, error);
  // PROJ's database always has these; without it GDAL cannot work at all.
  if (!crs) throw InternalError(fmt::format("PROJ does not know {} (is its database, proj.db, installed?): {}", code, error));
  return *crs;
}

std::optional<std::size_t> transform_points(const Crs& from, const Crs& to, std::vector<plan::Vec2>& points,
                                            std::string& error) {
  return detail::transform_with_gdal(from.wkt, to.wkt, points, error);
}

std::optional<Crs> sidecar_crs(const std::filesystem::path& file) {
  std::filesystem::path prj = file;
  prj.replace_extension(".prj");
  if (!std::filesystem::exists(prj)) {
    prj.replace_extension(".PRJ");
    if (!std::filesystem::exists(prj)) return std::nullopt;
  }
  std::ifstream in(prj);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(location_in(prj.string()), "cannot read the CRS file beside the data", "check its permissions");
  std::string error;
  std::optional<Crs> crs = crs_from_text(text.str(), error);
  if (!crs)
    throw InputError(location_in(prj.string()), fmt::format("the file holds no CRS GDAL reads: {}", error),
                     fmt::format("write the CRS of {} as WKT (e.g. gdalsrsinfo -o wkt EPSG:4326), or remove the .prj",
                                 file.filename().string()));
  return crs;
}

}  // namespace tetfront::coastal
