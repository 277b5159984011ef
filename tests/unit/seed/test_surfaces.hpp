// Surfaces for the seed tests: the corpus STL files (read by a minimal binary STL reader and
// welded on identical float coordinates, so these tests do not depend on lib/io and
// lib/surface), and an icosphere.
#pragma once

#include <string>

#include "mesh/surface_mesh.hpp"

namespace tetfront::test {

// Binary STL -> SurfaceMesh with identical coordinates welded (orientation left as in the file).
SurfaceMesh read_corpus_stl(const std::string& name);  // "sphere" -> tests/data/corpus/sphere.stl

// Sphere of `radius` about the origin: the icosahedron, each face split 4^levels times, with
// the points projected onto the sphere; outward normals. Edge ~ 1.05 radius / 2^levels.
SurfaceMesh icosphere(double radius, int levels);

// The closed surface of the box [lo, hi], each face split into n x n squares (two triangles
// each), outward normals, all tags 1; points along the box edges are repeated (not welded).
SurfaceMesh box_surface(Vec3 lo, Vec3 hi, int n);

}  // namespace tetfront::test
