// Topology-preserving Douglas-Peucker (contract in the header).
//
// 1. Per ring, anchors (tag changes) split it into chains; each chain is simplified by
//    Douglas-Peucker (iterative, farthest vertex first, ties to the lower index).
// 2. Check round: the kept segments of all rings go into a uniform bucket grid (each segment
//    into every cell it passes); pairs sharing a cell are tested exactly (orient2d). A shortcut
//    is also wrong when its ring's orientation flips or when the region between it and the
//    chain it replaces holds another ring's representative vertex (its first anchor): then the
//    rings' nesting would change without any crossing.
// 3. Every wrong shortcut gets back its farthest dropped vertex; repeat from 2.
// Original segments (no dropped vertex) are never wrong, since the input rings are simple and
// disjoint, so each round either ends the loop or restores at least one vertex.
#include "coastal/detail/simplify_rings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "geom/cell_lists.hpp"
#include "geom/predicates.hpp"

namespace tetfront::coastal::detail {
namespace {

using plan::Vec2;

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double length2 = dot(ab, ab);
  double t = length2 > 0.0 ? dot(ap, ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 foot = a + t * ab;
  return std::hypot(p.x - foot.x, p.y - foot.y);
}

int orient(Vec2 a, Vec2 b, Vec2 c) {
  return sign_of(orient2d_projected(Vec3{a.x, a.y, 0.0}, Vec3{b.x, b.y, 0.0}, Vec3{c.x, c.y, 0.0}, 2));
}

// p on the closed segment ab, given that the three are collinear.
bool within(Vec2 p, Vec2 a, Vec2 b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Closed segments pq and rs share a point (exact).
bool segments_meet(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(r, p, q)) || (o2 == 0 && within(s, p, q)) || (o3 == 0 && within(p, r, s)) ||
         (o4 == 0 && within(q, r, s));
}

double signed_area(const std::vector<Vec2>& points) {
  double twice = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) twice += cross(points[k], points[(k + 1) % points.size()]);
  return 0.5 * twice;
}

// The state of one ring during simplification.
struct RingState {
  const plan::Ring* ring = nullptr;
  std::vector<char> keep;
  std::size_t representative = 0;  // a vertex that is always kept
  double original_area = 0.0;

  std::size_t size() const { return ring->points.size(); }
  Vec2 at(std::size_t k) const { return ring->points[k % size()]; }
  // The vertex of the open chain (from, from + length) farthest from the shortcut, or none.
  std::size_t farthest(std::size_t from, std::size_t length, double* distance = nullptr) const {
    std::size_t best = from;
    double best_distance = -1.0;
    for (std::size_t k = 1; k < length; ++k) {
      const double d = distance_to_segment(at(from + k), at(from), at(from + length));
      if (d > best_distance) best_distance = d, best = from + k;
    }
    if (distance) *distance = best_distance;
    return best % size();
  }
  std::vector<std::size_t> kept() const {
    std::vector<std::size_t> list;
    for (std::size_t k = 0; k < size(); ++k)
      if (keep[k]) list.push_back(k);
    return list;
  }
};

void douglas_peucker(RingState& state, std::size_t from, std::size_t length, double tolerance) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{from, length}};
  while (!stack.empty()) {
    const auto [a, n] = stack.back();
    stack.pop_back();
    if (n < 2) continue;
    double d = 0.0;
    const std::size_t split = state.farthest(a, n, &d);
    if (d <= tolerance) continue;
    state.keep[split] = 1;
    const std::size_t offset = (split + state.size() - a % state.size()) % state.size();
    stack.push_back({a, offset});
    stack.push_back({a + offset, n - offset});
  }
}

void initial_simplification(RingState& state, double tolerance) {
  const plan::Ring& ring = *state.ring;
  const std::size_t n = ring.points.size();
  state.keep.assign(n, 0);
  std::vector<std::size_t> anchors;
  for (std::size_t k = 0; k < n; ++k)
    if (ring.segment_tags[(k + n - 1) % n] != ring.segment_tags[k]) anchors.push_back(k);
  if (anchors.size() < 2) {
    const std::size_t first = anchors.empty() ? 0 : anchors.front();
    std::size_t far = first;
    double far_distance = -1.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = std::hypot(ring.points[k].x - ring.points[first].x, ring.points[k].y - ring.points[first].y);
      if (d > far_distance) far_distance = d, far = k;
    }
    anchors = {first, far};
    std::sort(anchors.begin(), anchors.end());
  }
  state.representative = anchors.front();
  for (std::size_t a : anchors) state.keep[a] = 1;
  for (std::size_t k = 0; k < anchors.size(); ++k) {
    const std::size_t from = anchors[k], to = anchors[(k + 1) % anchors.size()];
    douglas_peucker(state, from, (to + n - from) % n == 0 ? n : (to + n - from) % n, tolerance);
  }
}

// A kept segment: ring, first vertex, number of original segments it replaces.
struct Shortcut {
  std::size_t ring, from, length;
};

// The check round's grid: about one cell per kept segment, at most 4096 cells along the longer
// side.
GridLayout fit_buckets(const std::vector<RingState>& states, std::size_t segment_count) {
  Box3 box;
  for (const RingState& s : states)
    for (const Vec2 p : s.ring->points) box.add({p.x, p.y, 0.0});
  if (box.empty()) box.add({0.0, 0.0, 0.0});
  const double w = std::max(box.hi.x - box.lo.x, 1e-300), h = std::max(box.hi.y - box.lo.y, 1e-300);
  const double cell =
      std::max(std::sqrt(w * h / static_cast<double>(std::max<std::size_t>(segment_count, 1))), std::max(w, h) / 4096.0);
  return fit_grid(box, cell, std::numeric_limits<std::size_t>::max());
}

Vec3 at(Vec2 p) { return {p.x, p.y, 0.0}; }

// Point-in-polygon by crossing parity; the polygon is the chain from..from+length of the ring,
// closed by the shortcut.
bool inside_chain(const RingState& s, std::size_t from, std::size_t length, Vec2 p) {
  bool inside = false;
  for (std::size_t k = 0; k <= length; ++k) {
    const Vec2 a = s.at(from + k), b = k == length ? s.at(from) : s.at(from + k + 1);
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

// One check round: the shortcuts that must get a vertex back.
std::vector<Shortcut> find_conflicts(const std::vector<RingState>& states) {
  std::vector<Shortcut> shortcuts;
  std::vector<std::size_t> first_of_ring;
  std::vector<char> wrong;
  for (std::size_t r = 0; r < states.size(); ++r) {
    const std::vector<std::size_t> kept = states[r].kept();
    const std::size_t n = states[r].size();
    first_of_ring.push_back(shortcuts.size());
    for (std::size_t m = 0; m < kept.size(); ++m) {
      const std::size_t to = kept[(m + 1) % kept.size()];
      const std::size_t length = (to + n - kept[m]) % n == 0 ? n : (to + n - kept[m]) % n;
      shortcuts.push_back({r, kept[m], length});
    }
  }
  first_of_ring.push_back(shortcuts.size());
  wrong.assign(shortcuts.size(), 0);

  // Orientation (and degeneracy) of each simplified ring.
  for (std::size_t r = 0; r < states.size(); ++r) {
    std::vector<Vec2> points;
    for (std::size_t k = first_of_ring[r]; k < first_of_ring[r + 1]; ++k) points.push_back(states[r].at(shortcuts[k].from));
    const double area = points.size() >= 3 ? signed_area(points) : 0.0;
    if (area * states[r].original_area <= 0.0)
      for (std::size_t k = first_of_ring[r]; k < first_of_ring[r + 1]; ++k) wrong[k] = 1;
  }

  // Crossings between kept segments.
  const GridLayout grid = fit_buckets(states, shortcuts.size());
  const CellLists buckets(grid.cell_count(), shortcuts.size(), [&](std::size_t k, auto&& emit) {
    const Shortcut& s = shortcuts[k];
    grid.for_each_cell_on_segment(at(states[s.ring].at(s.from)), at(states[s.ring].at(s.from + s.length)), emit);
  });
  const auto conflict = [&](const Shortcut& s, const Shortcut& t) {
    const RingState& rs = states[s.ring];
    const Vec2 p = rs.at(s.from), q = rs.at(s.from + s.length);
    const Vec2 u = states[t.ring].at(t.from), v = states[t.ring].at(t.from + t.length);
    if (s.ring == t.ring) {
      const std::size_t n = rs.size();
      const bool s_then_t = (s.from + s.length) % n == t.from, t_then_s = (t.from + t.length) % n == s.from;
      if (s_then_t && t_then_s) return true;  // a two-vertex ring
      if (s_then_t) return orient(p, q, v) == 0 && dot(v - q, p - q) > 0.0;  // folds back along s
      if (t_then_s) return orient(u, v, q) == 0 && dot(q - v, u - v) > 0.0;
    }
    return segments_meet(p, q, u, v);
  };
  for (std::size_t c = 0; c < buckets.cell_count(); ++c) {
    const auto members = buckets.items(c);
    for (std::size_t a = 0; a < members.size(); ++a)
      for (std::size_t b = a + 1; b < members.size(); ++b) {
        const std::size_t i = members[a], j = members[b];
        if ((shortcuts[i].length > 1 || shortcuts[j].length > 1) && conflict(shortcuts[i], shortcuts[j])) wrong[i] = wrong[j] = 1;
      }
  }

  // Nesting: no other ring's representative may lie between a shortcut and its chain.
  const CellLists representatives(grid.cell_count(), states.size(), [&](std::size_t r, auto&& emit) {
    emit(grid.cell_of(at(states[r].at(states[r].representative))));
  });
  for (std::size_t k = 0; k < shortcuts.size(); ++k) {
    const Shortcut& s = shortcuts[k];
    if (s.length < 2 || wrong[k]) continue;
    const RingState& rs = states[s.ring];
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
    for (std::size_t m = 0; m <= s.length; ++m) {
      const Vec2 p = rs.at(s.from + m);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    grid.for_each_cell(at(lo), at(hi), [&](std::size_t c) {
      for (std::size_t r : representatives.items(c)) {
        if (wrong[k]) return;
        if (r != s.ring && inside_chain(rs, s.from, s.length, states[r].at(states[r].representative))) wrong[k] = 1;
      }
    });
  }

  std::vector<Shortcut> result;
  for (std::size_t k = 0; k < shortcuts.size(); ++k)
    if (wrong[k] && shortcuts[k].length > 1) result.push_back(shortcuts[k]);
  return result;
}

}  // namespace

SimplifyReport simplify_rings(std::vector<plan::Ring>& rings, double tolerance) {
  SimplifyReport report;
  for (const plan::Ring& ring : rings) report.vertices_before += ring.points.size();
  report.vertices_after = report.vertices_before;
  if (!(tolerance > 0.0) || rings.empty()) return report;

  std::vector<RingState> states(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    states[r].ring = &rings[r];
    states[r].original_area = signed_area(rings[r].points);
    initial_simplification(states[r], tolerance);
  }
  for (;;) {
    ++report.rounds;
    const std::vector<Shortcut> conflicts = find_conflicts(states);
    if (conflicts.empty()) break;
    for (const Shortcut& s : conflicts) {
      states[s.ring].keep[states[s.ring].farthest(s.from, s.length)] = 1;
      ++report.restored;
    }
  }

  report.vertices_after = 0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    plan::Ring simplified;
    for (std::size_t k : states[r].kept()) {
      simplified.points.push_back(rings[r].points[k]);
      simplified.segment_tags.push_back(rings[r].segment_tags[k]);
    }
    report.vertices_after += simplified.points.size();
    rings[r] = std::move(simplified);
  }
  return report;
}

}  // namespace tetfront::coastal::detail
