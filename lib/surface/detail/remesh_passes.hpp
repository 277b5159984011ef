// The passes of the isotropic remesher (remesh.hpp): split, collapse, valence flips, angle flips
// and tangential smoothing with projection onto the Bezier surface, each guarded against
// fold-over and slivers. One pass visits the elements in increasing id; elements created during
// the pass are appended and visited by the same pass where that makes sense (splits).
#pragma once

#include "surface/detail/bezier_patches.hpp"
#include "surface/detail/remesh_locator.hpp"
#include "surface/detail/remesh_mesh.hpp"
#include "surface/remesh.hpp"

namespace tetfront::detail {

struct RemeshContext {
  RemeshMesh& mesh;
  RemeshLocator& locator;
  const BezierSurface& surface;
  const SurfaceSpacing& spacing;
  double cos_max_normal_change;  // cos(max_normal_change_deg)
  RemeshReport& report;
  const SurfaceFeatures& features;
  const ExactSurface& exact;  // the caller's exact geometry; empty callbacks: the Bezier surface
  bool keep_normal_z_sign = false;  // RemeshOptions::keep_normal_z_sign

  // The spacing at a point; throws InputError when it is not finite and > 0.
  double spacing_at(const Vec3& p) const;
  double target_length(Index a, Index b) const { return spacing_at(0.5 * (mesh.position[a] + mesh.position[b])); }
  // The point of the smooth surface of `region` nearest (through the flat facets) to q; with
  // exact.onto_surface, the exact surface's point for the input facet found.
  Vec3 project_to_region(Index region, const Vec3& q) const;
  // The point of feature chain `chain` nearest (through the input polyline) to q; with
  // exact.onto_feature, the exact curve's point for the two facets of the input edge found.
  Vec3 project_to_chain(Index chain, const Vec3& q) const;
};

// Splits every edge longer than 4/3 of its target (repeatedly, so long edges are cut at once).
void split_long_edges(RemeshContext& ctx);
// Collapses edges shorter than 4/5 of their target where the rules of remesh.hpp allow it.
void collapse_short_edges(RemeshContext& ctx);
// Flips non-feature edges that lower the valence excess sum |valence - 6| of their four vertices.
void flip_for_valence(RemeshContext& ctx);
// Flips non-feature edges whose two opposite angles sum above pi when the flip raises the smaller
// angle of the pair of triangles; repeated until none (at most `max_passes`). Returns the count.
std::size_t flip_for_angles(RemeshContext& ctx, int max_passes);
// Repairs facets whose smallest angle is under `min_angle_deg`, in face id order: first each
// movable corner is moved (tangentially, or along its feature line) by a compass search that
// raises the smallest angle around it; if the
// facet is still bad, the collapse of one of its edges (either direction, under
// collapse_short_edges' rules except the shortness) that raises the smallest angle around the
// two ends most. Only changes that raise the local minimum are made. Returns their number.
std::size_t improve_small_angles(RemeshContext& ctx, double min_angle_deg);
// Moves every movable vertex toward the area-weighted centroid of its ring, tangentially (along
// its feature line for feature vertices), then onto the Bezier surface.
void smooth_tangentially(RemeshContext& ctx);

}  // namespace tetfront::detail
