// RefinementRegion: a box or a sphere inside which the spacing is at most a given value.
// The sizing field returns min(interpolated spacing, region spacing) at points inside (closed
// region: points on the boundary count as inside).
#pragma once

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
  bool contains(const Vec3& p) const {
    if (shape == Shape::Sphere) return squared_distance(p, center) <= radius * radius;
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

}  // namespace tetfront
