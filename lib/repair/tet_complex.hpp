// TetComplex: a tet mesh that can change in place, for the mesh improvers (repair, smooth).
//
// It holds the TetMesh's points and tets plus face adjacency, and one tet per vertex to start
// walks from. Every change goes through replace(): a set of tets is taken out and a set of new
// tets filling the same region is put in; the adjacency of the new tets is rebuilt from the
// removed tets' outer faces. The callers are responsible for the new tets filling exactly the
// region of the removed ones (they check every new tet positive by exact orient3d first).
//
//   neighbor(4 t + i) = 4 t' + j when face i of tet t (geom/tet_measures.hpp numbering) is face
//   j of tet t'; kNoIndex on the mesh boundary.
//
// Constrained faces are never removed by an operation: the boundary faces, and the faces between
// tets of different regions (their tags must survive). A vertex on a constrained face is fixed:
// it never moves (the input surface points are kept exactly).
//
// Slots of removed tets are reused by the tets that replace them, then by later new tets (the
// last freed first); to_mesh() drops the dead ones, keeping the live tets in slot order, so the
// result depends only on the sequence of operations (deterministic).
//
// Cost: replace() is O(k^2) in the number k of tets removed and added (cavities hold a few
// dozen); a star walk is O(star size).
#pragma once

#include <array>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace tetfront::repair {

class TetComplex {
 public:
  explicit TetComplex(TetMesh mesh);

  // The mesh with dead slots dropped (live tets in slot order), the points as given plus any
  // added, less those no tet uses any more (then the tets and boundary are renumbered).
  TetMesh to_mesh() &&;

  const Vec3& point(Index v) const { return mesh_.points[v]; }
  void move_point(Index v, const Vec3& p) { mesh_.points[v] = p; }
  Index add_point(const Vec3& p);
  std::size_t point_count() const { return mesh_.points.size(); }

  std::size_t slot_count() const { return mesh_.tets.size(); }
  bool alive(Index t) const { return alive_[t] != 0; }
  const TetIds& tet(Index t) const { return mesh_.tets[t]; }
  Tag region(Index t) const { return mesh_.tet_regions[t]; }
  std::array<Vec3, 4> corners(Index t) const { return mesh_.corners(t); }
  std::size_t live_count() const { return live_; }

  Index neighbor(Index tet_face) const { return neighbors_[tet_face]; }
  // Face i of t is a boundary face or lies between two regions.
  bool constrained(Index t, int i) const;
  // v lies on a constrained face: it must not move.
  bool fixed(Index v) const { return fixed_[v] != 0; }

  // The live tets that contain v, in walk order from its hint (deterministic).
  void star(Index v, std::vector<Index>& tets) const;
  // The tets around edge (a, b) in rotation order when the edge is interior and not on a
  // constrained face (its faces can all be removed); false otherwise. `ring` gets the other
  // vertices, ring[k] and ring[k+1] being the third and fourth vertex of tets[k] as seen
  // rotating so that (a, b, ring[k], ring[k+1]) is positive. False as well when more than
  // `max_tets` tets are around the edge (the walk stops there).
  bool edge_ring(Index a, Index b, Index start_tet, std::vector<Index>& tets, std::vector<Index>& ring,
                 std::size_t max_tets = 64) const;

  // Takes the tets `removed` (live, distinct) out and puts `added` in (each positive, region
  // `region`), filling the same region. Returns the new tets' slots in `added` order.
  std::vector<Index> replace(const std::vector<Index>& removed, const std::vector<TetIds>& added, Tag region);

  // Local index of v in t, or -1.
  int local_index(Index t, Index v) const;

 private:
  TetMesh mesh_;
  std::vector<Index> neighbors_;
  std::vector<Index> vertex_tet_;  // a live tet containing v, kNoTet for unused points
  std::vector<unsigned char> alive_;
  std::vector<unsigned char> fixed_;
  std::vector<Index> free_slots_;  // dead slots, a stack: the last freed is reused first
  std::size_t live_ = 0;
  mutable std::vector<Index> walk_mark_;  // per slot: the walk that last visited it
  mutable Index walk_stamp_ = 0;
};

}  // namespace tetfront::repair
