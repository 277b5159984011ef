tetfront_add_library(deck
  SOURCES
    deck.cpp
    describe_deck.cpp
    parse_deck.cpp
    parse_domain.cpp
    parse_refine.cpp
    parse_sizing.cpp
    parse_stages.cpp
    schema.cpp
    detail/suggest.cpp
    detail/yaml_reader.cpp
  DEPS tetfront_core
  PRIVATE_DEPS yaml-cpp fmt::fmt)
