// The smooth geometry of a triangulated surface as remesh_surface sees it (remesh.hpp): one
// cubic PN triangle per facet, feature curves along creases and tag boundaries, smooth regions
// between them (detail/bezier_patches.hpp, remesh_features.hpp), and the projection the
// remesher places its nodes with: the closest point on the flat facets of a region (a uniform
// grid), then that facet's patch at the same barycentric weights; along a feature chain, the
// closest point of its input polyline, then the chain's curve at that parameter. Built from the
// same surface and options as a remeshing, it answers with the remesher's own bits.
//
// For callers outside the surface module (the refine stage puts the new boundary points of a
// remeshed domain on this geometry). Cost: O(T log T) to build; a query O(1) expected near the
// surface. Not thread-safe (the locator keeps per-query stamps); deterministic.
#pragma once

#include <cmath>
#include <memory>
#include <optional>

#include "mesh/surface_mesh.hpp"
#include "surface/remesh.hpp"

namespace tetfront {

class SmoothSurface {
 public:
  // `surface`: welded, closed, manifold, oriented (what remesh_surface takes). Of `options`
  // only feature_angle_deg and smooth_geometry matter. Throws InputError like remesh_surface on
  // an open or non-manifold edge.
  SmoothSurface(SurfaceMesh surface, const RemeshOptions& options);
  ~SmoothSurface();
  SmoothSurface(const SmoothSurface&) = delete;
  SmoothSurface& operator=(const SmoothSurface&) = delete;

  const SurfaceMesh& surface() const;

  struct FacetHit {
    Index facet = kNoTriangle;  // the nearest input facet (ties: lowest id)
    Index region = kNoIndex;    // its smooth region
    double distance = HUGE_VAL;
  };
  // The input facet nearest to q, any region.
  FacetHit nearest_facet(const Vec3& q);
  // The point of region `region`'s smooth surface for q (the remesher's projection).
  Vec3 onto_region(Index region, const Vec3& q);
  // The point of the feature curve between regions a and b for q: the chain nearest to q among
  // those whose edges separate a from b (the remesher's projection onto it); nullopt when no
  // feature edge separates them.
  std::optional<Vec3> onto_curve_between(Index region_a, Index region_b, const Vec3& q);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace tetfront
