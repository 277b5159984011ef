#include "pipeline/stages.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "front/front.hpp"
#include "io/read_surface.hpp"
#include "seed/seed_interior.hpp"
#include "sizing/courant.hpp"
#include "surface/prepare.hpp"
#include "surface/shapes.hpp"

namespace tetfront::stages {
namespace {

Vec3 to_vec3(const deck::DeckPoint& p) { return {p[0], p[1], p[2]}; }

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

}  // namespace

SurfaceMesh surface_stage(const deck::Deck& deck, StageReport& report) {
  SurfaceMesh all;
  TagTable tags;
  if (deck.domain.is_coastal()) {
    throw NotImplementedError(
        "stage 'surface': coastal domains (domain.coastal) are not implemented in this version; "
        "give the domain as `surfaces:` files or `shapes:` for now");
  }
  if (deck.domain.is_surfaces()) {
    for (const deck::SurfaceSpec& spec : std::get<std::vector<deck::SurfaceSpec>>(deck.domain.source)) {
      const SurfaceMesh piece = read_surface(spec.file);
      spdlog::debug("surface: {} has {} facets, tag '{}'", spec.file.string(), piece.triangles.size(), spec.tag);
      append_surface(all, piece, tags.id_of(spec.tag));
    }
  } else {
    std::vector<ShapeSpec> shapes;
    for (const deck::ShapeSpec& spec : std::get<std::vector<deck::ShapeSpec>>(deck.domain.source)) {
      ShapeSpec shape;
      shape.spacing = spec.spacing.value_or(deck.sizing.default_spacing.value_or(0.0));
      if (!(shape.spacing > 0.0)) {
        throw InputError(deck.locate(spec.where), "a shape needs a spacing when sizing.default is from_surface",
                         "give sizing.default or the shape's own `spacing`");
      }
      if (const auto* box = std::get_if<deck::BoxShape>(&spec.geometry)) {
        shape.kind = ShapeKind::Box;
        shape.min = to_vec3(box->min);
        shape.max = to_vec3(box->max);
      } else if (const auto* sphere = std::get_if<deck::SphereShape>(&spec.geometry)) {
        shape.kind = ShapeKind::Sphere;
        shape.center = to_vec3(sphere->center);
        shape.radius = sphere->radius;
      } else {
        const auto& cylinder = std::get<deck::CylinderShape>(spec.geometry);
        shape.kind = ShapeKind::Cylinder;
        shape.base = to_vec3(cylinder.base);
        shape.axis = to_vec3(cylinder.axis);
        shape.radius = cylinder.radius;
      }
      shape.tag = tags.id_of(spec.tag);
      shape.name = spec.tag;
      shapes.push_back(shape);
    }
    all = mesh_shapes(shapes, shapes.front().spacing);
  }
  all.tag_names = tags.names();
  add_surface_figures(all, report);
  return all;
}

OrderedSurface order_stage(const deck::Deck& deck, const SurfaceMesh& surface, StageReport& report) {
  SurfaceOptions options;
  options.weld_tolerance_rel = deck.domain.weld_tolerance_rel;
  options.repair.drop_zero_area_facets = deck.domain.drop_zero_area_facets;
  options.repair.max_hole_edges = static_cast<std::size_t>(deck.domain.max_hole_edges);
  options.target_spacing = deck.sizing.default_spacing.value_or(0.0);
  PreparedSurface prepared = [&] {
    try {
      return prepare_surface(surface, options, report);
    } catch (const InputError& error) {
      // The checks see the welded union of all pieces: name the file when there is one, else
      // the deck, so that the user knows where to look.
      if (!error.where().file.empty()) throw;
      InputLocation where = error.where();
      const auto* files = std::get_if<std::vector<deck::SurfaceSpec>>(&deck.domain.source);
      where.file = files && files->size() == 1 ? files->front().file.string() : deck.deck_file.string();
      throw InputError(where, error.message(), error.hint());
    }
  }();
  prepared.ordered.mesh.tag_names = surface.tag_names;
  return std::move(prepared.ordered);
}

SizingField size_stage(const deck::Deck& deck, const SurfaceMesh& ordered, StageReport& report) {
  const deck::SizingOptions& sizing = deck.sizing;
  std::vector<SpacingNode> clustering;
  for (const deck::ClusterNode& node : sizing.clustering) {
    double spacing = 0.0;
    if (const auto* given = std::get_if<double>(&node.control)) {
      spacing = *given;
    } else {
      const auto& courant = std::get<deck::CourantSpec>(node.control);
      if (!courant.depth) {
        throw InputError(deck.locate(node.where), "this Courant clustering node needs its depth h",
                         "give courant.h: only a coastal domain has a bathymetry to take it from");
      }
      spacing = courant_spacing(courant.courant_number, courant.gravity, *courant.depth, courant.time_step_s);
      spdlog::debug("size: Courant node at ({}, {}, {}): dl = sqrt(g h) dt / C = {:.6g}", node.at[0], node.at[1],
                    node.at[2], spacing);
    }
    clustering.push_back({to_vec3(node.at), spacing});
  }
  std::vector<RefinementRegion> regions;
  for (const deck::RefineRegion& refine : sizing.refine) {
    if (const auto* box = std::get_if<deck::RefineBox>(&refine.region)) {
      regions.push_back(RefinementRegion::box(to_vec3(box->min), to_vec3(box->max), refine.spacing));
    } else {
      const auto& sphere = std::get<deck::SphereShape>(refine.region);
      regions.push_back(RefinementRegion::sphere(to_vec3(sphere.center), sphere.radius, refine.spacing));
    }
  }
  SizingOptions options;
  options.interpolation.power = sizing.interpolation.power;
  options.interpolation.points = sizing.interpolation.points;
  options.min_spacing = sizing.min_spacing.value_or(0.0);
  options.max_spacing = sizing.max_spacing.value_or(0.0);
  // The coarse pass of section 3.1: the deck's interval, else the size stage's own choice.
  if (deck.seeding.coarse_interval) options.coarse_interval = *deck.seeding.coarse_interval;
  return SizingField::build(ordered, clustering, regions, options, report);
}

std::vector<Vec3> seed_stage(const deck::Deck& deck, const SurfaceMesh& ordered, const SizingField& sizing,
                             StageReport& report) {
  SeedOptions options;
  options.interval = deck.seeding.interval.value_or(0.0);
  options.boundary_clearance = deck.seeding.boundary_clearance;
  options.random_seed = deck.seed;
  return seed_interior(ordered, sizing, options, report).nodes;
}

TetMesh front_stage(const deck::Deck& deck, const SurfaceMesh& ordered, const std::vector<Vec3>& nodes,
                    const SizingField& sizing, StageReport& report) {
  FrontOptions options;
  options.max_candidates_checked = deck.front.max_candidates;
  options.max_deferrals = deck.front.max_deferrals;
  options.defer_gamma = deck.front.defer_below_quality;
  options.gap_regeneration_attempts = deck.front.regeneration_attempts;
  options.allow_steiner = deck.front.allow_steiner;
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
