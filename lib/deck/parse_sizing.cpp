// The `sizing` section: default spacing (a number or from_surface), clamps, grading, clustering
// nodes (spacing or Courant), interpolation and refinement regions. Cross-key rules checked
// here: min <= max, default within [min, max], a Courant node without h needs a coastal domain,
// and from_surface needs facets to take sizes from (not a coastal domain, and every shape must
// have its own spacing).
#include <fmt/format.h>

#include "deck/detail/parse_sections.hpp"

namespace tetfront::deck::detail {
namespace {

constexpr double kStandardGravity = 9.81;  // m/s^2

ClusterNode parse_cluster_node(const Reader& reader, const Section& item,
                               const DomainOptions& domain, const std::string& units) {
  ClusterNode node;
  node.where = item.deck_mark();
  node.at = reader.point(item.require("at"));
  const std::string kind = item.exactly_one_of({"spacing", "courant"});
  if (kind == "spacing") {
    node.control = reader.number(item.require("spacing"));
    return node;
  }
  const Section body = reader.section(item.require("courant"));
  CourantSpec courant;
  courant.courant_number = reader.number(body.require("C"));
  courant.time_step_s = reader.number(body.require("dt"));
  courant.gravity = kStandardGravity / metres_per_unit(units);
  if (auto g = body.find("g")) courant.gravity = reader.number(*g);
  if (auto h = body.find("h")) courant.depth = reader.number(*h);
  if (!courant.depth && !domain.is_coastal())
    reader.fail(body.mark(),
                fmt::format("missing required key 'h' in {}", body.display_path()),
                "without a coastal domain there is no bathymetry to take the depth from");
  node.control = courant;
  return node;
}

RefineRegion parse_refine_region(const Reader& reader, const Section& item) {
  RefineRegion region;
  region.where = item.deck_mark();
  const std::string kind = item.exactly_one_of({"box", "sphere"});
  if (kind == "box") {
    RefineBox box = parse_box(reader, item.require("box"));
    region.region = box;
  } else {
    region.region = parse_sphere(reader, reader.section(item.require("sphere")));
  }
  region.spacing = reader.number(item.require("spacing"));
  return region;
}

// from_surface takes sizes from bounding facets: a coastal domain has none before it is built,
// and analytic shapes have none unless each one names its own spacing.
void check_from_surface(const Reader& reader, const std::optional<Entry>& default_entry,
                        const DomainOptions& domain) {
  const std::string hint = "set sizing.default to a spacing";
  if (domain.is_coastal()) {
    const std::string message = "sizing.default cannot be from_surface for a coastal domain";
    if (default_entry) reader.fail(*default_entry, message, hint);
    reader.fail(std::get<CoastalOptions>(domain.source).where,
                message + " (the default when sizing.default is absent)", hint);
  }
  if (const auto* shapes = std::get_if<std::vector<ShapeItem>>(&domain.source)) {
    for (std::size_t i = 0; i < shapes->size(); ++i) {
      const ShapeItem& shape = (*shapes)[i];
      if (shape.spacing) continue;
      reader.fail(shape.where,
                  fmt::format("domain.shapes[{}] has no spacing and sizing.default is from_surface{}",
                              i, default_entry ? "" : " (its default)"),
                  "shapes have no facets to take a size from: " + hint + " or give the shape a spacing");
    }
  }
}

}  // namespace

SizingSection parse_sizing(const Reader& reader, const Section& sizing, const DomainOptions& domain,
                           const std::string& units) {
  SizingSection options;
  const std::optional<Entry> default_entry = sizing.find("default");
  if (default_entry && !(default_entry->value.IsScalar() &&
                         default_entry->value.Scalar() == "from_surface"))
    options.default_spacing = reader.number(*default_entry);
  if (!options.default_spacing) check_from_surface(reader, default_entry, domain);

  const std::optional<Entry> min_entry = sizing.find("min");
  const std::optional<Entry> max_entry = sizing.find("max");
  if (min_entry) options.min_spacing = reader.number(*min_entry);
  if (max_entry) options.max_spacing = reader.number(*max_entry);
  if (options.min_spacing && options.max_spacing && *options.min_spacing > *options.max_spacing)
    reader.fail(*max_entry, fmt::format("sizing.max ({}) is below sizing.min ({})",
                                        *options.max_spacing, *options.min_spacing),
                "sizing.min must not exceed sizing.max");
  if (options.default_spacing) {
    const double spacing = *options.default_spacing;
    if (options.min_spacing && spacing < *options.min_spacing)
      reader.fail(*default_entry, fmt::format("sizing.default ({}) is below sizing.min ({})",
                                              spacing, *options.min_spacing));
    if (options.max_spacing && spacing > *options.max_spacing)
      reader.fail(*default_entry, fmt::format("sizing.default ({}) is above sizing.max ({})",
                                              spacing, *options.max_spacing));
  }
  if (auto e = sizing.find("growth")) options.growth = reader.number(*e);

  if (auto e = sizing.find("clustering"))
    for (const Section& item : reader.list_of_maps(*e))
      options.clustering.push_back(parse_cluster_node(reader, item, domain, units));

  if (auto e = sizing.find("interpolation")) {
    const Section interpolation = reader.section(*e);
    if (auto power = interpolation.find("power")) options.interpolation.power = reader.integer(*power);
    if (auto points = interpolation.find("points"))
      options.interpolation.points = reader.integer(*points);
  }

  if (auto e = sizing.find("refine"))
    for (const Section& item : reader.list_of_maps(*e))
      options.refine.push_back(parse_refine_region(reader, item));
  return options;
}

RefineBox parse_box(const Reader& reader, const Entry& box_entry) {
  if (!box_entry.value.IsSequence() || box_entry.value.size() != 2)
    reader.fail(box_entry, fmt::format("expected [[xmin, ymin, zmin], [xmax, ymax, zmax]] for {}, got {}",
                                       box_entry.display_path, describe_value(box_entry.value)));
  RefineBox box;
  box.min = reader.point(reader.item(box_entry, 0, ""));
  const Entry max_entry = reader.item(box_entry, 1, "");
  box.max = reader.point(max_entry);
  for (std::size_t i = 0; i < 3; ++i)
    if (!(box.max[i] > box.min[i]))
      reader.fail(max_entry, fmt::format("{} must exceed {}[0] in every coordinate", max_entry.display_path,
                                         box_entry.display_path));
  return box;
}

}  // namespace tetfront::deck::detail
