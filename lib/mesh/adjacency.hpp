// Adjacency built on demand from the flat arrays: nothing in SurfaceMesh or TetMesh caches it.
// Every builder visits keys in sorted order, so its output does not depend on hash order.
//
// Tet faces are matched through an index of the tets by their two smallest points (~8 bytes per
// tet): the faces whose smallest point is v all come from tets listed under v, so they can be
// gathered and sorted one point at a time (a few dozen faces, in cache). for_each_face() is
// O(#tets log d) for d faces per point, holds ~8 bytes per tet plus 4 per point, and never
// materialises a record per face; the sorted global order of FaceKeys comes out because keys
// start with their smallest point. (A global sort of 16-byte face records costs 64 bytes per
// tet, plus the grouped copy.)
#pragma once

#include <array>
#include <functional>
#include <span>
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

// Calls visit(key, entries) once per distinct face of the tets, in ascending key order; entries
// are the face's uses, each 4 * tet + local face index (tet_face), ascending. A conforming mesh
// has one entry on a boundary face and two on an interior face; more is a non-manifold face.
// A tet with a repeated point id has faces with repeated ids; each of its four faces is still
// visited once. The span is valid during the call only. Memory: ~8 bytes per tet + 4 per point
// (up to the largest point id used).
using FaceVisitor = std::function<void(const FaceKey& key, std::span<const Index> entries)>;
void for_each_face(const TetMesh& mesh, const FaceVisitor& visit);

// Face -> tets of a tet mesh, as the same kind of compressed list over distinct faces (what
// for_each_face visits, stored: ~24 bytes per tet). Prefer for_each_face when one pass will do.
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
