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

inline double distance(Vec2 a, Vec2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Distance from x to the closed segment pq.
inline double distance_to_segment(Vec2 x, Vec2 p, Vec2 q) {
  const Vec2 d = q - p;
  const double dd = dot(d, d);
  const double t = dd > 0.0 ? std::clamp(dot(x - p, d) / dd, 0.0, 1.0) : 0.0;
  return distance(x, p + t * d);
}

}  // namespace tetfront::plan::detail
