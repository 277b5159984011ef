// The entry points of tetfront's GDAL reader module (libtetfront_gdal.so), loaded on first use
// by gdal_loader.cpp. Kept apart from the program so that a run that reads no GDAL format does
// not load GDAL's ~120 shared libraries (~30 MB of resident memory, ~70 ms at every start).
// The module resolves tetfront's own symbols (InputError, ...) against the executable, which
// exports them (-rdynamic), so an InputError thrown here is the program's own type.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "coastal/detail/gdal_crs.hpp"
#include "coastal/detail/gdal_raster.hpp"
#include "coastal/detail/outline_readers.hpp"

extern "C" {

void tetfront_gdal_read_raster(const std::filesystem::path* file, tetfront::coastal::Bathymetry* out) {
  *out = tetfront::coastal::detail::read_gdal_raster(*file);
}

void tetfront_gdal_read_outline(const std::filesystem::path* file, const std::string_view* default_tag,
                                tetfront::coastal::Outline* out) {
  *out = tetfront::coastal::detail::read_ogr_outline(*file, *default_tag);
}

bool tetfront_gdal_crs_from_text(const std::string* text, tetfront::coastal::Crs* out, std::string* error) {
  auto crs = tetfront::coastal::detail::gdal_crs_from_text(*text, *error);
  if (crs) *out = std::move(*crs);
  return crs.has_value();
}

bool tetfront_gdal_same_crs(const std::string* wkt_a, const std::string* wkt_b) {
  return tetfront::coastal::detail::gdal_same_crs(*wkt_a, *wkt_b);
}

// Returns whether every point was transformed; else *failed is the first that was not.
bool tetfront_gdal_transform_points(const std::string* from_wkt, const std::string* to_wkt,
                                    std::vector<tetfront::plan::Vec2>* points, std::size_t* failed, std::string* error) {
  const auto bad = tetfront::coastal::detail::gdal_transform_points(*from_wkt, *to_wkt, *points, *error);
  if (bad) *failed = *bad;
  return !bad;
}

}  // extern "C"
