// Improver: the local operations that raise a tet mesh's worst qualities, on a TetComplex with
// each tet's quality (tet_quality.hpp) cached. Both the repair and the smooth stage drive it.
//
// Every operation takes a small cavity of tets out and puts better ones in; it is kept only when
//   - every new tet is positive by exact orient3d (so the cavity is tiled again, exactly), and
//   - the worst quality in the cavity rises (strictly, by more than 1e-9),
// and it never removes a constrained face (boundary, region interface) nor moves a fixed vertex.
// So the boundary faces, their tags and the input surface points come out bit for bit.
//
// The operations (Klingner & Shewchuk 2007, "Aggressive tetrahedral mesh improvement"):
//   - edge removal: the n tets around an interior edge (n <= 5) replaced by the best
//     triangulation of their ring, 2n - 4 tets (Shewchuk's dynamic program, O(n^3)); n = 3 is
//     the 3-2 flip and n = 4 the 4-4 flip; the paper's type (a) repair is the 2-3 flip read
//     backwards;
//   - multi-face removal (the inverse of edge removal): the faces sandwiched between two
//     vertices a and b, a disk of up to 12 faces chosen by a dynamic program over the tree of
//     sandwiched faces around a first one, replaced with their 2m tets by the edge ab and its
//     m + 2 tets; one face is the 2-3 flip;
//   - vertex move: one free vertex to the position that maximises its star's worst quality
//     (vertex_move.hpp) - the paper's repairs of types (b) and (c);
//   - vertex insertion: a new vertex in a bad tet, its cavity the tets whose circumspheres hold
//     it or else the bad tet and its face neighbours (grown until star-shaped, never across a
//     constrained face), the vertex then placed by the same optimisation before the change is
//     weighed;
//   - vertex removal: a free vertex collapsed onto one of its neighbours (its tets that hold
//     both vanish, the others take the neighbour's place), the neighbour chosen to leave the
//     best worst tet. The collapsed star is tiled again exactly when every new tet is positive.
// Cost: each operation is O(cavity), and the passes visit only the tets below the threshold
// they are given, so a good mesh costs one scan of its qualities.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "repair/tet_complex.hpp"
#include "repair/vertex_move.hpp"

namespace tetfront::repair {

// How many operations of each kind were kept.
struct OperationCounts {
  std::size_t edge_removals = 0;
  std::size_t face_removals = 0;
  std::size_t vertex_moves = 0;
  std::size_t insertions = 0;
  std::size_t removals = 0;  // vertices removed by collapsing them onto a neighbour

  std::size_t total() const { return edge_removals + face_removals + vertex_moves + insertions + removals; }
  OperationCounts& operator+=(const OperationCounts& o) {
    edge_removals += o.edge_removals, face_removals += o.face_removals;
    vertex_moves += o.vertex_moves, insertions += o.insertions, removals += o.removals;
    return *this;
  }
};

// How a smoothing step picks the new position of a vertex.
enum class MoveRule {
  Laplacian,  // the centroid of its neighbours (the paper), kept when the star's worst does not drop
  Optimize,   // ODT point and centroid (or half-way to either), then ascent on the star's worst
};

class Improver {
 public:
  // `ascent_below`: a vertex move ascends the star's worst quality (about 20 star evaluations)
  // only when the star's worst tet is below this after the ODT / centroid step; the stars above
  // it keep the closed-form step, which serves the mean better. The repair target fits.
  Improver(TetMesh mesh, double ascent_below);
  TetMesh finish() &&;

  const TetComplex& complex() const { return complex_; }
  double quality(Index t) const { return quality_[t]; }
  // The smallest cached quality over the live tets, and the slot that has it.
  std::pair<double, Index> worst() const;
  // prod rho_i^(1/n) over the live tets, from the cached radius ratios (0 when a tet is flat).
  double geometric_mean_rho() const;
  // The live tets below `threshold`, worst first (ties by slot).
  std::vector<Index> tets_below(double threshold) const;
  // The live tets whose smallest dihedral sine is below `sine` (a sliver: a dihedral under
  // asin(sine) or over 180 minus it); only tets below quality `below` are measured, which must
  // be at least sine / sin 70.53 deg so that no sliver is missed.
  std::size_t count_slivers(double sine, double below) const;

  // Flips (edge and face removal) at every tet below `threshold`, new bad tets included.
  OperationCounts flip_pass(double threshold);
  // One move per free vertex of the tets below `threshold` (threshold > 1: every free vertex),
  // in vertex order; a vertex whose star has not changed since its last move or failed try is
  // skipped.
  OperationCounts smooth_pass(MoveRule rule, double threshold);
  // Insertion at the tets below `threshold` that flips and moves left.
  OperationCounts insert_pass(double threshold);
  // Removal of a free vertex of each tet below `threshold`, collapsing it onto the neighbour
  // that leaves the best tets (where a layer is too thin for a vertex inside it).
  OperationCounts remove_pass(double threshold);

  // Operations that act where the caller points (the passes use them; tests call them too).
  bool remove_edge(Index a, Index b, Index tet);
  // Multi-face removal from face `face` of `tet` (see above); false when nothing better is found.
  bool remove_face(Index tet, int face);
  bool move_vertex(Index v, MoveRule rule);
  bool insert_vertex(Index tet);
  bool remove_vertex(Index v);

  // Lowers OpenFOAM's boundary-face skewness (geom/face_skewness.hpp) measured with z divided by
  // `vertical_scale` (the output's true coordinates; repair/skew_pass.cpp): at every boundary
  // face whose skewness is above `bound`, the flips that give it another fourth vertex and the
  // moves of its fourth vertex toward the face's normal line, each kept when it is exactly
  // valid, lowers the largest skewness over the faces of the cavity it changes, and leaves the
  // cavity's worst quality (in the meshing space) at least min(its old worst, `floor`).
  struct SkewPass {
    std::size_t faces_above_before = 0, faces_above_after = 0;  // boundary faces over `bound`
    double max_before = 0.0, max_after = 0.0;                    // the largest boundary skewness
    OperationCounts operations;
  };
  SkewPass skew_pass(double vertical_scale, double bound, double floor);

 private:
  bool improve_tet_by_flips(Index t);
  bool insert_vertex_in_cavity(Index tet, bool delaunay);
  void gather_link(Index v);
  // Centroid of the distinct vertices in link_ids_ (the paper's "centre of the surrounding
  // polyhedron").
  Vec3 link_centroid();
  void commit(const std::vector<Index>& removed, const std::vector<TetIds>& added, Tag region);
  // skew_pass.cpp: the outside tet across each outer face of `removed` (kNoTet on the boundary),
  // and the largest true-coordinate skewness over the faces of `tets` tiling the same cavity.
  struct OuterFace {
    std::array<Index, 3> key;
    Index across;
  };
  void outer_faces(const std::vector<Index>& removed, std::vector<OuterFace>& outer) const;
  double cavity_skewness(const std::vector<TetIds>& tets, const std::vector<OuterFace>& outer, double scale) const;
  bool reduce_face_skew(Index tet, int face, double scale, double bound, double floor);
  bool all_positive(const std::vector<TetIds>& tets) const;  // every tet positive by exact orient3d

  void measure(Index t);  // quality_ and rho_ of slot t from its corners
  void touch_tet(Index t);
  void touch_neighbours(Index t);
  void touch_star_of(Index v);

  TetComplex complex_;
  double ascent_below_;
  std::vector<double> quality_;  // per slot; meaningless for dead slots
  std::vector<double> rho_;      // per slot, the radius ratio (what "the mean rises" sums)
  // What failed and has not changed since, so the passes do not try it again: per slot, flips
  // and insertion; per vertex, a move. A change clears the flags of the tets it made and of
  // their neighbours, and of their vertices (their stars changed).
  std::vector<unsigned char> flips_failed_, insertion_failed_, removal_failed_, move_settled_;
  OperationCounts counts_;
  // Scratch, reused between operations.
  std::vector<Index> star_, ring_tets_, ring_;
  std::vector<LinkFace> link_;
  std::vector<Index> link_ids_;  // the link faces' vertex ids, with repeats
  std::vector<Index> point_mark_;  // per point: the link_centroid() call that last counted it
  Index mark_stamp_ = 0;
  std::vector<Index> last_flips_;  // slots the last flip made
};

}  // namespace tetfront::repair
