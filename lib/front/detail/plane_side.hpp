// PlaneSide: the exact sign of orient3d(a, b, c, x) for one plane (a, b, c) and many points x,
// as the front's validity check asks it (every nearby front vertex against the four planes of
// a candidate tet).
//
// The plane's normal n = (b - a) x (c - a) and the per-axis sums of the absolute values of its
// monomials are computed once; a point then costs one difference, one dot product and one
// bound: det = (x - a) . n is the same floating-point expression as the filtered orient3d of
// geom/predicates.cpp (Shewchuk's, with the differences taken to a), so the same static bound
// (o3derrboundA x permanent, here rounded up to 9 eps x permanent) certifies its sign. When it
// cannot (the point is within a few ulps of the plane), the exact orient3d decides. So the
// answer is always the exact sign; only the cost differs (about 15 flops against ~40 for a
// call of the general predicate, which recomputes the plane's differences each time).
// Compiled with -ffp-contract=off (lib/front/CMakeLists.txt): a fused multiply-add would
// break the bound.
#pragma once

#include <cmath>

#include "geom/predicates.hpp"
#include "geom/vec3.hpp"

namespace tetfront::front_detail {

class PlaneSide {
 public:
  PlaneSide() = default;
  PlaneSide(const Vec3& a, const Vec3& b, const Vec3& c) : a_(&a), b_(&b), c_(&c) {
    const Vec3 u = b - a, v = c - a;
    n_ = cross(u, v);
    permanent_ = {std::fabs(u.y * v.z) + std::fabs(u.z * v.y), std::fabs(u.z * v.x) + std::fabs(u.x * v.z),
                  std::fabs(u.x * v.y) + std::fabs(u.y * v.x)};
  }

  // -1, 0 or +1: the exact sign of orient3d(a, b, c, x).
  int sign(const Vec3& x) const {
    const Vec3 w = x - *a_;
    const double det = w.x * n_.x + w.y * n_.y + w.z * n_.z;
    const double bound =
        kBound * (std::fabs(w.x) * permanent_.x + std::fabs(w.y) * permanent_.y + std::fabs(w.z) * permanent_.z);
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return sign_of(orient3d(*a_, *b_, *c_, x));
  }

 private:
  // o3derrboundA = (7 + 56 eps) eps, with margin.
  static constexpr double kBound = 9.0 * 0x1p-53;
  const Vec3* a_ = nullptr;
  const Vec3* b_ = nullptr;
  const Vec3* c_ = nullptr;
  Vec3 n_{};
  Vec3 permanent_{};
};

}  // namespace tetfront::front_detail
