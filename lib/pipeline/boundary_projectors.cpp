#include "pipeline/boundary_projectors.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "coastal/build_coastal.hpp"
#include "pipeline/seabed_remesh.hpp"
#include "pipeline/stage_options.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"
#include "surface/exact_shape.hpp"
#include "surface/smooth_surface.hpp"

namespace tetfront::stages {
namespace {

using refine::BoundaryFaceView;

// The mesh's tag named `name`; `fallback` when the mesh has no names at all; 0 when it has names
// but not this one (no tag of the mesh).
Tag mesh_tag(const TagNames& mesh_tags, const std::string& name, Tag fallback) {
  if (mesh_tags.empty()) return fallback;
  for (const auto& [tag, known] : mesh_tags)
    if (known == name) return tag;
  return 0;
}

// Analytic shapes: see boundary_projectors.hpp.
class ShapeProjector final : public refine::BoundaryProjector {
 public:
  ShapeProjector(std::vector<ExactShape> shapes, double scale) : shapes_(std::move(shapes)), scale_(scale) {}

  std::optional<Vec3> onto_surface(Tag, const Vec3& p, std::span<const BoundaryFaceView> faces) override {
    const Vec3 q = stretch_z(p, 1.0 / scale_);  // exact: a power of two
    const ExactShape* shape = &shapes_.front();
    double nearest = shape->distance_to_surface(q);
    for (const ExactShape& s : shapes_) {
      const double d = s.distance_to_surface(q);
      if (d < nearest) nearest = d, shape = &s;
    }
    std::vector<int> pieces;
    for (const BoundaryFaceView& f : faces) {
      const int piece = shape->piece_of(stretch_z(f.corners[0], 1.0 / scale_), stretch_z(f.corners[1], 1.0 / scale_),
                                        stretch_z(f.corners[2], 1.0 / scale_));
      if (std::find(pieces.begin(), pieces.end(), piece) == pieces.end()) pieces.push_back(piece);
    }
    std::optional<Vec3> on;
    if (pieces.size() == 1) on = shape->onto_piece(pieces[0], q);
    else if (pieces.size() == 2) on = shape->onto_curve(pieces[0], pieces[1], q);
    if (!on) return std::nullopt;
    return stretch_z(*on, scale_);
  }

 private:
  std::vector<ExactShape> shapes_;
  double scale_;
};

// The coastal seabed: see boundary_projectors.hpp.
class SeabedProjector final : public refine::BoundaryProjector {
 public:
  // A face whose outward normal has |n_z| under this fraction of |n| is a wall, not the bed.
  static constexpr double kWallNormalZ = 1e-3;

  SeabedProjector(std::shared_ptr<const coastal::Seabed> seabed, double scale)
      : seabed_(std::move(seabed)), scale_(scale) {}

  std::optional<Vec3> onto_surface(Tag, const Vec3& p, std::span<const BoundaryFaceView> faces) override {
    for (const BoundaryFaceView& f : faces) {
      const Vec3 n = cross(f.corners[1] - f.corners[0], f.corners[2] - f.corners[0]);
      if (!(n.z < -kWallNormalZ * norm(n))) return std::nullopt;  // a wall (or an overhang)
    }
    return Vec3{p.x, p.y, scale_ * seabed_->z(p.x, p.y)};
  }

 private:
  std::shared_ptr<const coastal::Seabed> seabed_;
  double scale_;
};

// A remeshed surface's smooth geometry: see boundary_projectors.hpp.
class RemeshProjector final : public refine::BoundaryProjector {
 public:
  RemeshProjector(const SurfaceMesh& surface, const RemeshOptions& options, std::optional<Box3> within)
      : smooth_(surface, options), within_(within) {}

  std::optional<Vec3> onto_surface(Tag, const Vec3& p, std::span<const BoundaryFaceView> faces) override {
    return place(p, faces);
  }
  std::optional<Vec3> onto_border(const Vec3& p, std::span<const BoundaryFaceView> faces) override {
    return place(p, faces);  // tag boundaries are feature curves of the smooth geometry
  }

 private:
  std::optional<Vec3> place(const Vec3& p, std::span<const BoundaryFaceView> faces) {
    std::vector<Index> regions;
    for (const BoundaryFaceView& f : faces) {
      const SmoothSurface::FacetHit hit = smooth_.nearest_facet((f.corners[0] + f.corners[1] + f.corners[2]) / 3.0);
      if (hit.facet == kNoTriangle || !remeshed(hit.facet)) return std::nullopt;
      if (std::find(regions.begin(), regions.end(), hit.region) == regions.end()) regions.push_back(hit.region);
    }
    if (regions.size() == 1) return smooth_.onto_region(regions[0], p);
    if (regions.size() == 2) return smooth_.onto_curve_between(regions[0], regions[1], p);
    return std::nullopt;
  }

  // Whether the remesher worked on input facet f (remesh.hpp's RemeshRegion: centroid in the
  // box, inclusive), rather than keeping it as given.
  bool remeshed(Index f) const {
    if (!within_) return true;
    const auto [a, b, c] = smooth_.surface().corners(f);
    const Vec3 m = (a + b + c) / 3.0;
    const Box3& box = *within_;
    return m.x >= box.lo.x && m.x <= box.hi.x && m.y >= box.lo.y && m.y <= box.hi.y && m.z >= box.lo.z &&
           m.z <= box.hi.z;
  }

  SmoothSurface smooth_;
  std::optional<Box3> within_;
};

}  // namespace

refine::BoundaryProjectors boundary_projectors(const deck::Deck& deck, const MeshingSpace& space,
                                               const TagNames& mesh_tags, const SurfaceMesh* before_remesh,
                                               std::shared_ptr<const coastal::Seabed> seabed) {
  refine::BoundaryProjectors projectors;
  if (deck.domain.is_shapes()) {
    const std::vector<ShapeSpec> shapes = deck_shapes(domain_inputs(deck));
    std::map<Tag, std::vector<ExactShape>> per_tag;
    for (const ShapeSpec& shape : shapes) {
      const Tag tag = mesh_tag(mesh_tags, shape.name, shape.tag);
      if (tag != 0) per_tag[tag].emplace_back(shape);
    }
    for (auto& [tag, list] : per_tag) projectors[tag] = std::make_shared<ShapeProjector>(std::move(list), space.scale);
  } else if (deck.domain.is_coastal()) {
    const auto& coastal = std::get<deck::CoastalOptions>(deck.domain.source);
    const Tag tag = mesh_tag(mesh_tags, coastal.bottom_tag, tetfront::coastal::kBottomTag);
    if (tag != 0 && seabed) projectors[tag] = std::make_shared<SeabedProjector>(std::move(seabed), space.scale);
  } else if (deck.domain.remesh.enabled && before_remesh) {
    auto projector = std::make_shared<RemeshProjector>(*before_remesh, remesh_options(deck), space.remesh_within);
    std::vector<Tag> tags = before_remesh->tags;
    std::sort(tags.begin(), tags.end());
    tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
    for (const Tag t : tags) {
      const Tag tag = mesh_tag(mesh_tags, tag_name(before_remesh->tag_names, t), t);
      if (tag != 0) projectors[tag] = projector;
    }
  }
  return projectors;
}

refine::BoundaryProjectors boundary_projectors_from_deck(const deck::Deck& deck, double scale, const TagNames& mesh_tags) {
  const bool shapes = deck.domain.is_shapes() && !std::get<std::vector<deck::ShapeItem>>(deck.domain.source).empty();
  const bool remesh = deck.domain.is_surfaces() && deck.domain.remesh.enabled;
  if (!shapes && !remesh && !deck.domain.is_coastal()) return {};
  const MeshingSpace space = meshing_space(deck, scale);
  DomainInputs inputs = domain_inputs(deck);
  StageReport ignored;
  if (deck.domain.is_coastal()) {
    // The bed is the bathymetry lifted where the plan's walls were shortened (coastal/seabed.hpp):
    // the run's surface stage builds it; its seabed remesh does not change it and is skipped.
    std::get<deck::CoastalOptions>(inputs.domain.source).remesh_seabed = false;
    return boundary_projectors(deck, space, mesh_tags, nullptr, surface_stage(inputs, space, ignored).seabed);
  }
  if (!remesh) return boundary_projectors(deck, space, mesh_tags, nullptr);
  // The run's surface and order stages up to the remeshing, for its input surface.
  const DomainSurface surface = surface_stage(inputs, space, ignored);
  inputs.domain.remesh.enabled = false;
  SurfaceMesh before_remesh;
  order_stage(inputs, stretch_z(surface.surface, scale), space, ignored, &before_remesh);
  return boundary_projectors(deck, space, mesh_tags, &before_remesh);
}

}  // namespace tetfront::stages
