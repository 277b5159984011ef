// Every kind of deck error, with the exact 1-based line:column it must name.
#include <catch2/catch.hpp>

#include "deck_test_support.hpp"

using tetfront::InputError;
using tetfront::test::kSphereDomain;
using tetfront::test::parse_error;

namespace {

void check_at(const InputError& error, int line, int column) {
  INFO(error.what());
  REQUIRE(error.where().line.has_value());
  REQUIRE(error.where().column.has_value());
  CHECK(*error.where().line == line);
  CHECK(*error.where().column == column);
}

std::string with_sphere(std::string_view rest) { return std::string(kSphereDomain) + std::string(rest); }

}  // namespace

TEST_CASE("parse_deck: unknown top-level key, at its line:column, with a suggestion", "[deck]") {
  const InputError error = parse_error(with_sphere("sizng: {default: 0.1}\n"));
  check_at(error, 5, 1);
  CHECK(error.message() == "unknown key 'sizng' in the deck");
  CHECK(error.hint() == "did you mean 'sizing'?");
  CHECK(error.where().file == tetfront::test::inline_deck_path().string());
  CHECK(std::string(error.what()) == tetfront::test::inline_deck_path().string() +
                                         ":5:1: unknown key 'sizng' in the deck (did you mean 'sizing'?)");
}

TEST_CASE("parse_deck: unknown nested key names its section", "[deck]") {
  const InputError error = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - sphere:\n"
      "        center: [0, 0, 0]\n"
      "        radus: 1\n"
      "      tag: wall\n");
  check_at(error, 6, 9);
  CHECK(error.message() == "unknown key 'radus' in domain.shapes[0].sphere");
  CHECK(error.hint() == "did you mean 'radius'?");
}

TEST_CASE("parse_deck: wrong type names the key and the value", "[deck]") {
  const InputError error = parse_error(with_sphere("sizing:\n  default: abc\n"));
  check_at(error, 6, 12);
  CHECK(error.message() == "expected a number for sizing.default, got 'abc'");

  const InputError map_for_number = parse_error(with_sphere("sizing:\n  default: 1\n  growth: {a: 1}\n"));
  check_at(map_for_number, 7, 11);
  CHECK(map_for_number.message() == "expected a number for sizing.growth, got a map");

  const InputError not_integer = parse_error(with_sphere("sizing: {default: 0.1}\nsmooth: {iterations: 2.5}\n"));
  check_at(not_integer, 6, 22);
  CHECK(not_integer.message() == "expected an integer for smooth.iterations, got '2.5'");

  const InputError not_bool = parse_error(with_sphere("sizing: {default: 0.1}\nrepair: {enabled: maybe}\n"));
  check_at(not_bool, 6, 19);
  CHECK(not_bool.message() == "expected true or false for repair.enabled, got 'maybe'");

  const InputError short_point = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {sphere: {center: [0, 0], radius: 1}, tag: wall}\n");
  check_at(short_point, 4, 25);
  CHECK(short_point.message() == "expected 3 coordinates [x, y, z] for domain.shapes[0].sphere.center, got a list of 2");

  const InputError bad_coordinate = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {sphere: {center: [0, x, 0], radius: 1}, tag: wall}\n");
  check_at(bad_coordinate, 4, 29);
  CHECK(bad_coordinate.message() == "expected a finite number for domain.shapes[0].sphere.center[1], got 'x'");

  const InputError bad_tag = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {sphere: {center: [0, 0, 0], radius: 1}, tag: \"my wall\"}\n");
  check_at(bad_tag, 4, 53);
  CHECK(bad_tag.message() == "'my wall' is not a valid tag name for domain.shapes[0].tag");
}

TEST_CASE("parse_deck: out-of-range values name the range", "[deck]") {
  const InputError error = parse_error(with_sphere("sizing:\n  default: 0.1\n  min: -1\n"));
  check_at(error, 7, 8);
  CHECK(error.message() == "sizing.min must be > 0, got -1");

  const InputError radius = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {sphere: {center: [0, 0, 0], radius: 0}, tag: wall}\n");
  check_at(radius, 4, 44);
  CHECK(radius.message() == "domain.shapes[0].sphere.radius must be > 0, got 0");

  const InputError infinite = parse_error(with_sphere("sizing:\n  default: .inf\n"));
  check_at(infinite, 6, 12);
  CHECK(infinite.message() == "expected a number for sizing.default, got '.inf'");
}

TEST_CASE("parse_deck: missing required keys point at the enclosing map", "[deck]") {
  const InputError radius = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - sphere:\n"
      "        center: [0, 0, 0]\n"
      "      tag: wall\n");
  check_at(radius, 5, 9);
  CHECK(radius.message() == "missing required key 'radius' in domain.shapes[0].sphere");

  const InputError domain = parse_error("tetfront: 1\nname: x\n");
  check_at(domain, 1, 1);
  CHECK(domain.message() == "missing required key 'domain' in the deck");

  const InputError tag = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  surfaces:\n"
      "    - {file: files/box.stl}\n");
  check_at(tag, 4, 7);
  CHECK(tag.message() == "missing required key 'tag' in domain.surfaces[0]");
}

TEST_CASE("parse_deck: a missing surface file says where it looked", "[deck]") {
  const InputError error = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  surfaces:\n"
      "    - {file: box.stl, tag: walls}\n");
  check_at(error, 4, 14);
  CHECK(error.message() == "file 'box.stl' not found");
  const auto looked = (tetfront::test::deck_data_dir() / "box.stl").lexically_normal();
  CHECK(error.hint() == "looked in " + looked.string());

  const InputError directory = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  surfaces:\n"
      "    - {file: files, tag: walls}\n");
  check_at(directory, 4, 14);
  CHECK(directory.message() == "'files' is not a regular file");
}

TEST_CASE("parse_deck: YAML syntax errors keep yaml-cpp's position", "[deck]") {
  // yaml-cpp notices the unclosed flow sequence at the next line's ':'.
  const InputError unclosed = parse_error("tetfront: 1\ndomain: [1, 2\nsizing: 3\n");
  CHECK_THAT(unclosed.message(), Catch::StartsWith("YAML syntax error: "));
  check_at(unclosed, 3, 7);

  const InputError indentation = parse_error("tetfront: 1\n domain: 2\n");
  CHECK_THAT(indentation.message(), Catch::StartsWith("YAML syntax error: "));
  check_at(indentation, 2, 8);

  const InputError two_documents = parse_error(with_sphere("---\ntetfront: 1\n"));
  CHECK(two_documents.message() == "the deck holds 2 YAML documents; it must hold one");
  check_at(two_documents, 6, 1);
}

TEST_CASE("parse_deck: empty and non-map decks", "[deck]") {
  const InputError empty = parse_error("# only a comment\n");
  check_at(empty, 1, 1);
  CHECK(empty.message() == "the deck is empty");

  const InputError list = parse_error("- tetfront\n- 1\n");
  check_at(list, 1, 1);
  CHECK_THAT(list.message(), Catch::StartsWith("the deck must be a map"));
}

TEST_CASE("parse_deck: the format version is required and checked first", "[deck]") {
  const InputError newer = parse_error("tetfront: 2\nfuture_key: 1\n");
  check_at(newer, 1, 11);
  CHECK(newer.message() == "unsupported deck format version '2'");
  CHECK(newer.hint() == "this tetfront reads deck format 1");

  const InputError missing = parse_error("domain: {}\n");
  check_at(missing, 1, 1);
  CHECK(missing.message() == "missing required key 'tetfront' in the deck");
}

TEST_CASE("parse_deck: exactly-one-of violations", "[deck]") {
  const InputError both_shapes = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {sphere: {center: [0, 0, 0], radius: 1}, box: {min: [0, 0, 0], max: [1, 1, 1]}, tag: w}\n");
  check_at(both_shapes, 4, 48);
  CHECK(both_shapes.message() ==
        "domain.shapes[0] needs exactly one of box, sphere, cylinder; found sphere and box");

  const InputError no_source = parse_error("tetfront: 1\ndomain:\n  weld_tolerance: 1e-9\n");
  check_at(no_source, 3, 3);
  CHECK(no_source.message() == "domain needs exactly one of shapes, surfaces, coastal; found none");

  const InputError two_sources = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {sphere: {center: [0, 0, 0], radius: 1}, tag: wall}\n"
      "  surfaces:\n"
      "    - {file: files/box.stl, tag: walls}\n");
  check_at(two_sources, 5, 3);
  CHECK(two_sources.message() == "domain needs exactly one of shapes, surfaces, coastal; found shapes and surfaces");

  const InputError spacing_and_courant = parse_error(with_sphere(
      "sizing:\n"
      "  default: 0.1\n"
      "  clustering:\n"
      "    - {at: [0, 0, 0], spacing: 0.1, courant: {C: 1, dt: 1, h: 2}}\n"));
  check_at(spacing_and_courant, 8, 37);
  CHECK(spacing_and_courant.message() ==
        "sizing.clustering[0] needs exactly one of spacing, courant; found spacing and courant");
}

TEST_CASE("parse_deck: cross-key rules (min > max, default outside, coarse < fine)", "[deck]") {
  const InputError min_max = parse_error(with_sphere("sizing:\n  default: 0.1\n  min: 2\n  max: 1\n"));
  check_at(min_max, 8, 8);
  CHECK(min_max.message() == "sizing.max (1) is below sizing.min (2)");

  const InputError default_below = parse_error(with_sphere("sizing:\n  default: 0.1\n  min: 0.5\n"));
  check_at(default_below, 6, 12);
  CHECK(default_below.message() == "sizing.default (0.1) is below sizing.min (0.5)");

  const InputError coarse = parse_error(
      with_sphere("sizing: {default: 0.1}\nseeding:\n  interval: 0.02\n  coarse_interval: 0.01\n"));
  check_at(coarse, 8, 20);
  CHECK(coarse.message() == "seeding.coarse_interval (0.01) is below seeding.interval (0.02)");

  const InputError box = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - box: {min: [0, 0, 0], max: [1, 1, 0]}\n"
      "      tag: walls\n"
      "sizing: {default: 0.1}\n");
  check_at(box, 4, 34);
  CHECK(box.message() == "domain.shapes[0].box.max must exceed min in every coordinate; z: max 0 <= min 0");
}

TEST_CASE("parse_deck: duplicate keys name the first occurrence", "[deck]") {
  const InputError error = parse_error(with_sphere("sizing: {default: 0.1}\nsizing: {default: 0.2}\n"));
  check_at(error, 6, 1);
  CHECK(error.message() == "duplicate key 'sizing' in the deck");
  CHECK(error.hint() == "first given at line 5, column 1");

  const InputError nested = parse_error(with_sphere("sizing: {default: 0.1, default: 0.2}\n"));
  check_at(nested, 5, 24);
  CHECK(nested.message() == "duplicate key 'default' in sizing");
}

TEST_CASE("parse_deck: Courant nodes need h unless the domain is coastal", "[deck]") {
  const InputError error = parse_error(with_sphere(
      "sizing:\n"
      "  default: 0.1\n"
      "  clustering:\n"
      "    - at: [0, 0, 0]\n"
      "      courant: {C: 0.9, dt: 2.0}\n"));
  check_at(error, 9, 16);
  CHECK(error.message() == "missing required key 'h' in sizing.clustering[0].courant");
}

TEST_CASE("parse_deck: from_surface needs facets to take a size from", "[deck]") {
  const InputError shapes = parse_error(std::string(kSphereDomain));
  check_at(shapes, 4, 7);
  CHECK(shapes.message() == "domain.shapes[0] has no spacing and sizing.default is from_surface (its default)");

  const InputError coastal = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  coastal:\n"
      "    bathymetry: {file: files/depth.asc, values: depth}\n"
      "    outline: {file: files/outline.csv}\n"
      "    min_depth: 2\n"
      "sizing: {default: from_surface}\n");
  check_at(coastal, 7, 19);
  CHECK(coastal.message() == "sizing.default cannot be from_surface for a coastal domain");
}

TEST_CASE("parse_deck: output names and formats", "[deck]") {
  const InputError extension = parse_error(with_sphere("sizing: {default: 0.1}\noutput: [mesh.stl]\n"));
  check_at(extension, 6, 10);
  CHECK(extension.message() == "cannot tell the format of 'mesh.stl' from its extension");
  CHECK_THAT(extension.hint(), Catch::Contains(".msh (msh22)") && Catch::Contains(".node/.ele (tetgen)"));

  const InputError format = parse_error(with_sphere("sizing: {default: 0.1}\noutput:\n  - {file: a.msh, format: msh5}\n"));
  check_at(format, 7, 27);
  CHECK(format.message() ==
        "output[0].format must be one of: msh2, msh22, msh4, msh41, vtu, medit, tetgen, got 'msh5'");
  CHECK(format.hint() == "did you mean 'msh2'?");

  const InputError twice = parse_error(with_sphere("sizing: {default: 0.1}\noutput: [a.node, a.ele]\n"));
  check_at(twice, 6, 18);
  CHECK(twice.message() == "output 'a.ele' is written twice");
  CHECK(twice.hint() == "first listed at line 6, column 10");

  const InputError report = parse_error(with_sphere("sizing: {default: 0.1}\nreport: true\n"));
  check_at(report, 6, 9);
  CHECK(report.message() == "report: true is not a file name");
}

TEST_CASE("load_deck: a missing deck file is an InputError without a line", "[deck]") {
  const auto missing = tetfront::test::deck_data_dir() / "no-such-deck.yaml";
  try {
    tetfront::deck::load_deck(missing);
    FAIL("load_deck accepted a missing file");
  } catch (const InputError& error) {
    CHECK(error.where().file == missing.string());
    CHECK_FALSE(error.where().line.has_value());
    CHECK(error.message() == "deck file not found");
    CHECK(error.hint() == "looked in " + missing.lexically_normal().string());
  }
  CHECK_THROWS_AS(tetfront::deck::load_deck(tetfront::test::deck_data_dir()), InputError);
}

TEST_CASE("load_deck: errors in a deck file carry its name and position", "[deck]") {
  const auto file = tetfront::test::deck_data_dir() / "bad-typo.yaml";
  try {
    tetfront::deck::load_deck(file);
    FAIL("load_deck accepted a deck with a misspelt key");
  } catch (const InputError& error) {
    CHECK(error.where().file == file.string());
    check_at(error, 7, 3);
    CHECK(error.message() == "unknown key 'intervall' in seeding");
    CHECK(error.hint() == "did you mean 'interval'?");
  }
}
