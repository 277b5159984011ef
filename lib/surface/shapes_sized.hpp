// Analytic shapes (deck `shapes:`) meshed at a sizing field by the project's surface remesher,
// with every node on the exact surface (issue 3 item 6).
//
// Algorithm, per shape (shapes are meshed one by one and concatenated in the given order, like
// mesh_shapes; nested shapes stay outward, order_surface turns them into cavities):
//   1. start: the parametric mesh_shape (shapes.hpp) at the coarsest spacing that still shows the
//      shape's features to the remesher's crease detection (feature angle 30 deg):
//        h0 = min(upper bound, cap), cap = the box's longest side / the sphere's 320-facet
//        icosphere (n = 4: neighbouring facets turn by < 16 deg) / 16 points per cylinder rim
//        (22.5 deg: the rims are corner-free feature loops, the side has no creases);
//      the upper bound is the shape's own `spacing` (none when 0).
//   2. remesh_surface (remesh.hpp: split / collapse / flip / tangential smoothing) at
//      s(p) = min(spacing(p), upper bound), with RemeshOptions::exact set to the shape's
//      closest-point maps (detail/shape_geometry.hpp): every new or moved node is put on the true
//      sphere, cylinder side, cap plane or box face, every node of a box edge on the exact
//      segment, every rim node on the exact circle. Box corners are feature corners (never move)
//      and are the spec's coordinates; the pieces of a facet are told apart from the start mesh.
//   3. figures: the remesher's, plus the largest distance of a node to the exact surface
//      (an independent closed-form distance, not the projector).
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

struct ShapeMeshReport {
  std::size_t shapes = 0;
  std::size_t facets_start = 0;        // facets of the start meshes
  std::size_t facets = 0, points = 0;  // of the result
  std::size_t feature_edges = 0, feature_corners = 0;  // of the start meshes, as the remesher saw them
  double min_angle_deg = 180.0;        // smallest facet angle of the result
  std::size_t facets_below_25_deg = 0;
  double edges_within_1_5 = 0.0;       // fraction of all edges within [s/1.5, 1.5 s] of the target
  double max_distance_to_surface = 0.0;      // largest distance of a node to its exact shape (length)
  double max_distance_to_surface_rel = 0.0;  // the same, over the shape's size, largest over shapes
  std::size_t operations = 0, rejected_operations = 0;  // remesher splits+collapses+flips+moves
  double seconds = 0.0;
  std::vector<RemeshReport> per_shape;
};

// The spacing at which mesh_shape_sized starts shape `shape` (step 1 above). `shape` must be valid.
double shape_start_spacing(const ShapeSpec& shape);

// Meshes one shape at s(p) = min(spacing(p), shape.spacing if > 0); an empty `spacing` means
// shape.spacing everywhere (then it must be > 0). `options.exact` is replaced by the shape's own
// geometry; the other options are the remesher's. Throws InputError (element_id = shape_index)
// on an invalid shape or a missing spacing, and what remesh_surface throws.
SurfaceMesh mesh_shape_sized(const ShapeSpec& shape, const SurfaceSpacing& spacing, const RemeshOptions& options,
                             Index shape_index, RemeshReport& report, double& max_distance_to_surface);

// Every shape by mesh_shape_sized, concatenated shape by shape; tags and tag names from the specs.
SurfaceMesh mesh_shapes_sized(const std::vector<ShapeSpec>& shapes, const SurfaceSpacing& spacing,
                              const RemeshOptions& options, ShapeMeshReport& report);

}  // namespace tetfront
