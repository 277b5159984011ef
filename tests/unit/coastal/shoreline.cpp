// shoreline_from_bathymetry on analytic basins: ring count, island filter, areas, open-sea
// tags, narrow channels, exact simplicity of the simplified rings, determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "coastal/shoreline.hpp"
#include "coastal_test_support.hpp"
#include "core/error.hpp"

using namespace tetfront;
using namespace tetfront::coastal;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A circular bowl of radius 400 centred at (500, 500) on a 200 x 200 grid of 5 m cells (cell
// centres 2.5 ... 997.5): z = 10 ((r / 400)^2 - 1), water inside the circle. Two island bumps
// rise above the sea: a big one (radius 60 at (350, 500)) and a small one (radius 12 at
// (650, 560)). A channel half_width_cells cells either side of y = 500 runs from the bowl east
// to the grid border (z = -5 in it).
Bathymetry basin(int channel_cells) {
  Bathymetry grid;
  grid.nx = grid.ny = 200;
  grid.dx = grid.dy = 5.0;
  grid.x0 = grid.y0 = 2.5;
  grid.source = "basin";
  grid.z.resize(grid.nx * grid.ny);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const plan::Vec2 c = grid.centre(i, j);
      const double r = std::hypot(c.x - 500.0, c.y - 500.0);
      double z = 10.0 * ((r / 400.0) * (r / 400.0) - 1.0);
      // The channel's cells: centres y = 502.5 (one cell) or 497.5 and 502.5 (two cells).
      const bool in_channel = c.x > 500.0 && (channel_cells == 1 ? std::fabs(c.y - 502.5) < 1.0 : std::fabs(c.y - 500.0) < 5.0);
      if (in_channel) z = std::min(z, -5.0);
      const double d1 = std::hypot(c.x - 350.0, c.y - 500.0) / 60.0;
      const double d2 = std::hypot(c.x - 650.0, c.y - 560.0) / 12.0;
      z = std::max(z, 20.0 * (1.0 - d1 * d1));
      z = std::max(z, 20.0 * (1.0 - d2 * d2));
      grid.z[j * grid.nx + i] = z;
    }
  return grid;
}

std::size_t count_tag(const plan::Ring& ring, Tag tag) {
  std::size_t n = 0;
  for (Tag t : ring.segment_tags) n += t == tag;
  return n;
}

Tag tag_of(const Outline& outline, const std::string& name) {
  for (const auto& [id, text] : outline.tag_names)
    if (text == name) return id;
  return 0;
}

}  // namespace

TEST_CASE("shoreline_from_bathymetry: bowl with two islands and a channel to the sea", "[coastal]") {
  const Bathymetry grid = basin(2);
  ShorelineReport report;
  const Outline all = shoreline_from_bathymetry(grid, 0.0, 0.0, 0.0, "land", "open", &report);
  REQUIRE(all.rings.size() == 3);  // the water body and both islands
  CHECK(report.islands_dropped == 0);

  const Outline outline = shoreline_from_bathymetry(grid, 0.0, 2000.0, 1.0, "land", "open", &report);
  REQUIRE(outline.rings.size() == 2);  // the small island (area ~450) is gone, the big one (~11300) stays
  CHECK(report.islands_dropped == 1);
  CHECK(report.water_bodies_dropped == 0);
  CHECK(report.vertices_kept < report.vertices_traced);
  CHECK(outline.source == "basin");

  const plan::Ring& water = test::signed_area(outline.rings[0]) > 0 ? outline.rings[0] : outline.rings[1];
  const plan::Ring& island = test::signed_area(outline.rings[0]) > 0 ? outline.rings[1] : outline.rings[0];
  CHECK(test::signed_area(water) > 0.0);   // counter-clockwise: water on the left
  CHECK(test::signed_area(island) < 0.0);  // clockwise
  CHECK(-test::signed_area(island) == Approx(kPi * 60.0 * 60.0).epsilon(0.03));
  // The enclosed water: the disc, the channel (2 cells wide, from the circle to the border's
  // cell centres at x = 997.5), minus the island.
  const double channel = 10.0 * (997.5 - 900.0);
  const double expected = kPi * 400.0 * 400.0 + channel - kPi * 60.0 * 60.0;
  CHECK(test::signed_area(water) + test::signed_area(island) == Approx(expected).epsilon(0.02));

  // Open sea exactly where the channel meets the border.
  const Tag open = tag_of(outline, "open"), land = tag_of(outline, "land");
  REQUIRE(open != 0);
  REQUIRE(land != 0);
  CHECK(count_tag(island, open) == 0);
  REQUIRE(count_tag(water, open) >= 1);
  for (std::size_t k = 0; k < water.points.size(); ++k) {
    if (water.segment_tags[k] != open) continue;
    const plan::Vec2 a = water.points[k], b = water.points[(k + 1) % water.points.size()];
    CHECK(a.x == 997.5);
    CHECK(b.x == 997.5);
    CHECK(std::fabs(a.y - 500.0) < 10.0);
    CHECK(std::fabs(b.y - 500.0) < 10.0);
  }
  // Simplified to a few hundred vertices, and still simple, exactly.
  CHECK(water.points.size() < 400);
  CHECK(test::count_bad_contacts(outline.rings) == 0);
  CHECK(test::inside(water, island.points[0]));
}

TEST_CASE("shoreline_from_bathymetry: a channel one cell wide stays one channel", "[coastal]") {
  const Bathymetry grid = basin(1);
  const Outline outline = shoreline_from_bathymetry(grid, 0.0, 2000.0, 2.0);
  REQUIRE(outline.rings.size() == 2);
  const Tag open = tag_of(outline, "open");
  std::size_t open_segments = 0;
  for (const plan::Ring& ring : outline.rings) open_segments += count_tag(ring, open);
  CHECK(open_segments >= 1);  // the bowl reaches the sea through the channel
  CHECK(test::count_bad_contacts(outline.rings) == 0);
  // Across x = 950 (inside the channel) the water ring has exactly its two banks, either side
  // of the channel's cell centres y = 502.5 and less than two cells apart.
  const plan::Ring& water = test::signed_area(outline.rings[0]) > 0 ? outline.rings[0] : outline.rings[1];
  std::vector<double> banks;
  for (std::size_t k = 0; k < water.points.size(); ++k) {
    const plan::Vec2 a = water.points[k], b = water.points[(k + 1) % water.points.size()];
    if ((a.x < 950.0) != (b.x < 950.0)) banks.push_back(a.y + (950.0 - a.x) * (b.y - a.y) / (b.x - a.x));
  }
  REQUIRE(banks.size() == 2);
  std::sort(banks.begin(), banks.end());
  CHECK(banks[0] < 502.5);
  CHECK(banks[1] > 502.5);
  CHECK(banks[1] - banks[0] < 10.0);
}

TEST_CASE("shoreline_from_bathymetry: free surface level, NODATA as land, determinism", "[coastal]") {
  Bathymetry grid = basin(2);
  // A higher free surface floods more: the bowl's circle grows to r = 400 sqrt(1 + 2/10).
  const Outline high = shoreline_from_bathymetry(grid, 2.0, 2000.0, 0.0);
  double high_area = 0.0;
  for (const plan::Ring& ring : high.rings) high_area += test::signed_area(ring);
  CHECK(high_area > kPi * 400.0 * 400.0 * 1.15);

  // NODATA over the western half of the bowl is land: the water shrinks to about half.
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < 100; ++i) grid.z[j * grid.nx + i] = std::nan("");
  const Outline half = shoreline_from_bathymetry(grid, 0.0, 2000.0, 1.0);
  REQUIRE(half.rings.size() == 1);  // the big island sat in the western half
  CHECK(test::signed_area(half.rings[0]) == Approx(kPi * 400.0 * 400.0 / 2.0).epsilon(0.03));
  CHECK(test::count_bad_contacts(half.rings) == 0);

  const Outline again = shoreline_from_bathymetry(grid, 0.0, 2000.0, 1.0);
  REQUIRE(again.rings.size() == half.rings.size());
  CHECK(again.rings[0].points == half.rings[0].points);
  CHECK(again.rings[0].segment_tags == half.rings[0].segment_tags);
}

TEST_CASE("shoreline_from_bathymetry: water over the whole grid is bounded by open sea", "[coastal]") {
  Bathymetry grid;
  grid.nx = 4, grid.ny = 3, grid.dx = 2.0, grid.dy = 1.0, grid.x0 = 10.0, grid.y0 = 20.0;
  grid.z.assign(12, -1.0);
  const Outline outline = shoreline_from_bathymetry(grid, 0.0, 0.0, 0.5);
  REQUIRE(outline.rings.size() == 1);
  const plan::Ring& ring = outline.rings[0];
  CHECK(ring.points.size() == 4);  // the four corner cell centres, after simplification
  CHECK(test::signed_area(ring) == Approx(6.0 * 2.0));
  CHECK(outline.tag_names.size() == 1);
  CHECK(outline.tag_names.begin()->second == "open");
}

TEST_CASE("shoreline_from_bathymetry: a noisy coast simplifies without crossings or nesting changes", "[coastal]") {
  // Hash noise on a tilted plane: many small islands and lakes near a ragged shore.
  Bathymetry grid;
  grid.nx = 90, grid.ny = 70, grid.dx = grid.dy = 1.0, grid.x0 = grid.y0 = 0.0;
  grid.source = "noise";
  grid.z.resize(grid.nx * grid.ny);
  std::uint64_t state = 99;
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      const double noise = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
      grid.z[j * grid.nx + i] = 0.08 * (static_cast<double>(i) - 45.0) + 3.0 * noise;
    }
  const Outline raw = shoreline_from_bathymetry(grid, 0.0, 0.0, 0.0);
  REQUIRE(raw.rings.size() > 20);
  CHECK(test::count_bad_contacts(raw.rings) == 0);
  ShorelineReport report;
  const Outline simplified = shoreline_from_bathymetry(grid, 0.0, 0.0, 1.5, "land", "open", &report);
  REQUIRE(simplified.rings.size() == raw.rings.size());
  CHECK(report.vertices_kept < report.vertices_traced / 2);
  CHECK(test::count_bad_contacts(simplified.rings) == 0);
  for (std::size_t r = 0; r < raw.rings.size(); ++r) {
    CHECK(test::signed_area(simplified.rings[r]) * test::signed_area(raw.rings[r]) > 0.0);
    // Nesting: every ring's first vertex is inside the same rings as before.
    for (std::size_t s = 0; s < raw.rings.size(); ++s) {
      if (s == r) continue;
      CHECK(test::inside(simplified.rings[s], simplified.rings[r].points[0]) == test::inside(raw.rings[s], raw.rings[r].points[0]));
    }
  }
}

TEST_CASE("shoreline_from_bathymetry: no water is an input error", "[coastal]") {
  Bathymetry grid;
  grid.nx = grid.ny = 2;
  grid.z = {1.0, 2.0, 3.0, 4.0};
  grid.source = "dry.asc";
  CHECK_THROWS_WITH(shoreline_from_bathymetry(grid, 0.0, 0.0, 0.0), Contains("dry.asc") && Contains("free surface"));
}

// Hidden (run with "[.perf]"): the figures of the report, a 1000 x 1000 grid.
TEST_CASE("shoreline_from_bathymetry: 1000 x 1000 grid figures", "[.perf]") {
  Bathymetry grid;
  grid.nx = grid.ny = 1000;
  grid.dx = grid.dy = 1.0;
  grid.source = "big";
  grid.z.resize(grid.nx * grid.ny);
  std::uint64_t state = 7;
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const double x = static_cast<double>(i), y = static_cast<double>(j);
      // A wavy bay open to the east with a field of islands.
      const double r = std::hypot(x - 400.0, y - 500.0) / 380.0;
      double z = 10.0 * (r * r - 1.0) + 2.0 * std::sin(x / 17.0) * std::cos(y / 23.0);
      if (x > 400.0 && std::fabs(y - 500.0) < 150.0) z = std::min(z, -3.0);
      z = std::max(z, 6.0 * std::sin(x / 31.0) * std::sin(y / 29.0) - 3.0);
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      z += 1.0 * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);  // survey noise: a ragged coast
      grid.z[j * grid.nx + i] = z;
    }
  ShorelineReport report;
  const auto start = std::chrono::steady_clock::now();
  const Outline outline = shoreline_from_bathymetry(grid, 0.0, 50.0, 0.5, "land", "open", &report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t largest = 0;
  for (const plan::Ring& ring : outline.rings) largest = std::max(largest, ring.points.size());
  WARN("1000x1000: " << seconds << " s, rings traced " << report.rings_traced << ", kept " << outline.rings.size()
                     << ", vertices traced " << report.vertices_traced << ", kept " << report.vertices_kept << " (largest ring "
                     << largest << "), restored " << report.vertices_restored);
  CHECK(report.vertices_kept < report.vertices_traced / 2);
}
