// Closure of the gaps the ordinary front leaves (paper section 4.1, made robust and bounded).
//
// When the queue is empty, every face still on the front is parked: it found no valid fourth
// point after all its deferrals. Gaps are taken one at a time, oldest parked face first (the
// seed); h = the spacing at the seed (its mean edge if there is none). close_gap tries, in turn:
//   1. Regeneration, up to gap_regeneration_attempts times: dig out every tet with a vertex
//      strictly within a ball around the seed (radius cavity_growth_factor x the seed's
//      circumradius, at least h; input facets are never removed), give the parked faces near
//      it back to the queue and re-advance. Done when no face is parked near the gap; else a
//      Steiner point in the gap's pocket (step 2's fill) is tried. The ball then grows by
//      cavity_growth_factor, up to max_cavity_radius_factor x h; regeneration stops early when
//      a re-advance after the first did not at least halve the faces parked near the gap (the
//      apex choice is the Delaunay one, so the same cavity tends to come back), or when the
//      budget cannot pay for the dig.
//   2. Steiner point in the pocket as it stands (the closed, edge-connected component of live
//      faces around the gap): fill_with_steiner tries points (vertex and area centroids,
//      relaxations towards the kernel of the face planes, points just inside faces) and fans
//      the pocket from the first one that strictly sees every face (exact orient3d) and whose
//      fan tets all pass the ordinary exact checks; else fill_star_cavity takes in the tets
//      behind the faces P does not see (at most 128, no other pocket) until P sees them all,
//      and fans that star-shaped cavity if every fan tet passes the checks. A fan that fails
//      them leaves the cavity open, its faces given back to the queue.
//   3. Digs of growing balls (up to steiner_attempts), each re-advanced and followed by step 2.
//   4. Up to kMaxPartialFans rounds (closure.cpp) of partial fans: the point that strictly
//      sees the most pocket faces gets the fan tets that pass the exact checks one after
//      another, and the front re-advances the rest with it as a candidate. When no point makes
//      a tet, fill_grown_cavity puts P at the Chebyshev centre of the pocket's face planes
//      (and a few more places), grows a cavity of up to 512 tets that may take in other
//      pockets until P sees it whole, and fans it after the exact checks (a failed fan's
//      faces go back to the queue); when P cannot see an input facet, the cavity keeps that
//      facet and is fanned in part.
//   5. Otherwise the gap is reported as an UnclosedRegion (the pipeline names it in a
//      MeshingError) and its faces are abandoned.
// Steiner points are always strictly inside the domain (P strictly sees the faces it fans).
// Bounds: every dig's radius is at most max_cavity_radius_factor x h, and all digs together
// remove at most max(4096, regeneration_budget x the ordinary front's tets) tets. Parked faces
// near a gap and a gap's pocket are face-grid queries; the tets of a node come from a node ->
// tets list that takes in each new tet once. So closure costs O(tets) once plus O(budget)
// re-advanced tets at worst, and logs its progress every 10 seconds. Its work (candidates given
// the exact checks) is capped at max(kMinClosureWork, closure_work_factor x the ordinary
// front's): past that, closure stops and reports every gap left at once. Why gaps appear and what each
// step closes (jagged slabs, the archipelago): docs/front.md.
#pragma once

#include <chrono>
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
  // Digs out the tets with a vertex strictly within the ball; false (and nothing dug) when the
  // closure budget cannot pay for them.
  bool dig(const Vec3& centre, double radius);
  void unpark_near(const Vec3& centre, double radius);
  std::size_t parked_near(const Vec3& centre, double radius);
  // The live parked face nearest `centre` within `radius` (ties: older), or kNoIndex.
  Index nearest_parked(const Vec3& centre, double radius);
  // The edge-connected component of live front faces holding `seed`, by serial; true when
  // closed (every edge has a neighbour) and of at most kMaxPocket faces.
  bool pocket_of(Index seed, std::vector<Index>& pocket);
  bool fill_with_steiner(const std::vector<Index>& pocket);
  // A Steiner point P inside a closed pocket that is not star-shaped: the tets behind the
  // faces P does not strictly see are taken into the pocket (at most 128, within the budget)
  // until P sees every face, and the pocket is fanned from P. False when no tried P works.
  bool fill_star_cavity(const std::vector<Index>& pocket);
  // Grows `boundary` (the pocket's faces, as front faces) by the tets behind the faces P does
  // not strictly see, until P sees all; the tets taken in are `removed` (not yet removed from
  // the state). With `merge_fronts`, a tet that touches another closed pocket takes that pocket
  // in; without, it fails. False when P cannot see a face no tet is behind (an input facet),
  // or past `max_tets`.
  bool grow_star_cavity(const Vec3& p, const std::vector<Index>& pocket, std::size_t max_tets, bool merge_fronts,
                        std::vector<TriangleIds>& boundary, std::vector<Index>& removed);
  // When partial fans stall: P at the Chebyshev centre of the pocket's planes (and a few more)
  // grows a cavity that may take in up to 512 tets and other pockets, and fans it. True when it
  // changed the front (fanned, or a cavity left open to re-advance).
  bool fill_grown_cavity(const std::vector<Index>& pocket);
  // Removes the cavity's tets and fans the faces of `boundary` the Steiner point `id` strictly
  // sees and whose tets pass the exact checks; the rest goes back to the ordinary front.
  void fan_part_of_cavity(Index id, const std::vector<TriangleIds>& boundary, const std::vector<Index>& removed);
  // A Steiner point inside a pocket no single point sees whole: it takes the pocket faces it
  // strictly sees, each fan tet given the ordinary exact checks, and the ordinary front goes on
  // with the point as a candidate. False when no tried point makes a valid tet.
  bool fill_partial_fan(const std::vector<Index>& pocket);
  // The live tet with these three vertices, or kNoIndex (an input facet's outer side).
  // Tets in `skip` are passed over (a cavity's tets, still alive until it is applied).
  Index tet_behind(const TriangleIds& face, const std::vector<Index>* skip = nullptr);
  bool sees_all(const Vec3& p, const std::vector<Index>& pocket) const;
  // The tet of front face `face` and the Steiner point `apex`, counted as a fan tet.
  void fan_tet(Index face, Index apex);
  void count_regeneration(std::size_t tets_removed);
  // Charges the dig budget for `removed`, takes those tets out and returns the front faces of
  // `boundary` (kNoIndex for one that is not on the front).
  std::vector<Index> open_cavity(const std::vector<TriangleIds>& boundary, const std::vector<Index>& removed);
  // Every face of the cavity is on the front and its tet with `apex` passes the exact checks.
  bool fan_is_valid(const std::vector<Index>& cavity, Index apex);
  // Appends the tets made since the last call to their nodes' lists (tet order).
  void index_new_tets();
  // Calls f(t) for every tet, live or dead, that has node v, in tet order.
  template <class F>
  void for_each_tet_of(Index v, F&& f);
  // An info line every 10 s: faces parked, gaps closed and given up, tets dug, Steiner points.
  void log_progress();
  Vec3 centroid(Index face) const;
  // A point moved from `start` towards the kernel of the faces: onto the side of each face
  // plane its normal points away from, `margin` beyond each plane it had to cross.
  Vec3 relax_into_kernel(Vec3 start, const std::vector<Index>& faces, double margin) const;
  // Visits each live parked face whose centroid is within `radius` of `centre` once.
  template <class F>
  void for_each_parked_near(const Vec3& centre, double radius, F&& f);
  // Orders live face ids by creation serial (older first): the deterministic face order.
  auto by_serial() const {
    return [this](Index a, Index b) { return s_.face(a).serial < s_.face(b).serial; };
  }

  FrontState& s_;
  Advancer& advancer_;
  std::function<void()> advance_queue_;
  // node -> tets, as one singly linked list per node over the tets' corners: first_use_[v] and
  // last_use_[v] are corner ids 4 t + i (kNoIndex: none), next_use_[4 t + i] the next corner of
  // the same node. Tets [0, indexed_tets_) are in the lists. Kept current instead of rebuilt,
  // so that no query scans the tets made since a rebuild (a real sea's closure spent 21
  // minutes in that scan).
  std::vector<Index> first_use_, last_use_, next_use_;
  std::size_t indexed_tets_ = 0;
  std::chrono::steady_clock::time_point last_progress_{};
  std::size_t gaps_closed_ = 0, gaps_given_up_ = 0;
  std::size_t dig_budget_ = 0;  // tets that digs may still remove
  // candidates_examined past which closure stops (FrontOptions::closure_work_factor)
  std::size_t work_limit_ = 0;
  bool out_of_work() const { return s_.counters.candidates_examined > work_limit_; }
  std::vector<Index> scratch_nodes_;
  std::vector<Index> scratch_tets_;
  std::vector<Index> scratch_faces_;
  bool keep_unseen_facets_ = false;  // grow_star_cavity leaves input facets P does not see
};

}  // namespace tetfront::front_detail
