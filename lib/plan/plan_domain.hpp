// Plan-view (2D, x-y) description of a domain: closed rings of vertices with a boundary tag per
// segment, grouped into regions (one outer ring with any number of hole rings, e.g. islands).
// Plain data shared by the readers that produce it (coastal outlines, shoreline contours) and
// the plan mesher that consumes it (plan/mesh_plan.hpp).
//
// Conventions:
//   - A Ring's segment i runs from points[i] to points[(i + 1) % n]; segment_tags[i] is its tag.
//     The closing vertex is NOT repeated. n >= 3.
//   - After arrange_rings (plan/arrange.hpp): an outer ring is counter-clockwise (water on its
//     left), a hole ring is clockwise (water on its left too), no two rings cross or touch, and
//     every hole lies inside its region's outer ring and outside the other holes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mesh/ids.hpp"

namespace tetfront::plan {

struct Vec2 {
  double x = 0.0, y = 0.0;
  friend constexpr bool operator==(const Vec2&, const Vec2&) = default;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

struct Ring {
  std::vector<Vec2> points;
  std::vector<Tag> segment_tags;  // one per segment (points.size() entries)
};

struct PlanRegion {
  Ring outer;
  std::vector<Ring> holes;
};

struct PlanDomain {
  std::vector<PlanRegion> regions;   // disjoint water bodies, in a deterministic order
  std::map<Tag, std::string> tag_names;  // every tag used by a segment
};

}  // namespace tetfront::plan
