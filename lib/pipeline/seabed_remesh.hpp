// The seabed of a coastal surface remeshed in the meshing space (deck: domain.coastal.
// remesh_seabed), so that its triangles are well shaped where the volume is meshed.
//
// Why: build_coastal_surface lifts the plan triangles onto the bed, and the volume is meshed
// with z x S. A plan triangle of size s on a bed of slope m (in the stretched space) is
// stretched by sqrt(1 + m^2) across the slope; islands that fall 17 m within a 20 m cell at
// S = 4 (m ~ 3.4) left 10.8 deg triangles on the archipelago deck. No isotropic plan fixes that.
//
// Algorithm: the surface is stretched (z x S, exact: S is a power of two), the seabed facets
// (build_coastal_surface's bottom facets, identified by their place in its output, not by tag:
// a wall segment may share the bottom's tag) get a tag of their own, and surface::remesh_surface
// remeshes only them (RemeshRegion by that tag), keeping every other facet bit for bit and the
// border edges with the walls, at the plan's spacing evaluated at the stretched point. Nodes are
// placed by an exact projector (RemeshOptions::exact): vertical, (x, y) kept and
// z = S x seabed.z(x, y), the very function the build puts its seabed nodes on
// (coastal/seabed.hpp), so that every node lies exactly where the build would have put a
// seabed node at its (x, y). Vertical rather than closest-point: the bed is a height field,
// vertical projection is exact, O(1), deterministic and never leaves the bed's domain of
// definition; the remesher's moves are tangential and short (within a spacing), so the vertical
// step is small where the bed is not a cliff, and the remesher's normal guard refuses a node
// that would fold a triangle. The feature angle is high (see SeabedRemeshOptions): with an
// exact projector the bed needs no creases to keep its shape, and on a steep bed the
// "creases" between sampled facets are artefacts of the sampling, which would pin the nodes to
// the old plan edges. The result is mapped back to true coordinates (divided by S, exact) and
// its seabed nodes get z = seabed.z(x, y) afresh (the same value).
//
// Height field: the remesher runs with keep_normal_z_sign, so no facet tips past the vertical
// on a cliff (an overhanging chord: 1 on the river, 9 on the archipelago without it).
// Check: the exact intersection test (check.hpp) decides whether the surface crosses itself;
// if so the remeshing is run again with a stricter guard.
// Keep the better of the two, per region: the lifted seabed is cut into regions (patches of
// about region_facets facets grown over shared edges, never across water bodies); each facet
// of the remeshed seabed belongs to the region whose lifted facet holds its centroid in plan.
// A region whose remeshed facets have a smaller minimum angle than its lifted facets, or fold
// the bed sharper than its lifted facets and min_fold_angle_deg, or that holds a facet of a
// crossing pair (after both guards), keeps its lifted facets: they get a
// tag of their own, so that the next round's remesher copies them bit for bit and keeps their
// border edges (the seams conform), and the other regions are remeshed again. The kept set
// only grows; after max_rounds rounds, or when every region is kept, the lifted plan is kept
// whole, with a warning. So the bed's minimum angle is never below the lifted plan's, region
// by region.
// Cost: that of the remesher on the whole surface (analysis and locator over all facets, the
// passes over the seabed only), O(F) per iteration, plus one intersection test per attempt,
// per round (rounds: 1 when no region is worse, 2-3 on the example decks otherwise):
// 0.4 s for the bay's 18.8k facets, 1.2 s for the archipelago's 52k (Release).
// Limits: the walls' bottom edges are kept, so the seabed triangles along the shore keep the
// border's edges (the wall slope limit keeps those near the spacing); the bed between nodes is
// still the chord of the bilinear bathymetry.
#pragma once

#include <cstddef>

#include "coastal/seabed.hpp"
#include "core/stage_report.hpp"
#include "mesh/surface_mesh.hpp"
#include "surface/remesh.hpp"

namespace tetfront::stages {

struct SeabedRemeshOptions {
  // The meshing space's z factor; a power of two (exact_vertical_scale), so that stretching and
  // mapping back are exact.
  double vertical_scale = 1.0;
  // Dihedral angle above which an edge between seabed facets is a crease the remesher keeps.
  // The bed is a height field placed exactly by the projector: creases are sampling artefacts.
  // 80 deg keeps only a real step (a fall steeper than ~80 deg against its neighbour); lower
  // values pinned nodes to the old plan edges along the islands' shelves. (0, 180).
  double feature_angle_deg = 80.0;
  // The remesher's small-angle clean-up target (RemeshOptions::min_angle_target_deg), [0, 35].
  double min_angle_target_deg = 30.0;
  // The remesher's fold guard (RemeshOptions::max_normal_change_deg) of the second attempt,
  // when the first (the remesher's default, 60) makes the surface cross itself. (0, 90].
  double retry_normal_change_deg = 30.0;
  // Regions of the seabed for the keep-better rule: patches of about this many lifted facets,
  // grown over shared edges within a water body. >= 1.
  std::size_t region_facets = 128;
  // Rounds of (remesh the regions not kept, keep those worse than lifted) before every region
  // still open is kept too. >= 1.
  int max_rounds = 6;
  // A region is worse remeshed when it folds the bed sharper than this and than its lifted
  // facets: at an edge of its facets (with another seabed facet or a wall), 180 minus the
  // angle between the two normals, in the meshing space. A fold bounds every tet's dihedral at
  // that edge: on the Cyclades at z x 32 a remeshed curtain of near-vertical facets met at
  // 0.018 deg and left a 0.015 deg sliver. 20 deg keeps it clear of the 10 deg sliver bound.
  // [0, 180).
  double min_fold_angle_deg = 20.0;
};

struct SeabedRemeshFigures {
  std::size_t facets_in = 0, facets_out = 0;
  double min_angle_deg_before = 180.0, min_angle_deg_after = 180.0;  // seabed, meshing space
  // The seabed's distinct edges within [1/1.5, 1.5] x the spacing at their midpoint (meshing
  // space), before and after.
  double edges_within_1_5_before = 0.0, edges_within_1_5 = 0.0;
  // The whole surface's distinct edges within [1/1.5, 1.5] x the spacing at their midpoint
  // (meshing space), before and after.
  double surface_edges_within_1_5_before = 0.0, surface_edges_within_1_5 = 0.0;
  std::size_t creases = 0;        // edges between two input seabed facets over feature_angle_deg
  std::size_t rejected_operations = 0;  // refused by the remesher's guards (last attempt)
  // The remesher's guard refusals (last attempt, RemeshReport::guard_refusals_*): triangles that
  // would tip past the vertical (keep_normal_z_sign) and that would turn past the fold guard.
  // On a bed that is a cliff in the meshing space the first dominate.
  std::size_t height_field_refusals = 0, fold_refusals = 0;
  std::size_t attempts = 0;             // remesher runs: 1, or 2 when the first folded
  // Seabed facets not clockwise in plan (last attempt): chords of a steep bed tipped past the
  // vertical. The remesher's keep_normal_z_sign guard refuses them, so this is 0 unless the
  // input plan itself had one.
  std::size_t folds = 0;
  std::size_t crossing_pairs = 0;       // facet pairs that cross (last attempt; 0 when accepted)
  // The input seabed is returned: both attempts crossed, or the remeshed seabed's minimum angle
  // (remeshed_min_angle_deg) was below the lifted plan's (the remesh never makes it worse).
  bool kept_plan = false;             // every region kept (the input surface is returned)
  bool kept_plan_for_angle = false;   // ... for the angle rule, not a crossing
  // Smallest angle of the remeshed seabed in the regions it was kept (180 when none).
  double remeshed_min_angle_deg = 0.0;
  // Smallest angle the remesh reached in the regions kept as lifted (180 when none): how
  // much worse the refused remesh was.
  double refused_min_angle_deg = 180.0;
  std::size_t regions = 0, regions_kept = 0, regions_kept_for_crossing = 0;
  std::size_t regions_kept_for_fold = 0;  // kept for min_fold_angle_deg alone
  // The sharpest fold at an edge of a seabed facet (see min_fold_angle_deg), meshing space.
  double sharpest_fold_deg_before = 180.0, sharpest_fold_deg_after = 180.0;
  std::size_t facets_kept = 0;        // lifted facets in the kept regions
  std::size_t water_bodies = 0;       // connected components of the seabed
  std::size_t water_bodies_kept = 0;      // ... every region of which was kept as lifted
  std::size_t water_bodies_remeshed = 0;  // ... none of which was
  std::size_t rounds = 0;             // remesh rounds (each of one or two attempts)
};

// The seabed facets are surface.triangles[first_facet, first_facet + facet_count) (the
// bottom block of build_coastal_surface, built on `seabed`); `surface` in true coordinates, welded, closed,
// oriented. `spacing` is the target edge length at a point of the meshing space. Returns the
// surface in true coordinates with the seabed remeshed (tagged `bottom_tag`) and every other
// facet and node unchanged; the output order is the remesher's (kept facets in their order).
// Figures go to `report` with the prefix "seabed_remesh_" (regions, regions_kept,
// regions_kept_for_crossing, facets_kept, water_bodies, water_bodies_kept (every region kept),
// water_bodies_remeshed (none kept), rounds, height_field_refusals, fold_refusals,
// refused_min_angle_deg), and a note per region kept for its angle (its water body,
// centre and the two minima; the first 20). When every region is kept, the input surface is
// returned unchanged, with a warning (figure seabed_remesh_kept_plan). Throws InternalError (core/error.hpp) when vertical_scale is not a
// power of two or the facet range is out of the surface, InputError for bad remesher options.
SurfaceMesh remesh_seabed(const SurfaceMesh& surface, std::size_t first_facet, std::size_t facet_count,
                          Tag bottom_tag, const coastal::Seabed& seabed, const SurfaceSpacing& spacing,
                          const SeabedRemeshOptions& options, StageReport& report,
                          SeabedRemeshFigures* figures = nullptr);

}  // namespace tetfront::stages
