// The quality the mesh improvers maximise: q = min(rho, s), where rho = 3 r_in / R_circ is the
// radius ratio and s the smallest sine of the six dihedral angles divided by the regular tet's
// (sin 70.53 deg = 2 sqrt(2) / 3). Both are 1 for the regular tet and 0 for a flat one.
//
// Why both: the sine measure sees exactly the slivers (a dihedral near 0 or 180 deg, the
// solver's bane) but not needles, whose dihedral angles can all be fine while an edge is tiny;
// the radius ratio sees every degenerate shape but ranks a sliver no worse than a needle. The
// minimum of the two penalises both. (Klingner & Shewchuk 2007 use the sine measure for the
// same reason; Shewchuk 2002, "What is a good linear finite element", compares the measures.)
//
// Floating point: a measure, not a predicate. A tet whose float volume is not positive gets a
// quality below -1 so that every improver rejects it; acceptance of a change is still decided by
// exact orient3d (repair/improver.hpp). Cost: 5 cross products, 6 square roots.
#pragma once

#include <algorithm>
#include <cmath>

#include "geom/vec3.hpp"

namespace tetfront::repair {

inline constexpr double kInvertedQuality = -2.0;
inline constexpr double kRegularTetSine = 0.94280904158206336587;  // sin 70.53 deg = 2 sqrt(2) / 3

struct TetShape {
  double quality = kInvertedQuality;  // min(rho, s)
  double radius_ratio = 0.0;
  double min_sine = 0.0;  // the smallest sine of a dihedral angle (not normalised)
};

inline TetShape tet_shape(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
  const double v6 = dot(ab, cross(ac, ad));  // 6 x volume
  if (!(v6 > 0.0)) return {};
  // Face normals (twice the area): face i is opposite vertex i; acd's is the volume's own cross.
  const Vec3 m0 = cross(bc, bd), m1 = cross(ac, ad), m2 = cross(ab, ad), m3 = cross(ab, ac);
  const double q0 = dot(m0, m0), q1 = dot(m1, m1), q2 = dot(m2, m2), q3 = dot(m3, m3);
  const double lab2 = dot(ab, ab), lac2 = dot(ac, ac), lad2 = dot(ad, ad);
  // sin(dihedral at edge e) = 6V l_e / (|n_i| |n_j|), faces i, j the two that share e (the faces
  // opposite the other two vertices). Compared squared, so that only the smallest needs a root.
  const double s2 = std::min({lab2 / (q2 * q3), lac2 / (q1 * q3), lad2 / (q1 * q2), dot(bc, bc) / (q0 * q3),
                              dot(bd, bd) / (q0 * q2), dot(cd, cd) / (q0 * q1)});
  const double min_sine = v6 * std::sqrt(s2);
  // Inradius 3V / area sum = v6 / (n0 + n1 + n2 + n3); circumcentre offset from a.
  const Vec3 o = (lab2 * m1 + lac2 * cross(ad, ab) + lad2 * m3) / (2.0 * v6);
  const double inradius = v6 / (std::sqrt(q0) + std::sqrt(q1) + std::sqrt(q2) + std::sqrt(q3));
  const double rho = 3.0 * inradius / std::sqrt(dot(o, o));
  TetShape shape;
  shape.radius_ratio = rho;
  shape.min_sine = min_sine;
  shape.quality = std::min(rho, min_sine / kRegularTetSine);
  return shape;
}

inline double tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return tet_shape(a, b, c, d).quality;
}

// The sine of `degrees`, for thresholds given as angles.
inline double sine_of_degrees(double degrees) { return std::sin(degrees * 3.14159265358979323846 / 180.0); }

}  // namespace tetfront::repair
