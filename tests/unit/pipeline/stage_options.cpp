// stage_options: a deck that gives no stage key runs every stage with the stage's own defaults,
// and those are the defaults the schema (and so docs/deck.md) states; every key a deck gives
// reaches the stage's options.
#include <catch2/catch.hpp>

#include <charconv>
#include <functional>
#include <map>
#include <string>

#include <fmt/format.h>

#include "deck/schema.hpp"
#include "pipeline/stage_options.hpp"

using namespace tetfront;

namespace {

constexpr std::string_view kMinimal =
    "tetfront: 1\n"
    "domain:\n"
    "  shapes:\n"
    "    - {sphere: {center: [0, 0, 0], radius: 1}, tag: wall}\n"
    "sizing: {default: 0.1}\n";

deck::Deck parse(std::string_view text) { return deck::parse_deck(text, "/tmp/stage_options.yaml"); }

double as_double(std::string_view text) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  REQUIRE((error == std::errc{} && end == text.data() + text.size()));
  return value;
}

// Each deck key whose default the stage owns, and the stage option it sets.
std::map<std::string, std::function<double(const deck::Deck&)>> stage_keys() {
  using stages::front_options, stages::seed_options, stages::sizing_options, stages::surface_options,
      stages::remesh_options;
  return {
      {"domain.weld_tolerance", [](const deck::Deck& d) { return surface_options(d).weld_tolerance_rel; }},
      {"domain.repair.drop_zero_area_facets",
       [](const deck::Deck& d) { return double(surface_options(d).repair.drop_zero_area_facets); }},
      {"domain.repair.max_hole_edges",
       [](const deck::Deck& d) { return double(surface_options(d).repair.max_hole_edges); }},
      {"domain.remesh.feature_angle", [](const deck::Deck& d) { return remesh_options(d).feature_angle_deg; }},
      {"sizing.interpolation.power", [](const deck::Deck& d) { return double(sizing_options(d).interpolation.power); }},
      {"sizing.interpolation.points", [](const deck::Deck& d) { return double(sizing_options(d).interpolation.points); }},
      {"seeding.boundary_clearance", [](const deck::Deck& d) { return seed_options(d).boundary_clearance; }},
      {"front.max_candidates", [](const deck::Deck& d) { return double(front_options(d).max_candidates_checked); }},
      {"front.max_deferrals", [](const deck::Deck& d) { return double(front_options(d).max_deferrals); }},
      {"front.defer_below_quality", [](const deck::Deck& d) { return front_options(d).defer_gamma; }},
      {"front.regeneration_attempts",
       [](const deck::Deck& d) { return double(front_options(d).gap_regeneration_attempts); }},
      {"front.allow_steiner", [](const deck::Deck& d) { return double(front_options(d).allow_steiner); }},
  };
}

const deck::KeyInfo& schema_row(const std::string& path) {
  for (const deck::KeyInfo& key : deck::deck_schema())
    if (key.path == path) return key;
  FAIL("no schema row " << path);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("stage_options: a minimal deck runs each stage with the stage's defaults, as the schema states them",
          "[pipeline]") {
  const deck::Deck deck = parse(kMinimal);
  for (const auto& [path, option] : stage_keys()) {
    INFO(path);
    CHECK(option(deck) == as_double(schema_row(path).default_text));
  }
}

TEST_CASE("stage_options: every stage key a deck gives reaches the stage", "[pipeline]") {
  const deck::Deck deck = parse(std::string(kMinimal.substr(0, kMinimal.find("sizing:"))) +
                                "  weld_tolerance: 1.0e-6\n"
                                "  repair: {drop_zero_area_facets: true, max_hole_edges: 7}\n"
                                "  remesh: {feature_angle: 45}\n"
                                "sizing: {default: 0.1, interpolation: {power: 3, points: 6}}\n"
                                "seeding: {boundary_clearance: 0.25}\n"
                                "front: {max_candidates: 16, max_deferrals: 5, defer_below_quality: 0.1, "
                                "regeneration_attempts: 4, allow_steiner: false}\n");
  const std::map<std::string, double> given{
      {"domain.weld_tolerance", 1.0e-6},     {"domain.repair.drop_zero_area_facets", 1.0},
      {"domain.repair.max_hole_edges", 7.0}, {"domain.remesh.feature_angle", 45.0},
      {"sizing.interpolation.power", 3.0},   {"sizing.interpolation.points", 6.0},
      {"seeding.boundary_clearance", 0.25},  {"front.max_candidates", 16.0},
      {"front.max_deferrals", 5.0},          {"front.defer_below_quality", 0.1},
      {"front.regeneration_attempts", 4.0},  {"front.allow_steiner", 0.0},
  };
  const auto keys = stage_keys();
  REQUIRE(given.size() == keys.size());
  for (const auto& [path, option] : keys) {
    INFO(path);
    CHECK(option(deck) == given.at(path));
    CHECK(option(deck) != as_double(schema_row(path).default_text));  // the test gives a non-default
  }
}
