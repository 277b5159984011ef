// Shape specs for the surface tests: one builder per kind, so every test spells a shape the
// same way.
#pragma once

#include "surface/shapes.hpp"

namespace tetfront::shape_test {

inline ShapeSpec box(Vec3 lo, Vec3 hi, Tag tag = 1) {
  ShapeSpec s;
  s.kind = ShapeKind::Box;
  s.min = lo;
  s.max = hi;
  s.tag = tag;
  return s;
}
inline ShapeSpec sphere(Vec3 c, double r, Tag tag = 1) {
  ShapeSpec s;
  s.kind = ShapeKind::Sphere;
  s.center = c;
  s.radius = r;
  s.tag = tag;
  return s;
}
inline ShapeSpec cylinder(Vec3 base, Vec3 axis, double r, Tag tag = 1) {
  ShapeSpec s;
  s.kind = ShapeKind::Cylinder;
  s.base = base;
  s.axis = axis;
  s.radius = r;
  s.tag = tag;
  return s;
}

}  // namespace tetfront::shape_test
