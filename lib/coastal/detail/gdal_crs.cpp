#include "coastal/detail/gdal_crs.hpp"

#include <cmath>
#include <memory>

#include <cpl_conv.h>
#include <ogr_srs_api.h>

#include "coastal/detail/gdal_session.hpp"

namespace tetfront::coastal::detail {
namespace {

struct SrsRelease {
  void operator()(void* srs) const { OSRRelease(static_cast<OGRSpatialReferenceH>(srs)); }
};
using SrsHandle = std::unique_ptr<void, SrsRelease>;
struct TransformDestroy {
  void operator()(void* ct) const { OCTDestroyCoordinateTransformation(static_cast<OGRCoordinateTransformationH>(ct)); }
};

// Longitude (easting) first, whatever the CRS's own axis order (EPSG:4326 is latitude first):
// every coordinate in tetfront's files and meshes is x, y.
SrsHandle srs_of_wkt(const std::string& wkt) {
  SrsHandle srs(OSRNewSpatialReference(nullptr));
  char* text = const_cast<char*>(wkt.c_str());
  if (OSRImportFromWkt(static_cast<OGRSpatialReferenceH>(srs.get()), &text) != OGRERR_NONE) return nullptr;
  OSRSetAxisMappingStrategy(static_cast<OGRSpatialReferenceH>(srs.get()), OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

std::string authority_id(OGRSpatialReferenceH srs) {
  const char* name = OSRGetAuthorityName(srs, nullptr);
  const char* code = OSRGetAuthorityCode(srs, nullptr);
  return name && code ? std::string(name) + ":" + code : std::string();
}

}  // namespace

Crs describe_crs(OGRSpatialReferenceH srs) {
  Crs crs;
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT2_2018", nullptr};
  if (OSRExportToWktEx(srs, &wkt, options) == OGRERR_NONE && wkt) crs.wkt = wkt;
  CPLFree(wkt);
  if (const char* name = OSRGetName(srs)) crs.name = name;
  crs.id = authority_id(srs);
  if (crs.id.empty()) {
    // A .prj in ESRI's dialect names no authority: PROJ's best match, when it is the only one
    // PROJ rates equivalent (90 % and above: names aside), gives the id. It labels the CRS in
    // messages and the report; the WKT stays as read.
    int count = 0;
    int* confidence = nullptr;
    OGRSpatialReferenceH* matches = OSRFindMatches(srs, nullptr, &count, &confidence);
    if (matches && count >= 1 && confidence[0] >= 90 && (count == 1 || confidence[1] < 90))
      crs.id = authority_id(matches[0]);
    OSRFreeSRSArray(matches);
    CPLFree(confidence);
  }
  crs.geographic = OSRIsGeographic(srs) != 0;
  if (!crs.geographic) crs.metres_per_unit = OSRGetLinearUnits(srs, nullptr);
  return crs;
}

std::optional<Crs> gdal_crs_from_text(const std::string& text, std::string& error) {
  GdalSession session;
  SrsHandle srs(OSRNewSpatialReference(nullptr));
  auto* handle = static_cast<OGRSpatialReferenceH>(srs.get());
  if (OSRSetFromUserInput(handle, text.c_str()) != OGRERR_NONE) {
    error = session.message_or("GDAL/PROJ reads no CRS in it");
    return std::nullopt;
  }
  return describe_crs(handle);
}

bool gdal_same_crs(const std::string& wkt_a, const std::string& wkt_b) {
  GdalSession session;
  const SrsHandle a = srs_of_wkt(wkt_a), b = srs_of_wkt(wkt_b);
  if (!a || !b) return false;
  const char* const options[] = {"IGNORE_DATA_AXIS_TO_SRS_AXIS_MAPPING=YES",
                                 "CRITERION=EQUIVALENT_EXCEPT_AXIS_ORDER_GEOGCRS", nullptr};
  return OSRIsSameEx(static_cast<OGRSpatialReferenceH>(a.get()), static_cast<OGRSpatialReferenceH>(b.get()), options) != 0;
}

std::optional<std::size_t> gdal_transform_points(const std::string& from_wkt, const std::string& to_wkt,
                                                 std::vector<plan::Vec2>& points, std::string& error) {
  GdalSession session;
  const SrsHandle from = srs_of_wkt(from_wkt), to = srs_of_wkt(to_wkt);
  if (!from || !to) {
    error = session.message_or("GDAL cannot read a CRS's WKT");
    return 0;
  }
  std::unique_ptr<void, TransformDestroy> ct(OCTNewCoordinateTransformation(static_cast<OGRSpatialReferenceH>(from.get()),
                                                                            static_cast<OGRSpatialReferenceH>(to.get())));
  if (!ct) {
    error = session.message_or("PROJ knows no transformation between the two CRSs");
    return 0;
  }
  std::vector<double> x(points.size()), y(points.size());
  std::vector<int> ok(points.size(), 0);
  for (std::size_t k = 0; k < points.size(); ++k) x[k] = points[k].x, y[k] = points[k].y;
  OCTTransformEx(static_cast<OGRCoordinateTransformationH>(ct.get()), static_cast<int>(points.size()), x.data(),
                 y.data(), nullptr, ok.data());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!ok[k] || !std::isfinite(x[k]) || !std::isfinite(y[k])) {
      error = session.message_or("PROJ cannot transform this point (outside the CRS's area of use?)");
      return k;
    }
    points[k] = {x[k], y[k]};
  }
  return std::nullopt;
}

}  // namespace tetfront::coastal::detail
