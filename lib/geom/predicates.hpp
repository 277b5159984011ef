// Exact geometric predicates: the sign of orient3d and insphere, always correct for the double
// inputs given (no tolerance). A floating-point filter answers almost every call; when its error
// bound cannot certify the sign, an adaptive expansion-arithmetic evaluation (Shewchuk 1997,
// "Adaptive precision floating-point arithmetic and fast robust geometric predicates") gives
// the exact sign. Compiled with -ffp-contract=off: a fused multiply-add would break the error
// bounds. Inputs must be finite and their products must not overflow or underflow (|coords| in
// roughly [1e-60, 1e60] or exactly zero); this covers any mesh in metres or kilometres.
//
// THE SIGN CONVENTION (one for the whole project):
//   orient3d(a, b, c, d) is Positive when the tetrahedron (a, b, c, d) is positively oriented,
//   that is det[b - a, c - a, d - a] > 0: seen from d, the triangle a, b, c runs clockwise;
//   equivalently d lies on the side of plane abc that the right-hand normal (b-a) x (c-a)
//   points to. Example (pinned by a test):
//     orient3d({0,0,0}, {1,0,0}, {0,1,0}, {0,0,1}) == Orientation::Positive.
//   This is geogram's orient_3d sign, and the opposite of Shewchuk's orient3d.
//
//   insphere(a, b, c, d, e) is Positive when e lies strictly inside the sphere through
//   a, b, c, d, provided orient3d(a, b, c, d) is Positive (the sign flips when it is Negative);
//   Zero when e is on the sphere.
#pragma once

#include "geom/vec3.hpp"

namespace tetfront {

enum class Orientation : int { Negative = -1, Zero = 0, Positive = 1 };

constexpr Orientation operator-(Orientation o) { return static_cast<Orientation>(-static_cast<int>(o)); }
constexpr int sign_of(Orientation o) { return static_cast<int>(o); }

// Exact sign of det[b - a, c - a, d - a]. See the convention above.
Orientation orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Exact insphere sign. See the convention above.
Orientation insphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e);

// Exact sign of the 2D orientation of (a, b, c) in the plane that drops axis `drop_axis`
// (0 = x, 1 = y, 2 = z): used for coplanar cases and projections. Positive when a, b, c run
// counter-clockwise seen from the positive side of the dropped axis with the remaining axes
// in cyclic order ((y,z) for x, (z,x) for y, (x,y) for z).
Orientation orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int drop_axis);

// Exact sign of det[q - p, s - r, x - p]: the side of x relative to the plane through p spanned
// by the directions of the segments pq and rs (Zero for every x when they are parallel). Used by
// the separating-plane test of tetrahedra_overlap; a degree-3 polynomial like orient3d, with
// the same filter and exact fallback.
Orientation orient3d_edge_pair(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, const Vec3& x);

// The plain double determinant det[b - a, c - a, d - a], no guarantee of sign: for benchmarks
// and for magnitudes (6 x signed volume).
double orient3d_fast(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace tetfront
