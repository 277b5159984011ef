// Coordinate reference systems of coastal inputs, resolved and applied by GDAL/PROJ through the
// reader module (detail/gdal_loader.hpp): a grid or outline in longitude/latitude (EPSG:4326,
// as GEBCO, ETOPO and GSHHG come) must be projected to a CRS in the deck's length unit before
// it is meshed, since degrees taken as lengths give nonsense shapes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plan/plan_domain.hpp"

namespace tetfront::coastal {

struct Crs {
  std::string wkt;             // WKT2 as GDAL exports it: what the transformations are built from
  std::string id;              // "EPSG:32633" when PROJ identifies an authority code, else ""
  std::string name;            // "WGS 84 / UTM zone 33N"
  bool geographic = false;     // coordinates are longitude/latitude angles
  double metres_per_unit = 1;  // projected CRSs: metres per coordinate unit (0.3048 for feet)

  // "EPSG:32633 (WGS 84 / UTM zone 33N)", or the name alone when there is no id.
  std::string label() const;
};

// A CRS from text: an AUTHORITY:CODE ("EPSG:32633"), WKT (WKT1, WKT2 or ESRI's, as a .prj
// holds) or anything else OGRSpatialReference::SetFromUserInput takes. Coordinates are in GIS
// order (x = easting or longitude, y = northing or latitude) whatever the CRS's axis order.
// nullopt with `error` set when GDAL/PROJ cannot make a CRS of it.
std::optional<Crs> crs_from_text(const std::string& text, std::string& error);

// Whether a and b are the same CRS (GDAL's equivalence, axis order aside).
bool same_crs(const Crs& a, const Crs& b);

// The WGS 84 / UTM zone (EPSG:326zz north, 327zz south) of the 6-degree band holding
// longitude `lon` (the plain rule: no Norway or Svalbard exception). lon in [-180, 180].
Crs utm_crs(double lon, double lat);

// Transforms points from `from` to `to` in place (GIS order). nullopt on success; else the
// index of the first point PROJ could not transform, with `error` set (an unknown
// transformation between the two CRSs gives index 0).
std::optional<std::size_t> transform_points(const Crs& from, const Crs& to, std::vector<plan::Vec2>& points,
                                            std::string& error);

// The CRS of a file's sidecar `.prj` (same name, extension .prj, as GIS tools write beside ESRI
// ASCII grids and CSV tables); nullopt when there is none. Throws InputError naming the .prj
// when it holds no CRS GDAL reads.
std::optional<Crs> sidecar_crs(const std::filesystem::path& file);

}  // namespace tetfront::coastal
