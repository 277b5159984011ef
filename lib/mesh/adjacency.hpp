// Adjacency built on demand from the flat arrays: nothing in SurfaceMesh or TetMesh caches it.
// Both builders sort keys, so their output does not depend on hash order: O(n log n).
#pragma once

#include <array>
#include <vector>

#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront {

// An undirected edge, its two point ids sorted (first < second).
using EdgeKey = std::array<Index, 2>;
// A face as its three point ids sorted ascending: equal for any orientation or rotation.
using FaceKey = std::array<Index, 3>;

FaceKey face_key(const TriangleIds& f);
EdgeKey edge_key(Index a, Index b);

// Edge -> triangles of a surface, as a compressed list: edges[k] is the k-th distinct edge
// (sorted), its triangles are triangles[offsets[k] .. offsets[k+1]). A closed 2-manifold has
// exactly two per edge.
struct EdgeTriangles {
  std::vector<EdgeKey> edges;
  std::vector<Index> offsets;
  std::vector<Index> triangles;

  std::size_t edge_count() const { return edges.size(); }
  std::size_t degree(std::size_t k) const { return offsets[k + 1] - offsets[k]; }
};
EdgeTriangles build_edge_triangles(const SurfaceMesh& surface);

// Face -> tets of a tet mesh, as the same kind of compressed list over distinct faces; each
// entry is 4 * tet + local face. A conforming mesh has one entry on a boundary face and two on
// an interior face; more is a non-manifold face.
struct FaceTets {
  std::vector<FaceKey> faces;
  std::vector<Index> offsets;
  std::vector<Index> tet_faces;  // 4 * tet + local face index

  std::size_t face_count() const { return faces.size(); }
  std::size_t degree(std::size_t k) const { return offsets[k + 1] - offsets[k]; }
};
FaceTets build_face_tets(const TetMesh& mesh);

// neighbors[4 t + i] = 4 t' + j when face i of tet t is face j of tet t', kNoIndex on the
// boundary (or on a non-manifold face, which has no single neighbour).
std::vector<Index> build_tet_neighbors(const TetMesh& mesh);

}  // namespace tetfront
