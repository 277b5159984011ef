#include "pipeline/stages.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "front/front.hpp"
#include "io/read_surface.hpp"
#include "pipeline/surface_files.hpp"
#include "pipeline/coastal_stage.hpp"
#include "pipeline/sizing_inputs.hpp"
#include "pipeline/stage_options.hpp"
#include "pipeline/vertical_scale.hpp"
#include "seed/seed_interior.hpp"
#include "surface/prepare.hpp"
#include "surface/remesh.hpp"
#include "surface/shapes.hpp"
#include "surface/shapes_sized.hpp"

namespace tetfront::stages {
namespace {

// Tag ids for the deck's tag names: 1, 2, ... in order of first appearance.
class TagTable {
 public:
  Tag id_of(const std::string& name) {
    for (const auto& [tag, known] : names_)
      if (known == name) return tag;
    const Tag tag = static_cast<Tag>(names_.size() + 1);
    names_.emplace(tag, name);
    return tag;
  }
  const TagNames& names() const { return names_; }

 private:
  TagNames names_;
};

// Appends `piece` to `all`, every facet tagged `tag`.
void append_surface(SurfaceMesh& all, const SurfaceMesh& piece, Tag tag) {
  const auto offset = static_cast<Index>(all.points.size());
  all.points.insert(all.points.end(), piece.points.begin(), piece.points.end());
  for (const TriangleIds& f : piece.triangles) {
    all.triangles.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
    all.tags.push_back(tag);
  }
}

void add_surface_figures(const SurfaceMesh& surface, StageReport& report) {
  report.add("points", static_cast<double>(surface.points.size()));
  report.add("facets", static_cast<double>(surface.triangles.size()));
  std::map<Tag, std::size_t> per_tag;
  for (Tag tag : surface.tags) ++per_tag[tag];
  for (const auto& [tag, count] : per_tag)
    report.add(fmt::format("facets[{}]", tag_name(surface.tag_names, tag)), static_cast<double>(count));
}

// Bounding box of a shape (a cylinder's: its end discs' boxes).
Box3 shape_bounds(const ShapeSpec& s) {
  Box3 box;
  switch (s.kind) {
    case ShapeKind::Box:
      box.add(s.min);
      box.add(s.max);
      break;
    case ShapeKind::Sphere:
      box.add(s.center - Vec3{s.radius, s.radius, s.radius});
      box.add(s.center + Vec3{s.radius, s.radius, s.radius});
      break;
    case ShapeKind::Cylinder: {
      const Vec3 w = normalized(s.axis);
      // Half-extent of a disc of radius r normal to w along axis i: r sqrt(1 - w_i^2).
      const Vec3 r{s.radius * std::sqrt(std::max(0.0, 1.0 - w.x * w.x)), s.radius * std::sqrt(std::max(0.0, 1.0 - w.y * w.y)),
                   s.radius * std::sqrt(std::max(0.0, 1.0 - w.z * w.z))};
      for (const Vec3& end : {s.base, s.base + s.axis}) {
        box.add(end - r);
        box.add(end + r);
      }
      break;
    }
  }
  return box;
}

// The deck's shapes as ShapeSpecs, tagged through `tags` (first appearance order).
std::vector<ShapeSpec> deck_shapes(const DomainInputs& inputs, TagTable& tags) {
  std::vector<ShapeSpec> shapes;
  for (const deck::ShapeItem& spec : std::get<std::vector<deck::ShapeItem>>(inputs.domain.source)) {
    ShapeSpec shape;
    // The shape's own spacing bounds the deck's field on its surface (0: the field alone).
    shape.spacing = spec.spacing.value_or(0.0);
    if (!spec.spacing && inputs.sizing.from_surface()) {
      throw InputError(inputs.locate(spec.where), "a shape needs a spacing when sizing.default is from_surface",
                       "give sizing.default or the shape's own `spacing`");
    }
    if (const auto* box = std::get_if<deck::BoxShape>(&spec.geometry)) {
      shape.kind = ShapeKind::Box;
      shape.min = deck_point(box->min);
      shape.max = deck_point(box->max);
    } else if (const auto* sphere = std::get_if<deck::SphereShape>(&spec.geometry)) {
      shape.kind = ShapeKind::Sphere;
      shape.center = deck_point(sphere->center);
      shape.radius = sphere->radius;
    } else {
      const auto& cylinder = std::get<deck::CylinderShape>(spec.geometry);
      shape.kind = ShapeKind::Cylinder;
      shape.base = deck_point(cylinder.base);
      shape.axis = deck_point(cylinder.axis);
      shape.radius = cylinder.radius;
    }
    shape.tag = tags.id_of(spec.tag);
    shape.name = spec.tag;
    shapes.push_back(shape);
  }
  return shapes;
}

// domain.shapes: every shape remeshed from its parametric start mesh at the deck's spacing
// (sizing.default, clustering nodes, growth, refinement regions, clamps; a shape's own spacing an
// upper bound on its surface), nodes on the exact surface (surface/shapes_sized.hpp). Without
// sizing.default every shape has its own spacing (the deck check above), and the largest of them
// stands in for the default of the field.
SurfaceMesh sized_shapes(const DomainInputs& inputs, const std::vector<ShapeSpec>& shapes, const MeshingSpace& space,
                         StageReport& report) {
  Box3 box;
  double largest_own = 0.0;
  for (const ShapeSpec& s : shapes) {
    const Box3 b = shape_bounds(s);
    box.add(space.stretched(b.lo));
    box.add(space.stretched(b.hi));
    largest_own = std::max(largest_own, s.spacing);
  }
  const SizingField field =
      spacing_without_surface(inputs.sizing.default_spacing.value_or(largest_own), box, space, inputs.sizing_options);
  // The field lives in the (possibly stretched) meshing space; the shapes are meshed in true
  // coordinates, isotropic there.
  const SurfaceSpacing spacing = [&field, &space](const Vec3& p) { return field.spacing_at(space.stretched(p)); };
  ShapeMeshReport figures;
  SurfaceMesh all = mesh_shapes_sized(shapes, spacing, ShapeMeshOptions{}, figures);
  report.add("shapes_facets_start", static_cast<double>(figures.facets_start));
  report.add("shapes_feature_edges", static_cast<double>(figures.feature_edges));
  report.add("shapes_feature_corners", static_cast<double>(figures.feature_corners));
  report.add("shapes_min_angle_deg", figures.min_angle_deg);
  report.add("shapes_facets_below_25_deg", static_cast<double>(figures.facets_below_25_deg));
  report.add("shapes_edges_within_1.5", figures.edges_within_1_5);
  report.add("shapes_mean_edge_ratio", figures.mean_edge_ratio);
  report.add("shapes_max_distance_to_surface", figures.max_distance_to_surface);
  report.add("shapes_rejected_operations", static_cast<double>(figures.rejected_operations));
  report.note(fmt::format("{} shape(s) meshed at the deck's spacing: {} facets (from {}), min angle {:.1f} deg, "
                          "{:.1f} % of edges within 1.5 x the spacing (mean length {:.2f} x), nodes within {:.2g} of the exact surface "
                          "({:.2g} of the shape's size)",
                          figures.shapes, figures.facets, figures.facets_start, figures.min_angle_deg,
                          100.0 * figures.edges_within_1_5, figures.mean_edge_ratio, figures.max_distance_to_surface,
                          figures.max_distance_to_surface_rel));  // no timing: the report is byte-identical
  return all;
}

}  // namespace

std::vector<ShapeSpec> deck_shapes(const DomainInputs& inputs) {
  if (!std::holds_alternative<std::vector<deck::ShapeItem>>(inputs.domain.source)) return {};
  TagTable tags;
  return deck_shapes(inputs, tags);
}

DomainSurface surface_stage(const DomainInputs& inputs, const MeshingSpace& space, StageReport& report) {
  if (inputs.domain.is_coastal()) {
    CoastalSurface coast = coastal_surface(inputs, space, report);
    DomainSurface built{std::move(coast.surface), std::move(coast.seabed)};
    add_surface_figures(built.surface, report);
    return built;
  }
  SurfaceMesh all;
  TagTable tags;
  if (inputs.domain.is_surfaces()) {
    SharedFacetCheck shared_facets;
    for (const deck::SurfaceSpec& spec : std::get<std::vector<deck::SurfaceSpec>>(inputs.domain.source)) {
      const SurfaceMesh piece = read_surface(spec.file);
      shared_facets.add(piece, spec);
      spdlog::debug("surface: {} has {} facets, tag '{}'", spec.file.string(), piece.triangles.size(), spec.tag);
      append_surface(all, piece, tags.id_of(spec.tag));
    }
  } else {
    const std::vector<ShapeSpec> shapes = deck_shapes(inputs, tags);
    all = sized_shapes(inputs, shapes, space, report);
  }
  all.tag_names = tags.names();
  add_surface_figures(all, report);
  return {std::move(all), nullptr};
}

namespace {

// domain.remesh: the ordered surface remeshed at the deck's spacing (its facets' own sizes when
// sizing.default is from_surface, with the clustering nodes and regions), then checked and
// ordered again like any input.
OrderedSurface remeshed(const DomainInputs& inputs, const OrderedSurface& ordered, const MeshingSpace& space,
                        StageReport& report) {
  const SizingField sizing = [&] {
    if (inputs.sizing.from_surface()) {
      StageReport ignored;  // the size stage reports the volume's field
      return SizingField::build(ordered.mesh, space.clustering, space.regions, inputs.sizing_options, ignored);
    }
    Box3 box;
    for (const Vec3& p : ordered.mesh.points) box.add(p);
    return spacing_without_surface(*inputs.sizing.default_spacing, box, space, inputs.sizing_options);
  }();
  const RemeshOptions options = inputs.remesh_options;
  std::optional<RemeshRegion> region;
  if (space.remesh_within) {
    region.emplace();
    region->box = *space.remesh_within;
  }
  RemeshReport figures;
  const SurfaceSpacing spacing = [&sizing](const Vec3& p) { return sizing.spacing_at(p); };
  const SurfaceMesh surface = remesh_surface(ordered.mesh, spacing, options, region, figures);
  report.add("remesh_facets_in", static_cast<double>(figures.facets_in));
  report.add("remesh_facets_out", static_cast<double>(figures.facets_out));
  report.add("remesh_feature_edges", static_cast<double>(figures.feature_edges));
  report.add("remesh_feature_corners", static_cast<double>(figures.feature_corners));
  report.add("remesh_min_angle_deg", figures.min_angle_deg);
  report.add("remesh_min_angle_deg_off_features", figures.min_angle_deg_off_features);
  report.add("remesh_facets_below_25_deg", static_cast<double>(figures.facets_below_25_deg));
  report.add("remesh_edges_within_1.5", figures.edges_within_1_5);
  report.add("remesh_max_distance_to_input", figures.max_distance_to_input);
  report.add("remesh_rejected_operations", static_cast<double>(figures.rejected_splits + figures.rejected_collapses +
                                                               figures.rejected_flips + figures.rejected_moves));
  // The remesher's guards are local: two parts of the surface closer than the spacing could
  // still be made to cross. The exact checks say so before anything is meshed.
  try {
    check_surface(surface);
  } catch (const InputError& error) {
    throw MeshingError(fmt::format("the remeshed surface is not valid ({}); nothing was written", error.message()) +
                       "; try a finer sizing or domain.remesh.within to leave the narrow part as it is");
  }
  OrderedSurface result = order_surface(surface);
  result.mesh.tag_names = ordered.mesh.tag_names;
  report.add("remesh_enclosed_volume", enclosed_volume(result));
  report.note(fmt::format("remeshed: {} facets -> {}, min angle {:.1f} deg, {:.1f} % of edges within 1.5 x the "
                          "spacing, nodes up to {:.3g} off the flat input facets (on its smooth surface)",
                          figures.facets_in, figures.facets_out, figures.min_angle_deg,
                          100.0 * figures.edges_within_1_5, figures.max_distance_to_input));
  return result;
}

}  // namespace

OrderedSurface order_stage(const DomainInputs& inputs, const SurfaceMesh& surface, const MeshingSpace& space,
                           StageReport& report, SurfaceMesh* before_remesh) {
  SurfaceOptions options = inputs.surface_options;
  // A coastal surface is sized by the plan's field, not by the default: the surface stage
  // reports its edges against the local spacing.
  options.target_spacing = inputs.domain.is_coastal() ? 0.0 : inputs.sizing.default_spacing.value_or(0.0);
  PreparedSurface prepared = [&] {
    try {
      return prepare_surface(surface, options, report);
    } catch (const InputError& error) {
      // The checks see the welded union of all pieces: name the file when there is one, else
      // the deck, so that the user knows where to look.
      if (!error.where().file.empty()) throw;
      InputLocation where = error.where();
      const auto* files = std::get_if<std::vector<deck::SurfaceSpec>>(&inputs.domain.source);
      where.file = files && files->size() == 1 ? files->front().file.string() : inputs.deck_file.string();
      throw InputError(where, error.message(), error.hint());
    }
  }();
  prepared.ordered.mesh.tag_names = surface.tag_names;
  if (before_remesh) *before_remesh = prepared.ordered.mesh;
  if (inputs.domain.remesh.enabled) return remeshed(inputs, prepared.ordered, space, report);
  return std::move(prepared.ordered);
}

SizingField size_stage(const SizingOptions& options, const SurfaceMesh& ordered, const MeshingSpace& space,
                       StageReport& report) {
  return SizingField::build(ordered, space.clustering, space.regions, options, report);
}

std::vector<Vec3> seed_stage(const SeedOptions& options, const SurfaceMesh& ordered, const SizingField& sizing,
                             StageReport& report) {
  return seed_interior(ordered, sizing, options, report).nodes;
}

TetMesh front_stage(const FrontOptions& options, const SurfaceMesh& ordered, const std::vector<Vec3>& nodes,
                    const SizingField& sizing, StageReport& report) {
  const SpacingFn spacing = [&sizing](const Vec3& p) { return sizing.spacing_at(p); };
  FrontResult result = run_front(ordered, nodes, spacing, options, report);
  if (result.status != FrontStatus::Closed) {
    std::string regions;
    for (const UnclosedRegion& gap : result.unclosed)
      regions += fmt::format("\n  {} faces left within {:.6g} of ({:.9g}, {:.9g}, {:.9g})", gap.faces_left,
                             gap.radius, gap.centre.x, gap.centre.y, gap.centre.z);
    throw MeshingError(fmt::format("the front could not close {} region(s); no mesh was written:{}",
                                   result.unclosed.size(), regions));
  }
  return std::move(result.mesh);
}

}  // namespace tetfront::stages
