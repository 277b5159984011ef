#include "front/detail/closure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <spdlog/spdlog.h>

#include "core/assert.hpp"
#include "front/detail/chebyshev.hpp"
#include "front/detail/shape.hpp"
#include "geom/predicates.hpp"

namespace tetfront::front_detail {

namespace {
// A pocket larger than this is not fanned (its kernel is then almost surely empty, and the
// checks would cost O(pocket^2)).
constexpr std::size_t kMaxPocket = 4096;
// Rounds of partial fans and grown cavities per gap (each adds a Steiner point and at least
// one tet, or takes tets out within the dig budget); docs/front.md says why 160.
constexpr int kMaxPartialFans = 160;
// Closure logs where it stands this often (a user watching a long closure must see it move).
constexpr std::chrono::seconds kProgressInterval{10};

}  // namespace

Vec3 Closer::relax_into_kernel(Vec3 start, const std::vector<Index>& faces, double margin) const {
  // Each sweep moves P across every face plane it lies on the normal side of, `margin` deep;
  // it stops when a sweep moves nothing (P is in the kernel) or after 200 sweeps.
  Vec3 p = start;
  for (int sweep = 0; sweep < 200; ++sweep) {
    bool moved = false;
    for (Index f : faces) {
      const auto c = s_.corners(f);
      const Vec3 n = normalized(cross(c[1] - c[0], c[2] - c[0]));
      const double excess = dot(n, p - c[0]) + margin;
      if (excess > 0.0) {
        p -= excess * n;
        moved = true;
      }
    }
    if (!moved) break;
  }
  return p;
}

void Closer::count_regeneration(std::size_t tets_removed) {
  ++s_.counters.regenerations;
  s_.counters.regeneration_tets_removed += tets_removed;
  s_.counters.largest_regeneration = std::max(s_.counters.largest_regeneration, tets_removed);
}

std::vector<Index> Closer::open_cavity(const std::vector<TriangleIds>& boundary, const std::vector<Index>& removed) {
  dig_budget_ -= removed.size();
  for (Index t : removed) s_.remove_tet(t);
  std::vector<Index> cavity;
  for (const TriangleIds& b : boundary) cavity.push_back(s_.find_face(b[0], b[1], b[2]));
  return cavity;
}

bool Closer::fan_is_valid(const std::vector<Index>& cavity, Index apex) {
  for (Index f : cavity)
    if (f == kNoIndex || advancer_.check_tet(f, apex, /*ignore_unused_interior=*/true) != Verdict::Valid) return false;
  return true;
}

void Closer::fan_tet(Index face, Index apex) {
  const TriangleIds v = s_.face(face).v;
  s_.insert_tet({v[0], v[2], v[1], apex}, s_.face(face).label);
  ++s_.counters.steiner_fan_tets;
}

Vec3 Closer::centroid(Index face) const {
  const auto c = s_.corners(face);
  return (c[0] + c[1] + c[2]) / 3.0;
}

template <class F>
void Closer::for_each_parked_near(const Vec3& centre, double radius, F&& f) {
  // A face whose centroid is within the radius has its box within the radius's box.
  scratch_faces_.clear();
  const Vec3 reach{radius, radius, radius};
  const std::uint32_t stamp = s_.next_visit();
  s_.face_grid.for_each_near(centre - reach, centre + reach, [&](Index g, const TriangleIds&) {
    if (s_.is_parked(g) && s_.first_visit(g, stamp) &&
        distance(centroid(g), centre) <= radius)
      scratch_faces_.push_back(g);
  });
  // Grid order is deterministic, but the callers may change the front: act on a sorted copy.
  std::sort(scratch_faces_.begin(), scratch_faces_.end(), by_serial());
  const std::vector<Index> found = scratch_faces_;
  for (Index g : found) f(g);
}

void Closer::close_all(std::vector<UnclosedRegion>& unclosed) {
  dig_budget_ = std::max<std::size_t>(
      4096, static_cast<std::size_t>(s_.options.regeneration_budget * static_cast<double>(s_.tets.size())));
  const std::size_t front_work = s_.counters.candidates_examined;
  work_limit_ = front_work + std::max(s_.options.closure_min_work,
                                      static_cast<std::size_t>(s_.options.closure_work_factor *
                                                               static_cast<double>(front_work)));
  // A front that spent its own budget has said so; closure does not try (work_limit_ is spent).
  if (s_.counters.front_out_of_work) work_limit_ = 0;
  bool stop_logged = s_.counters.front_out_of_work;
  std::size_t rounds_left = 4 * s_.live_parked().size() + 64;
  last_progress_ = std::chrono::steady_clock::now();
  for (;;) {
    gaps_given_up_ = unclosed.size();
    log_progress();
    const std::vector<Index> live = s_.live_parked();
    if (live.empty()) return;
    const Index seed = live.front();
    if (out_of_work() && !stop_logged) {
      spdlog::info("front: closure stopped: it gave {} candidates the exact checks, past its budget of {} ({} x the "
                   "ordinary front's {}, at least {}); the {} faces left are reported as unclosed",
                   s_.counters.candidates_examined - front_work, work_limit_ - front_work,
                   s_.options.closure_work_factor, front_work, s_.options.closure_min_work, live.size());
      stop_logged = true;
    }
    const bool closed = !out_of_work() && rounds_left-- > 0 && close_gap(seed);
    TETFRONT_PARANOID_ASSERT("front", (s_.check_invariants(), true), "after a gap");
    if (closed) {
      ++gaps_closed_;
      continue;
    }
    // Give up on this gap: report the faces edge-connected to the parked face nearest it.
    const Vec3 centre = centroid(seed);
    const Index near = s_.is_parked(seed) ? seed : nearest_parked(centre, HUGE_VAL);
    std::vector<Index> pocket;
    if (near != kNoIndex) pocket_of(near, pocket);
    if (pocket.empty()) pocket.push_back(seed);
    UnclosedRegion region;
    Vec3 sum{};
    for (Index f : pocket) sum += centroid(f);
    region.centre = sum / static_cast<double>(pocket.size());
    for (Index f : pocket)
      for (Index v : s_.face(f).v) region.radius = std::max(region.radius, distance(region.centre, s_.points[v]));
    region.faces_left = pocket.size();
    for (Index f : pocket) s_.abandon(f);
    if (s_.face(seed).alive) s_.abandon(seed);
    unclosed.push_back(region);
  }
}

void Closer::log_progress() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_progress_ < kProgressInterval) return;
  last_progress_ = now;
  spdlog::info("front: closing gaps: {} faces parked, {} gap(s) closed, {} given up, {} tets dug out, {} Steiner point(s)",
               s_.live_parked().size(), gaps_closed_, gaps_given_up_, s_.counters.regeneration_tets_removed,
               s_.counters.steiner_points);
}

bool Closer::close_gap(Index seed) {
  const Vec3 centre = centroid(seed);
  // h: the local spacing (a long wall facet in a thin part is no measure of the cells there:
  // the archipelago's and the slab's are 2-4x the spacing, and balls sized by them took in
  // most of a slab at once).
  const double spacing = s_.spacing(centre);
  const double h = spacing > 0.0 ? spacing : s_.face_mean_edge(seed);
  const double growth = s_.options.cavity_growth_factor;
  double radius = 0.0;
  for (Index v : s_.face(seed).v) radius = std::max(radius, distance(centre, s_.points[v]));
  radius = std::max(radius * growth, h);
  const double max_radius = std::max(s_.options.max_cavity_radius_factor * h, radius);
  const double first_radius = radius;

  // 1. Regeneration, each re-advance followed by a Steiner point in the gap's pocket if it
  // is still there (step 2 of the header), the ball growing while the budget lasts.
  std::vector<Index> pocket;
  const auto steiner_in_pocket = [&](double around) {
    if (!s_.options.allow_steiner) return false;
    const Index near = nearest_parked(centre, around);
    if (near == kNoIndex || !pocket_of(near, pocket)) return false;
    if (!fill_with_steiner(pocket) && !fill_star_cavity(pocket)) return false;
    advance_queue_();  // whatever the fan left (nothing, for a closed pocket)
    return true;
  };
  for (int attempt = 0; attempt < s_.options.gap_regeneration_attempts; ++attempt) {
    const std::size_t before = parked_near(centre, radius * growth + h);
    if (!dig(centre, radius)) break;
    unpark_near(centre, radius + h);
    advance_queue_();
    const std::size_t after = parked_near(centre, radius * growth + h);
    if (after == 0) return true;
    if (out_of_work()) return false;
    if (steiner_in_pocket(radius + h)) return true;  // faces parked elsewhere are gaps of their own
    // The apex choice does not depend on the order faces come in, so a re-advance that did not
    // at least halve the faces parked around the gap will seldom do better in a bigger ball
    // (measured on the archipelago: 74 -> 64 -> 64 and 34 -> 24 -> 24 at 5000 tets a dig).
    if (2 * after > before && attempt > 0) break;
    if (radius >= max_radius) break;
    radius = std::min(max_radius, radius * growth);
  }
  if (!s_.options.allow_steiner || out_of_work()) return false;

  // 2. Without (more) regeneration: the pocket as it stands, then dug balls.
  if (steiner_in_pocket(first_radius + h)) return true;
  // 3. Digs of growing balls, each re-advanced and followed by a Steiner point in the new
  // pocket: a dug ball's own boundary holds input facets a point seldom sees all of, but the
  // re-advance leaves a different, smaller pocket.
  radius = std::min(max_radius, first_radius * growth);
  for (int attempt = 0; attempt < s_.options.steiner_attempts; ++attempt) {
    if (!dig(centre, radius)) break;
    unpark_near(centre, radius + h);
    advance_queue_();
    if (parked_near(centre, radius * growth + h) == 0 || steiner_in_pocket(radius + h)) return true;
    if (out_of_work()) return false;
    if (radius >= max_radius) break;
    radius = std::min(max_radius, radius * growth);
  }
  // 4. Partial fans: a Steiner point that sees part of the pocket fills what it sees, and the
  // front re-advances the rest with the new point as a candidate, until the gap is closed or
  // a point finds nothing to fill.
  advance_queue_();
  for (int fan = 0; fan < kMaxPartialFans; ++fan) {
    log_progress();
    const Index near = nearest_parked(centre, max_radius + h);
    if (near == kNoIndex) return true;
    if (out_of_work()) return false;
    pocket_of(near, pocket);
    if (!fill_partial_fan(pocket) && !fill_grown_cavity(pocket)) break;
    unpark_near(centre, max_radius + h);
    advance_queue_();
  }
  // Leave the gap re-advanced (no tets lost), then report it.
  return false;
}

void Closer::index_new_tets() {
  if (first_use_.size() < s_.points.size()) {
    first_use_.resize(s_.points.size(), kNoIndex);
    last_use_.resize(s_.points.size(), kNoIndex);
  }
  next_use_.resize(4 * s_.tets.size(), kNoIndex);
  for (std::size_t t = indexed_tets_; t < s_.tets.size(); ++t) {
    if (!s_.tet_alive(static_cast<Index>(t))) continue;  // dug out already: never alive again
    for (int i = 0; i < 4; ++i) {
      const Index v = s_.tets[t][i], use = static_cast<Index>(4 * t + i);
      if (last_use_[v] == kNoIndex) first_use_[v] = use;
      else next_use_[last_use_[v]] = use;
      last_use_[v] = use;
    }
  }
  indexed_tets_ = s_.tets.size();
}

template <class F>
void Closer::for_each_tet_of(Index v, F&& f) {
  index_new_tets();
  if (v >= first_use_.size()) return;
  for (Index use = first_use_[v]; use != kNoIndex; use = next_use_[use]) f(use / 4);
}

bool Closer::dig(const Vec3& centre, double radius) {
  scratch_nodes_.clear();
  scratch_tets_.clear();
  const Vec3 reach{radius, radius, radius};
  const double radius2 = radius * radius;
  s_.point_grid.for_each_near(centre - reach, centre + reach, [&](Index q) {
    if (squared_distance(s_.points[q], centre) < radius2) scratch_nodes_.push_back(q);
  });
  for (Index q : scratch_nodes_)
    for_each_tet_of(q, [&](Index t) { scratch_tets_.push_back(t); });
  std::sort(scratch_tets_.begin(), scratch_tets_.end());
  scratch_tets_.erase(std::unique(scratch_tets_.begin(), scratch_tets_.end()), scratch_tets_.end());
  std::size_t live = 0;
  for (Index t : scratch_tets_) live += s_.tet_alive(t);
  if (live > dig_budget_) return false;  // smaller digs of later gaps may still be paid
  dig_budget_ -= live;
  log_progress();
  for (Index t : scratch_tets_)
    if (s_.tet_alive(t)) s_.remove_tet(t);
  count_regeneration(live);
  return true;
}

void Closer::unpark_near(const Vec3& centre, double radius) {
  for_each_parked_near(centre, radius, [&](Index f) { s_.give_back(f); });
}

std::size_t Closer::parked_near(const Vec3& centre, double radius) {
  std::size_t count = 0;
  for_each_parked_near(centre, radius, [&](Index) { ++count; });
  return count;
}

Index Closer::nearest_parked(const Vec3& centre, double radius) {
  Index best = kNoIndex;
  double best_distance = HUGE_VAL;
  const auto consider = [&](Index f) {
    const double d = distance(centroid(f), centre);
    if (d < best_distance || (d == best_distance && s_.face(f).serial < s_.face(best).serial)) {
      best_distance = d;
      best = f;
    }
  };
  if (std::isfinite(radius)) {
    for_each_parked_near(centre, radius, consider);
  } else {
    for (Index f : s_.live_parked()) consider(f);
  }
  return best;
}

bool Closer::pocket_of(Index seed, std::vector<Index>& pocket) {
  // Breadth-first over shared edges, the neighbours found in the face grid.
  pocket.clear();
  const std::uint32_t stamp = s_.next_visit();
  s_.first_visit(seed, stamp);
  pocket.push_back(seed);
  bool closed = true;
  for (std::size_t k = 0; k < pocket.size(); ++k) {
    const TriangleIds v = s_.face(pocket[k]).v;
    for (int e = 0; e < 3; ++e) {
      const Index a = v[e], b = v[(e + 1) % 3];
      Box3 box;
      box.add(s_.points[a]);
      box.add(s_.points[b]);
      bool has_neighbour = false;
      s_.face_grid.for_each_near(box.lo, box.hi, [&](Index g, const TriangleIds& gv) {
        const bool has_a = gv[0] == a || gv[1] == a || gv[2] == a;
        const bool has_b = gv[0] == b || gv[1] == b || gv[2] == b;
        if (g == pocket[k] || !has_a || !has_b || !s_.face(g).alive) return;
        has_neighbour = true;
        if (s_.first_visit(g, stamp)) pocket.push_back(g);
      });
      closed = closed && has_neighbour;
    }
    if (pocket.size() > kMaxPocket) closed = false;
    if (!closed) break;
  }
  std::sort(pocket.begin(), pocket.end(), by_serial());
  return closed;
}

Index Closer::tet_behind(const TriangleIds& face, const std::vector<Index>* skip) {
  // The live tet with the face's three vertices: the first among the tets of its first vertex.
  const auto has_all = [&](Index t) {
    if (!s_.tet_alive(t)) return false;
    if (skip && std::find(skip->begin(), skip->end(), t) != skip->end()) return false;
    const TetIds& x = s_.tets[t];
    for (Index v : face)
      if (x[0] != v && x[1] != v && x[2] != v && x[3] != v) return false;
    return true;
  };
  Index found = kNoIndex;
  for_each_tet_of(face[0], [&](Index t) {
    if (found == kNoIndex && has_all(t)) found = t;
  });
  return found;
}

bool Closer::grow_star_cavity(const Vec3& p, const std::vector<Index>& pocket, std::size_t max_tets, bool merge_fronts,
                              std::vector<TriangleIds>& boundary, std::vector<Index>& removed) {
  // Grow the cavity on a copy of the pocket's faces: a face P does not strictly see takes in
  // the tet behind it (its faces toggle, as FrontState::remove_tet does). A surface facet P
  // does not see, or too many tets: give up P. A tet touching another part of the front gives
  // up P too, unless `merge_fronts`: then that part's closed pocket joins the cavity (the face
  // between them vanishes with the tet).
  boundary.clear();
  for (Index f : pocket) boundary.push_back(s_.face(f).v);
  removed.clear();
  std::vector<Index> members;  // the front faces in the cavity (pocket_of takes its own stamps)
  if (merge_fronts) members = pocket;
  std::vector<Index> other;
  const auto find_in_boundary = [&](const TriangleIds& key) {
    return std::find_if(boundary.begin(), boundary.end(),
                        [&](const TriangleIds& b) { return sorted_triple(b[0], b[1], b[2]) == key; });
  };
  for (std::size_t k = 0; k < boundary.size();) {
    const TriangleIds fv = boundary[k];
    if (orient3d(s_.points[fv[0]], s_.points[fv[1]], s_.points[fv[2]], p) == Orientation::Negative) {
      ++k;
      continue;
    }
    // A face of a tet taken in has that tet too: the tet behind it is the other one.
    const Index t = tet_behind(fv, merge_fronts ? &removed : nullptr);
    if (t == kNoIndex && keep_unseen_facets_) {
      ++k;  // an input facet P does not see stays in the cavity's boundary, unfanned
      continue;
    }
    if (t == kNoIndex || removed.size() >= max_tets || std::find(removed.begin(), removed.end(), t) != removed.end()) return false;
    removed.push_back(t);
    for (int i = 0; i < 4; ++i) {
      const TriangleIds out = tet_face(s_.tets[t], i);
      const TriangleIds key = sorted_triple(out[0], out[1], out[2]);
      const auto it = find_in_boundary(key);
      if (it != boundary.end()) {
        boundary.erase(it);
        continue;
      }
      const Index g = s_.find_face(out[0], out[1], out[2]);
      if (g == kNoIndex) {
        boundary.push_back(out);
        continue;
      }
      // The tet joins another part of the front, g seen from the other side.
      if (!merge_fronts || std::find(members.begin(), members.end(), g) != members.end()) return false;
      const bool closed = pocket_of(g, other);
      if (!closed || boundary.size() + other.size() > kMaxPocket) return false;
      for (Index o : other) {
        members.push_back(o);
        if (o != g) boundary.push_back(s_.face(o).v);
      }
    }
    k = 0;  // the boundary changed: check it again from the start
  }
  return true;
}

bool Closer::fill_star_cavity(const std::vector<Index>& pocket) {
  // P: first points of the kernel of the pocket's faces that no dig can remove (the input
  // facets, with no tet behind them), then of all its faces, found by relaxation (P moved onto
  // the inner side of each violated plane with a margin), then points just inside each face.
  // P needs not be inside the pocket at first: the cavity grows until P sees all its faces,
  // and a closed surface whose every face P strictly sees from its inner side is star-shaped
  // around P, with P inside (the fan tets are checked all the same).
  std::vector<Vec3> tries;
  Vec3 sum{};
  double size = 0.0;
  std::vector<Index> fixed_faces;
  for (Index f : pocket) {
    for (Index v : s_.face(f).v) sum += s_.points[v];
    size = std::max(size, s_.face_mean_edge(f));
    if (tet_behind(s_.face(f).v) == kNoIndex) fixed_faces.push_back(f);
  }
  const Vec3 middle = sum / static_cast<double>(3 * pocket.size());
  for (double margin : {0.1, 0.02, 0.002}) {
    if (!fixed_faces.empty()) tries.push_back(relax_into_kernel(middle, fixed_faces, margin * size));
    tries.push_back(relax_into_kernel(middle, pocket, margin * size));
  }
  std::vector<std::pair<double, Index>> faces;  // nearest the middle first
  for (Index f : pocket) faces.push_back({distance(centroid(f), middle), f});
  std::sort(faces.begin(), faces.end(), [this](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : s_.face(a.second).serial < s_.face(b.second).serial;
  });
  for (std::size_t k = 0; k < faces.size() && k < 8; ++k) {
    const Index f = faces[k].second;
    const auto c = s_.corners(f);
    const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
    const double nn = norm(n);
    if (!(nn > 0.0)) continue;
    const double edge = s_.face_mean_edge(f);
    for (double height : {0.5, 0.25, 0.1}) tries.push_back(centroid(f) - (height * edge / nn) * n);
  }
  constexpr std::size_t kMaxCavityTets = 128;
  std::vector<Index> removed;
  std::vector<TriangleIds> boundary;
  for (const Vec3& p : tries) {
    const Index id = s_.add_steiner_point(p);
    const bool ok = grow_star_cavity(p, pocket, kMaxCavityTets, /*merge_fronts=*/false, boundary, removed);
    if (!ok || removed.size() > dig_budget_) {
      s_.drop_last_steiner_point();
      continue;
    }
    // Apply: remove the tets (the front becomes `boundary`), check every fan tet, fan.
    const std::vector<Index> cavity = open_cavity(boundary, removed);
    const bool valid = fan_is_valid(cavity, id);
    if (valid) {
      for (Index f : cavity) fan_tet(f, id);
      ++s_.counters.steiner_points;
      if (!removed.empty()) count_regeneration(removed.size());
      return true;
    }
    // Not valid after all (a node or face the visibility test cannot see): the cavity is left
    // open for the ordinary front to re-advance.
    ++s_.counters.star_fans_rejected;
    for (Index f : cavity)
      if (f != kNoIndex) s_.give_back(f);
    s_.drop_last_steiner_point();
    TETFRONT_PARANOID_ASSERT("front", (s_.check_invariants(), true), "after a rejected star fan");
    return false;
  }
  return false;
}

void Closer::fan_part_of_cavity(Index id, const std::vector<TriangleIds>& boundary, const std::vector<Index>& removed) {
  // The cavity's tets are removed; the faces P strictly sees get their fan tet when it passes
  // the exact checks against the front as it now stands, the others are given back to the
  // ordinary front (P is then one of its candidates).
  const std::vector<Index> cavity = open_cavity(boundary, removed);
  if (!removed.empty()) count_regeneration(removed.size());
  std::size_t made = 0;
  const Vec3 p = s_.points[id];
  for (Index f : cavity) {
    if (f == kNoIndex || !s_.face(f).alive) continue;
    const auto c = s_.corners(f);
    if (orient3d(c[0], c[1], c[2], p) != Orientation::Negative) continue;
    if (advancer_.check_tet(f, id, /*ignore_unused_interior=*/true) != Verdict::Valid) continue;
    fan_tet(f, id);
    ++made;
  }
  for (Index f : cavity)
    if (f != kNoIndex && s_.face(f).alive) s_.give_back(f);
  if (made == 0) {
    s_.drop_last_steiner_point();
  } else {
    ++s_.counters.steiner_points;
  }
}

bool Closer::fill_grown_cavity(const std::vector<Index>& pocket) {
  // P: the Chebyshev centre of the pocket's face planes (the point deepest in the kernel, or
  // the one least outside it when the kernel is empty), of its input facets (which no dig
  // removes), and points just inside the faces nearest the centre. Each P grows a cavity (up to
  // kMaxGrownTets tets, merging the other pockets it meets) until it sees every face; the
  // first P whose fan passes the exact checks fills it.
  constexpr std::size_t kMaxGrownTets = 512;
  std::vector<Vec3> normals, fixed_normals;
  std::vector<double> offsets, fixed_offsets;
  Box3 box;
  for (Index f : pocket) {
    const auto c = s_.corners(f);
    const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
    for (const Vec3& q : c) box.add(q);
    if (!(norm(n) > 0.0)) continue;
    const Vec3 u = normalized(n);
    normals.push_back(u);
    offsets.push_back(dot(u, c[0]));
    if (tet_behind(s_.face(f).v) == kNoIndex) {
      fixed_normals.push_back(u);
      fixed_offsets.push_back(dot(u, c[0]));
    }
  }
  if (normals.empty()) return false;
  std::vector<Vec3> tries;
  const Chebyshev all = chebyshev_centre(normals, offsets, box);
  tries.push_back(all.centre);
  std::vector<Index> fixed_faces;
  for (Index f : pocket)
    if (tet_behind(s_.face(f).v) == kNoIndex) fixed_faces.push_back(f);
  double size = 0.0;
  for (Index f : pocket) size = std::max(size, s_.face_mean_edge(f));
  if (!fixed_faces.empty()) {
    // The input facets bound every cavity: P must see them, whatever else it misses.
    for (double margin : {0.1, 0.02}) tries.push_back(relax_into_kernel(all.centre, fixed_faces, margin * size));
    tries.push_back(chebyshev_centre(fixed_normals, fixed_offsets, box).centre);
  }
  std::vector<std::pair<double, Index>> faces;  // nearest the centre first
  for (Index f : pocket) faces.push_back({distance(centroid(f), all.centre), f});
  std::sort(faces.begin(), faces.end(), [this](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : s_.face(a.second).serial < s_.face(b.second).serial;
  });
  for (std::size_t k = 0; k < faces.size() && k < 4; ++k) {
    const auto c = s_.corners(faces[k].second);
    const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
    const double nn = norm(n);
    if (nn > 0.0) tries.push_back(centroid(faces[k].second) - (0.3 * s_.face_mean_edge(faces[k].second) / nn) * n);
  }
  std::vector<Index> removed;
  std::vector<TriangleIds> boundary;
  // First pass: a P whose cavity it sees whole. Second pass, on the first three tries: the
  // input facets P does not see are kept in the cavity's boundary and the cavity is fanned in
  // part (each tet checked against the front as it grows), the ordinary front doing the rest.
  const std::size_t first_pass = tries.size();
  for (std::size_t k = 0; k < first_pass && k < 3; ++k) tries.push_back(tries[k]);
  for (std::size_t k = 0; k < tries.size(); ++k) {
    const Vec3 p = tries[k];
    const Index id = s_.add_steiner_point(p);
    keep_unseen_facets_ = k >= first_pass;
    const bool ok = grow_star_cavity(p, pocket, std::min(kMaxGrownTets, dig_budget_), /*merge_fronts=*/true, boundary, removed);
    if (!ok) {
      s_.drop_last_steiner_point();
      continue;
    }
    if (keep_unseen_facets_) {
      keep_unseen_facets_ = false;
      fan_part_of_cavity(id, boundary, removed);
      return true;
    }
    const std::vector<Index> cavity = open_cavity(boundary, removed);
    const bool valid = fan_is_valid(cavity, id);
    if (!removed.empty()) count_regeneration(removed.size());
    if (!valid) {
      // Left open for the ordinary front to re-advance (a different pocket comes back).
      ++s_.counters.grown_fans_rejected;
      for (Index f : cavity)
        if (f != kNoIndex) s_.give_back(f);
      s_.drop_last_steiner_point();
      return true;
    }
    for (Index f : cavity) fan_tet(f, id);
    ++s_.counters.steiner_points;
    return true;
  }
  return false;
}

bool Closer::sees_all(const Vec3& p, const std::vector<Index>& pocket) const {
  for (Index f : pocket) {
    const auto c = s_.corners(f);
    if (orient3d(c[0], c[1], c[2], p) != Orientation::Negative) return false;
  }
  return true;
}

bool Closer::fill_with_steiner(const std::vector<Index>& pocket) {
  // Candidate positions, best first.
  std::vector<Vec3> tries;
  Vec3 vertex_sum{}, area_sum{};
  double area_total = 0.0;
  std::vector<Index> vertices;
  for (Index f : pocket)
    for (Index v : s_.face(f).v) vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for (Index v : vertices) vertex_sum += s_.points[v];
  const Vec3 vertex_centroid = vertex_sum / static_cast<double>(vertices.size());
  double size = 0.0;
  for (Index f : pocket) {
    const double a = s_.face_area(f);
    area_sum += a * centroid(f);
    area_total += a;
    size = std::max(size, s_.face_mean_edge(f));
  }
  tries.push_back(vertex_centroid);
  if (area_total > 0.0) tries.push_back(area_sum / area_total);
  // Relaxation towards the kernel: P moves onto the inner side of each violated face plane
  // with a margin; the margin shrinks when a sweep does not converge.
  for (double margin : {0.2, 0.05, 0.01, 0.001})
    tries.push_back(relax_into_kernel(vertex_centroid, pocket, margin * size));
  for (std::size_t k = 0; k < pocket.size() && k < 64; ++k) {
    const auto c = s_.corners(pocket[k]);
    const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
    const double nn = norm(n);
    if (nn > 0.0) tries.push_back(centroid(pocket[k]) - (0.3 * s_.face_mean_edge(pocket[k]) / nn) * n);
  }
  for (const Vec3& p : tries) {
    if (!sees_all(p, pocket)) continue;
    const Index id = s_.add_steiner_point(p);
    bool valid = true;
    for (Index f : pocket)
      if (advancer_.check_tet(f, id, /*ignore_unused_interior=*/true) != Verdict::Valid) {
        valid = false;
        break;
      }
    if (!valid) {
      s_.drop_last_steiner_point();
      continue;
    }
    for (Index f : pocket) {
      if (!s_.face(f).alive) continue;
      fan_tet(f, id);
    }
    ++s_.counters.steiner_points;
    return true;
  }
  return false;
}

bool Closer::fill_partial_fan(const std::vector<Index>& pocket) {
  // Positions: the pocket's vertex centroid, its relaxations towards the kernel, and points
  // just inside each face; the one that strictly sees the most pocket faces is tried first.
  Vec3 sum{};
  double size = 0.0;
  for (Index f : pocket) {
    for (Index v : s_.face(f).v) sum += s_.points[v];
    size = std::max(size, s_.face_mean_edge(f));
  }
  const Vec3 middle = sum / static_cast<double>(3 * pocket.size());
  std::vector<Vec3> tries{middle};
  for (double margin : {0.1, 0.01}) tries.push_back(relax_into_kernel(middle, pocket, margin * size));
  for (std::size_t k = 0; k < pocket.size() && k < 64; ++k) {
    const auto c = s_.corners(pocket[k]);
    const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
    const double nn = norm(n);
    if (!(nn > 0.0)) continue;
    const double edge = s_.face_mean_edge(pocket[k]);
    for (double height : {0.5, 0.2}) tries.push_back(centroid(pocket[k]) - (height * edge / nn) * n);
  }
  std::vector<std::pair<std::size_t, std::size_t>> ranked;  // (-faces seen, try)
  for (std::size_t t = 0; t < tries.size(); ++t) {
    std::size_t seen = 0;
    for (Index f : pocket) {
      const auto c = s_.corners(f);
      seen += orient3d(c[0], c[1], c[2], tries[t]) == Orientation::Negative;
    }
    if (seen > 0) ranked.push_back({pocket.size() - seen, t});
  }
  std::sort(ranked.begin(), ranked.end());
  for (std::size_t r = 0; r < ranked.size() && r < 16; ++r) {
    const Vec3 p = tries[ranked[r].second];
    const Index id = s_.add_steiner_point(p);
    std::size_t made = 0;
    for (Index f : pocket) {
      if (!s_.face(f).alive) continue;
      const auto c = s_.corners(f);
      if (orient3d(c[0], c[1], c[2], p) != Orientation::Negative) continue;
      // Each tet is checked against the front as it now stands (the fan's own faces included),
      // so the tets of one fan never overlap each other either.
      if (advancer_.check_tet(f, id, /*ignore_unused_interior=*/true) != Verdict::Valid) continue;
      fan_tet(f, id);
      ++made;
    }
    if (made == 0) {
      s_.drop_last_steiner_point();
      continue;
    }
    ++s_.counters.steiner_points;
    return true;
  }
  return false;
}

}  // namespace tetfront::front_detail
