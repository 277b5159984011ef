// The deck's sections as the stages' own options. Each default lives in the stage's options
// struct (front/front.hpp FrontOptions, seed/seed_interior.hpp SeedOptions, ...); the deck
// holds a std::optional for every key that struct has, and each function here starts from the
// struct's defaults and overrides only the keys the deck gives.
//
// A new stage follows the same pattern: its options struct, with a default, unit and range per
// field, in lib/<stage>/; an std::optional per deck key in its deck section (deck/deck.hpp) and a
// schema row whose default text repeats the struct's; one function here; one line per key in
// tests/unit/pipeline/stage_options.cpp, which checks that a minimal deck maps to the schema's
// defaults and that every key the deck gives reaches the stage.
#pragma once

#include <filesystem>

#include "core/error.hpp"
#include "deck/deck.hpp"
#include "front/front.hpp"
#include "seed/seed_interior.hpp"
#include "sizing/sizing_field.hpp"
#include "surface/prepare.hpp"
#include "surface/remesh.hpp"

namespace tetfront::stages {

// What the surface and order stages take from the deck: its domain section (sources, tags,
// repair, remesh), its sizing section (the default spacing and the rules a surface without
// sizes of its own is meshed by), the options mapped from them below, and the deck file that
// error messages point at.
struct DomainInputs {
  deck::DomainOptions domain;
  deck::SizingSection sizing;
  SizingOptions sizing_options;
  SurfaceOptions surface_options;
  RemeshOptions remesh_options;
  std::filesystem::path deck_file;

  // An InputLocation in the deck file (Deck::locate).
  InputLocation locate(deck::DeckMark mark) const;
};
DomainInputs domain_inputs(const deck::Deck& deck);

// domain.weld_tolerance, domain.repair.*; target_spacing is left 0 (the order stage sets it).
SurfaceOptions surface_options(const deck::Deck& deck);

// domain.remesh.feature_angle.
RemeshOptions remesh_options(const deck::Deck& deck);

// sizing.interpolation.*, sizing.min / max, sizing.growth (as clustering_growth = growth - 1),
// seeding.coarse_interval.
SizingOptions sizing_options(const deck::Deck& deck);

// seeding.interval, seeding.boundary_clearance, the deck's seed.
SeedOptions seed_options(const deck::Deck& deck);

// front.max_candidates, max_deferrals, defer_below_quality, regeneration_attempts, allow_steiner.
FrontOptions front_options(const deck::Deck& deck);

}  // namespace tetfront::stages
