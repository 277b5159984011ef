// The coastal readers' rings are accepted by plan::arrange_rings (when lib/plan is built).
#include <catch2/catch.hpp>

#ifdef TETFRONT_HAVE_PLAN

#include <cmath>

#include "coastal/read_outline.hpp"
#include "coastal/shoreline.hpp"
#include "coastal_test_support.hpp"
#include "plan/arrange.hpp"

using namespace tetfront;
using namespace tetfront::coastal;

TEST_CASE("coastal rings: a shoreline arranges into one region with its island, orientation kept", "[coastal]") {
  Bathymetry grid;
  grid.nx = grid.ny = 60;
  grid.source = "bowl";
  grid.z.resize(grid.nx * grid.ny);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const double r = std::hypot(static_cast<double>(i) - 40.0, static_cast<double>(j) - 30.0) / 30.0;
      const double bump = std::hypot(static_cast<double>(i) - 35.0, static_cast<double>(j) - 30.0) / 6.0;
      grid.z[j * grid.nx + i] = std::max(10.0 * (r * r - 1.0), 5.0 * (1.0 - bump * bump));
    }
  const Outline outline = shoreline_from_bathymetry(grid, 0.0, 1.0, 0.5);
  REQUIRE(outline.rings.size() == 2);
  const plan::PlanDomain domain = plan::arrange_rings(outline.rings, outline.tag_names, outline.source);
  REQUIRE(domain.regions.size() == 1);
  REQUIRE(domain.regions[0].holes.size() == 1);
  // Already oriented as arrange_rings wants: the same rings come out.
  const bool outer_first = test::signed_area(outline.rings[0]) > 0.0;
  CHECK(domain.regions[0].outer.points.size() == outline.rings[outer_first ? 0 : 1].points.size());
  CHECK(domain.tag_names == outline.tag_names);
}

TEST_CASE("coastal rings: a GeoJSON outline with a hole arranges into one region", "[coastal]") {
  const auto dir = test::scratch_dir("arrange_geojson");
  const auto file = test::write_text(dir / "bay.geojson", R"({
  "type": "FeatureCollection",
  "features": [
    { "type": "Feature", "properties": {},
      "geometry": { "type": "Polygon", "coordinates": [
        [[0, 0], [0, 100], [100, 100], [100, 0], [0, 0]],
        [[40, 40], [60, 40], [60, 60], [40, 60], [40, 40]] ] } },
    { "type": "Feature", "properties": { "tag": "open" },
      "geometry": { "type": "LineString", "coordinates": [[100, 0], [100, 100]] } }
  ]
})");
  const Outline outline = read_outline(file, "land");
  const plan::PlanDomain domain = plan::arrange_rings(outline.rings, outline.tag_names, outline.source);
  REQUIRE(domain.regions.size() == 1);
  CHECK(domain.regions[0].holes.size() == 1);
  std::size_t open_segments = 0;
  for (Tag t : domain.regions[0].outer.segment_tags) open_segments += domain.tag_names.at(t) == "open";
  CHECK(open_segments == 1);
}

#endif  // TETFRONT_HAVE_PLAN
