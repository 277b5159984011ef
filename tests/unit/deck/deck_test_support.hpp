// Helpers shared by the deck tests: parse a deck given as text (relative paths resolve in
// tests/data/decks/), and catch the InputError it must throw.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "deck/deck.hpp"

namespace tetfront::test {

inline std::filesystem::path deck_data_dir() { return std::filesystem::path(TETFRONT_TEST_DATA) / "decks"; }

// Inline decks pretend to live in tests/data/decks/, so `files/box.stl` exists.
inline std::filesystem::path inline_deck_path() { return deck_data_dir() / "inline.yaml"; }

inline deck::Deck parse_text(std::string_view text) { return deck::parse_deck(text, inline_deck_path()); }

// The InputError that parsing `text` throws; a deck that parses is a test failure.
inline InputError parse_error(std::string_view text) {
  try {
    parse_text(text);
  } catch (const InputError& error) {
    return error;
  }
  throw std::logic_error("the deck parsed without an error:\n" + std::string(text));
}

// A valid domain for decks that test other sections (lines 1-4 of every such deck).
inline constexpr std::string_view kSphereDomain =
    "tetfront: 1\n"
    "domain:\n"
    "  shapes:\n"
    "    - {sphere: {center: [0, 0, 0], radius: 1}, tag: wall}\n";

}  // namespace tetfront::test
