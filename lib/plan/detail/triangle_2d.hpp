// Measures of a plan triangle: its angles and its smallest angle, in radians, for quality
// decisions (not topological ones: those use detail/exact_2d.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "plan/plan_domain.hpp"

namespace tetfront::plan::detail {

// Angle at vertex a between rays a->b and a->c, in [0, pi].
inline double angle_at(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = b - a, v = c - a;
  return std::atan2(std::fabs(cross(u, v)), dot(u, v));
}

inline std::array<double, 3> triangle_angles(Vec2 a, Vec2 b, Vec2 c) {
  return {angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)};
}

inline double min_angle(Vec2 a, Vec2 b, Vec2 c) {
  const auto angles = triangle_angles(a, b, c);
  return std::min({angles[0], angles[1], angles[2]});
}

// The cosine of the smallest angle: a decreasing function of it (the smallest angle is at most
// 60 degrees), for ranking shapes without trigonometry. Law of cosines at the vertex opposite
// the shortest side; 1 for a degenerate triangle.
inline double min_angle_cosine(Vec2 a, Vec2 b, Vec2 c) {
  const double ab = dot(b - a, b - a), bc = dot(c - b, c - b), ca = dot(a - c, a - c);
  double shortest = ab, p = bc, q = ca;
  if (bc < shortest) shortest = bc, p = ab, q = ca;
  if (ca < shortest) shortest = ca, p = ab, q = bc;
  const double pq = p * q;
  if (!(pq > 0.0)) return 1.0;
  return std::min(1.0, (p + q - shortest) / (2.0 * std::sqrt(pq)));
}

inline double distance(Vec2 a, Vec2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Distance from x to the closed segment pq.
inline double distance_to_segment(Vec2 x, Vec2 p, Vec2 q) {
  const Vec2 d = q - p;
  const double dd = dot(d, d);
  const double t = dd > 0.0 ? std::clamp(dot(x - p, d) / dd, 0.0, 1.0) : 0.0;
  return distance(x, p + t * d);
}

}  // namespace tetfront::plan::detail
