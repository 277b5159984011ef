// Closure of unclosurable gaps (paper section 4.1, made robust and bounded).
//
// When the queue is empty, every face still on the front is "parked": it found no valid
// fourth point after all its deferrals. Gaps are taken one at a time, oldest face first; the
// gap's reference length is h = the spacing at the face (its mean edge if there is none):
//   1. Regeneration: dig out every tet with a vertex within a ball around the gap (centre:
//      the face's centroid; radius: cavity_growth_factor x the distance to its farthest
//      vertex, at least h). The input facets are never removed: a dug tet's surface face
//      simply goes back on the front. The cavity is re-advanced by the ordinary front; if
//      faces near the gap are parked again, the ball grows by cavity_growth_factor and we
//      retry, up to gap_regeneration_attempts times. A re-advance that parks as many faces
//      near the gap as before is futile and stops the regeneration at once: the apex choice
//      is the (constrained) Delaunay one, which does not depend on the order the faces come
//      in, so the same cavity comes back with the same gap, and a bigger ball only repeats
//      more of the same work (that is what made closure run for minutes, see below).
//   2. Steiner point, first in the pocket as it stands (the edge-connected component of the
//      front around the gap, no dig), then after digs of growing balls. A point P that
//      strictly sees every face of a closed pocket from inside (orient3d Negative for all,
//      exact) makes the pocket star-shaped, so the fan of tets (face, P) fills it exactly. P
//      is tried at the vertex centroid, the area-weighted centroid, a relaxation towards the
//      kernel (project onto each violated half-space, with a shrinking margin), and face
//      centroids pushed inward. Every fan tet is also given the ordinary exact checks (which
//      catches a pocket holding another shell). P is strictly inside the domain, so never on
//      the boundary.
//   3. Partial fans: a pocket that no single point sees whole (input facets bound it, so no
//      dig can make it star-shaped) gets a Steiner point that strictly sees as many of its
//      faces as possible (tried at the vertex centroid, its relaxations towards the kernel and
//      points 0.5 and 0.2 of an edge inside each face); the tets (face, P) that pass the
//      ordinary exact checks, one after another against the front as it grows, are made, and
//      the ordinary front re-advances the rest with P as a candidate. Up to 160 rounds a gap
//      (with step 4's; it was 64).
//      On 60 jagged slabs (the unit test's, seeds 1-60) this took closure from 36 to 47
//      closed, each in under 2 s.
//   4. Grown cavities, when a partial fan finds no valid tet. Measured on the 13 slabs left:
//      the last pockets had 10-54 faces, only 0-4 of them input facets, and an empty kernel
//      (the Chebyshev LP's depth -1 to -24; one pocket of 10 faces had a kernel 0.05 deep that
//      the relaxation missed); the tries' fan tets were rejected ~45% wrong side, ~45%
//      intersection, ~10% node inside. They are not locked by input facets, so P is put at
//      the Chebyshev centre of the pocket's planes (a 4-unknown simplex: the point deepest in
//      the kernel, or least outside it), moved into the kernel of its input facets, and a few
//      points inside the faces nearest it; the tets behind the faces P does not strictly see
//      are taken in (a face of a tet already taken in looks past that tet: without this the
//      growth stopped at its second layer), up to 512 tets within the budget, and a tet that
//      touches another closed pocket takes that pocket in. Once P sees every face the cavity
//      is star-shaped around P (so P is strictly inside the domain) and is fanned after the
//      exact checks; a fan that fails them leaves the cavity to the ordinary front. When
//      every P's growth meets an input facet P does not see (the jagged seabed's facets near
//      a pocket often have no common kernel, so no single point can do), the first three
//      tries grow again keeping such facets in the cavity's boundary, and the cavity is fanned
//      in part: the faces P strictly sees get their tets if they pass the exact checks one
//      after another, the rest goes back to the ordinary front with P as a candidate. The
//      partial fans then go on (each round adds tets or takes a Steiner point back, within
//      the 160 rounds and the dig budget). Jagged slabs: 47 -> 58 of 60 closed with 64 rounds
//      (8 and 48 hit the round cap with budget left), 60 of 60 with 160; every mesh valid
//      (check_front_output), Steiner points strictly inside, slowest run 2.1 s (Release),
//      up to ~3900 tets dug out in all (the budget: 4096).
//   5. Otherwise the gap is left and reported as an UnclosedRegion (the pipeline names it in
//      a MeshingError).
// Bounds: every dig's radius is at most max_cavity_radius_factor x h, and all digs together
// remove at most max(4096, regeneration_budget x the ordinary front's tets) tets; past the
// budget only the no-dig Steiner fan is tried. Finding parked faces near a gap and a gap's
// pocket are face-grid queries (no scan of all parked faces). So closure costs
// O(tets) once (the node -> tets incidence) plus O(budget) re-advanced tets at worst.
//
// Why gaps appear (measured on the archipelago reproducer, 14 312 facets, z x 8, a clustering
// node of spacing 15): after the ordinary front 74 faces are left in 5 closed pockets of
// 10-26 faces, all within 70-200 of the clustering node and all where the depth changes fast,
// not in the thin shore wedge and not at the grading as such: one (26 faces) at the land wall
// y = 2980, where the seabed drops from min_depth 1.5 m to 12.2 m along 16 m of wall (wall
// facets fanned from one vertex, edges up to 58 against a spacing of ~25), and four on the
// channel's seabed, whose vertices 12-20 m apart differ by 6-10 m in depth, i.e. facets
// sloping up to ~5:1 after the x8 stretch. Such a surface is far from Delaunay (facets whose
// circumspheres hold nodes behind neighbouring facets): a constrained Delaunay
// tetrahedrization of facets and nodes need not exist (the Schönhardt prism is the extreme
// case), and the pocket's faces see no valid apex: of their candidates ~60% lie on the wrong
// side and ~40% make tets that cut the front (the whole run: 67.8k intersection and 13.3k
// node-inside rejections for 62.8k tets; the sphere: 15 and 0). 4 of the 5 pockets are
// star-shaped as they stand. The old closure regenerated each parked face's ball, growing it
// 1.6x up to 9 times and re-advancing it the same way each time, and never finished.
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
  void build_incidence();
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
  // node -> tets, compressed, for tets [0, incidence_tets_); later tets are scanned.
  std::vector<Index> incidence_offsets_;
  std::vector<Index> incidence_;
  std::size_t incidence_tets_ = 0;
  std::size_t dig_budget_ = 0;  // tets that digs may still remove
  std::vector<Index> scratch_nodes_;
  std::vector<Index> scratch_tets_;
  std::vector<Index> scratch_faces_;
  bool keep_unseen_facets_ = false;  // grow_star_cavity leaves input facets P does not see
};

}  // namespace tetfront::front_detail
