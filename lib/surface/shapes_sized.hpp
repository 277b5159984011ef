// Analytic shapes (deck `shapes:`) meshed at a sizing field by the project's surface remesher,
// with every node on the exact surface (issue 3 item 6).
//
// Algorithm, per shape (shapes are meshed one by one and concatenated in the given order, like
// mesh_shapes; nested shapes stay outward, order_surface turns them into cavities):
//   1. start: the parametric mesh_shape (shapes.hpp) at h0 = min(cap, upper bound, the largest
//      target on the shape): coarser than the largest target would only be split again, and the
//      cap keeps the shape's features visible to the remesher's crease detection (feature angle
//      30 deg): the box's longest side, the sphere's 320-facet icosphere (n = 4: neighbouring
//      facets turn by < 16 deg), 16 points per cylinder rim (22.5 deg: the rims are corner-free
//      feature loops, the side has no creases). The upper bound is the shape's own `spacing`
//      (none when 0); the largest target is sampled at the nodes of the capped start mesh. At a
//      uniform spacing the start is thus the old parametric mesh, which the remesher improves.
//   2. remesh_surface (remesh.hpp: split / collapse / flip / tangential smoothing) at
//      target_scale x s(p), s(p) = min(spacing(p), upper bound), with RemeshOptions::exact set to the shape's
//      closest-point maps (detail/shape_geometry.hpp): every new or moved node is put on the true
//      sphere, cylinder side, cap plane or box face, every node of a box edge on the exact
//      segment, every rim node on the exact circle. Box corners are feature corners (never move)
//      and are the spec's coordinates; the pieces of a facet are told apart from the start mesh.
//   3. figures: the remesher's, the edge lengths against s, and the largest distance of a node
//      to the exact surface (an independent closed-form distance, not the projector).
// Cost: O(F) per remesher iteration (remesh.hpp: ~35-50k output facets/s in Release) plus the
// start mesh, O(F0). Memory O(F).
// Limits: the guards of the remesher are local (two shapes closer than the spacing are not kept
// apart: check_surface finds a crossing). The spacing is evaluated in the shapes' own
// coordinates; a caller meshing a vertically stretched domain must map p itself. A shape much
// smaller than its spacing keeps the start mesh's resolution (the remesher's collapses stop at
// the features).
#pragma once

#include <cstddef>
#include <vector>

#include "surface/remesh.hpp"
#include "surface/shapes.hpp"

namespace tetfront {

struct ShapeMeshOptions {
  // The remesher's options; `exact` is replaced by each shape's own geometry. Default: the
  // remesher's, with the small-angle clean-up on at 30 deg (without it a graded box kept one
  // facet of 21.6 deg near a corner; with it the shapes of the tests are >= 29 deg).
  RemeshOptions remesh = [] {
    RemeshOptions o;
    o.min_angle_target_deg = 30.0;
    return o;
  }();
  // The remesher is handed target_scale x s(p). Its edges settle where its passes leave them
  // (it splits above 4/3 and collapses below 4/5 of its target, and a cascade of splits halves a
  // long start edge into pieces of 2/3 to 4/3), which depends on the start: at a uniform s,
  // measured mean length / s of 0.79 (5 x 1 x 0.08 box: every start diagonal of 1.41 s is
  // split), 1.09 (sphere), 1.01 (cylinder) at 1; 1.085, 1.094, 1.009 at 1.1, every edge within
  // [0.65, 1.42] s and the facet counts those of the parametric meshes. Range [1, 1.5].
  double target_scale = 1.1;
};

// Figures of one shape, measured against s (not the scaled target).
struct ShapeFigures {
  RemeshReport remesh;                  // the remesher's own figures (against its target)
  std::size_t edges = 0;
  double edges_within_1_5 = 0.0;        // fraction of edges with length / s(midpoint) in [1/1.5, 1.5]
  double mean_edge_ratio = 0.0;         // mean of length / s(midpoint)
  double max_distance_to_surface = 0.0; // largest distance of a node to the exact shape (length)
};

struct ShapeMeshReport {
  std::size_t shapes = 0;
  std::size_t facets_start = 0;        // facets of the start meshes
  std::size_t facets = 0, points = 0;  // of the result
  std::size_t feature_edges = 0, feature_corners = 0;  // of the start meshes, as the remesher saw them
  double min_angle_deg = 180.0;        // smallest facet angle of the result
  std::size_t facets_below_25_deg = 0;
  double edges_within_1_5 = 0.0;       // over all shapes' edges, against s
  double mean_edge_ratio = 0.0;        // over all shapes' edges
  double max_distance_to_surface = 0.0;      // largest distance of a node to its exact shape (length)
  double max_distance_to_surface_rel = 0.0;  // the same, over the shape's size, largest over shapes
  std::size_t operations = 0, rejected_operations = 0;  // remesher splits+collapses+flips+moves
  double seconds = 0.0;
  std::vector<ShapeFigures> per_shape;
};

// The spacing at which mesh_shape_sized starts shape `shape` (step 1 above). `shape` must be valid.
double shape_start_spacing(const ShapeSpec& shape);

// Meshes one shape at s(p) = min(spacing(p), shape.spacing if > 0); an empty `spacing` means
// shape.spacing everywhere (then it must be > 0). Throws InputError (element_id = shape_index)
// on an invalid shape, a missing spacing or target_scale outside [1, 1.5], and what
// remesh_surface throws.
SurfaceMesh mesh_shape_sized(const ShapeSpec& shape, const SurfaceSpacing& spacing, const ShapeMeshOptions& options,
                             Index shape_index, ShapeFigures& figures);

// Every shape by mesh_shape_sized, concatenated shape by shape; tags and tag names from the specs.
SurfaceMesh mesh_shapes_sized(const std::vector<ShapeSpec>& shapes, const SurfaceSpacing& spacing,
                              const ShapeMeshOptions& options, ShapeMeshReport& report);

}  // namespace tetfront
