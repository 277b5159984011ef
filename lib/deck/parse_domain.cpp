// The `domain` section: exactly one of shapes, surfaces or coastal, plus the weld tolerance.
// Files are resolved against the deck's directory and must exist; their content is read later
// by the surface stage.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "deck/detail/parse_sections.hpp"

namespace tetfront::deck::detail {
namespace {

// max must exceed min in every coordinate; fails at `max_entry` naming the first bad axis.
void check_box_corners(const Reader& reader, const Entry& max_entry, const DeckPoint& min,
                       const DeckPoint& max) {
  static constexpr char kAxis[] = {'x', 'y', 'z'};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(max[i] > min[i]))
      reader.fail(max_entry,
                  fmt::format("{} must exceed min in every coordinate; {}: max {} <= min {}",
                              max_entry.display_path, kAxis[i], max[i], min[i]));
  }
}

// `utm`, or AUTHORITY:CODE as PROJ names CRSs (EPSG:32633, ESRI:102001, IGNF:LAMB93): letters,
// a colon, then letters, digits, '_' or '.'. Whether PROJ knows it is decided when it is used.
bool is_crs_name(std::string_view text) {
  if (text == "utm") return true;
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) return false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (k < colon ? !std::isalpha(c) : k > colon && !(std::isalnum(c) || c == '_' || c == '.')) return false;
  }
  return true;
}

ShapeItem parse_shape(const Reader& reader, const Section& item) {
  ShapeItem shape;
  shape.where = item.deck_mark();
  const std::string kind = item.exactly_one_of({"box", "sphere", "cylinder"});
  const Section body = reader.section(item.require(kind));
  if (kind == "box") {
    BoxShape box;
    box.min = reader.point(body.require("min"));
    const Entry max_entry = body.require("max");
    box.max = reader.point(max_entry);
    check_box_corners(reader, max_entry, box.min, box.max);
    shape.geometry = box;
  } else if (kind == "sphere") {
    shape.geometry = parse_sphere(reader, body);
  } else {
    shape.geometry = parse_cylinder(reader, body);
  }
  shape.tag = reader.tag(item.require("tag"));
  if (auto spacing = item.find("spacing")) shape.spacing = reader.number(*spacing);
  return shape;
}

std::vector<ShapeItem> parse_shapes(const Reader& reader, const Entry& entry) {
  std::vector<ShapeItem> shapes;
  for (const Section& item : reader.list_of_maps(entry)) shapes.push_back(parse_shape(reader, item));
  if (shapes.empty())
    reader.fail(entry, "domain.shapes is empty", "list at least one box, sphere or cylinder");
  return shapes;
}

std::vector<SurfaceSpec> parse_surfaces(const Reader& reader, const Entry& entry) {
  std::vector<SurfaceSpec> surfaces;
  for (const Section& item : reader.list_of_maps(entry)) {
    SurfaceSpec surface;
    surface.where = item.deck_mark();
    const Entry file = item.require("file");
    surface.file = reader.existing_file(file);
    // The readers' formats (io/read_surface.hpp): an unknown one fails here, before any meshing.
    std::string ext = surface.file.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".stl" && ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".mesh" && ext != ".msh")
      reader.fail(file, fmt::format("unknown surface format '{}' of '{}'", ext, surface.file.filename().string()),
                  "known extensions: .stl .obj .off .ply .mesh .msh");
    surface.tag = reader.tag(item.require("tag"));
    surfaces.push_back(std::move(surface));
  }
  if (surfaces.empty())
    reader.fail(entry, "domain.surfaces is empty", "list at least one {file, tag}");
  return surfaces;
}

CoastalOptions parse_coastal(const Reader& reader, const Section& coastal) {
  CoastalOptions options;
  options.where = coastal.deck_mark();

  const Section bathymetry = reader.section(coastal.require("bathymetry"));
  options.bathymetry_file = reader.existing_file(bathymetry.require("file"));
  options.bathymetry_values = reader.choice(bathymetry.require("values")) == "depth"
                                  ? BathymetryValues::Depth
                                  : BathymetryValues::Elevation;

  if (auto e = bathymetry.find("cell_size")) options.soundings_cell_size = reader.number(*e);

  const Section outline = reader.section(coastal.require("outline"));
  if (outline.exactly_one_of({"file", "shoreline"}) == "file") {
    options.outline_file = reader.existing_file(outline.require("file"));
  } else {
    const Section shoreline = reader.section(outline.require("shoreline"));
    if (auto e = shoreline.find("min_island_area")) options.min_island_area = reader.number(*e);
    if (auto e = shoreline.find("open_tag")) options.open_tag = reader.tag(*e);
  }
  if (auto e = outline.find("tag")) options.land_tag = reader.tag(*e);

  if (auto e = coastal.find("free_surface")) options.free_surface = reader.number(*e);
  options.min_depth = reader.number(coastal.require("min_depth"));
  if (auto e = coastal.find("depth_spacing_ratio")) options.depth_spacing_ratio = reader.number(*e);
  if (auto e = coastal.find("remesh_seabed")) options.remesh_seabed = reader.boolean(*e);
  if (auto e = coastal.find("crs")) {
    options.crs = reader.string(*e);
    options.crs_where = Reader::to_deck_mark(reader.mark_of(*e));
    if (!is_crs_name(*options.crs))
      reader.fail(*e, fmt::format("domain.coastal.crs must be `utm` or an authority code such as EPSG:32633, got '{}'", *options.crs),
                  "name the projected CRS the mesh is to be in (PROJ's codes: projinfo EPSG:32633)");
  }
  if (auto e = coastal.find("tags")) {
    const Section tags = reader.section(*e);
    if (auto top = tags.find("top")) options.top_tag = reader.tag(*top);
    if (auto bottom = tags.find("bottom")) options.bottom_tag = reader.tag(*bottom);
    if (options.top_tag == options.bottom_tag)
      reader.fail(tags.mark(), fmt::format("{}.top and .bottom are both '{}'", tags.display_path(),
                                           options.top_tag),
                  "the free surface and the seabed need different tags");
  }
  return options;
}

}  // namespace

DomainOptions parse_domain(const Reader& reader, const Section& domain) {
  DomainOptions options;
  const std::string kind = domain.exactly_one_of({"shapes", "surfaces", "coastal"});
  if (kind == "shapes")
    options.source = parse_shapes(reader, domain.require("shapes"));
  else if (kind == "surfaces")
    options.source = parse_surfaces(reader, domain.require("surfaces"));
  else
    options.source = parse_coastal(reader, reader.section(domain.require("coastal")));
  if (auto e = domain.find("weld_tolerance")) options.weld_tolerance_rel = reader.number(*e);
  if (auto e = domain.find("vertical_scale")) options.vertical_scale = reader.number(*e);
  if (auto e = domain.find("remesh")) {
    const Section remesh = reader.section(*e);
    options.remesh.enabled = true;
    if (auto f = remesh.find("within")) options.remesh.within = parse_box(reader, *f);
    if (auto f = remesh.find("feature_angle")) options.remesh.feature_angle_deg = reader.number(*f);
    if (options.is_coastal())
      reader.fail(remesh.mark(), "domain.remesh applies to shapes and surfaces; a coastal surface is meshed at the "
                                 "spacing already",
                  "remove domain.remesh");
  }
  if (auto e = domain.find("repair")) {
    const Section repair = reader.section(*e);
    if (auto f = repair.find("drop_zero_area_facets")) options.drop_zero_area_facets = reader.boolean(*f);
    if (auto f = repair.find("max_hole_edges")) options.max_hole_edges = reader.integer(*f);
  }
  return options;
}

// Largest |coordinate| a shape's points take and its smallest size (sphere: diameter; box: the
// shortest side; cylinder: the smaller of diameter and length).
std::pair<double, double> shape_reach_and_size(const ShapeItem& shape) {
  auto reach = [](const DeckPoint& p, double pad) {
    return std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}) + pad;
  };
  if (const auto* box = std::get_if<BoxShape>(&shape.geometry))
    return {std::max(reach(box->min, 0.0), reach(box->max, 0.0)),
            std::min({box->max[0] - box->min[0], box->max[1] - box->min[1], box->max[2] - box->min[2]})};
  if (const auto* sphere = std::get_if<SphereShape>(&shape.geometry))
    return {reach(sphere->center, sphere->radius), 2.0 * sphere->radius};
  const auto& cylinder = std::get<CylinderShape>(shape.geometry);
  const DeckPoint top{cylinder.base[0] + cylinder.axis[0], cylinder.base[1] + cylinder.axis[1],
                      cylinder.base[2] + cylinder.axis[2]};
  const double length = std::sqrt(cylinder.axis[0] * cylinder.axis[0] + cylinder.axis[1] * cylinder.axis[1] +
                                  cylinder.axis[2] * cylinder.axis[2]);
  return {std::max(reach(cylinder.base, cylinder.radius), reach(top, cylinder.radius)),
          std::min(2.0 * cylinder.radius, length)};
}

void check_shapes_resolvable(const Reader& reader, const DomainOptions& domain, const SizingSection& sizing) {
  const auto* shapes = std::get_if<std::vector<ShapeItem>>(&domain.source);
  if (shapes == nullptr) return;
  for (const ShapeItem& shape : *shapes) {
    const auto [reach, size] = shape_reach_and_size(shape);
    const std::string name = fmt::format("shape '{}'", shape.tag);
    if (!(reach <= kMaxShapeCoordinate))
      reader.fail(shape.where, fmt::format("{} reaches coordinate {:.3g}: coordinates beyond {:.0e} overflow the "
                                           "geometry's products", name, reach, kMaxShapeCoordinate),
                  "use smaller units (deck `units`) or move the shape towards the origin");
    // The spacing on the shape's surface: its own, bounded by sizing.default.
    std::optional<double> spacing = shape.spacing;
    if (sizing.default_spacing) spacing = spacing ? std::min(*spacing, *sizing.default_spacing) : *sizing.default_spacing;
    if (!spacing) continue;  // from_surface without a shape spacing: the surface stage says so
    if (*spacing > size / 2.0)
      reader.fail(shape.where, fmt::format("spacing {:.6g} cannot resolve {}: its smallest size is {:.6g}, and at least "
                                           "two spacings must fit across it", *spacing, name, size),
                  fmt::format("give a spacing of at most {:.6g} (sizing.default or the shape's own `spacing`)", size / 2.0));
    // Coordinates of magnitude `reach` are ulp(reach) apart: the spacing must span many of them.
    const double ulp = std::nextafter(reach, std::numeric_limits<double>::infinity()) - reach;
    if (*spacing < ulp * kMinSpacingInUlps)
      reader.fail(shape.where,
                  fmt::format("spacing {:.6g} is too fine for the coordinates of {}: near {:.6g} doubles are {:.3g} "
                              "apart, and a spacing needs at least {:.3g} of those steps", *spacing, name, reach, ulp,
                              kMinSpacingInUlps),
                  fmt::format("move the shape towards the origin (coordinates below {:.3g} hold this spacing)",
                              *spacing / kMinSpacingInUlps * std::pow(2.0, 52)));
  }
}

SphereShape parse_sphere(const Reader& reader, const Section& body) {
  SphereShape sphere;
  sphere.center = reader.point(body.require("center"));
  sphere.radius = reader.number(body.require("radius"));
  return sphere;
}

CylinderShape parse_cylinder(const Reader& reader, const Section& body) {
  CylinderShape cylinder;
  cylinder.base = reader.point(body.require("base"));
  const Entry axis_entry = body.require("axis");
  cylinder.axis = reader.point(axis_entry);
  if (cylinder.axis == DeckPoint{0.0, 0.0, 0.0})
    reader.fail(axis_entry, fmt::format("{} must not be zero", axis_entry.display_path),
                "axis is the vector from the bottom cap's centre to the top cap's centre");
  cylinder.radius = reader.number(body.require("radius"));
  return cylinder;
}

}  // namespace tetfront::deck::detail
