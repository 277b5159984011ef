// Test domains for the plan mesher: a square, a disc-like coast with two islands, a meandering
// river reach, a channel around an island, and their spacing functions. Built through
// arrange_rings like a reader's output.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "plan/arrange.hpp"
#include "plan/discretize.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan::test {

inline Ring ring_of(std::vector<Vec2> points, Tag tag = 1) {
  Ring ring;
  ring.segment_tags.assign(points.size(), tag);
  ring.points = std::move(points);
  return ring;
}

inline Ring rectangle(double x0, double y0, double x1, double y1, Tag tag = 1) {
  return ring_of({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, tag);
}

// A wavy closed curve around (cx, cy): radius r (1 + wave sin(k t)), n vertices, clockwise
// when `clockwise` (arrange_rings must not care).
inline Ring blob(double cx, double cy, double r, double wave, int k, int n, bool clockwise = false, Tag tag = 1) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * (clockwise ? -i : i) / n;
    const double radius = r * (1.0 + wave * std::sin(k * t));
    points.push_back({cx + radius * std::cos(t), cy + radius * std::sin(t)});
  }
  return ring_of(std::move(points), tag);
}

inline PlanDomain square_domain(double side = 1000.0) {
  Ring ring = rectangle(0, 0, side, side);
  ring.segment_tags = {1, 2, 1, 3};  // open boundary on the east side, a river on the north
  return arrange_rings({ring}, {{1, "land"}, {2, "open"}, {3, "river"}}, "square");
}

// A coast of radius ~5 km with two islands; the second ring given clockwise, the first island
// counter-clockwise, to exercise the orientation.
inline PlanDomain coast_with_islands() {
  Ring coast = blob(0, 0, 5000, 0.08, 5, 400);
  // Open sea boundary over an eighth of the coast.
  for (std::size_t i = 0; i < 50; ++i) coast.segment_tags[i] = 2;
  return arrange_rings({blob(1500, 800, 900, 0.15, 3, 90, false, 3), coast, blob(-2000, -1500, 600, 0.1, 4, 60, true, 3)},
                       {{1, "land"}, {2, "open"}, {3, "island"}}, "coast");
}

// A meandering channel: centre line y = A sin(2 pi x / wavelength), x in [0, length], width w;
// banks offset along the normal; inflow (tag 3) upstream, outflow (tag 2) downstream.
inline PlanDomain river_reach(double length = 10000.0, double width = 200.0, double amplitude = 600.0,
                              double wavelength = 2500.0, int samples = 800) {
  std::vector<Vec2> left, right;
  for (int i = 0; i <= samples; ++i) {
    const double x = length * i / samples;
    const double k = 2.0 * std::numbers::pi / wavelength;
    const double y = amplitude * std::sin(k * x);
    const double slope = amplitude * k * std::cos(k * x);
    const double norm = std::sqrt(1.0 + slope * slope);
    const Vec2 normal{-slope / norm, 1.0 / norm};
    right.push_back({x - 0.5 * width * normal.x, y - 0.5 * width * normal.y});
    left.push_back({x + 0.5 * width * normal.x, y + 0.5 * width * normal.y});
  }
  Ring ring;
  for (const Vec2& p : right) ring.points.push_back(p), ring.segment_tags.push_back(1);
  ring.segment_tags.back() = 2;  // the downstream end
  for (auto it = left.rbegin(); it != left.rend(); ++it) ring.points.push_back(*it), ring.segment_tags.push_back(1);
  ring.segment_tags.back() = 3;  // the upstream end
  return arrange_rings({ring}, {{1, "bank"}, {2, "outflow"}, {3, "inflow"}}, "river");
}

inline PlanSpacing uniform_spacing(double s) {
  return [s](Vec2) { return s; };
}

// s = base + slope * distance from `source`.
inline PlanSpacing graded_spacing(Vec2 source, double base, double slope) {
  return [=](Vec2 p) { return base + slope * std::hypot(p.x - source.x, p.y - source.y); };
}

}  // namespace tetfront::plan::test
