// The `refine` section: what each item parses to, and the errors it must give.
#include <catch2/catch.hpp>

#include <variant>

#include "deck_test_support.hpp"

using tetfront::test::kSphereDomain;
using tetfront::test::parse_error;
using tetfront::test::parse_text;
namespace deck = tetfront::deck;

namespace {
std::string with_sphere(std::string_view rest) {
  return std::string(kSphereDomain) + "sizing: {default: 0.2}\n" + std::string(rest);
}
}  // namespace

TEST_CASE("parse_deck: refine regions, boundaries and oversize parse with their levels", "[deck]") {
  const deck::Deck parsed = parse_text(with_sphere(
      "refine:\n"
      "  regions:\n"
      "    - {box: [[0, 0, 0], [1, 1, 1]], levels: 2}\n"
      "    - {sphere: {center: [0, 0, 0], radius: 0.5}}\n"
      "    - {cylinder: {base: [0, 0, -1], axis: [0, 0, 2], radius: 0.25}, levels: 3}\n"
      "  boundaries: [{tag: wall, levels: 1}]\n"
      "  oversize: {factor: 2}\n"
      "  max_levels: 4\n"));
  REQUIRE(parsed.refine.has_value());
  const deck::RefineSection& refine = *parsed.refine;
  REQUIRE(refine.regions.size() == 3);
  CHECK(std::holds_alternative<deck::RefineBox>(refine.regions[0].region));
  CHECK(refine.regions[0].levels == 2);
  CHECK(std::holds_alternative<deck::SphereShape>(refine.regions[1].region));
  CHECK(refine.regions[1].levels == 1);
  const auto& cylinder = std::get<deck::CylinderShape>(refine.regions[2].region);
  CHECK(cylinder.radius == 0.25);
  CHECK(cylinder.axis[2] == 2.0);
  CHECK(refine.regions[2].levels == 3);
  REQUIRE(refine.boundaries.size() == 1);
  CHECK(refine.boundaries[0].tag == "wall");
  REQUIRE(refine.oversize.has_value());
  CHECK(refine.oversize->factor == 2.0);
  CHECK(refine.oversize->levels == 1);
  CHECK(!refine.elements.has_value());
  CHECK(refine.max_levels == 4);
  CHECK(!refine.empty());
  CHECK(deck::deck_warnings(parsed).empty());
}

TEST_CASE("parse_deck: no refine block, no division; an empty one is a warning", "[deck]") {
  CHECK(!parse_text(with_sphere("")).refine.has_value());
  const deck::Deck idle = parse_text(with_sphere("refine: {max_levels: 2}\n"));
  REQUIRE(idle.refine.has_value());
  CHECK(idle.refine->empty());
  const auto warnings = deck::deck_warnings(idle);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("refine names nothing to divide") != std::string::npos);
}

TEST_CASE("parse_deck: refine errors name the key", "[deck]") {
  const auto two_shapes = parse_error(with_sphere(
      "refine:\n  regions:\n    - {box: [[0, 0, 0], [1, 1, 1]], sphere: {center: [0, 0, 0], radius: 1}}\n"));
  CHECK(two_shapes.message().find("box") != std::string::npos);
  CHECK(*two_shapes.where().line == 8);

  const auto too_deep = parse_error(with_sphere("refine:\n  regions: [{box: [[0, 0, 0], [1, 1, 1]], levels: 9}]\n"));
  CHECK(too_deep.message().find("refine.regions[0].levels") != std::string::npos);

  const auto zero_axis = parse_error(with_sphere(
      "refine:\n  regions: [{cylinder: {base: [0, 0, 0], axis: [0, 0, 0], radius: 1}}]\n"));
  CHECK(zero_axis.message().find("must not be zero") != std::string::npos);

  const auto no_file = parse_error(with_sphere("refine:\n  elements: {file: no-such-indicator.txt}\n"));
  CHECK(no_file.message().find("no-such-indicator.txt") != std::string::npos);

  const auto no_levels = parse_error(with_sphere("refine:\n  elements: {file: files/box.stl, levels: 0}\n"));
  CHECK(no_levels.message() == "refine.elements.levels must be [1, 8], got 0");

  const auto bad_tag = parse_error(with_sphere("refine:\n  boundaries: [{tag: 3wall}]\n"));
  CHECK(bad_tag.message().find("refine.boundaries[0].tag") != std::string::npos);
}
