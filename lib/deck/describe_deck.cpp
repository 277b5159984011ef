// describe_deck: the few lines the pipeline logs at start, so a log says what was asked for.
#include <type_traits>

#include <fmt/format.h>

#include "deck/deck.hpp"

namespace tetfront::deck {
namespace {

std::string point_text(const DeckPoint& p) { return fmt::format("[{:g}, {:g}, {:g}]", p[0], p[1], p[2]); }

std::string optional_text(const std::optional<double>& value, std::string_view absent) {
  return value ? fmt::format("{:g}", *value) : std::string(absent);
}

// A key the stage has its own default for: its value when the deck gives it, else "default".
template <class T>
std::string given(const std::optional<T>& value) {
  if (!value) return "default";
  if constexpr (std::is_same_v<T, bool>) return *value ? "true" : "false";
  else if constexpr (std::is_integral_v<T>) return fmt::format("{}", *value);
  else return fmt::format("{:g}", *value);
}

std::string shape_text(const ShapeItem& shape) {
  std::string text;
  if (const auto* box = std::get_if<BoxShape>(&shape.geometry))
    text = fmt::format("box {}..{}", point_text(box->min), point_text(box->max));
  else if (const auto* sphere = std::get_if<SphereShape>(&shape.geometry))
    text = fmt::format("sphere at {} r {:g}", point_text(sphere->center), sphere->radius);
  else if (const auto* cylinder = std::get_if<CylinderShape>(&shape.geometry))
    text = fmt::format("cylinder from {} along {} r {:g}", point_text(cylinder->base),
                       point_text(cylinder->axis), cylinder->radius);
  text += fmt::format(" -> {}", shape.tag);
  if (shape.spacing) text += fmt::format(" (spacing {:g})", *shape.spacing);
  return text;
}

std::string domain_text(const DomainOptions& domain) {
  std::string text;
  if (const auto* shapes = std::get_if<std::vector<ShapeItem>>(&domain.source)) {
    text = fmt::format("{} shape(s)", shapes->size());
    for (const ShapeItem& shape : *shapes) text += "; " + shape_text(shape);
  } else if (const auto* surfaces = std::get_if<std::vector<SurfaceSpec>>(&domain.source)) {
    text = fmt::format("{} surface(s)", surfaces->size());
    for (const SurfaceSpec& surface : *surfaces)
      text += fmt::format("; {} -> {}", surface.file.filename().string(), surface.tag);
  } else {
    const auto& coastal = std::get<CoastalOptions>(domain.source);
    const std::string outline =
        coastal.outline_file
            ? coastal.outline_file->filename().string()
            : fmt::format("the shoreline at the free surface (islands under {:g} dropped)", coastal.min_island_area);
    text = fmt::format("coastal; bathymetry {} ({}), outline {}, free surface z {:g}, min depth {:g}, spacing <= "
                       "{:g} x depth x vertical scale, tags {}/{}",
                       coastal.bathymetry_file.filename().string(),
                       coastal.bathymetry_values == BathymetryValues::Depth ? "depth" : "elevation", outline,
                       coastal.free_surface, coastal.min_depth, coastal.depth_spacing_ratio, coastal.top_tag,
                       coastal.bottom_tag);
    if (!coastal.remesh_seabed) text += ", seabed as the plan lifted onto the bed";
    if (coastal.crs) text += fmt::format(", projected to {}", *coastal.crs);
  }
  if (domain.remesh.enabled)
    text += fmt::format("; remeshed{} (creases over {} deg kept)", domain.remesh.within ? " within a box" : "",
                        given(domain.remesh.feature_angle_deg));
  if (domain.vertical_scale != 1.0) text += fmt::format("; z stretched by {:g} while meshing", domain.vertical_scale);
  if (domain.weld_tolerance_rel) text += fmt::format("; weld tolerance {:g} of the bbox diagonal", *domain.weld_tolerance_rel);
  if (domain.drop_zero_area_facets.value_or(false)) text += "; zero-area facets dropped";
  if (domain.max_hole_edges.value_or(0) > 0) text += fmt::format("; holes of up to {} edges closed", *domain.max_hole_edges);
  return text;
}

}  // namespace

std::string describe_deck(const Deck& deck) {
  const SizingSection& sizing = deck.sizing;
  const SeedingSection& seeding = deck.seeding;
  const FrontSection& front = deck.front;
  std::string outputs;
  for (const OutputSpec& spec : deck.output)
    outputs += fmt::format("{}{} ({})", outputs.empty() ? "" : ", ", spec.file.string(), format_name(spec.format));

  std::string text = fmt::format("deck '{}' ({}): format {}, units {}, seed {}\n", deck.name,
                                 deck.deck_file.string(), deck.format_version, deck.units, deck.seed);
  text += fmt::format("  domain: {}\n", domain_text(deck.domain));
  text += fmt::format(
      "  sizing: default {}, min {}, max {}, growth {:g}, {} clustering node(s), interpolation "
      "power {} points {}, {} refine region(s)\n",
      optional_text(sizing.default_spacing, "from_surface"), optional_text(sizing.min_spacing, "none"),
      optional_text(sizing.max_spacing, "none"), sizing.growth, sizing.clustering.size(),
      given(sizing.interpolation.power), given(sizing.interpolation.points), sizing.refine.size());
  text += fmt::format("  seeding: interval {}, coarse interval {}, boundary clearance {}\n",
                      optional_text(seeding.interval, "derived"),
                      optional_text(seeding.coarse_interval, "derived"), given(seeding.boundary_clearance));
  text += fmt::format(
      "  front: candidates {}, deferrals {}, below quality {}, regeneration attempts {}, "
      "Steiner points {}\n",
      given(front.max_candidates), given(front.max_deferrals), given(front.defer_below_quality),
      given(front.regeneration_attempts), front.allow_steiner.value_or(true) ? "allowed" : "forbidden");
  text += fmt::format("  repair: {}, target quality {:g}, slivers below {:g} deg; smooth: {}, {} pass(es)\n",
                      deck.repair.enabled ? "on" : "off", deck.repair.target_quality, deck.repair.min_dihedral_deg,
                      deck.smooth.method == deck::SmoothMethod::Laplacian ? "laplacian" : "optimize",
                      deck.smooth.iterations);
  text += fmt::format("  output: {}; report: {}", outputs,
                      deck.report ? deck.report->string() : std::string("none"));
  return text;
}

}  // namespace tetfront::deck
