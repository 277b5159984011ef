// One step of the advancing front: the best valid fourth point for a front face.
//
// Candidates: the nodes that may still be used (front nodes and unused interior nodes),
// strictly on the face's inner side, within a ball of radius search_radius_factor * max(e, h)
// centred 0.2 L inside the face's centroid (where a regular tet's circumcentre would be; e the
// face's mean edge, h the spacing at its centroid, L = (e + h) / 2). The pick is the Delaunay
// one: the candidate whose sphere through the face holds no other (exact insphere, ties broken
// by a symbolic perturbation), taken in a floating-point key order that makes the first one the
// winner almost always. If its sphere does not fit in the ball, the ball is widened to hold it
// (so the choice is Delaunay among all nodes) and the gathering repeats. The pick gets the
// exact checks of check_tet; a rejected one is dropped and the next Delaunay pick is taken.
// With no valid candidate, the ball is doubled up to search_radius_growths times.
// gamma (shape.hpp) of the chosen tet is returned for the deferral rule and the report.
//
// check_tet: P strictly inside (orient3d), no live node in the closed tet, and no front face
// meeting the new faces other than in shared vertices/edges. Front faces come from the face
// grid (float boxes filter them); a face whose vertices lie strictly outside one face plane of
// the tet (tet vertices on that plane excepted) is conforming without classify_triangles,
// which is left for ~1 face per check. Plane sides use PlaneSide (static filter, exact
// fallback), cached per vertex per check as 4-bit masks.
// Cost per face (measured on an 88k-tet icosphere): ~1.1 gathers, ~1.0 checks, each scanning
// ~100 face-grid entries (~20 distinct faces near the tet); ~26k instructions per tet in all
// (callgrind). No allocation (the scratch vectors are reused).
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
  // Whether gather's keys order the candidates reliably enough for delaunay_best to stop at a
  // clear gap (the face is not so skinny that its circumcentre is ill-conditioned).
  bool keys_reliable_ = false;
  double key_scale_ = 0.0;  // a key's size for a good apex (the face's circumradius / twice its area)
  std::vector<std::uint32_t> checked_stamp_;  // == checked_epoch_: checked for the current face
  std::uint32_t checked_epoch_ = 0;
  // Per node: (check epoch << 8) | plane mask, the vertex masks of check_tet's face test.
  std::vector<std::uint32_t> vertex_tag_;
  std::uint32_t vertex_epoch_ = 0;
};

}  // namespace tetfront::front_detail
