// Shape measures of the front, in plain floating point: gamma of the chosen tet decides whether
// its face is deferred (front.hpp, step 4), and the radius ratios give the report's quality
// figures. They do not rank candidates (the Delaunay choice does, advance.hpp), and validity is
// decided by the exact predicates elsewhere.
//
// rho = 3 r_in / R_circ (Liu & Joe), 1 for the regular tet. With u = b - a, v = c - a,
// w = d - a and D = u . (v x w) = 6 V:  r_in = D / (sum of |cross products| of the four faces)
// and the circumcentre is a + (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 D).
//
// gamma = rho0 rho1 rho2 rho3 (the paper, after Lo): rho0 is the candidate tet's ratio and
// rho_i the ratio of the best "future" tet on its i-th new face. We approximate that future
// tet, as documented, by the tet on the new face whose apex sits at the ideal height
// sqrt(2/3) L above the face's centroid (L = the reference length of the face being advanced):
// it is 1 for an equilateral face of edge L and drops both for a badly shaped face and for a
// face much larger or smaller than the spacing. A new face that closes a face already on the
// front makes no future tet: its factor is 1.
#pragma once

#include <cmath>

#include "geom/vec3.hpp"

namespace tetfront::front_detail {

inline constexpr double kIdealHeight = 0.816496580927726;  // sqrt(2/3): regular tet height / edge

// Radius ratio of the tet (a, b, c, d); 0 when it is flat or negatively oriented.
inline double radius_ratio_fast(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const Vec3 vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const double six_volume = dot(u, vw);
  if (!(six_volume > 0.0)) return 0.0;
  const double face_sum = norm(vw) + norm(wu) + norm(uv) + norm(cross(c - b, d - b));
  const Vec3 offset = (squared_norm(u) * vw + squared_norm(v) * wu + squared_norm(w) * uv) /
                      (2.0 * six_volume);
  const double circumradius = norm(offset);
  if (!(circumradius > 0.0) || !(face_sum > 0.0)) return 0.0;
  return 3.0 * (six_volume / face_sum) / circumradius;
}

// Ratio of the ideal future tet on the front face (a, b, c) (the tet goes on the side its
// right-hand normal points away from), apex height kIdealHeight * length.
inline double future_ratio(const Vec3& a, const Vec3& b, const Vec3& c, double length) {
  const Vec3 n = cross(b - a, c - a);
  const double n_norm = norm(n);
  if (!(n_norm > 0.0)) return 0.0;
  const Vec3 apex = (a + b + c) / 3.0 - (kIdealHeight * length / n_norm) * n;
  return radius_ratio_fast(a, c, b, apex);
}

}  // namespace tetfront::front_detail
