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
// exact orient3d (repair/operations.hpp). Cost: 4 cross products, 11 square roots.
#pragma once

#include <algorithm>
#include <cmath>

#include "geom/vec3.hpp"

namespace tetfront::repair {

inline constexpr double kInvertedQuality = -2.0;

struct TetShape {
  double quality = kInvertedQuality;  // min(rho, s)
  double radius_ratio = 0.0;
  double min_sine = 0.0;  // the smallest sine of a dihedral angle (not normalised)
};

inline TetShape tet_shape(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 ab = b - a, ac = c - a, ad = d - a, bc = c - b, bd = d - b, cd = d - c;
  const double v6 = dot(ab, cross(ac, ad));  // 6 x volume
  if (!(v6 > 0.0)) return {};
  // Face normals (twice the area): face i is opposite vertex i.
  const double n0 = norm(cross(bc, bd));  // bcd
  const double n1 = norm(cross(ac, ad));  // acd
  const double n2 = norm(cross(ab, ad));  // abd
  const double n3 = norm(cross(ab, ac));  // abc
  const double lab2 = dot(ab, ab), lac2 = dot(ac, ac), lad2 = dot(ad, ad);
  // sin(dihedral at edge e) = 6V l_e / (|n_i| |n_j|), faces i, j the two that share e: the faces
  // that contain edge uv are the ones opposite the other two vertices.
  const double s_ab = v6 * std::sqrt(lab2) / (n2 * n3);
  const double s_ac = v6 * std::sqrt(lac2) / (n1 * n3);
  const double s_ad = v6 * std::sqrt(lad2) / (n1 * n2);
  const double s_bc = v6 * norm(bc) / (n0 * n3);
  const double s_bd = v6 * norm(bd) / (n0 * n2);
  const double s_cd = v6 * norm(cd) / (n0 * n1);
  const double min_sine = std::min({s_ab, s_ac, s_ad, s_bc, s_bd, s_cd});
  // Inradius 3V / area sum = v6 / (n0 + n1 + n2 + n3); circumcentre offset from a.
  const Vec3 o = (lab2 * cross(ac, ad) + lac2 * cross(ad, ab) + lad2 * cross(ab, ac)) / (2.0 * v6);
  const double inradius = v6 / (n0 + n1 + n2 + n3);
  const double rho = 3.0 * inradius / norm(o);
  constexpr double kRegularSine = 0.94280904158206336587;  // 2 sqrt(2) / 3
  TetShape shape;
  shape.radius_ratio = rho;
  shape.min_sine = min_sine;
  shape.quality = std::min(rho, min_sine / kRegularSine);
  return shape;
}

inline double tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return tet_shape(a, b, c, d).quality;
}

// The sine of `degrees`, for thresholds given as angles.
inline double sine_of_degrees(double degrees) { return std::sin(degrees * 3.14159265358979323846 / 180.0); }

}  // namespace tetfront::repair
