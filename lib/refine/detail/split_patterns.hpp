// The ways one coarse element (a tet) is divided, in its own local numbering, so that the
// templates are written once and the mesh-level code only maps local nodes to point ids.
//
// Local nodes: 0..3 the corners, 4 + e the midpoint of edge e (geom/tet_measures.hpp numbering:
// 0:01 1:02 2:03 3:12 4:13 5:23), 10 the centroid. Every child is listed positively oriented
// for a positive parent (with midpoints and centroid at their exact positions); divide() checks
// the actual (rounded) positions with the exact orient3d.
//
// The "support" of a node is the set of corners whose convex hull it lies in: corner j has bit
// j, a midpoint of (p, q) bits p and q, the centroid all four. A child face lies on parent face
// i (the one opposite corner i) iff the union of its nodes' supports lacks bit i.
#pragma once

#include <array>
#include <cstdint>

#include "geom/vec3.hpp"
#include "mesh/ids.hpp"

namespace tetfront::refine::detail {

inline constexpr int kCentroidNode = 10;
inline constexpr int kNodeCount = 11;
inline constexpr int kEdgeVertex[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
inline constexpr unsigned kAllEdges = 0x3f;

inline constexpr unsigned node_support(int node) {
  if (node < 4) return 1u << node;
  if (node < 10) return (1u << kEdgeVertex[node - 4][0]) | (1u << kEdgeVertex[node - 4][1]);
  return 0xfu;
}

// The edge (0..5) joining local corners p != q.
inline constexpr int edge_of(int p, int q) {
  constexpr int table[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
  return table[p][q];
}

using LocalTet = std::array<std::uint8_t, 4>;

// Up to 16 children (centroidal closure with every face cut in four), no heap.
struct LocalTets {
  std::array<LocalTet, 16> tets{};
  int count = 0;
  void add(int a, int b, int c, int d) {
    tets[count++] = {static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(c),
                     static_cast<std::uint8_t>(d)};
  }
};

enum class SplitKind { None, Regular, Half, Quarter, Centroidal };

// How a coarse element whose split edges are `marks` (bit e: edge e) is closed: none, 1:2 (one
// mark), 1:4 (the three edges of one face), regular 1:8 (all six), centroidal otherwise.
SplitKind classify_marks(unsigned marks);

// The octahedron diagonal of a 1:8 split: 0 m01-m23, 1 m02-m13, 2 m03-m12. shortest_diagonal
// takes the six midpoints (node 4 + e at index e) and returns the shortest, ties to the lower.
int shortest_diagonal(const std::array<Vec3, 6>& midpoints);
// The 8 children of the 1:8 split with that diagonal: the 4 corner tets, then the 4 around the
// diagonal.
const std::array<LocalTet, 8>& regular_children(int diagonal);

// The closure children for `marks` of kind Half, Quarter or Centroidal (Centroidal uses node
// 10). `ids` and `pos` give the nodes' global point ids and positions (only the corners and
// the marked edges' midpoints are read): a face with two marks is cut along the shorter
// diagonal of its quad, ties to the one at the lower corner id, so the tet on the other side
// of the face, which sees the same three ids, makes the same choice.
LocalTets closure_children(unsigned marks, SplitKind kind, const std::array<Index, kNodeCount>& ids,
                           const std::array<Vec3, kNodeCount>& pos);

// For tests: the 1:8 split of a tet with midpoints 0.5 * (a + b), as corner positions.
int shortest_diagonal(const std::array<Vec3, 4>& corners);
std::array<std::array<Vec3, 4>, 8> regular_children_corners(const std::array<Vec3, 4>& corners, int diagonal);

}  // namespace tetfront::refine::detail
