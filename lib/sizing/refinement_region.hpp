// RefinementRegion: a box or a sphere inside which the spacing is at most a given value.
// The sizing field returns min(interpolated spacing, region spacing) at points inside (closed
// region: points on the boundary count as inside).
#pragma once

#include <algorithm>

#include "geom/vec3.hpp"

namespace tetfront {

struct RefinementRegion {
  enum class Shape { Box, Sphere };
  Shape shape = Shape::Box;
  Vec3 lo, hi;          // Box: opposite corners, lo <= hi componentwise (m)
  Vec3 center;          // Sphere: centre (m)
  double radius = 0.0;  // Sphere: radius (m), > 0
  double spacing = 0.0; // the spacing cap inside (m), > 0

  static RefinementRegion box(Vec3 lo, Vec3 hi, double spacing) {
    return {Shape::Box, lo, hi, {}, 0.0, spacing};
  }
  static RefinementRegion sphere(Vec3 center, double radius, double spacing) {
    return {Shape::Sphere, {}, {}, center, radius, spacing};
  }
  // Whether the region meets the closed box (exact for both shapes).
  bool touches(const Box3& box) const {
    if (shape == Shape::Box)
      return lo.x <= box.hi.x && hi.x >= box.lo.x && lo.y <= box.hi.y && hi.y >= box.lo.y && lo.z <= box.hi.z &&
             hi.z >= box.lo.z;
    const Vec3 nearest{std::clamp(center.x, box.lo.x, box.hi.x), std::clamp(center.y, box.lo.y, box.hi.y),
                       std::clamp(center.z, box.lo.z, box.hi.z)};
    return squared_distance(nearest, center) <= radius * radius;
  }
  bool contains(const Vec3& p) const {
    if (shape == Shape::Sphere) return squared_distance(p, center) <= radius * radius;
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

}  // namespace tetfront
