// Cutting sharp shore-border corners (contract in the header).
#include "coastal/detail/border_corners.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tetfront::coastal::detail {
namespace {

using plan::Vec2;

double length(Vec2 a) { return std::sqrt(plan::dot(a, a)); }

bool is_border_corner(const plan::Ring& ring, std::size_t k, Tag open_tag) {
  const std::size_t n = ring.points.size();
  const Tag before = ring.segment_tags[(k + n - 1) % n], after = ring.segment_tags[k];
  return before != after && (before == open_tag || after == open_tag);
}

// p inside or on the triangle abc (either orientation); floating point is enough: the cut's
// vertices are at least a fraction of a grid cell away from anything else on a clean ring.
bool in_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const double d1 = plan::cross(b - a, p - a), d2 = plan::cross(c - b, p - b), d3 = plan::cross(a - c, p - c);
  const bool negative = d1 < 0.0 || d2 < 0.0 || d3 < 0.0, positive = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
  return !(negative && positive);
}

}  // namespace

double water_side_angle_deg(const plan::Ring& ring, std::size_t k) {
  const std::size_t n = ring.points.size();
  const Vec2 in = ring.points[k] - ring.points[(k + n - 1) % n];
  const Vec2 out = ring.points[(k + 1) % n] - ring.points[k];
  const double turn = std::atan2(plan::cross(in, out), plan::dot(in, out));  // left turn > 0
  return (std::numbers::pi - turn) * 180.0 / std::numbers::pi;
}

BorderCornerReport cut_sharp_border_corners(std::vector<plan::Ring>& rings, Tag open_tag, double width,
                                            double min_angle_deg) {
  BorderCornerReport report;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    for (std::size_t k = 0; k < rings[r].points.size(); ++k) {
      plan::Ring& ring = rings[r];
      if (ring.points.size() < 3 || !is_border_corner(ring, k, open_tag)) continue;
      ++report.corners;
      const double theta = water_side_angle_deg(ring, k);
      report.sharpest_before_deg = std::min(report.sharpest_before_deg, theta);
      if (theta >= min_angle_deg) continue;
      const std::size_t n = ring.points.size();
      const Vec2 m = ring.points[k], a = ring.points[(k + n - 1) % n], b = ring.points[(k + 1) % n];
      const double half_theta = 0.5 * theta * std::numbers::pi / 180.0;
      const double c = std::min({width / (2.0 * std::sin(half_theta)), 0.5 * length(a - m), 0.5 * length(b - m)});
      const Vec2 q_in = m + (c / length(a - m)) * (a - m), q_out = m + (c / length(b - m)) * (b - m);
      bool clear = c > 0.0;
      for (std::size_t s = 0; s < rings.size() && clear; ++s)
        for (std::size_t v = 0; v < rings[s].points.size() && clear; ++v)
          if (!(s == r && v == k) && in_triangle(rings[s].points[v], m, q_in, q_out)) clear = false;
      if (!clear) {
        ++report.left_sharp;
        continue;
      }
      const Tag before = ring.segment_tags[(k + n - 1) % n], after = ring.segment_tags[k];
      const Tag shore = before == open_tag ? after : before;
      // M becomes q_in (its incoming segment keeps its tag), then q_out after the chord.
      ring.points[k] = q_in;
      ring.segment_tags[k] = shore;
      ring.points.insert(ring.points.begin() + static_cast<std::ptrdiff_t>(k + 1), q_out);
      ring.segment_tags.insert(ring.segment_tags.begin() + static_cast<std::ptrdiff_t>(k + 1), after);
      ++report.cut;
      ++k;  // q_out is not a sharp corner (90 + theta / 2)
    }
  }
  for (const plan::Ring& ring : rings)
    for (std::size_t k = 0; k < ring.points.size(); ++k)
      if (is_border_corner(ring, k, open_tag))
        report.sharpest_after_deg = std::min(report.sharpest_after_deg, water_side_angle_deg(ring, k));
  return report;
}

}  // namespace tetfront::coastal::detail
