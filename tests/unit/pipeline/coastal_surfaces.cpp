// The coastal example decks give closed, outward, tagged surfaces whose enclosed volume matches
// a value computed independently of the plan mesh: the water depth integrated over the water
// (cell by cell from the grid for a shoreline outline, by fine sampling of the outline polygon
// for an outline file).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "coastal/build_coastal.hpp"
#include "deck/deck.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"

using namespace tetfront;

namespace {

struct Built {
  stages::DomainSurface domain;
  OrderedSurface ordered;
  double min_depth = 0.0;  // the deck's
};

Built build(const std::string& deck_path) {
  const deck::Deck deck = deck::load_deck(deck_path);
  StageReport surface_report, order_report;
  const double scale = exact_vertical_scale(deck.domain.vertical_scale);
  Built built{stages::surface_stage(deck, scale, surface_report), {},
              std::get<deck::CoastalOptions>(deck.domain.source).min_depth};
  built.ordered = stages::order_stage(deck, built.domain.surface, 1.0, order_report);  // true coordinates
  return built;
}

std::set<std::string> tag_names_used(const SurfaceMesh& surface) {
  std::set<std::string> names;
  for (Tag tag : surface.tags) names.insert(tag_name(surface.tag_names, tag));
  return names;
}

// Independent of the plan: every water cell of the grid (below the free surface z = 0; NODATA
// is land) holds its cell area times its depth, at least min_depth.
double water_in_cells(const coastal::Bathymetry& grid, double min_depth) {
  double volume = 0.0;
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const double elevation = grid.at(i, j);
      if (!std::isnan(elevation) && elevation < 0.0) volume += grid.dx * grid.dy * std::max(-elevation, min_depth);
    }
  return volume;
}

// Crossing-parity point-in-polygon (floating point is fine for a sampling estimate).
bool inside(const std::vector<std::pair<double, double>>& ring, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const auto [xi, yi] = ring[i];
    const auto [xj, yj] = ring[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

std::vector<std::pair<double, double>> read_csv_ring(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::pair<double, double>> ring;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double x = 0, y = 0;
    if (fields >> x >> y) ring.push_back({x, y});
  }
  return ring;
}

}  // namespace

TEST_CASE("coastal deck bay: a shoreline with two islands, volume from the grid", "[pipeline][coastal]") {
  const Built bay = build(TETFRONT_SOURCE_DIR "/decks/bay.yaml");
  REQUIRE(bay.ordered.shells.size() == 1);
  CHECK(bay.ordered.shells[0].genus == 2);  // the two islands are holes through the water
  CHECK(bay.ordered.facets_flipped == 0);   // built outward
  CHECK(tag_names_used(bay.domain.surface) == std::set<std::string>{"free_surface", "seabed", "land", "open_sea"});
  const double expected = water_in_cells(*bay.domain.bathymetry, bay.min_depth);
  const double volume = enclosed_volume(bay.ordered);
  INFO("surface " << volume << " grid " << expected);
  // The plan follows the shoreline through the cells it cuts, and samples the seabed at nodes
  // 50-150 m apart over 25 m cells: a few per cent.
  CHECK(volume == Approx(expected).epsilon(0.03));
}

TEST_CASE("coastal deck river: an outline with inflow and outflow, volume by sampling", "[pipeline][coastal]") {
  const Built river = build(TETFRONT_SOURCE_DIR "/decks/river.yaml");
  REQUIRE(river.ordered.shells.size() == 1);
  CHECK(river.ordered.shells[0].genus == 0);
  CHECK(river.ordered.facets_flipped == 0);
  CHECK(tag_names_used(river.domain.surface) ==
        std::set<std::string>{"free_surface", "seabed", "bank", "inflow", "outflow"});
  const auto ring = read_csv_ring(TETFRONT_SOURCE_DIR "/decks/data/river_outline.csv");
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const auto& [x, y] : ring) {
    lo_x = std::min(lo_x, x), lo_y = std::min(lo_y, y), hi_x = std::max(hi_x, x), hi_y = std::max(hi_y, y);
  }
  const double step = 2.0;  // m: 60 samples across the 120 m channel
  double expected = 0.0;
  for (double y = lo_y + 0.5 * step; y < hi_y; y += step)
    for (double x = lo_x + 0.5 * step; x < hi_x; x += step)
      if (inside(ring, x, y)) expected += step * step * coastal::water_depth(*river.domain.bathymetry, x, y, 0.0, river.min_depth);
  const double volume = enclosed_volume(river.ordered);
  INFO("surface " << volume << " sampled " << expected);
  // The bed is parabolic across the channel and the seabed linear between nodes 30 m apart, so
  // the surface holds less than the sampled bed: 1.9 % when this test was written.
  CHECK(volume < expected);
  CHECK(volume == Approx(expected).epsilon(0.03));
}

TEST_CASE("coastal deck archipelago: several islands, narrow channels, NODATA land", "[pipeline][coastal]") {
  const Built archipelago = build(TETFRONT_SOURCE_DIR "/decks/archipelago.yaml");
  REQUIRE(archipelago.ordered.shells.size() == 1);
  // Five islands, two of them joined and cut by the 60 m channel: four holes through the water.
  // The two 2 x 2-cell islets are under min_island_area and dropped.
  CHECK(archipelago.ordered.shells[0].genus == 4);
  CHECK(archipelago.ordered.facets_flipped == 0);
  CHECK(tag_names_used(archipelago.domain.surface) ==
        std::set<std::string>{"free_surface", "seabed", "land", "open_sea"});
  const double expected = water_in_cells(*archipelago.domain.bathymetry, archipelago.min_depth);
  const double volume = enclosed_volume(archipelago.ordered);
  INFO("surface " << volume << " grid " << expected);
  CHECK(volume == Approx(expected).epsilon(0.03));
}
