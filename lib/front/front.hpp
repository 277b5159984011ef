// Stage `front`: tetrahedrization of a closed, outward-oriented surface and a set of interior
// nodes by an advancing front (Chan & Anastasiou, section 4 of the paper) whose fourth point is
// the Delaunay choice, with closure by local regeneration and, as the last resort, Steiner
// points.
//
// Algorithm (details in the detail/ headers):
//   1. The front starts as the input facets, each oriented so that the tetrahedron to build lies
//      on its inner side: for a face (c1, c2, c3) whose right-hand normal points out of the
//      material, the fourth point P must satisfy orient3d(c1, c2, c3, P) == Negative.
//   2. Faces are taken block by block (8 x 8 x 8 cells of the grid, blocks in Morton order),
//      within a block by size class (area in octaves, smaller first), then creation order;
//      deferred faces wait behind every fresh one (detail/front_state.hpp).
//   3. Candidates P are the front nodes and unused interior nodes in a ball of radius
//      search_radius_factor x max(e, h) (e the face's mean edge, h the spacing at its centroid)
//      centred 0.2 L inside the face, L = (e + h) / 2. The pick is the Delaunay one (no other
//      node in its sphere through the face, exact insphere); the ball is widened until it holds
//      that sphere, so the choice is Delaunay among all nodes. Picks get the exact validity
//      checks in turn (P strictly on the inner side, no node in the closed tet, no
//      non-conforming contact with nearby front faces), at most max_candidates_checked per
//      ball; the first valid one is taken (detail/advance.hpp).
//   4. Its quality gamma = rho0 rho1 rho2 rho3 (detail/shape.hpp) decides deferral: below
//      defer_gamma (halved per deferral) the face is re-queued, at most max_deferrals times;
//      a face without a valid candidate after them is parked for closure.
//   5. The front is updated by the paper's four rules through a hash table keyed by the sorted
//      vertex triple: a new face that is already on the front (opposite orientation) closes it.
//   6. Parked faces form gaps: tets near a gap are dug out and re-advanced, then Steiner points
//      fan the gap's pocket (whole, grown to a star-shaped cavity, or in part). Digs are capped
//      in radius and in total (regeneration_budget), so closure's cost is bounded; a gap left
//      comes back Unclosed (detail/closure.hpp).
//
// Cost: O(n) expected for n tets on a mesh whose interior nodes follow the spacing; memory flat
// arrays with 32-bit ids, face slots reused (figure bytes_per_tet). Measurements: docs/front.md.
// Limits: the grids use one cell size, so a spacing varying by more than ~100x over the domain
// costs time (not correctness); interior nodes are never moved (Steiner points instead of the
// paper's perturbation).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/stage_report.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront {

// Target edge length at a point, in model units (> 0).
using SpacingFn = std::function<double(const Vec3&)>;

struct FrontOptions {
  // Radius of the first candidate ball around the point where a regular tet on the face would
  // have its circumcentre (0.2 L inside the face's centroid, L = (mean edge + spacing) / 2), as
  // a multiple of max(mean edge, spacing at the centroid). Unit: 1. Default 1.0 (measured
  // fastest, docs/front.md), range [0.5, 10]. The ball is widened to hold the sphere of the
  // chosen tet, so that the choice is the Delaunay one among all nodes: this sets speed, not
  // the result (up to the cap below).
  double search_radius_factor = 1.0;
  // The ball may grow to search_radius_factor * 2^search_radius_growths * L, for the Delaunay
  // test above and for a face with no valid candidate before it is deferred. Default 3, range
  // [0, 6].
  int search_radius_growths = 3;
  // At most this many candidates (Delaunay choice first, then the next Delaunay choice among
  // those left) get the exact validity checks per ball. Default 64, range [1, 4096].
  int max_candidates_checked = 64;
  // A face whose best valid gamma is below this is deferred (tried again later, when the
  // front around it has moved); the threshold halves with each deferral of the face. gamma is
  // a product of four radius ratios: 0.2 ~ rho 0.67 each (good BCC-like tets score 0.3-0.6).
  // Default 0.2, range [0, 1]; 0 disables deferral for quality.
  double defer_gamma = 0.2;
  // Deferrals per face before it takes any valid candidate, or, without one, is handed to gap
  // closure. Default 3, range [0, 50].
  int max_deferrals = 3;
  // Local regeneration attempts (dig out a ball of tets, re-advance) per gap before a Steiner
  // point is used. Default 3, range [0, 20].
  int gap_regeneration_attempts = 3;
  // Ball radius growth per regeneration or Steiner attempt. Unit: 1. Default 1.6, range
  // (1, 4].
  double cavity_growth_factor = 1.6;
  // Steiner-point attempts (each one digs a bigger ball) per gap. Default 6, range [0, 30].
  int steiner_attempts = 6;
  // Cap of the cavity ball radius of every dig, as a multiple of the spacing h at the gap
  // (the first ball, which must hold the gap face, may exceed it). Unit: 1. Default 4, range
  // [1, 64]. Digs never grow past it: the re-advance of a bigger ball does the same Delaunay
  // work again.
  double max_cavity_radius_factor = 4.0;
  // Budget of the whole closure: at most max(4096, this x the tets of the ordinary front)
  // tets are dug out over all gaps. Past it no more digging; the gaps left get a Steiner point
  // in their pocket as it stands, or are returned Unclosed. Unit: 1. Default 0.25, range
  // [0, 10]. Bounds closure's cost to about that many re-advanced tets.
  double regeneration_budget = 0.25;
  // Budget of closure's work: the candidates it gives the exact checks (what re-advances and
  // fans cost), at most max(closure_min_work, this x those of the ordinary front). Past it
  // closure stops at once and every gap left is returned Unclosed: a closure that cannot close
  // does not run on (a reservoir stretched x 128 checked 40 times the front's candidates in
  // 50 s and still failed; now it stops after 7 s). Unit: 1. Default 1, range [0, 100].
  double closure_work_factor = 1.0;
  // The least work closure may do whatever the ordinary front's, a few seconds: a small mesh
  // with hard gaps still gets its regenerations and fans (the hardest jagged slab of the front
  // tests needs 637,000, 37 x its front's). Unit: candidates. Default 1,000,000, range >= 0.
  std::size_t closure_min_work = 1000000;
  // Budget of the ordinary front's work: the candidates it gives the exact checks, at most
  // max(front_min_work, this x the tets it is expected to make (6 per interior node plus one
  // per surface facet, or the tets made when more)). Past it the front stops, closure is not
  // tried, and every face left is returned Unclosed. A front that fills its domain checks
  // 1.1-1.6 candidates per tet on every example deck; one on needle triangles (a seabed that
  // is a cliff in the meshing space) checked over 100 per tet and ran for minutes before
  // failing anyway. Unit: 1 (candidates per tet). Default 20, range [1, 1000].
  double front_work_factor = 20.0;
  // The least work the ordinary front may do before that budget applies. Unit: candidates.
  // Default 1,000,000, range >= 0.
  std::size_t front_min_work = 1000000;
  // Allow Steiner points at all; without them a gap that regeneration cannot close is
  // returned as Unclosed. Default true.
  bool allow_steiner = true;
};

enum class FrontStatus { Closed, Unclosed };

// A part of the domain the front could not fill.
struct UnclosedRegion {
  Vec3 centre;             // centroid of the remaining faces
  double radius = 0.0;     // distance from the centre to the farthest of their vertices
  std::size_t faces_left = 0;
};

struct FrontResult {
  FrontStatus status = FrontStatus::Closed;
  // The tetrahedra. Points: the surface points used by facets (in their order), then the
  // interior nodes used (in their order), then Steiner points. Tets positively oriented.
  // Boundary: exactly the input facets with their tags. tet_regions: 1, 2, ... per connected
  // body, numbered by the body's lowest facet id; region_names "region1", ...
  // When Unclosed, the tets made so far (valid but not filling the domain).
  TetMesh mesh;
  std::vector<UnclosedRegion> unclosed;
  std::size_t steiner_points = 0;
  std::size_t gap_regenerations = 0;
  double mean_radius_ratio = 0.0;
  double min_radius_ratio = 0.0;
};

// Tetrahedrizes the region enclosed by `ordered_surface` (closed, every shell oriented with
// normals out of the material, tags per facet) using `interior_nodes` (strictly inside the
// material; nodes outside or on the surface are never used and are dropped) and `spacing`.
// Fills `report` (stage "front") with the figures listed in front.cpp. Deterministic: the
// same input gives the same mesh, bit for bit. Never throws for geometric reasons: a domain
// it cannot fill comes back Unclosed with the regions left.
FrontResult run_front(const SurfaceMesh& ordered_surface, const std::vector<Vec3>& interior_nodes,
                      const SpacingFn& spacing, const FrontOptions& options, StageReport& report);

}  // namespace tetfront
