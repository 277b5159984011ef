// One step of the advancing front: the best valid fourth point for a front face.
//
// Candidates: the nodes that may still be used (front nodes and unused interior nodes) within
// a ball of radius search_radius_factor * max(e, h) around the face's ideal apex, where e is
// the face's mean edge and h the spacing at its centroid (the ideal apex is at height
// sqrt(2/3) (e + h) / 2 on the inner side). Each is scored in floating point by gamma
// (shape.hpp); candidates are then taken in decreasing gamma (ties: lower node id) and given the
// exact checks of check_tet; the first valid one is the best valid one. With no valid
// candidate, the ball is doubled up to search_radius_growths times.
// Cost per face: O(candidates x (nodes + front faces near the tet)); no allocation (the
// scratch vectors live in Advancer and are reused).
#pragma once

#include <cstdint>
#include <vector>

#include "front/detail/front_state.hpp"

namespace tetfront::front_detail {

enum class Verdict { Valid, WrongSide, NodeInside, Intersection };

struct Choice {
  Index node = kNoIndex;  // kNoIndex: no valid candidate
  double gamma = 0.0;
};

class Advancer {
 public:
  explicit Advancer(FrontState& state) : s_(state) {}

  Choice best_candidate(Index face);

  // Exact validity of the tet on front face `face` (its vertices, oriented as on the front)
  // with apex p. With `ignore_unused_interior`, interior nodes in no tet and not on the front
  // may lie inside (the Steiner fan, which drops them).
  Verdict check_tet(Index face, Index p, bool ignore_unused_interior = false);

 private:
  struct Candidate {
    double key;  // floating Delaunay order (see gather), smaller first
    Index node;
  };
  void gather(Index face, const Vec3& centre, double radius);
  double gamma(Index face, Index q, double length) const;
  std::size_t delaunay_best(Index face) const;  // index into candidates_, size() if none left
  // Whether v[4] lies inside the sphere of the positive tet v[0..3], ties broken symbolically.
  bool inside_perturbed(const Index (&v)[5]) const;

  FrontState& s_;
  std::vector<Candidate> candidates_;
  std::vector<Index> checked_;
  // Per node: (check epoch << 8) | plane mask, the vertex masks of check_tet's face test.
  std::vector<std::uint32_t> vertex_tag_;
  std::uint32_t vertex_epoch_ = 0;
};

}  // namespace tetfront::front_detail
