// The entry points of tetfront's GDAL reader module (libtetfront_gdal.so), loaded on first use
// by gdal_loader.cpp. Kept apart from the program so that a run that reads no GDAL format does
// not load GDAL's ~120 shared libraries (~30 MB of resident memory, ~70 ms at every start).
// The module resolves tetfront's own symbols (InputError, ...) against the executable, which
// exports them (-rdynamic), so an InputError thrown here is the program's own type.
#include <filesystem>
#include <string_view>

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

}  // extern "C"
