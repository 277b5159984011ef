// GDAL formats through the reader module (gdal_module.cpp), loaded on first use: the directory
// of the running program is searched first (an installed tetfront keeps the module beside it),
// then the module's path in the build tree. Same contracts as read_gdal_raster,
// read_ogr_outline and detail/gdal_crs.hpp; a missing module is an InternalError naming the paths tried.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coastal/bathymetry.hpp"
#include "coastal/crs.hpp"
#include "coastal/read_outline.hpp"

namespace tetfront::coastal::detail {

Bathymetry read_raster_with_gdal(const std::filesystem::path& file);
Outline read_outline_with_gdal(const std::filesystem::path& file, std::string_view default_tag);
// coastal/crs.hpp's GDAL half (detail/gdal_crs.hpp).
std::optional<Crs> crs_with_gdal(const std::string& text, std::string& error);
bool same_crs_with_gdal(const std::string& wkt_a, const std::string& wkt_b);
std::optional<std::size_t> transform_with_gdal(const std::string& from_wkt, const std::string& to_wkt,
                                               std::vector<plan::Vec2>& points, std::string& error);

}  // namespace tetfront::coastal::detail
