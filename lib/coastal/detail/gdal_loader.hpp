// GDAL formats through the reader module (gdal_module.cpp), loaded on first use: the directory
// of the running program is searched first (an installed tetfront keeps the module beside it),
// then the module's path in the build tree. Same contracts as read_gdal_raster and
// read_ogr_outline; a missing module is an InternalError naming the paths tried.
#pragma once

#include <filesystem>
#include <string_view>

#include "coastal/bathymetry.hpp"
#include "coastal/read_outline.hpp"

namespace tetfront::coastal::detail {

Bathymetry read_raster_with_gdal(const std::filesystem::path& file);
Outline read_outline_with_gdal(const std::filesystem::path& file, std::string_view default_tag);

}  // namespace tetfront::coastal::detail
