// The mutable triangle mesh of the remesher: flat arrays, 32-bit ids, triangle-corner half-edges.
//
//            c                 half-edge 3 f + i runs from corner i to corner (i + 1) % 3 of
//           / \                face f: for f = (a, b, c), 3f: a->b, 3f+1: b->c, 3f+2: c->a.
//     3f+2 /   \ 3f+1          opposite[h] is the same edge in the neighbouring face (the mesh
//         /  f  \              is closed: there is always one). next/prev stay inside the face.
//        a ----- b             Around a vertex: h outgoing -> opposite[prev(h)] is the next
//           3f                 outgoing half-edge (clockwise seen from outside).
//
// Navigation and the three local operations, each O(valence), no geometry and no checks (the
// caller guards them, see remesh_passes.hpp). Dead faces and vertices stay in the arrays
// (alive = 0) until compaction; new ones are appended, so ids only grow during a pass.
#pragma once

#include <cstdint>
#include <vector>

#include "surface/detail/remesh_features.hpp"

namespace tetfront::detail {

struct RemeshMesh {
  // Vertices
  std::vector<Vec3> position;
  std::vector<Index> vertex_halfedge;    // one outgoing half-edge; kNoIndex when dead
  std::vector<NodeKind> kind;
  std::vector<Index> vertex_chain;       // chain of a Feature vertex
  // Half-edges (3 per face)
  std::vector<Index> origin;             // the corner's vertex
  std::vector<Index> opposite;
  std::vector<Index> chain;              // feature chain of the edge, kNoIndex when not a feature
  // Faces
  std::vector<Index> face_region;
  std::vector<Tag> face_tag;
  std::vector<std::uint8_t> face_alive;
  std::vector<std::uint8_t> face_frozen;  // outside the remeshed region: never touched

  std::size_t face_slots() const { return face_region.size(); }
  std::size_t vertex_slots() const { return position.size(); }
  Index target(Index h) const { return origin[next_halfedge(h)]; }
  Index face(Index h) const { return h / 3; }
  bool is_feature(Index h) const { return chain[h] != kNoIndex; }
  bool edge_frozen(Index h) const { return face_frozen[h / 3] || face_frozen[opposite[h] / 3]; }
  bool movable(Index v) const { return kind[v] == NodeKind::Smooth || kind[v] == NodeKind::Feature; }
  Index next_outgoing(Index h) const { return opposite[prev_halfedge(h)]; }

  template <class F>
  void for_each_outgoing(Index v, F&& f) const {
    const Index start = vertex_halfedge[v];
    Index h = start;
    do {
      f(h);
      h = next_outgoing(h);
    } while (h != start);
  }
  std::size_t valence(Index v) const;
  // The outgoing half-edge v -> w, or kNoIndex.
  Index find_halfedge(Index v, Index w) const;
  Vec3 face_normal_unnormalized(Index f) const;  // (p1 - p0) x (p2 - p0)

  // Splits the edge of h at a new vertex (position, kind, chain given); the edge's two halves
  // keep its chain, the two new edges are not features. Returns the new vertex.
  Index split(Index h, const Vec3& p, NodeKind k, Index vertex_chain_id);
  // Collapses the edge of h (a -> b): a disappears, b keeps its position. The caller has checked
  // the link condition. The merged edges keep the chain of whichever was a feature.
  void collapse(Index h);
  // Flips the edge of h (a, b) between faces (a, b, c) and (b, a, d) to (c, d).
  void flip(Index h);

 private:
  void link(Index h, Index g) {
    opposite[h] = g;
    opposite[g] = h;
  }
  Index add_face(Index region, Tag tag);
};

}  // namespace tetfront::detail
