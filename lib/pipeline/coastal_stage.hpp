// The surface stage of a coastal domain (deck: domain.coastal): bathymetry -> outline (a file,
// or the shoreline contour of the bathymetry) -> rings arranged into water bodies with islands
// -> plan triangulation at the deck's spacing (2D advancing front) -> free surface, seabed and
// walls (coastal/build_coastal.hpp), in true coordinates.
#pragma once

#include <memory>

#include "coastal/bathymetry.hpp"
#include "coastal/georeference.hpp"
#include "coastal/seabed.hpp"
#include "core/stage_report.hpp"
#include "deck/deck.hpp"
#include "pipeline/meshing_space.hpp"
#include "plan/narrow_passages.hpp"
#include "pipeline/stage_options.hpp"
#include "mesh/surface_mesh.hpp"
#include "sizing/sizing_field.hpp"
#include "sizing/spacing_cap.hpp"

namespace tetfront::stages {

// The deck's bathymetry, read with its sign convention, in the file's CRS.
coastal::Bathymetry read_deck_bathymetry(const deck::CoastalOptions& coastal);

// What coastal/georeference.hpp needs of a coastal deck: domain.coastal.crs, where it and the
// coastal section are, the deck's units.
coastal::CrsRequest crs_request(const deck::Deck& deck);

// The spacing of a coastal surface (the plan, and the layers of its walls), in the meshing space
// (z x vertical_scale): the deck's field on the free surface (spacing_without_surface), capped
// by the depth limit (depth_spacing_cap: ratio x depth x vertical_scale, graded by
// sizing.growth) and, exactly at every point, by ratio x water_depth(x, y) x vertical_scale
// itself (the raster's bilinear lookup alone would overshoot at the shoreline, between a dry
// and a wet cell centre); never below sizing.min, the user's explicit floor. Logs a warning
// when that floor is above the depth limit at min_depth (the walls then keep thin triangles).
class CoastalSpacing {
 public:
  // `space` holds the deck's bathymetry.
  CoastalSpacing(const DomainInputs& inputs, const MeshingSpace& space);

  // The spacing at p (meshing space): > 0, finite.
  double at(const Vec3& p) const;
  // A lower bound of at() over the grid (tight: the field's minimum or the cap at min_depth).
  double minimum() const;
  bool depth_limited() const { return !cap_.empty(); }
  // The depth limit alone at (x, y), before sizing.min; +inf when there is none.
  double depth_limit(double x, double y) const;
  const SizingField& field() const { return field_; }
  const SpacingCap& cap() const { return cap_; }
  // Narrow passages (plan/narrow_passages.hpp): from now on at() is also at most the passages'
  // limit, which may go below sizing.min (two elements across a channel narrower than it).
  void limit_passages(plan::PassageLimit limit) { passages_ = std::move(limit); }

 private:
  const coastal::Bathymetry* bathymetry_;
  SizingField field_;
  SpacingCap cap_;
  plan::PassageLimit passages_;
  double ratio_ = 0.0, scale_ = 1.0, floor_ = 0.0, free_surface_ = 0.0, min_depth_ = 1.0;
};

// The closed surface of the sea. The plan is sized by the deck's spacing rules evaluated on the
// free surface in the meshing space (z x vertical_scale): the clustering nodes (Courant ones
// take h from the bathymetry) interpolated by inverse powers together with the default spacing
// at the four corners of the bathymetry grid, then the refinement regions and the clamps, then
// the depth limit (CoastalSpacing). The walls' layers take the same spacing. The seabed returned
// is the bed every seabed node lies on (coastal/seabed.hpp), for the refine stage's projector.
struct CoastalSurface {
  SurfaceMesh surface;  // true coordinates
  std::shared_ptr<const coastal::Seabed> seabed;
};
CoastalSurface coastal_surface(const DomainInputs& inputs, const MeshingSpace& space, StageReport& report);

}  // namespace tetfront::stages
