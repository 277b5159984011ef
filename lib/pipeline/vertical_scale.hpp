// The vertical stretch of thin domains (deck: domain.vertical_scale). A sea a thousand times
// wider than deep cannot be filled with isotropic tets at any sane count; meshing it with z
// multiplied by S gives tets that are isotropic in the stretched space and flat (aspect ~S) in
// true coordinates. Every stage from order on works in the stretched space; the mesh is mapped
// back before it is written.
//
// Exactness: S is rounded to the nearest power of two, so that multiplying and dividing by it
// only changes exponents: no coordinate is rounded, the surface comes back bit for bit, and
// every orientation the exact predicates decided in the stretched space holds in true
// coordinates. (With S = 1000, say, z/S*S is not z in general and a nearly flat tet could
// invert on the way back.) Overflow and underflow are out of reach for S in (0, 1024].
#pragma once

#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront {

// The power of two nearest to `requested` in log scale (> 0).
double exact_vertical_scale(double requested);

// z of every point multiplied by `scale` (a power of two).
Vec3 stretch_z(Vec3 p, double scale);
SurfaceMesh stretch_z(SurfaceMesh surface, double scale);
TetMesh stretch_z(TetMesh mesh, double scale);
std::vector<Vec3> stretch_z(std::vector<Vec3> points, double scale);

}  // namespace tetfront
