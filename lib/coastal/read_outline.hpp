// Plan-view outlines of a coastal domain: closed rings with a boundary tag per segment, read
// from a CSV vertex list or from any vector file OGR opens (GeoJSON, shapefile, GeoPackage...).
// The rings come out as written: neither oriented nor nested (plan::arrange_rings does that).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coastal/crs.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::coastal {

struct Outline {
  std::vector<plan::Ring> rings;        // each with >= 3 vertices, no closing vertex repeated
  std::map<Tag, std::string> tag_names;  // every tag named in the input, ids from 1 in order of first appearance
  std::string source;                    // the file it came from, for messages
  std::optional<Crs> crs;                // the file's CRS; none given: nullopt
};

// Reads the rings of an outline file. The format follows the extension:
//   - .csv, .txt: one vertex per line "x,y[,tag]" (commas or blanks). The tag names the segment
//     that STARTS at the vertex; a vertex without a tag repeats the previous vertex's tag, the
//     first vertex of the file defaults to `default_tag`. A blank line, a line "ring", or a
//     whole-line '#' comment ends the current ring (so "# island 2" can head each ring). The
//     first line may be a header "x,y" or "x,y,tag". Errors carry line:column.
//   - anything else: opened by OGR; every layer's features in order. A Polygon or MultiPolygon
//     feature gives its exterior and interior rings, all segments tagged by the feature's `tag`
//     attribute (or `default_tag` if it has none or it is empty). A LineString or
//     MultiLineString feature must have a `tag`: it re-tags every ring segment whose two end
//     vertices are consecutive vertices of the line (either direction; vertices compared
//     within 1e-9 of the outline's extent). Errors name the feature by its 0-based index in the
//     file (element_id) and the vertex where it matters.
// A closing vertex equal to the first and consecutive repeated vertices are dropped.
// The CRS: a CSV's sidecar .prj; an OGR file's layer CRS (every layer's must be the same),
// except that a GeoJSON file without a "crs" member has none (GDAL would say WGS 84, as RFC
// 7946 does, but GeoJSON in projected metres without the member is common; a file GDAL writes
// in EPSG:4326 carries the member). The rings come as the file holds them; coastal/
// georeference.hpp projects them.
// Throws InputError: file missing, unreadable or in an unknown format, a bad number, a ring of
// fewer than 3 distinct vertices, no ring at all, a line that runs along no ring segment, a
// feature of another geometry type (points).
Outline read_outline(const std::filesystem::path& file, std::string_view default_tag = "land");

}  // namespace tetfront::coastal
