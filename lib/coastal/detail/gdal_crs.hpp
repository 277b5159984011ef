// The module's side of coastal/crs.hpp: CRSs and transformations by GDAL's OGRSpatialReference
// and OGRCoordinateTransformation (PROJ underneath), in GIS axis order. Part of the GDAL reader
// module (libtetfront_gdal.so); the program reaches it through detail/gdal_loader.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <ogr_srs_api.h>

#include "coastal/crs.hpp"

namespace tetfront::coastal::detail {

// What tetfront keeps of a spatial reference (WKT2, id, name, kind, unit).
Crs describe_crs(OGRSpatialReferenceH srs);

std::optional<Crs> gdal_crs_from_text(const std::string& text, std::string& error);
bool gdal_same_crs(const std::string& wkt_a, const std::string& wkt_b);
std::optional<std::size_t> gdal_transform_points(const std::string& from_wkt, const std::string& to_wkt,
                                                 std::vector<plan::Vec2>& points, std::string& error);

}  // namespace tetfront::coastal::detail
