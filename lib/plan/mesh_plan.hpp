// mesh_plan: the plan-view (2D) triangulation of a PlanDomain, the first step of the coastal
// builder (which lifts it to the free surface and the seabed and builds walls on its
// boundary loops).
//
// Steps:
//   1. discretize every ring (plan/discretize.hpp); if two discretized rings (or one with
//      itself) meet - a chord cutting across a narrow channel - the input vertices of the
//      chains involved become corners and those chains are discretized again (at most until
//      the discretized rings follow the input polylines exactly, which are disjoint);
//   2. per region, the 2D advancing front (detail/advancing_front_2d.hpp) from its loops;
//   3. per region, edge swaps raising the smallest angle and smoothing of the interior nodes
//      that never inverts a triangle (detail/improve_2d.hpp);
//   4. the regions' points, triangles and loops concatenated in region order.
// The boundary nodes are never moved nor added to after step 1: the walls share them. The
// result is deterministic (no unordered iteration reaches it).
// Cost: O(n log n) for n triangles (heap + sorts), O(n) expected for the grids.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "core/stage_report.hpp"
#include "mesh/ids.hpp"
#include "plan/discretize.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan {

struct PlanMeshOptions {
  double corner_angle_deg = 30.0;  // boundary vertices turning by more than this are kept [0, 180]
  int smoothing_passes = 4;        // rounds of (swaps, one smoothing pass); 0 = swaps only
  double min_distance_ratio = 0.55;  // apex distance from the base edge's ends, x its length:
  double max_distance_ratio = 2.0;   //   clamp range of the spacing
  double node_exclusion = 0.7;     // a new node keeps this x the local spacing from every node
  double edge_exclusion = 0.45;    // and this x the local spacing from every front edge
  int max_attempts = 3;            // tries of a front edge before the fallback closes it
};

// One boundary ring as meshed: nodes in ring order (outer counter-clockwise, hole clockwise,
// the water on the left), segment k from nodes[k] to nodes[(k + 1) % n] with segment_tags[k].
struct BoundaryLoop {
  std::vector<Index> nodes;
  std::vector<Tag> segment_tags;
  bool outer = true;
  std::size_t region = 0;   // index into PlanDomain::regions
  std::size_t ring = 0;     // 0 = the region's outer ring, k >= 1 = its hole k - 1
};

struct PlanMesh {
  std::vector<Vec2> points;
  std::vector<std::array<Index, 3>> triangles;  // counter-clockwise
  std::vector<std::size_t> triangle_region;     // per triangle: its region
  std::vector<BoundaryLoop> loops;              // per region: outer loop, then its holes
  std::map<Tag, std::string> tag_names;
};

// Throws InputError (file "spacing") for a non-positive spacing; MeshingError if the
// discretized boundary cannot be made disjoint (rings closer than rounding).
// Report figures: "plan nodes", "plan triangles", "boundary nodes", "loops", "min angle deg",
// "min angle away from sharp corners deg", "edges within 1.5 of spacing" (fraction),
// "triangles at sharp corners", "fallback triangles", "deferred edges", "boundary chains
// re-discretized", "swaps", "smoothing moves", "plan_forced_corners" (boundary nodes whose
// water-side angle is under 50 deg with a triangle under 25 deg: the outline forces it; each
// named in a note with its position and angles, the first 20) and
// "plan_forced_corner_min_angle_deg" (when there is one), "front seconds", "improve seconds",
// "seconds" (all of mesh_plan, quality figures included).
PlanMesh mesh_plan(const PlanDomain& domain, const PlanSpacing& spacing, const PlanMeshOptions& options,
                   StageReport& report);

// A plan edge to mesh finer: its midpoint and length.
struct EdgeToRefine {
  Vec2 mid;
  double length = 0.0;
};

// `spacing` made 30 % finer at each edge's midpoint, tapering to none at 1.5 edge lengths from
// it: the spacing of mesh_plan's second plan at thin boundary triangles, and of the coastal
// stage's second plan at wall strips under 25 deg (pipeline/coastal_stage.hpp). O(edges) per
// query: for a few edges only.
PlanSpacing finer_near_edges(PlanSpacing spacing, std::vector<EdgeToRefine> edges);

}  // namespace tetfront::plan
