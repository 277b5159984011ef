// Analytic shapes (deck `shapes:`): box, sphere and cylinder meshed at a target spacing, each a
// closed outward shell with its own tag, for tests and demonstrations. Nested shapes are given
// outward like the others; order_surface turns the nested ones into cavities.
//
// Meshing (all deterministic; shared curve points are created once and reused by id, so every
// shell is watertight by construction):
//   box       per axis n = max(1, round(L / h')) divisions with h' = min(h, shortest side), each
//             face a structured grid of cells split into right triangles. Cell sides stay within
//             a factor ~1.9 of each other, so the minimum angle is >= 28 deg (45 deg when the
//             sides are multiples of h). Equilateral patterns cannot tile a face whose borders
//             are straight grid lines shared with the neighbouring faces; right triangles are
//             accepted and documented.
//   sphere    icosahedron, every edge divided into n = max(1, round(1.0515 R / h)) parts (the
//             icosahedron's edge is 1.0515 R), the triangular grid of each face projected on the
//             sphere: angles >= ~50 deg at every n.
//   cylinder  m = max(6, round(2 pi r / h)) points per ring, rings at k = max(1, round(H / (0.866 s)))
//             levels along the axis with s = 2 pi r / m, alternate rings turned by half a step
//             (near-equilateral side triangles). Each cap is triangulated by concentric rings
//             (ring i of q has max(6 i, ...) points, the outer one is the side's end ring itself)
//             zipped together by the shorter diagonal, then improved by planar Delaunay flips.
// Cost: O(number of facets). Limits: the spacing is uniform per shape (no sizing field); the
// pipeline meshes shapes with mesh_shapes_sized (shapes_sized.hpp), which starts from these
// meshes and remeshes them at the deck's sizing field on the exact surface.
#pragma once

#include <string>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront {

enum class ShapeKind { Box, Sphere, Cylinder };

struct ShapeSpec {
  ShapeKind kind = ShapeKind::Box;
  Vec3 min{0, 0, 0}, max{1, 1, 1};  // box: opposite corners, min < max on every axis (length unit)
  Vec3 center{0, 0, 0};             // sphere centre
  double radius = 1.0;              // sphere or cylinder radius, > 0
  Vec3 base{0, 0, 0};               // cylinder: centre of the bottom cap
  Vec3 axis{0, 0, 1};               // cylinder: bottom-to-top vector; its length is the height, > 0
  double spacing = 0.0;             // target edge length (length unit); 0 = the default spacing
  Tag tag = 1;                      // boundary tag of every facet of the shape, >= 1
  std::string name;                 // tag name (optional)
};

// Meshes one shape at spacing h (> 0). Throws InputError (element_id = the shape's index given)
// on an invalid spec.
SurfaceMesh mesh_shape(const ShapeSpec& shape, double h, Index shape_index = 0);

// Meshes every shape (spec.spacing, or default_spacing when it is 0) and concatenates them,
// shape by shape in the given order; tag names come from the specs.
SurfaceMesh mesh_shapes(const std::vector<ShapeSpec>& shapes, double default_spacing);

}  // namespace tetfront
