// OGR outline reader: Polygon / MultiPolygon features give rings, LineString / MultiLineString
// features re-tag the ring segments they run along (contract at read_outline).
// Cost: O(vertices) to read, plus O(line vertices x log(ring vertices)) to match the lines
// through an ordered bucket map of the ring vertices (buckets of the matching tolerance).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include <cpl_json.h>
#include <fmt/format.h>
#include <gdal.h>
#include <ogr_api.h>

#include "coastal/detail/gdal_crs.hpp"
#include "coastal/detail/gdal_session.hpp"
#include "coastal/detail/outline_readers.hpp"
#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

struct DatasetCloser {
  void operator()(void* dataset) const { GDALClose(dataset); }
};
struct FeatureDestroyer {
  void operator()(void* feature) const { OGR_F_Destroy(feature); }
};

// A LineString waiting to re-tag ring segments once every ring is known.
struct TagLine {
  std::int64_t feature = 0;
  Tag tag = 0;
  std::vector<plan::Vec2> points;
};

InputError feature_error(const std::string& file, std::int64_t feature, std::string message, std::string hint) {
  InputLocation where = location_in(file);
  where.element_id = feature;
  return InputError(std::move(where), std::move(message), std::move(hint));
}

// The feature's `tag` attribute, if set and not empty.
std::optional<std::string> tag_attribute(OGRFeatureH feature) {
  const int field = OGR_F_GetFieldIndex(feature, "tag");
  if (field < 0 || !OGR_F_IsFieldSetAndNotNull(feature, field)) return std::nullopt;
  std::string text = OGR_F_GetFieldAsString(feature, field);
  if (text.empty()) return std::nullopt;
  return text;
}

std::vector<plan::Vec2> curve_points(OGRGeometryH curve) {
  std::vector<plan::Vec2> points;
  const int n = OGR_G_GetPointCount(curve);
  points.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int k = 0; k < n; ++k) points.push_back({OGR_G_GetX(curve, k), OGR_G_GetY(curve, k)});
  return points;
}

// Ring vertices bucketed by cells of the matching tolerance, for the line matching.
class VertexIndex {
 public:
  VertexIndex(const std::vector<plan::Ring>& rings, double tolerance) : rings_(rings), tolerance_(tolerance) {
    for (std::size_t r = 0; r < rings.size(); ++r)
      for (std::size_t k = 0; k < rings[r].points.size(); ++k) buckets_[key(rings[r].points[k])].push_back({r, k});
  }

  // Every (ring, vertex) within the tolerance of p, in (ring, vertex) order.
  std::vector<std::pair<std::size_t, std::size_t>> near(plan::Vec2 p) const {
    std::vector<std::pair<std::size_t, std::size_t>> found;
    const auto [bx, by] = key(p);
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const auto bucket = buckets_.find({bx + dx, by + dy});
        if (bucket == buckets_.end()) continue;
        for (const auto& ref : bucket->second)
          if (same(rings_[ref.first].points[ref.second], p)) found.push_back(ref);
      }
    std::sort(found.begin(), found.end());
    return found;
  }
  bool same(plan::Vec2 a, plan::Vec2 b) const {
    return std::fabs(a.x - b.x) <= tolerance_ && std::fabs(a.y - b.y) <= tolerance_;
  }

 private:
  std::pair<std::int64_t, std::int64_t> key(plan::Vec2 p) const {
    const double cell = std::max(2.0 * tolerance_, 1e-300);
    return {static_cast<std::int64_t>(std::floor(p.x / cell)), static_cast<std::int64_t>(std::floor(p.y / cell))};
  }
  const std::vector<plan::Ring>& rings_;
  double tolerance_;
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::pair<std::size_t, std::size_t>>> buckets_;
};

void apply_tag_line(const TagLine& line, const VertexIndex& index, std::vector<plan::Ring>& rings, const std::string& file) {
  for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
    const plan::Vec2 p = line.points[k], q = line.points[k + 1];
    bool matched = false;
    for (const auto& [r, v] : index.near(p)) {
      plan::Ring& ring = rings[r];
      const std::size_t n = ring.points.size();
      if (index.same(ring.points[(v + 1) % n], q)) ring.segment_tags[v] = line.tag, matched = true;
      if (index.same(ring.points[(v + n - 1) % n], q)) ring.segment_tags[(v + n - 1) % n] = line.tag, matched = true;
    }
    if (!matched) {
      throw feature_error(file, line.feature,
                          fmt::format("segment {} of the tag line, ({}, {}) to ({}, {}), is not a segment of any ring", k,
                                      p.x, p.y, q.x, q.y),
                          "a tag line must follow ring vertices exactly (snap it to the polygon's vertices)");
    }
  }
}

// GDAL gives every GeoJSON layer WGS 84 when the file has no "crs" member (RFC 7946); tetfront
// takes such a file as it is (read_outline.hpp says why), so it asks the file itself.
bool geojson_names_crs(const std::string& file) {
  CPLJSONDocument document;
  return document.Load(file) && document.GetRoot().GetObj("crs").IsValid();
}

// The CRS of the dataset's layers: all the same, or an error naming the two that differ.
std::optional<Crs> layers_crs(GDALDatasetH dataset, const std::string& file) {
  if (GDALDriverH driver = GDALGetDatasetDriver(dataset);
      driver && std::string(GDALGetDriverShortName(driver)) == "GeoJSON" && !geojson_names_crs(file))
    return std::nullopt;
  std::optional<Crs> found;
  for (int layer = 0; layer < GDALDatasetGetLayerCount(dataset); ++layer) {
    OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(GDALDatasetGetLayer(dataset, layer));
    std::optional<Crs> crs;
    if (srs) crs = describe_crs(srs);
    if (layer == 0) {
      found = crs;
    } else if (crs.has_value() != found.has_value() || (crs && !gdal_same_crs(crs->wkt, found->wkt))) {
      throw InputError(location_in(file),
                       fmt::format("layer {} is in {} but layer 0 in {}", layer, crs ? crs->label() : "no CRS",
                                   found ? found->label() : "no CRS"),
                       "give every layer of the outline the same CRS (ogr2ogr -t_srs)");
    }
  }
  return found;
}

}  // namespace

Outline read_ogr_outline(const std::filesystem::path& file, std::string_view default_tag) {
  const std::string name = file.string();
  GdalSession session;
  std::unique_ptr<void, DatasetCloser> dataset(
      GDALOpenEx(name.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr, nullptr, nullptr));
  if (!dataset) {
    throw InputError(location_in(name), session.message_or("GDAL cannot open this file as vector data"),
                     "give a CSV vertex list (.csv) or a vector file OGR reads (.geojson, .shp, .gpkg)");
  }
  Outline outline;
  outline.source = name;
  TagTable tags;
  std::vector<TagLine> lines;
  std::int64_t feature_index = -1;

  const auto add_polygon = [&](OGRGeometryH polygon, Tag tag) {
    for (int part = 0; part < OGR_G_GetGeometryCount(polygon); ++part) {
      plan::Ring ring;
      for (const plan::Vec2 p : curve_points(OGR_G_GetGeometryRef(polygon, part))) append_vertex(ring, p, tag);
      drop_closing_vertex(ring);
      if (ring.points.size() < 3) {
        throw feature_error(name, feature_index, fmt::format("ring {} of the polygon has {} distinct vertices", part, ring.points.size()),
                            "a ring needs at least 3");
      }
      outline.rings.push_back(std::move(ring));
    }
  };

  for (int layer_index = 0; layer_index < GDALDatasetGetLayerCount(dataset.get()); ++layer_index) {
    OGRLayerH layer = GDALDatasetGetLayer(dataset.get(), layer_index);
    OGR_L_ResetReading(layer);
    for (;;) {
      std::unique_ptr<void, FeatureDestroyer> feature(OGR_L_GetNextFeature(layer));
      if (!feature) break;
      ++feature_index;
      OGRGeometryH geometry = OGR_F_GetGeometryRef(feature.get());
      if (!geometry) continue;  // attribute-only rows carry no outline
      const std::optional<std::string> tag_name = tag_attribute(feature.get());
      const OGRwkbGeometryType type = wkbFlatten(OGR_G_GetGeometryType(geometry));
      if (type == wkbPolygon || type == wkbMultiPolygon) {
        const Tag tag = tags.id_of(tag_name ? std::string_view(*tag_name) : default_tag);
        if (type == wkbPolygon) {
          add_polygon(geometry, tag);
        } else {
          for (int k = 0; k < OGR_G_GetGeometryCount(geometry); ++k) add_polygon(OGR_G_GetGeometryRef(geometry, k), tag);
        }
      } else if (type == wkbLineString || type == wkbMultiLineString) {
        if (!tag_name) {
          throw feature_error(name, feature_index, "a line feature without a 'tag' attribute",
                              "lines re-tag ring segments: give the line a tag such as open or river");
        }
        const Tag tag = tags.id_of(*tag_name);
        if (type == wkbLineString) {
          lines.push_back({feature_index, tag, curve_points(geometry)});
        } else {
          for (int k = 0; k < OGR_G_GetGeometryCount(geometry); ++k)
            lines.push_back({feature_index, tag, curve_points(OGR_G_GetGeometryRef(geometry, k))});
        }
      } else {
        throw feature_error(name, feature_index, fmt::format("a {} feature", OGRGeometryTypeToName(type)),
                            "an outline holds Polygon / MultiPolygon rings and LineString tag lines only");
      }
    }
  }

  if (!lines.empty() && !outline.rings.empty()) {
    double x_lo = HUGE_VAL, y_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_hi = -HUGE_VAL;
    for (const plan::Ring& ring : outline.rings)
      for (const plan::Vec2 p : ring.points) {
        x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
        y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
      }
    const VertexIndex index(outline.rings, 1e-9 * std::max(x_hi - x_lo, y_hi - y_lo));
    for (const TagLine& line : lines) apply_tag_line(line, index, outline.rings, name);
  } else if (!lines.empty()) {
    throw feature_error(name, lines.front().feature, "a tag line but no polygon to tag", "give the outline as Polygon features");
  }
  outline.tag_names = tags.names();
  outline.crs = layers_crs(dataset.get(), name);
  return outline;
}

}  // namespace tetfront::coastal::detail
