// Test shapes for the front, built in code: closed surfaces with normals out of the material,
// and simple interior seedings (kept here, out of lib/: the real seeding is lib/seed).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront::test {

// A union of boxes of a tensor grid: xs, ys, zs are increasing coordinates, occupied(i, j, k)
// says whether cell [xs[i], xs[i+1]] x ... is material. The surface is every cell face between
// material and void, split into two triangles, with normals out of the material and tag =
// 1 + axis-side (1..6: -x, +x, -y, +y, -z, +z). The occupancy must not touch itself along an
// edge or a vertex only (that surface would be non-manifold).
struct VoxelShape {
  std::vector<double> xs, ys, zs;
  std::function<bool(int, int, int)> occupied;
};
SurfaceMesh voxel_surface(const VoxelShape& shape);
// Interior nodes: the centre of every material cell and every grid vertex whose eight cells
// are all material (a body-centred lattice).
std::vector<Vec3> voxel_seeds(const VoxelShape& shape);

std::vector<double> uniform_coordinates(double lo, double hi, int cells);
// Cells that grow geometrically from `first` to `last` size over [lo, hi] (approximately).
std::vector<double> graded_coordinates(double lo, double hi, double first, double last);

// The icosahedron subdivided `level` times, projected on the sphere of `radius` at the origin.
SurfaceMesh icosphere(int level, double radius);
// Body-centred lattice of spacing h, kept where `inside` and farther than `clearance` from the
// surface (brute-force distance to every facet).
std::vector<Vec3> lattice_seeds(const SurfaceMesh& surface, double h, double clearance,
                                const std::function<bool(const Vec3&)>& inside);

// The Schönhardt prism: a triangle at z = 0 and the same triangle turned by `twist_deg` at
// z = 1, the side quads split along their reflex diagonals. 6 points, 8 facets.
SurfaceMesh schonhardt_prism(double twist_deg);

// The unit tet's four faces, normals out.
SurfaceMesh single_tet();

// Both surfaces in one (points of b renumbered after a's; tags kept).
SurfaceMesh merge(const SurfaceMesh& a, const SurfaceMesh& b);

}  // namespace tetfront::test
