// Remeshing of a triangulated input surface at the deck's spacing, on its smooth geometry
// (issue 3 item 5: "triangular Bezier patches ... so that remeshing it at another spacing puts
// new nodes on the smooth surface, not on the flat facets"; deck `remesh: true`).
//
// Geometry (detail/bezier_patches.hpp)
//   One cubic PN triangle (Vlachos, Peters, Boyd, Mitchell, "Curved PN triangles", I3D 2001) per
//   input facet. Corner normals are angle-weighted averages of the facet normals over the smooth
//   sector of the vertex's fan (the sector is bounded by crease edges), so a crease keeps one
//   normal per side and stays sharp. Every edge curve is stored once and shared by both facets,
//   so the patches join without cracks (C0 everywhere); across a smooth edge both facets use the
//   same two end normals, so the tangent planes agree at the vertices and the normal jump along
//   the edge is small (PN triangles are G1 at the vertices and nearly G1 along smooth edges, not
//   exactly; Walton-Meek/Gregory patches would be exact G1 at the price of rational quartics).
//   Chosen over Nagata (quadratic, folds at inflections) for its robustness: it always
//   interpolates the input vertices and reproduces planes exactly.
//   Feature lines: a crease edge is a cubic Hermite curve through the input polyline whose end
//   tangents are the bisectors of the adjacent polyline edges (chords at corners), so a straight
//   crease stays exactly straight and a curved one (a cylinder rim) becomes smooth. A tag
//   boundary that is not a crease keeps the PN edge curve (both sides share its normals).
//
// Algorithm (Botsch & Kobbelt, "A remeshing approach to multiresolution modeling", SGP 2004, as
// in pmp-library and CGAL isotropic_remeshing), s = spacing(midpoint of the edge):
//   features: crease edges (facet normals differ by more than feature_angle_deg), tag boundaries;
//   chains of feature edges meet at corners (a vertex with != 2 feature edges, or a polyline that
//   turns by more than feature_angle_deg), which never move.
//   repeat `iterations` times:
//     split every edge longer than 4/3 s (new edges too, so a long input edge is cut at once);
//     collapse edges shorter than 4/5 s: the removed end must be free to go (not a corner; on a
//       feature only along its own feature line), the link condition must hold, no new edge may be
//       longer than 4/3 s, no feature edges may merge;
//     flip edges that lower the valence excess sum |valence - 6| (never a feature edge);
//     tangential smoothing: area-weighted centroid of the ring, moved in the tangent plane (along
//       the feature line for feature vertices), then projected onto the Bezier surface.
//   finish: flips that raise the smaller angle of the two triangles (Delaunay criterion), then a
//   few rounds of smoothing + angle flips; optionally (min_angle_target_deg) up to 3 rounds of
//   repairing the facets still under a given angle (corner moves by a compass search on the
//   smallest angle of their star, else the edge collapse that raises it most) and angle flips.
//   Projection: a node keeps nothing but its position, its kind and its smooth region (a connected
//   set of input facets bounded by features) or feature chain; it is projected by a closest-point
//   query on the flat input facets of that region (a uniform grid, O(1) expected), and the PN
//   patch of the facet found is evaluated at the barycentric coordinates of that closest point.
//   With RemeshOptions::exact the facet (or feature edge) found only names the piece of surface,
//   and the caller's callback places the node on the exact geometry (shapes_sized.hpp uses it for
//   spheres, cylinders and boxes: nodes on the true surface to rounding).
//   Every operation is guarded: the normals of the triangles it creates must stay within
//   max_normal_change_deg of the ones they replace, and their area above a floor; rejected
//   operations are counted.
//
// Data: a flat triangle-corner half-edge structure, 32-bit ids (half-edge 3 f + i runs from
// corner i to corner i+1 of face f). Deterministic: every pass runs in id order, new elements are
// appended and visited in the same pass; no hashing. Cost per iteration O(F) operations, each
// O(valence) plus one grid query; 94k output facets from a 320-facet sphere in 1.9-2.7 s in
// Release (35k-50k facets/s, the [.bench] test).
//
// Limits: the input must be a welded, closed, consistently oriented 2-manifold (check_surface +
// order_surface). The guards are local: a global self-intersection between two distant parts of
// the surface closer than the spacing is not prevented (check_surface on the output finds it).
// With a region, the border edges are kept as they are, so triangles along a border made of long
// input edges stay as poor as the border forces them to be.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront {

// Target edge length (length unit) at a point; must return a finite value > 0 everywhere near
// the surface.
using SurfaceSpacing = std::function<double(const Vec3&)>;

// The exact geometry of the input, for a caller who knows it (analytic shapes, CAD): where a
// callback is set, the remesher places its nodes with it instead of on the PN patches, so that
// they lie on the true surface. Both callbacks receive the point q to place (an edge midpoint or a
// tangentially smoothed position, within about a spacing of the surface) and the input facet(s)
// that say which piece of the surface it belongs to:
//   onto_surface(facet, q)       facet = the input facet of q's smooth region nearest to q;
//   onto_feature(fa, fb, q)      fa, fb = the two input facets of the input feature edge of q's
//                                feature chain nearest to q (fa holds the edge's lower half-edge).
// Each must return a point of that piece (feature curve), ideally the one nearest to q; it must
// be a pure, deterministic function. An empty callback (the default) keeps the PN geometry (or
// the flat facets, smooth_geometry = false) for that kind of node. Corners of the input never
// move, so they must already lie on the exact geometry.
struct ExactSurface {
  std::function<Vec3(Index facet, const Vec3& q)> onto_surface;
  std::function<Vec3(Index facet_a, Index facet_b, const Vec3& q)> onto_feature;
};

struct RemeshOptions {
  // Dihedral angle (degrees) between neighbouring facet normals above which their edge is a crease
  // (kept sharp, a feature line). Default 30, range (0, 180).
  double feature_angle_deg = 30.0;
  // Rounds of split / collapse / flip / smooth. Default 10, range [1, 100].
  int iterations = 10;
  // Rounds of (smooth + angle-improving flips) after the iterations. Default 5, range [0, 100].
  int final_rounds = 5;
  // Fold-over guard: a triangle created by an operation must have its normal within this angle
  // (degrees) of the triangle(s) it replaces. Default 60, range (0, 90].
  double max_normal_change_deg = 60.0;
  // true: nodes lie on the PN-triangle surface; false: on the flat input facets (for comparison).
  bool smooth_geometry = true;
  // Height fields (a seabed): a triangle created by an operation must have the sign of the z
  // component of the normal of the triangle(s) it replaces, so that no facet tips past the
  // vertical and the surface stays a graph over its plan. Default false.
  bool keep_normal_z_sign = false;
  // Clean-up after the final rounds: a facet with a smaller angle (degrees) gets its corners moved
  // by a compass search on the smallest angle around them, else the edge collapse that raises it
  // most (if any does), then angle flips; up to 3 times. Default 0 = off, range [0, 35].
  double min_angle_target_deg = 0.0;
  // Exact placement of the nodes (see ExactSurface); default: none, the PN/flat geometry.
  ExactSurface exact;
};

// Remesh only part of the input: the facets whose centroid lies in `box` (inclusive; an empty
// box, the default, means everywhere) and whose tag is in `tags` (empty: any tag; this is how a
// deck's per-surface `remesh: true` selects its surfaces). The other facets are copied unchanged
// (same coordinates, bit for bit, same order among themselves) and the border edges between the
// two sets are kept.
struct RemeshRegion {
  Box3 box;
  std::vector<Tag> tags;
};

struct RemeshReport {
  std::size_t facets_in = 0, facets_out = 0;
  std::size_t points_out = 0;
  std::size_t feature_edges = 0;     // input edges that are creases or tag boundaries
  std::size_t feature_corners = 0;   // input vertices that never move
  std::size_t smooth_regions = 0;    // connected input facet sets bounded by feature edges
  std::size_t splits = 0, collapses = 0, flips = 0, moves = 0;
  // Operations refused by a geometric guard (fold-over or sliver) or the topology rules.
  std::size_t rejected_splits = 0, rejected_collapses = 0, rejected_flips = 0, rejected_moves = 0;
  // Triangles the geometric guard refused, by the rule that refused them (an operation stops at
  // its first refused triangle; the clean-up's compass search counts each candidate it tries):
  // degenerate (the shape floor), tipped past the vertical (keep_normal_z_sign), turned past
  // max_normal_change_deg.
  std::size_t guard_refusals_shape = 0, guard_refusals_height_field = 0, guard_refusals_fold = 0;
  double min_angle_deg = 0.0;              // smallest angle of any output facet
  // Same, over the facets away from sharp input features: no vertex on a feature line, a corner
  // or a region border (180 when there is none).
  double min_angle_deg_off_features = 0.0;
  std::size_t facets_below_25_deg = 0;     // facets whose smallest angle is under 25 degrees
  double edges_within_1_5 = 0.0;          // fraction of edges with length within [s/1.5, 1.5 s]
  // One-sided distance from the output to the flat input facets, sampled at output vertices and
  // facet centroids (length unit). With smooth_geometry it includes the patches' bulge.
  double max_distance_to_input = 0.0;
  double seconds = 0.0;
};

// Remeshes `surface` (welded, oriented, closed, manifold: OrderedSurface::mesh) at `spacing`.
// The output is closed, manifold and oriented like the input; each facet carries the tag of the
// input facets it lies on (tag boundaries are feature lines, so tags never mix); tag names are
// copied. Throws InputError on an out-of-range option, an open or non-manifold input edge, or a
// spacing that is not finite and > 0 at a point where it is evaluated.
SurfaceMesh remesh_surface(const SurfaceMesh& surface, const SurfaceSpacing& spacing, const RemeshOptions& options,
                           const std::optional<RemeshRegion>& region, RemeshReport& report);

}  // namespace tetfront
