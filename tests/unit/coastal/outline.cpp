// read_outline: CSV vertex lists and OGR vector files (GeoJSON), tags and tag lines.
#include <catch2/catch.hpp>

#include "coastal/read_outline.hpp"
#include "coastal_test_support.hpp"
#include "core/error.hpp"

using namespace tetfront;
using namespace tetfront::coastal;
using Catch::Matchers::Contains;

namespace {

InputError outline_error(const std::filesystem::path& file) {
  try {
    read_outline(file, "land");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << file);
  throw;  // not reached
}

std::string tag_name(const Outline& outline, Tag tag) { return outline.tag_names.at(tag); }

}  // namespace

TEST_CASE("read_outline CSV: rings, tags per segment, separators, closing vertex", "[coastal]") {
  const auto dir = test::scratch_dir("csv_rings");
  const auto file = test::write_text(dir / "outline.csv",
                                     "x,y,tag\n"
                                     "0,0\n"              // no tag yet: the default
                                     "100,0,open\n"       // the segment (100,0)-(100,50) is open sea
                                     "100,50,land\n"
                                     "0,50\n"             // repeats land
                                     "0,0\n"              // explicit closing vertex: dropped
                                     "\n"
                                     "# island\n"
                                     "40 20\n"            // blanks work as separators too
                                     "60 20 rock\n"
                                     "60 30\n"
                                     "ring\n"
                                     "10,10,land\n"
                                     "20,10\n"
                                     "20,10\n"            // a repeated vertex: dropped
                                     "15,15\r\n");        // a Windows line end
  const Outline outline = read_outline(file, "wall");
  REQUIRE(outline.rings.size() == 3);
  const plan::Ring& outer = outline.rings[0];
  REQUIRE(outer.points.size() == 4);
  CHECK(outer.points[1] == plan::Vec2{100.0, 0.0});
  REQUIRE(outer.segment_tags.size() == 4);
  CHECK(tag_name(outline, outer.segment_tags[0]) == "wall");
  CHECK(tag_name(outline, outer.segment_tags[1]) == "open");
  CHECK(tag_name(outline, outer.segment_tags[2]) == "land");
  CHECK(tag_name(outline, outer.segment_tags[3]) == "land");
  // Ids from 1 in order of first appearance.
  CHECK(outline.tag_names == std::map<Tag, std::string>{{1, "wall"}, {2, "open"}, {3, "land"}, {4, "rock"}});
  const plan::Ring& island = outline.rings[1];
  REQUIRE(island.points.size() == 3);
  CHECK(tag_name(outline, island.segment_tags[0]) == "land");  // the previous ring's last tag goes on
  CHECK(tag_name(outline, island.segment_tags[1]) == "rock");
  CHECK(tag_name(outline, island.segment_tags[2]) == "rock");
  REQUIRE(outline.rings[2].points.size() == 3);
  CHECK(outline.rings[2].points[2] == plan::Vec2{15.0, 15.0});
  // Neither oriented nor reordered: as written.
  CHECK(test::signed_area(outer) > 0.0);
  CHECK(test::signed_area(island) > 0.0);
}

TEST_CASE("read_outline CSV: errors carry line and column", "[coastal]") {
  const auto dir = test::scratch_dir("csv_errors");
  SECTION("a bad number") {
    const InputError e = outline_error(test::write_text(dir / "bad.csv", "0,0\n10,0\n10,1O\n"));
    CHECK(e.where().line == 3);
    CHECK(e.where().column == 4);
    CHECK_THAT(e.message(), Contains("1O"));
  }
  SECTION("too many fields") {
    const InputError e = outline_error(test::write_text(dir / "four.csv", "0,0\n10,0,land,extra\n10,10\n"));
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 11);
  }
  SECTION("a ring of two vertices") {
    const InputError e = outline_error(test::write_text(dir / "short.csv", "0,0\n10,0\n10,10\n\n5,5\n6,6\n5,5\n"));
    CHECK(e.where().line == 5);
    CHECK_THAT(e.message(), Contains("2 distinct vertices"));
  }
  SECTION("no ring at all") {
    CHECK_THROWS_WITH(read_outline(test::write_text(dir / "empty.csv", "# nothing\n"), "land"), Contains("no ring"));
  }
  SECTION("missing file") {
    CHECK_THROWS_WITH(read_outline(dir / "absent.csv", "land"), Contains("absent.csv") && Contains("not found"));
  }
}

TEST_CASE("read_outline GeoJSON: polygon with a hole, tag attribute, tag lines", "[coastal]") {
  const auto dir = test::scratch_dir("geojson");
  const auto file = test::write_text(dir / "bay.geojson", R"({
  "type": "FeatureCollection",
  "features": [
    { "type": "Feature", "properties": { "tag": "open" },
      "geometry": { "type": "LineString", "coordinates": [[100, 100], [100, 0]] } },
    { "type": "Feature", "properties": { "name": "bay" },
      "geometry": { "type": "Polygon", "coordinates": [
        [[0, 0], [100, 0], [100, 100], [0, 100], [0, 0]],
        [[40, 40], [40, 60], [60, 60], [60, 40], [40, 40]] ] } },
    { "type": "Feature", "properties": { "tag": "river" },
      "geometry": { "type": "LineString", "coordinates": [[0, 100], [0, 0]] } },
    { "type": "Feature", "properties": { "tag": "pier" },
      "geometry": { "type": "MultiPolygon", "coordinates": [
        [[[200, 0], [210, 0], [210, 10], [200, 0]]] ] } }
  ]
})");
  const Outline outline = read_outline(file, "land");
  REQUIRE(outline.rings.size() == 3);
  const plan::Ring& outer = outline.rings[0];
  REQUIRE(outer.points.size() == 4);  // the closing vertex dropped
  CHECK(tag_name(outline, outer.segment_tags[0]) == "land");
  CHECK(tag_name(outline, outer.segment_tags[1]) == "open");   // (100,0)-(100,100), the line ran the other way
  CHECK(tag_name(outline, outer.segment_tags[2]) == "land");
  CHECK(tag_name(outline, outer.segment_tags[3]) == "river");  // (0,100)-(0,0)
  const plan::Ring& hole = outline.rings[1];
  REQUIRE(hole.points.size() == 4);
  CHECK(hole.points[0] == plan::Vec2{40.0, 40.0});
  for (Tag t : hole.segment_tags) CHECK(tag_name(outline, t) == "land");
  REQUIRE(outline.rings[2].points.size() == 3);
  for (Tag t : outline.rings[2].segment_tags) CHECK(tag_name(outline, t) == "pier");
  CHECK(outline.tag_names == std::map<Tag, std::string>{{1, "open"}, {2, "land"}, {3, "river"}, {4, "pier"}});
}

TEST_CASE("read_outline GeoJSON: a tag line off the rings names its feature", "[coastal]") {
  const auto dir = test::scratch_dir("geojson_errors");
  SECTION("a line along no ring segment") {
    const InputError e = outline_error(test::write_text(dir / "off.geojson", R"({
  "type": "FeatureCollection",
  "features": [
    { "type": "Feature", "properties": {},
      "geometry": { "type": "Polygon", "coordinates": [[[0, 0], [100, 0], [100, 100], [0, 0]]] } },
    { "type": "Feature", "properties": { "tag": "open" },
      "geometry": { "type": "LineString", "coordinates": [[100, 0], [100, 100], [50, 100]] } }
  ]
})"));
    CHECK(e.where().element_id == 1);
    CHECK_THAT(e.message(), Contains("segment 1"));
  }
  SECTION("a line without a tag") {
    const InputError e = outline_error(test::write_text(dir / "untagged.geojson", R"({
  "type": "FeatureCollection",
  "features": [
    { "type": "Feature", "properties": {},
      "geometry": { "type": "Polygon", "coordinates": [[[0, 0], [100, 0], [100, 100], [0, 0]]] } },
    { "type": "Feature", "properties": {},
      "geometry": { "type": "LineString", "coordinates": [[100, 0], [100, 100]] } }
  ]
})"));
    CHECK(e.where().element_id == 1);
  }
  SECTION("a point feature") {
    const InputError e = outline_error(test::write_text(dir / "point.geojson", R"({
  "type": "FeatureCollection",
  "features": [
    { "type": "Feature", "properties": {}, "geometry": { "type": "Point", "coordinates": [1, 2] } }
  ]
})"));
    CHECK(e.where().element_id == 0);
    CHECK_THAT(e.message(), Contains("Point"));
  }
  SECTION("not a vector file") {
    const InputError e = outline_error(test::write_text(dir / "junk.geojson", "{ not json"));
    CHECK(e.where().file == (dir / "junk.geojson").string());
  }
}
