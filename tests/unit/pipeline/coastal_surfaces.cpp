// The coastal example decks give closed, outward, tagged surfaces whose enclosed volume matches
// a value computed independently of the plan mesh: the water depth integrated over the water
// (cell by cell from the grid for a shoreline outline, by fine sampling of the outline polygon
// for an outline file).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "coastal/build_coastal.hpp"
#include "deck/deck.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"
#include "depth_profile_grid.hpp"

using namespace tetfront;

namespace {

struct Built {
  stages::DomainSurface domain;
  OrderedSurface ordered;
  double min_depth = 0.0;  // the deck's
};

// The deck's surface (remesh_seabed as given: the default, on), or with the seabed as the plan
// lifted onto the bed (remesh_seabed false).
Built build(const std::string& deck_path, bool lifted_seabed = false) {
  deck::Deck deck = deck::load_deck(deck_path);
  if (lifted_seabed) std::get<deck::CoastalOptions>(deck.domain.source).remesh_seabed = false;
  StageReport surface_report, order_report;
  const double scale = exact_vertical_scale(deck.domain.vertical_scale);
  Built built{stages::surface_stage(stages::domain_inputs(deck), stages::meshing_space(deck, scale), surface_report), {},
              std::get<deck::CoastalOptions>(deck.domain.source).min_depth};
  built.ordered = stages::order_stage(stages::domain_inputs(deck), built.domain.surface, stages::meshing_space(deck, 1.0), order_report);  // true coordinates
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

// The deck's enclosed volume against an independent value: within 3 %, and with the seabed
// remeshed in the meshing space no worse than the lifted plan's by more than half a per cent
// (both sample the same bed). Returns the volume.
double check_volume(const std::string& deck_path, const Built& built, double expected) {
  const double volume = enclosed_volume(built.ordered);
  const double lifted = enclosed_volume(build(deck_path, true).ordered);
  INFO("surface " << volume << " (seabed lifted: " << lifted << ") independent " << expected);
  CHECK(volume == Approx(expected).epsilon(0.03));
  CHECK(std::abs(volume - expected) <= std::abs(lifted - expected) + 0.005 * expected);
  return volume;
}

}  // namespace

TEST_CASE("coastal deck bay: a shoreline with two islands, volume from the grid", "[pipeline][coastal]") {
  const Built bay = build(TETFRONT_SOURCE_DIR "/decks/bay.yaml");
  REQUIRE(bay.ordered.shells.size() == 1);
  CHECK(bay.ordered.shells[0].genus == 2);  // the two islands are holes through the water
  CHECK(bay.ordered.facets_flipped == 0);   // built outward
  CHECK(tag_names_used(bay.domain.surface) == std::set<std::string>{"free_surface", "seabed", "land", "open_sea"});
  const double expected = water_in_cells(bay.domain.seabed->bathymetry(), bay.min_depth);
  // The plan follows the shoreline through the cells it cuts, and samples the seabed at nodes
  // 50-150 m apart over 25 m cells: a few per cent.
  check_volume(TETFRONT_SOURCE_DIR "/decks/bay.yaml", bay, expected);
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
      if (inside(ring, x, y)) expected += step * step * coastal::water_depth(river.domain.seabed->bathymetry(), x, y, 0.0, river.min_depth);
  // The bed is parabolic across the channel and the seabed linear between nodes 30 m apart, so
  // the surface holds less than the sampled bed: 1.9 % when this test was written.
  const double volume = check_volume(TETFRONT_SOURCE_DIR "/decks/river.yaml", river, expected);
  CHECK(volume < expected);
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
  const double expected = water_in_cells(archipelago.domain.seabed->bathymetry(), archipelago.min_depth);
  check_volume(TETFRONT_SOURCE_DIR "/decks/archipelago.yaml", archipelago, expected);
}

namespace {

// A synthetic bay (2 km x 1.5 km of 25 m cells, depths positive down): land (NODATA) west of
// x = 300, a 2.5 m shelf to x = 800, a ramp to 20 m at x = 1000, open sea to the east, north
// and south. Meshed like decks/bay.yaml: min_depth 2, vertical scale 8, default spacing 150,
// growth 1.3, and the given depth_spacing_ratio ("" = the default).
std::filesystem::path shelf_deck(const std::string& name, const std::string& ratio_line) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tetfront_walls_" + name);
  std::filesystem::create_directories(dir);
  pipeline_test::write_depth_profile_grid(dir / "shelf.asc", 80, 60, 25.0, [](double x) {
    return x < 300.0 ? -9999.0 : x < 800.0 ? 2.5 : x < 1000.0 ? 2.5 + 17.5 * (x - 800.0) / 200.0 : 20.0;
  });
  std::ofstream(dir / "shelf.yaml") << "tetfront: 1\n"
                                       "domain:\n"
                                       "  coastal:\n"
                                       "    bathymetry: {file: shelf.asc, values: depth}\n"
                                       "    outline: {shoreline: {open_tag: open_sea}}\n"
                                       "    min_depth: 2.0\n"
                                    << ratio_line
                                    << "  vertical_scale: 8\n"
                                       "sizing: {default: 150.0}\n";
  return dir / "shelf.yaml";
}

double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  const auto opposite = [](double x, double y, double z) { return std::acos((y * y + z * z - x * x) / (2.0 * y * z)); };
  return std::min({opposite(la, lb, lc), opposite(lb, lc, la), opposite(lc, la, lb)}) * 180.0 / 3.14159265358979323846;
}

struct WallFigures {
  double min_angle_deg = 180.0;    // over every wall triangle, in the meshing space
  double longest_shore_edge = 0.0;  // top edges of the land walls (the plan's shore edges)
  std::size_t shore_edges = 0;
};

WallFigures walls_of(const SurfaceMesh& surface, double scale) {
  WallFigures f;
  for (Index t = 0; t < surface.size(); ++t) {
    const std::string tag = tag_name(surface.tag_names, surface.tags[t]);
    if (tag == "free_surface" || tag == "seabed") continue;
    auto c = surface.corners(t);
    for (Vec3& p : c) p.z *= scale;
    f.min_angle_deg = std::min(f.min_angle_deg, smallest_angle_deg(c[0], c[1], c[2]));
    if (tag != "land") continue;
    for (int k = 0; k < 3; ++k)
      if (c[k].z == 0.0 && c[(k + 1) % 3].z == 0.0) {
        f.longest_shore_edge = std::max(f.longest_shore_edge, distance(c[k], c[(k + 1) % 3]));
        ++f.shore_edges;
      }
  }
  return f;
}

}  // namespace

TEST_CASE("coastal shelf: the depth limit gives the shore's walls >= 25 deg; ratio 0 does not", "[pipeline][coastal]") {
  StageReport capped_report, plain_report;
  const deck::Deck capped = deck::load_deck(shelf_deck("capped", ""));
  const deck::Deck plain = deck::load_deck(shelf_deck("plain", "    depth_spacing_ratio: 0\n"));
  const stages::DomainSurface with = stages::surface_stage(stages::domain_inputs(capped), stages::meshing_space(capped, 8.0), capped_report);
  const stages::DomainSurface without = stages::surface_stage(stages::domain_inputs(plain), stages::meshing_space(plain, 8.0), plain_report);
  const WallFigures on = walls_of(with.surface, 8.0), off = walls_of(without.surface, 8.0);
  INFO("walls " << on.min_angle_deg << " deg with the limit, " << off.min_angle_deg << " without; shore edges up to "
                << on.longest_shore_edge << " / " << off.longest_shore_edge);
  CHECK(on.min_angle_deg >= 25.0);
  CHECK(off.min_angle_deg < 25.0);
  // The shore is a 2 m wall, 16 in the meshing space: its plan edges are at most 1.5 x 2 x 8 =
  // 24 long, within the plan mesher's band of 1.5 x the spacing; without the limit they are
  // the default 150.
  REQUIRE(on.shore_edges > 0);
  CHECK(on.longest_shore_edge <= 1.5 * 24.0);
  CHECK(off.longest_shore_edge > 100.0);
  // Over the 2.5 m shelf the spacing is at most 1.5 x 2.5 x 8 = 30 (graded from the shore):
  // the plan's triangles there are small, the far deep water keeps the default.
  std::size_t shelf_nodes = 0;
  double longest_shelf_edge = 0.0;
  for (Index t = 0; t < with.surface.size(); ++t) {
    if (tag_name(with.surface.tag_names, with.surface.tags[t]) != "free_surface") continue;
    const auto c = with.surface.corners(t);
    for (int k = 0; k < 3; ++k)
      if (c[k].x > 400.0 && c[k].x < 700.0 && c[(k + 1) % 3].x > 400.0 && c[(k + 1) % 3].x < 700.0) {
        longest_shelf_edge = std::max(longest_shelf_edge, distance(c[k], c[(k + 1) % 3]));
        ++shelf_nodes;
      }
  }
  REQUIRE(shelf_nodes > 0);
  CHECK(longest_shelf_edge <= 1.5 * 30.0);
}

TEST_CASE("coastal shelf: sizing.min above the depth limit wins, with a warning", "[pipeline][coastal]") {
  // sizing.min 60 > 1.5 x 2 x 8 = 24: the user's floor holds, the walls stay thin.
  const std::filesystem::path file = shelf_deck("floor", "");
  {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    yaml.replace(yaml.find("sizing: {default: 150.0}"), 24, "sizing: {default: 150.0, min: 60.0}");
    std::ofstream(file) << yaml;
  }
  StageReport report;
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  const deck::Deck floor_deck = deck::load_deck(file);
  const stages::DomainSurface floor = stages::surface_stage(stages::domain_inputs(floor_deck), stages::meshing_space(floor_deck, 8.0), report);
  spdlog::set_default_logger(previous);
  INFO(log.str());
  CHECK(log.str().find("[warning]") != std::string::npos);
  for (const char* key : {"depth_spacing_ratio", "min_depth", "vertical_scale", "sizing.min", "deg"})
    CHECK(log.str().find(key) != std::string::npos);
  const WallFigures f = walls_of(floor.surface, 8.0);
  CHECK(f.longest_shore_edge >= 60.0 / 1.5);
  CHECK(f.min_angle_deg < 25.0);
}
