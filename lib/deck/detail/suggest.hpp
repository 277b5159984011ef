// "Did you mean ...?": the nearest valid key to a misspelt one, by the optimal-string-alignment
// (restricted Damerau-Levenshtein) distance: insertions, deletions, substitutions and swaps of
// two adjacent characters each cost 1. Case is ignored, so `c` finds `C`. Cost O(|a| |b|) per
// pair; keys are short and a map has at most a dozen of them.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace tetfront::deck::detail {

// The edit distance between a and b, ignoring ASCII case.
int edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, when it is near enough to be a plausible typo: distance at
// most 1 for words of up to 3 characters, at most 2 otherwise, and less than the word's length
// (so "x" does not suggest "g"). Ties go to the earliest candidate (the schema's order).
std::optional<std::string_view> nearest_word(std::string_view word,
                                             std::span<const std::string_view> candidates);

}  // namespace tetfront::deck::detail
