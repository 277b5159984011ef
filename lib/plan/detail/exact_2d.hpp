// Exact 2D predicates on plan points: orientation (through geom's exact orient2d_projected on
// the x-y plane), point-on-segment for collinear points, contact of closed segments, and
// point-in-polygon parity. Every topological decision of the plan module goes through these;
// none uses a tolerance. Cost: a filtered orient2d each (a few flops; exact fallback only on
// near-degenerate input).
#pragma once

#include <algorithm>
#include <vector>

#include "geom/predicates.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

// Positive when a, b, c run counter-clockwise (c left of the directed line a->b).
inline int orient(Vec2 a, Vec2 b, Vec2 c) {
  return sign_of(orient2d_projected({a.x, a.y, 0.0}, {b.x, b.y, 0.0}, {c.x, c.y, 0.0}, 2));
}

// Precondition: p, q, x collinear. True when x lies on the closed segment pq (exact: only
// coordinate comparisons).
inline bool within_collinear(Vec2 p, Vec2 q, Vec2 x) {
  return std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= x.y &&
         x.y <= std::max(p.y, q.y);
}

// True when the closed segments pq and rs share at least one point.
inline bool segments_meet(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const int o1 = orient(p, q, r), o2 = orient(p, q, s);
  if (o1 * o2 > 0) return false;
  const int o3 = orient(r, s, p), o4 = orient(r, s, q);
  if (o3 * o4 > 0) return false;
  if (o1 != 0 || o2 != 0 || o3 != 0 || o4 != 0) {
    // Not all collinear: a proper crossing, or an endpoint on the other segment.
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && within_collinear(p, q, r)) || (o2 == 0 && within_collinear(p, q, s)) ||
           (o3 == 0 && within_collinear(r, s, p)) || (o4 == 0 && within_collinear(r, s, q));
  }
  return within_collinear(p, q, r) || within_collinear(p, q, s) || within_collinear(r, s, p) ||
         within_collinear(r, s, q);
}

// Segments v->x and v->y share the endpoint v (x != v, y != v). True when they share more
// than v: they run along the same ray (collinear and one far end on the other segment).
inline bool shared_end_segments_overlap(Vec2 v, Vec2 x, Vec2 y) {
  if (orient(v, x, y) != 0) return false;
  return within_collinear(v, x, y) || within_collinear(v, y, x);
}

// Parity of crossings of the ray from `point` towards +x with the closed polygon `ring`.
// Precondition: `point` is not on the polygon. Exact: an edge straddling the line y = point.y
// (half-open rule: one endpoint strictly above, the other at or below) crosses the ray right
// of the point iff the point is left of the edge directed upwards.
inline bool point_in_ring(Vec2 point, const std::vector<Vec2>& ring) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 lo = ring[i], hi = ring[(i + 1) % n];
    if ((lo.y > point.y) == (hi.y > point.y)) continue;
    if (lo.y > hi.y) std::swap(lo, hi);
    if (orient(lo, hi, point) > 0) inside = !inside;
  }
  return inside;
}

// The lowest vertex (smallest y, then smallest x) of a ring: deterministic order of rings, and
// an extreme vertex where the exact orientation of a simple polygon can be read.
inline std::size_t lowest_vertex(const std::vector<Vec2>& ring) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < ring.size(); ++i)
    if (ring[i].y < ring[best].y || (ring[i].y == ring[best].y && ring[i].x < ring[best].x)) best = i;
  return best;
}

// +1 for a counter-clockwise simple polygon, -1 for clockwise. Precondition: simple (no
// contacts between non-adjacent edges, no fold-back at a vertex), so the turn at the lowest
// vertex is strict and its sign is the polygon's orientation.
inline int ring_orientation(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size(), i = lowest_vertex(ring);
  return orient(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
}

inline bool lower_point(Vec2 a, Vec2 b) { return a.y < b.y || (a.y == b.y && a.x < b.x); }

}  // namespace tetfront::plan::detail
