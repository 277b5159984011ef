// Relative paths: deck files are resolved against the deck's directory; output paths stay
// relative (to the output directory chosen on the command line).
#include <catch2/catch.hpp>

#include "deck_test_support.hpp"

namespace fs = std::filesystem;
using namespace tetfront;
using namespace tetfront::deck;
using tetfront::test::deck_data_dir;

TEST_CASE("load_deck: surface files resolve against the deck's directory", "[deck]") {
  const Deck deck = load_deck(deck_data_dir() / "sub" / "relative.yaml");
  CHECK(deck.base_dir == (deck_data_dir() / "sub").lexically_normal());
  const auto& surfaces = std::get<std::vector<SurfaceSpec>>(deck.domain.source);
  REQUIRE(surfaces.size() == 2);
  CHECK(surfaces[0].file.is_absolute());
  CHECK(surfaces[0].file == (deck_data_dir() / "files" / "box.stl").lexically_normal());
  CHECK(surfaces[1].file == (deck_data_dir() / "files" / "cavity.stl").lexically_normal());
  CHECK(surfaces[1].tag == "hole");
  CHECK(surfaces[1].where.line == 6);
  CHECK(surfaces[1].where.column == 7);
}

TEST_CASE("parse_deck: a relative deck path still gives absolute file paths", "[deck]") {
  const fs::path cwd = fs::current_path();
  fs::current_path(deck_data_dir());
  Deck deck;
  REQUIRE_NOTHROW(deck = parse_deck("tetfront: 1\ndomain:\n  surfaces:\n    - {file: files/box.stl, tag: w}\n",
                                    "relative.yaml"));
  fs::current_path(cwd);
  CHECK(deck.deck_file == (deck_data_dir() / "relative.yaml").lexically_normal());
  CHECK(std::get<std::vector<SurfaceSpec>>(deck.domain.source)[0].file ==
        (deck_data_dir() / "files" / "box.stl").lexically_normal());
}

TEST_CASE("parse_deck: absolute file paths are used as they are", "[deck]") {
  const fs::path box = (deck_data_dir() / "files" / "box.stl").lexically_normal();
  const Deck deck = parse_deck("tetfront: 1\ndomain:\n  surfaces:\n    - {file: '" + box.string() + "', tag: w}\n",
                               "/nonexistent/dir/deck.yaml");
  CHECK(std::get<std::vector<SurfaceSpec>>(deck.domain.source)[0].file == box);
  CHECK(deck.base_dir == fs::path("/nonexistent/dir"));
}

TEST_CASE("parse_deck: output paths stay relative to the output directory", "[deck]") {
  const Deck deck = tetfront::test::parse_text(std::string(tetfront::test::kSphereDomain) +
                                               "sizing: {default: 0.1}\n"
                                               "output: [meshes/a.msh, {file: b.vtu, format: vtu}]\n");
  REQUIRE(deck.output.size() == 2);
  CHECK(deck.output[0].file == fs::path("meshes/a.msh"));
  CHECK(deck.output[0].file.is_relative());
  CHECK(deck.output[0].where.line == 6);
  CHECK(deck.output[0].where.column == 10);
}

TEST_CASE("load_deck: a complete coastal deck", "[deck]") {
  const Deck deck = load_deck(deck_data_dir() / "coastal.yaml");
  CHECK(deck.name == "harbour");
  const auto& coastal = std::get<CoastalOptions>(deck.domain.source);
  CHECK(coastal.bathymetry_file == (deck_data_dir() / "files" / "depth.asc").lexically_normal());
  CHECK(coastal.bathymetry_values == BathymetryValues::Elevation);
  CHECK(coastal.outline_file == (deck_data_dir() / "files" / "outline.csv").lexically_normal());
  CHECK(coastal.free_surface == 0.5);
  CHECK(coastal.min_depth == 2.0);
  CHECK(deck.domain.vertical_scale == 4.0);
  CHECK(coastal.top_tag == "surface");
  CHECK(coastal.bottom_tag == "bed");
  REQUIRE(deck.sizing.clustering.size() == 2);
  const auto& courant = std::get<CourantSpec>(deck.sizing.clustering[0].control);
  CHECK(courant.courant_number == 0.9);
  CHECK(courant.time_step_s == 2.0);
  CHECK_FALSE(courant.depth.has_value());  // from the bathymetry
  CHECK(std::get<double>(deck.sizing.clustering[1].control) == 5.0);
  CHECK(deck.sizing.interpolation.power == 3);
  CHECK(deck.sizing.interpolation.points == 6);
  REQUIRE(deck.sizing.refine.size() == 2);
  CHECK(std::get<RefineBox>(deck.sizing.refine[0].region).max == DeckPoint{1400, 500, 0});
  CHECK(std::get<SphereShape>(deck.sizing.refine[1].region).radius == 50);
  CHECK(deck.seeding.interval == 2.0);
  CHECK(deck.seeding.coarse_interval == 20.0);
  CHECK(deck.seeding.boundary_clearance == 0.25);
  CHECK(deck.front.max_candidates == 64);
  CHECK(deck.front.max_deferrals == 5);
  CHECK(deck.front.defer_below_quality == 0.1);
  CHECK(deck.front.regeneration_attempts == 4);
  CHECK(deck.front.allow_steiner == false);
  CHECK_FALSE(deck.repair.enabled);
  CHECK(deck.repair.min_dihedral_deg == 12.5);
  CHECK(deck.smooth.iterations == 30);
  REQUIRE(deck.output.size() == 3);
  CHECK(deck.output[1].format == MeshFormat::Msh41);
  CHECK(deck.output[2].format == MeshFormat::TetGen);
  CHECK_FALSE(deck.report.has_value());
  CHECK(deck.seed == 18446744073709551615ULL);
  const InputLocation where = deck.locate(deck.sizing.clustering[1].where);
  CHECK(where.file == deck.deck_file.string());
  CHECK(where.line == 23);
  CHECK(where.column == 7);
}
