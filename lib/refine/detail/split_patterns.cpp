#include "refine/detail/split_patterns.hpp"

#include <bit>
#include <utility>

#include "geom/predicates.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront::refine::detail {
namespace {

constexpr int midpoint_node(int p, int q) { return 4 + edge_of(p, q); }

// The edges of face i (those that do not touch corner i), as a mark mask.
constexpr unsigned face_edges(int face) {
  unsigned mask = 0;
  for (int e = 0; e < 6; ++e)
    if (kEdgeVertex[e][0] != face && kEdgeVertex[e][1] != face) mask |= 1u << e;
  return mask;
}

// The reference tet's nodes at exact positions (halves and quarters of 0 and 1 are exact), to
// orient the octahedron's tets once.
std::array<Vec3, kNodeCount> reference_nodes() {
  std::array<Vec3, kNodeCount> node{};
  node[0] = {0, 0, 0};
  node[1] = {1, 0, 0};
  node[2] = {0, 1, 0};
  node[3] = {0, 0, 1};
  for (int e = 0; e < 6; ++e) node[4 + e] = 0.5 * (node[kEdgeVertex[e][0]] + node[kEdgeVertex[e][1]]);
  node[kCentroidNode] = 0.25 * (node[0] + node[1] + node[2] + node[3]);
  return node;
}

LocalTet oriented(LocalTet t, const std::array<Vec3, kNodeCount>& node) {
  if (orient3d(node[t[0]], node[t[1]], node[t[2]], node[t[3]]) == Orientation::Negative) std::swap(t[2], t[3]);
  return t;
}

// The corners p, q, r, s of diagonal d: it joins mid(p, q) and mid(r, s).
constexpr int kDiagonalCorners[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};

std::array<LocalTet, 8> make_regular_children(int diagonal) {
  const std::array<Vec3, kNodeCount> node = reference_nodes();
  std::array<LocalTet, 8> child{};
  // Corner k: the parent shrunk by half towards k, so it keeps the parent's orientation.
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 4; ++j) child[k][j] = static_cast<std::uint8_t>(j == k ? k : midpoint_node(k, j));
  }
  // The octahedron around the diagonal: its equator runs mid(p,r) mid(r,q) mid(q,s) mid(s,p),
  // consecutive ones sharing a corner.
  const auto [p, q, r, s] = kDiagonalCorners[diagonal];
  const int equator[4] = {midpoint_node(p, r), midpoint_node(r, q), midpoint_node(q, s), midpoint_node(s, p)};
  for (int k = 0; k < 4; ++k) {
    const LocalTet t{static_cast<std::uint8_t>(midpoint_node(p, q)), static_cast<std::uint8_t>(midpoint_node(r, s)),
                     static_cast<std::uint8_t>(equator[k]), static_cast<std::uint8_t>(equator[(k + 1) % 4])};
    child[4 + k] = oriented(t, node);
  }
  return child;
}

// The triangles of parent face `face` cut by its marks, each listed like the face (normal out
// of the parent).
struct Triangles {
  std::array<std::array<int, 3>, 4> tri{};
  int count = 0;
  void add(int a, int b, int c) { tri[count++] = {a, b, c}; }
};

Triangles triangulate_face(int face, unsigned marks, const std::array<Index, kNodeCount>& ids,
                           const std::array<Vec3, kNodeCount>& pos) {
  const int* f = kTetFaceVertex[face];
  const bool cut[3] = {((marks >> edge_of(f[0], f[1])) & 1u) != 0, ((marks >> edge_of(f[1], f[2])) & 1u) != 0,
                       ((marks >> edge_of(f[2], f[0])) & 1u) != 0};
  const int cuts = cut[0] + cut[1] + cut[2];
  Triangles out;
  if (cuts == 0) {
    out.add(f[0], f[1], f[2]);
  } else if (cuts == 3) {
    const int m01 = midpoint_node(f[0], f[1]), m12 = midpoint_node(f[1], f[2]), m20 = midpoint_node(f[2], f[0]);
    out.add(f[0], m01, m20);
    out.add(m01, f[1], m12);
    out.add(m20, m12, f[2]);
    out.add(m01, m12, m20);
  } else if (cuts == 1) {
    // Rotate so that the cut edge is (x, y): the two halves share the midpoint and z.
    const int k = cut[0] ? 0 : (cut[1] ? 1 : 2);
    const int x = f[k], y = f[(k + 1) % 3], z = f[(k + 2) % 3];
    const int m = midpoint_node(x, y);
    out.add(x, m, z);
    out.add(m, y, z);
  } else {
    // Rotate so that the uncut edge is (u, w) and s is the corner both cuts touch: the corner
    // triangle at s, then the quad m1 u w m2 cut along its shorter diagonal. The lengths and
    // the ids are those of the same points seen from either side, so both sides agree.
    const int k = !cut[0] ? 2 : (!cut[1] ? 0 : 1);  // the index of s in f
    const int s = f[k], u = f[(k + 1) % 3], w = f[(k + 2) % 3];
    const int m1 = midpoint_node(s, u), m2 = midpoint_node(s, w);
    out.add(s, m1, m2);
    const double via_w = squared_distance(pos[m1], pos[w]);
    const double via_u = squared_distance(pos[u], pos[m2]);
    if (via_w < via_u || (via_w == via_u && ids[w] < ids[u])) {
      out.add(m1, u, w);
      out.add(m1, w, m2);
    } else {
      out.add(m1, u, m2);
      out.add(u, w, m2);
    }
  }
  return out;
}

// Each triangle (a, b, c) of a face, normal out of the parent, with an apex inside: (a, c, b,
// apex) is positive (face 3 of (0, 1, 2, 3) is (0, 2, 1)).
void cone(const Triangles& triangles, int apex, LocalTets& out) {
  for (int k = 0; k < triangles.count; ++k) {
    const auto& t = triangles.tri[k];
    out.add(t[0], t[2], t[1], apex);
  }
}

}  // namespace

SplitKind classify_marks(unsigned marks) {
  const int count = std::popcount(marks & kAllEdges);
  if (count == 0) return SplitKind::None;
  if (count == 6) return SplitKind::Regular;
  if (count == 1) return SplitKind::Half;
  if (count == 3) {
    for (int face = 0; face < 4; ++face)
      if ((marks & kAllEdges) == face_edges(face)) return SplitKind::Quarter;
  }
  return SplitKind::Centroidal;
}

int shortest_diagonal(const std::array<Vec3, 6>& midpoints) {
  int best = 0;
  double best_length = HUGE_VAL;
  for (int d = 0; d < 3; ++d) {
    const auto [p, q, r, s] = kDiagonalCorners[d];
    const double length = squared_distance(midpoints[edge_of(p, q)], midpoints[edge_of(r, s)]);
    if (length < best_length) {
      best = d;
      best_length = length;
    }
  }
  return best;
}

const std::array<LocalTet, 8>& regular_children(int diagonal) {
  static const std::array<std::array<LocalTet, 8>, 3> table{make_regular_children(0), make_regular_children(1),
                                                            make_regular_children(2)};
  return table[diagonal];
}

LocalTets closure_children(unsigned marks, SplitKind kind, const std::array<Index, kNodeCount>& ids,
                           const std::array<Vec3, kNodeCount>& pos) {
  LocalTets out;
  if (kind == SplitKind::Half) {
    // Replacing one end of the split edge by its midpoint keeps the parent's orientation.
    const int e = std::countr_zero(marks);
    const int p = kEdgeVertex[e][0], q = kEdgeVertex[e][1];
    LocalTet a{0, 1, 2, 3}, b{0, 1, 2, 3};
    a[q] = static_cast<std::uint8_t>(4 + e);
    b[p] = static_cast<std::uint8_t>(4 + e);
    out.add(a[0], a[1], a[2], a[3]);
    out.add(b[0], b[1], b[2], b[3]);
  } else if (kind == SplitKind::Quarter) {
    for (int face = 0; face < 4; ++face)
      if ((marks & kAllEdges) == face_edges(face)) cone(triangulate_face(face, marks, ids, pos), face, out);
  } else {
    for (int face = 0; face < 4; ++face) cone(triangulate_face(face, marks, ids, pos), kCentroidNode, out);
  }
  return out;
}

int shortest_diagonal(const std::array<Vec3, 4>& corners) {
  std::array<Vec3, 6> midpoints{};
  for (int e = 0; e < 6; ++e) midpoints[e] = 0.5 * (corners[kEdgeVertex[e][0]] + corners[kEdgeVertex[e][1]]);
  return shortest_diagonal(midpoints);
}

std::array<std::array<Vec3, 4>, 8> regular_children_corners(const std::array<Vec3, 4>& corners, int diagonal) {
  std::array<Vec3, kNodeCount> node{};
  for (int j = 0; j < 4; ++j) node[j] = corners[j];
  for (int e = 0; e < 6; ++e) node[4 + e] = 0.5 * (corners[kEdgeVertex[e][0]] + corners[kEdgeVertex[e][1]]);
  std::array<std::array<Vec3, 4>, 8> out{};
  const auto& children = regular_children(diagonal);
  for (int c = 0; c < 8; ++c)
    for (int j = 0; j < 4; ++j) out[c][j] = node[children[c][j]];
  return out;
}

}  // namespace tetfront::refine::detail
