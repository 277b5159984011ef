// Every example deck in decks/ loads, and says what its comments claim.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "deck/deck.hpp"

namespace fs = std::filesystem;
using namespace tetfront;
using namespace tetfront::deck;

namespace {
fs::path decks_dir() { return fs::path(TETFRONT_SOURCE_DIR) / "decks"; }

std::vector<fs::path> example_decks() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(decks_dir()))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

TEST_CASE("load_deck: every example deck in decks/ loads", "[deck][examples]") {
  const std::vector<fs::path> files = example_decks();
  REQUIRE(files.size() >= 6);
  for (const fs::path& file : files) {
    INFO(file.string());
    Deck deck;
    REQUIRE_NOTHROW(deck = load_deck(file));
    CHECK(deck.deck_file == fs::absolute(file).lexically_normal());
    CHECK(deck.base_dir == deck.deck_file.parent_path());
    CHECK_FALSE(deck.output.empty());
    CHECK_FALSE(describe_deck(deck).empty());
    if (const auto* surfaces = std::get_if<std::vector<SurfaceSpec>>(&deck.domain.source))
      for (const SurfaceSpec& surface : *surfaces) CHECK(fs::is_regular_file(surface.file));
  }
}

TEST_CASE("load_deck: decks/sphere.yaml is the corpus sphere at spacing 0.05", "[deck][examples]") {
  const Deck deck = load_deck(decks_dir() / "sphere.yaml");
  CHECK(deck.name == "sphere");
  const auto& surfaces = std::get<std::vector<SurfaceSpec>>(deck.domain.source);
  REQUIRE(surfaces.size() == 1);
  CHECK(surfaces[0].file == (decks_dir() / "data/sphere.stl").lexically_normal());
  CHECK(surfaces[0].tag == "wall");
  CHECK(deck.sizing.default_spacing == 0.05);
  REQUIRE(deck.output.size() == 2);
  CHECK(deck.output[0].format == MeshFormat::Msh22);
  CHECK(deck.output[1].format == MeshFormat::Vtu);
}

TEST_CASE("load_deck: decks/box-cavities.yaml has a box and two spherical cavities", "[deck][examples]") {
  const Deck deck = load_deck(decks_dir() / "box-cavities.yaml");
  const auto& shapes = std::get<std::vector<ShapeItem>>(deck.domain.source);
  REQUIRE(shapes.size() == 3);
  REQUIRE(std::holds_alternative<BoxShape>(shapes[0].geometry));
  CHECK(std::get<BoxShape>(shapes[0].geometry).min == DeckPoint{-1, -1, -1});
  CHECK_FALSE(shapes[0].spacing.has_value());
  for (std::size_t i = 1; i < 3; ++i) {
    REQUIRE(std::holds_alternative<SphereShape>(shapes[i].geometry));
    CHECK(std::get<SphereShape>(shapes[i].geometry).radius == 0.4);
    CHECK(shapes[i].tag == "obstacle");
    CHECK(shapes[i].spacing == 0.05);
  }
  REQUIRE(deck.output.size() == 3);
  CHECK(deck.output[1].format == MeshFormat::Msh41);
}

TEST_CASE("load_deck: decks/basin.yaml's Courant node gives about 6 m", "[deck][examples]") {
  const Deck deck = load_deck(decks_dir() / "basin.yaml");
  REQUIRE(deck.sizing.clustering.size() == 1);
  const auto& courant = std::get<CourantSpec>(deck.sizing.clustering[0].control);
  REQUIRE(courant.depth.has_value());
  CHECK(courant_spacing(courant, *courant.depth) == Approx(std::sqrt(9.81 * 3.0) / 0.9));
  CHECK(deck.sizing.min_spacing == 4.0);
  CHECK(deck.sizing.max_spacing == 20.0);
  CHECK(deck.report == fs::path("basin.quality.json"));
}
