// "Did you mean": the edit distance, the nearness rule, and the hints the parser gives.
#include <catch2/catch.hpp>

#include <array>

#include "deck/detail/suggest.hpp"
#include "deck_test_support.hpp"

using tetfront::deck::detail::edit_distance;
using tetfront::deck::detail::nearest_word;
using tetfront::test::parse_error;

TEST_CASE("edit_distance: insertions, deletions, substitutions, swaps, case", "[deck]") {
  CHECK(edit_distance("sizing", "sizing") == 0);
  CHECK(edit_distance("sizng", "sizing") == 1);      // deletion
  CHECK(edit_distance("sizzing", "sizing") == 1);    // insertion
  CHECK(edit_distance("sizimg", "sizing") == 1);     // substitution
  CHECK(edit_distance("siznig", "sizing") == 1);     // adjacent swap
  CHECK(edit_distance("Sizing", "sizing") == 0);     // case is ignored
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("output", "domain") == 6);
}

TEST_CASE("nearest_word: only plausible typos, ties to the first candidate", "[deck]") {
  const std::array<std::string_view, 4> keys{"C", "dt", "g", "h"};
  CHECK(nearest_word("c", keys) == std::optional<std::string_view>("C"));
  CHECK(nearest_word("td", keys) == std::optional<std::string_view>("dt"));
  CHECK_FALSE(nearest_word("x", keys).has_value());  // one edit, but the whole word
  const std::array<std::string_view, 3> sections{"seeding", "sizing", "smooth"};
  CHECK(nearest_word("seedin", sections) == std::optional<std::string_view>("seeding"));
  CHECK_FALSE(nearest_word("refinement", sections).has_value());
  const std::array<std::string_view, 2> tied{"abcd", "abce"};
  CHECK(nearest_word("abcf", tied) == std::optional<std::string_view>("abcd"));
}

TEST_CASE("parse_deck: typo suggestions at the top level and nested", "[deck]") {
  CHECK(parse_error("tetfront: 1\ndomian: {}\n").hint() == "did you mean 'domain'?");
  CHECK(parse_error("tetfront: 1\nOutput: [a.msh]\n").hint() == "did you mean 'output'?");
  const auto nested = parse_error(
      "tetfront: 1\n"
      "domain:\n"
      "  shapes:\n"
      "    - {cylinder: {base: [0, 0, 0], axsi: [0, 0, 1], radius: 1}, tag: wall}\n");
  CHECK(nested.message() == "unknown key 'axsi' in domain.shapes[0].cylinder");
  CHECK(nested.hint() == "did you mean 'axis'?");
  const auto courant = parse_error(std::string(tetfront::test::kSphereDomain) +
                                   "sizing:\n  default: 1\n  clustering:\n"
                                   "    - {at: [0, 0, 0], courant: {c: 1, dt: 1, h: 1, G: 9.8}}\n");
  CHECK(courant.message() == "unknown key 'c' in sizing.clustering[0].courant");
  CHECK(courant.hint() == "did you mean 'C'?");
}

TEST_CASE("parse_deck: a key in the wrong section is told where it belongs", "[deck]") {
  const auto error = parse_error(std::string(tetfront::test::kSphereDomain) + "sizing:\n  interval: 0.1\n");
  CHECK(error.message() == "unknown key 'interval' in sizing");
  CHECK(error.hint() == "'interval' belongs in seeding.interval");
}

TEST_CASE("parse_deck: with no near key, the hint lists the valid ones", "[deck]") {
  const auto error = parse_error(std::string(tetfront::test::kSphereDomain) +
                                 "sizing: {default: 1}\nsmooth: {passes: 3}\n");
  CHECK(error.message() == "unknown key 'passes' in smooth");
  CHECK(error.hint() == "valid keys here: method, iterations, tolerance, flip_below_quality");
}
