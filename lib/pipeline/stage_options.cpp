#include "pipeline/stage_options.hpp"

#include <optional>

namespace tetfront::stages {
namespace {

// The deck's value when it gives one; the stage's default otherwise.
template <class T, class D>
void override_with(T& option, const std::optional<D>& given) {
  if (given) option = static_cast<T>(*given);
}

}  // namespace

InputLocation DomainInputs::locate(deck::DeckMark mark) const { return deck::locate_in(deck_file, mark); }

DomainInputs domain_inputs(const deck::Deck& deck) {
  return {deck.domain, deck.sizing, sizing_options(deck), surface_options(deck), remesh_options(deck), deck.deck_file};
}

SurfaceOptions surface_options(const deck::Deck& deck) {
  SurfaceOptions options;
  override_with(options.weld_tolerance_rel, deck.domain.weld_tolerance_rel);
  override_with(options.repair.drop_zero_area_facets, deck.domain.drop_zero_area_facets);
  override_with(options.repair.max_hole_edges, deck.domain.max_hole_edges);
  return options;
}

RemeshOptions remesh_options(const deck::Deck& deck) {
  RemeshOptions options;
  override_with(options.feature_angle_deg, deck.domain.remesh.feature_angle_deg);
  return options;
}

SizingOptions sizing_options(const deck::Deck& deck) {
  const deck::SizingSection& sizing = deck.sizing;
  SizingOptions options;
  override_with(options.interpolation.power, sizing.interpolation.power);
  override_with(options.interpolation.points, sizing.interpolation.points);
  override_with(options.min_spacing, sizing.min_spacing);
  override_with(options.max_spacing, sizing.max_spacing);
  // A ratio `growth` between neighbouring points a spacing s apart is a slope of growth - 1.
  options.clustering_growth = sizing.growth - 1.0;
  // The coarse pass of section 3.1: the deck's interval, else the size stage's own choice.
  override_with(options.coarse_interval, deck.seeding.coarse_interval);
  return options;
}

SeedOptions seed_options(const deck::Deck& deck) {
  SeedOptions options;
  override_with(options.interval, deck.seeding.interval);
  override_with(options.boundary_clearance, deck.seeding.boundary_clearance);
  options.random_seed = deck.seed;
  return options;
}

FrontOptions front_options(const deck::Deck& deck) {
  const deck::FrontSection& front = deck.front;
  FrontOptions options;
  override_with(options.max_candidates_checked, front.max_candidates);
  override_with(options.max_deferrals, front.max_deferrals);
  override_with(options.defer_gamma, front.defer_below_quality);
  override_with(options.gap_regeneration_attempts, front.regeneration_attempts);
  override_with(options.allow_steiner, front.allow_steiner);
  return options;
}

}  // namespace tetfront::stages
