// The `refine` section: what flags a tet for division after the front, and how often.
#include <fmt/format.h>

#include "deck/detail/parse_sections.hpp"

namespace tetfront::deck::detail {
namespace {

RefineShapeRegion parse_refine_shape(const Reader& reader, const Section& item) {
  RefineShapeRegion region;
  region.where = item.deck_mark();
  const std::string kind = item.exactly_one_of({"box", "sphere", "cylinder"});
  if (kind == "box") {
    region.region = parse_box(reader, item.require("box"));
  } else if (kind == "sphere") {
    region.region = parse_sphere(reader, reader.section(item.require("sphere")));
  } else {
    region.region = parse_cylinder(reader, reader.section(item.require("cylinder")));
  }
  if (auto e = item.find("levels")) region.levels = reader.integer(*e);
  return region;
}

RefineBoundary parse_refine_boundary(const Reader& reader, const Section& item) {
  RefineBoundary boundary;
  boundary.where = item.deck_mark();
  boundary.tag = reader.tag(item.require("tag"));
  if (auto e = item.find("levels")) boundary.levels = reader.integer(*e);
  return boundary;
}

}  // namespace

RefineSection parse_refine(const Reader& reader, const Section& refine) {
  RefineSection options;
  options.where = refine.deck_mark();
  if (auto e = refine.find("regions"))
    for (const Section& item : reader.list_of_maps(*e)) options.regions.push_back(parse_refine_shape(reader, item));
  if (auto e = refine.find("boundaries"))
    for (const Section& item : reader.list_of_maps(*e))
      options.boundaries.push_back(parse_refine_boundary(reader, item));
  if (auto e = refine.find("oversize")) {
    const Section body = reader.section(*e);
    RefineOversize oversize;
    oversize.where = body.deck_mark();
    if (auto f = body.find("factor")) oversize.factor = reader.number(*f);
    if (auto f = body.find("levels")) oversize.levels = reader.integer(*f);
    options.oversize = oversize;
  }
  if (auto e = refine.find("elements")) {
    const Section body = reader.section(*e);
    RefineElements elements;
    elements.where = body.deck_mark();
    elements.file = reader.existing_file(body.require("file"));
    if (auto f = body.find("above")) elements.above = reader.number(*f);
    if (auto f = body.find("levels")) elements.levels = reader.integer(*f);
    options.elements = elements;
  }
  if (auto e = refine.find("max_levels")) options.max_levels = reader.integer(*e);
  return options;
}

}  // namespace tetfront::deck::detail
