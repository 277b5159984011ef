tetfront_add_test(deck
  examples.cpp
  errors.cpp
  suggestions.cpp
  defaults_and_ranges.cpp
  paths.cpp
  docs_in_step.cpp
  formats_and_units.cpp
  overrides.cpp
  refine_section.cpp)
# The range test builds decks as YAML trees, so it uses yaml-cpp directly.
target_link_libraries(test_deck PRIVATE yaml-cpp fmt::fmt)
