// Closure of unclosurable gaps (paper section 4.1, made robust).
//
// When the queue is empty, every face still on the front is "parked": it found no valid
// fourth point after all its deferrals. Gaps are taken one at a time, oldest face first:
//   1. Regeneration: dig out every tet with a vertex within a ball around the gap (centre:
//      the face's centroid; radius: cavity_growth_factor x the distance to its farthest
//      vertex, at least the local spacing). The input facets are never removed: a dug tet's
//      surface face simply goes back on the front. The cavity is re-advanced by the ordinary
//      front; if faces near the gap are parked again, the ball grows by cavity_growth_factor
//      and we retry, up to gap_regeneration_attempts times.
//   2. Steiner point: dig the ball again and take the pocket, the edge-connected component of
//      the front around the gap. A point P that strictly sees every face of a closed pocket
//      from inside (orient3d Negative for all, exact) makes the pocket star-shaped, so the fan
//      of tets (face, P) fills it exactly. P is tried at the vertex centroid, the area-weighted
//      centroid, a relaxation towards the kernel (project onto each violated half-space, with
//      a shrinking margin), and face centroids pushed inward. Every fan tet is also given the
//      ordinary exact checks (which catches a pocket holding another shell). If no P works the
//      ball grows, up to steiner_attempts times. P is strictly inside the domain, so never on
//      the boundary.
//   3. Otherwise the gap is left and reported as an UnclosedRegion.
// Cost: O(tets) once to build the node -> tets incidence, then O(cavity) per attempt.
#pragma once

#include <functional>
#include <vector>

#include "front/detail/advance.hpp"

namespace tetfront::front_detail {

class Closer {
 public:
  // `advance_queue` runs the ordinary front until the queue is empty.
  Closer(FrontState& state, Advancer& advancer, std::function<void()> advance_queue)
      : s_(state), advancer_(advancer), advance_queue_(std::move(advance_queue)) {}

  // Closes every gap it can; the others are appended to `unclosed`.
  void close_all(std::vector<UnclosedRegion>& unclosed);

 private:
  bool close_gap(Index seed);
  void dig(const Vec3& centre, double radius);
  void unpark_near(const Vec3& centre, double radius);
  bool parked_near(const Vec3& centre, double radius);
  bool pocket_around(const Vec3& centre, double radius, std::vector<Index>& pocket);
  bool fill_with_steiner(const std::vector<Index>& pocket);
  bool sees_all(const Vec3& p, const std::vector<Index>& pocket) const;
  void build_incidence();
  std::vector<Index> live_parked();
  Vec3 centroid(Index face) const;
  // Orders live face ids by creation serial (older first): the deterministic face order.
  auto by_serial() const {
    return [this](Index a, Index b) { return s_.faces[a].serial < s_.faces[b].serial; };
  }

  FrontState& s_;
  Advancer& advancer_;
  std::function<void()> advance_queue_;
  // node -> tets, compressed, for tets [0, incidence_tets_); later tets are scanned.
  std::vector<Index> incidence_offsets_;
  std::vector<Index> incidence_;
  std::size_t incidence_tets_ = 0;
  std::vector<Index> scratch_nodes_;
  std::vector<Index> scratch_tets_;
};

}  // namespace tetfront::front_detail
