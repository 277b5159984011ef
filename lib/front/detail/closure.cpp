#include "front/detail/closure.hpp"

#include <algorithm>
#include <cmath>

#include "geom/predicates.hpp"

namespace tetfront::front_detail {

namespace {
constexpr std::uint8_t kParked = 1;
constexpr std::uint8_t kAbandoned = 2;
}  // namespace

Vec3 Closer::centroid(Index face) const {
  const auto c = s_.corners(face);
  return (c[0] + c[1] + c[2]) / 3.0;
}

std::vector<Index> Closer::live_parked() {
  std::vector<Index> live;
  for (Index f : s_.parked)
    if (s_.faces[f].alive && s_.faces[f].parked == kParked) live.push_back(f);
  // Oldest face first (face slots are reused, so ids do not tell age; serials do).
  std::sort(live.begin(), live.end(), by_serial());
  live.erase(std::unique(live.begin(), live.end()), live.end());
  s_.parked = live;  // drop the dead entries for good
  return live;
}

void Closer::close_all(std::vector<UnclosedRegion>& unclosed) {
  std::size_t rounds_left = 4 * live_parked().size() + 64;
  for (;;) {
    const std::vector<Index> live = live_parked();
    if (live.empty()) return;
    const Index seed = live.front();
    if (rounds_left-- > 0 && close_gap(seed)) continue;
    // Give up on this gap: report the parked faces edge-connected to it.
    const Vec3 centre = centroid(seed);
    std::vector<Index> pocket;
    pocket_around(centre, 0.0, pocket);
    if (pocket.empty()) pocket.push_back(seed);
    UnclosedRegion region;
    Vec3 sum{};
    for (Index f : pocket) sum += centroid(f);
    region.centre = sum / static_cast<double>(pocket.size());
    for (Index f : pocket)
      for (Index v : s_.faces[f].v) region.radius = std::max(region.radius, distance(region.centre, s_.points[v]));
    region.faces_left = pocket.size();
    for (Index f : pocket) s_.faces[f].parked = kAbandoned;
    s_.faces[seed].parked = kAbandoned;
    unclosed.push_back(region);
  }
}

bool Closer::close_gap(Index seed) {
  const Vec3 centre = centroid(seed);
  const double h = std::max(s_.spacing(centre), s_.face_mean_edge(seed));
  double radius = 0.0;
  for (Index v : s_.faces[seed].v) radius = std::max(radius, distance(centre, s_.points[v]));
  radius = std::max(radius * s_.options.cavity_growth_factor, h);
  const double growth = s_.options.cavity_growth_factor;

  for (int attempt = 0; attempt < s_.options.gap_regeneration_attempts; ++attempt, radius *= growth) {
    dig(centre, radius);
    unpark_near(centre, radius + h);
    advance_queue_();
    if (!parked_near(centre, radius * growth + h)) return true;
  }
  if (!s_.options.allow_steiner) return false;
  for (int attempt = 0; attempt < s_.options.steiner_attempts; ++attempt, radius *= growth) {
    dig(centre, radius);
    unpark_near(centre, radius + h);
    std::vector<Index> pocket;
    if (pocket_around(centre, radius + h, pocket) && fill_with_steiner(pocket)) {
      advance_queue_();  // whatever the fan left (nothing, for a closed pocket)
      return !parked_near(centre, radius * growth + h);
    }
  }
  // Leave the gap re-advanced (no tets lost), then report it.
  advance_queue_();
  return false;
}

void Closer::build_incidence() {
  const std::size_t n = s_.points.size();
  incidence_offsets_.assign(n + 1, 0);
  for (std::size_t t = 0; t < s_.tets.size(); ++t)
    if (s_.tet_alive(static_cast<Index>(t)))
      for (Index v : s_.tets[t]) ++incidence_offsets_[v + 1];
  for (std::size_t i = 0; i < n; ++i) incidence_offsets_[i + 1] += incidence_offsets_[i];
  incidence_.resize(incidence_offsets_[n]);
  std::vector<Index> fill(incidence_offsets_.begin(), incidence_offsets_.end() - 1);
  for (std::size_t t = 0; t < s_.tets.size(); ++t)
    if (s_.tet_alive(static_cast<Index>(t)))
      for (Index v : s_.tets[t]) incidence_[fill[v]++] = static_cast<Index>(t);
  incidence_tets_ = s_.tets.size();
}

void Closer::dig(const Vec3& centre, double radius) {
  // Rebuild the incidence when the tets made since the last build would make the scan long.
  if (incidence_offsets_.empty() || s_.tets.size() - incidence_tets_ > 4096 + incidence_tets_ / 4)
    build_incidence();
  scratch_nodes_.clear();
  scratch_tets_.clear();
  const Vec3 reach{radius, radius, radius};
  const double radius2 = radius * radius;
  s_.point_grid.for_each_near(centre - reach, centre + reach, [&](Index q) {
    if (squared_distance(s_.points[q], centre) < radius2) scratch_nodes_.push_back(q);
  });
  for (Index q : scratch_nodes_)
    if (q + 1 < incidence_offsets_.size())
      for (Index k = incidence_offsets_[q]; k < incidence_offsets_[q + 1]; ++k) scratch_tets_.push_back(incidence_[k]);
  for (std::size_t t = incidence_tets_; t < s_.tets.size(); ++t) {
    if (!s_.tet_alive(static_cast<Index>(t))) continue;
    for (Index v : s_.tets[t])
      if (squared_distance(s_.points[v], centre) < radius2) {
        scratch_tets_.push_back(static_cast<Index>(t));
        break;
      }
  }
  std::sort(scratch_tets_.begin(), scratch_tets_.end());
  scratch_tets_.erase(std::unique(scratch_tets_.begin(), scratch_tets_.end()), scratch_tets_.end());
  std::size_t removed = 0;
  for (Index t : scratch_tets_)
    if (s_.tet_alive(t)) {
      s_.remove_tet(t);
      ++removed;
    }
  ++s_.counters.regenerations;
  s_.counters.regeneration_tets_removed += removed;
  s_.counters.largest_regeneration = std::max(s_.counters.largest_regeneration, removed);
}

void Closer::unpark_near(const Vec3& centre, double radius) {
  for (Index f : live_parked())
    if (distance(centroid(f), centre) <= radius) {
      s_.faces[f].parked = 0;
      s_.faces[f].deferrals = 0;
      s_.queue(f);
    }
}

bool Closer::parked_near(const Vec3& centre, double radius) {
  for (Index f : live_parked())
    if (distance(centroid(f), centre) <= radius) return true;
  return false;
}

bool Closer::pocket_around(const Vec3& centre, double radius, std::vector<Index>& pocket) {
  // Seed: the live front face nearest the centre among those within the radius (or the
  // nearest parked face when radius is 0), then breadth-first over shared edges.
  pocket.clear();
  Index seed = kNoIndex;
  double best = HUGE_VAL;
  const auto consider = [&](Index f) {
    if (!s_.faces[f].alive) return;
    const double d = distance(centroid(f), centre);
    if (d < best || (d == best && (seed == kNoIndex || s_.faces[f].serial < s_.faces[seed].serial))) {
      best = d;
      seed = f;
    }
  };
  if (radius > 0.0) {
    const Vec3 reach{radius, radius, radius};
    s_.face_grid.for_each_near(centre - reach, centre + reach, [&](Index f, const TriangleIds&) { consider(f); });
  } else {
    for (Index f : s_.parked) consider(f);
  }
  if (seed == kNoIndex) return false;
  constexpr std::size_t kMaxPocket = 50000;
  const std::uint32_t stamp = s_.next_visit();
  s_.first_visit(seed, stamp);
  pocket.push_back(seed);
  bool closed = true;
  for (std::size_t k = 0; k < pocket.size(); ++k) {
    const TriangleIds v = s_.faces[pocket[k]].v;
    for (int e = 0; e < 3; ++e) {
      const Index a = v[e], b = v[(e + 1) % 3];
      Box3 box;
      box.add(s_.points[a]);
      box.add(s_.points[b]);
      bool has_neighbour = false;
      s_.face_grid.for_each_near(box.lo, box.hi, [&](Index g, const TriangleIds& gv) {
        const bool has_a = gv[0] == a || gv[1] == a || gv[2] == a;
        const bool has_b = gv[0] == b || gv[1] == b || gv[2] == b;
        if (g == pocket[k] || !has_a || !has_b || !s_.faces[g].alive) return;
        has_neighbour = true;
        if (s_.first_visit(g, stamp)) pocket.push_back(g);
      });
      closed = closed && has_neighbour;
    }
    if (pocket.size() > kMaxPocket) return false;
  }
  std::sort(pocket.begin(), pocket.end(), by_serial());
  return closed;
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
    for (Index v : s_.faces[f].v) vertices.push_back(v);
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
  for (double margin : {0.2, 0.05, 0.01, 0.001}) {
    Vec3 p = vertex_centroid;
    for (int sweep = 0; sweep < 200; ++sweep) {
      bool moved = false;
      for (Index f : pocket) {
        const auto c = s_.corners(f);
        const Vec3 n = normalized(cross(c[1] - c[0], c[2] - c[0]));
        const double excess = dot(n, p - c[0]) + margin * size;
        if (excess > 0.0) {
          p -= excess * n;
          moved = true;
        }
      }
      if (!moved) break;
    }
    tries.push_back(p);
  }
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
    if (!valid) continue;  // the point stays unused (it is dropped from the output)
    for (Index f : pocket) {
      if (!s_.faces[f].alive) continue;
      const TriangleIds v = s_.faces[f].v;
      s_.insert_tet({v[0], v[2], v[1], id}, s_.faces[f].label);
      ++s_.counters.steiner_fan_tets;
    }
    ++s_.counters.steiner_points;
    return true;
  }
  return false;
}

}  // namespace tetfront::front_detail
