// OpenFOAM's face skewness (primitiveMeshTools::faceSkewness and boundaryFaceSkewness), the
// figure checkMesh fails a mesh on when it exceeds 4 ("highly skew faces"): how far the point
// where the line between the cell centres crosses the face plane lies from the face centre,
// relative to the face's size in that direction.
//
// For a face with centre Cf (the vertex mean: a triangle's centroid), area vector A, owner cell
// centre C (a tet's centroid) and, inside, neighbour centre N:
//   Cpf = Cf - C;  d = N - C (inside), or n (n . Cpf) with n = A / |A| (on the boundary);
//   sv = Cpf - ((A . Cpf) / (A . d)) d;  svHat = sv / |sv|;
//   fd = max(k |d|, max over the face's vertices p of |svHat . (p - Cf)|), k = 0.2 inside, 0.4 on
//   the boundary;  skewness = |sv| / fd.
// A boundary face's skewness is the tangential offset of its cell's centroid from it: a tet whose
// fourth vertex lies far to the side of a thin face. Floating point (a measure, not a predicate),
// independent of the face's orientation. Cost: a few dot products.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "geom/vec3.hpp"

namespace tetfront {

inline constexpr double kFoamSkewnessLimit = 4.0;  // checkMesh's "highly skew" bound

namespace detail {
inline double skewness_from(const std::array<Vec3, 3>& face, const Vec3& cf, const Vec3& sv, double floor) {
  const double length = norm(sv);
  if (!(length > 0.0)) return 0.0;
  const Vec3 unit = sv / length;
  double fd = floor;
  for (const Vec3& p : face) fd = std::max(fd, std::abs(dot(unit, p - cf)));
  return fd > 0.0 ? length / fd : 0.0;
}
}  // namespace detail

inline Vec3 tet_centroid(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return 0.25 * (a + b + c + d);
}

// The skewness of boundary face `face` whose cell has centre `owner`.
inline double boundary_face_skewness(const std::array<Vec3, 3>& face, const Vec3& owner) {
  const Vec3 cf = (face[0] + face[1] + face[2]) / 3.0;
  const Vec3 area = cross(face[1] - face[0], face[2] - face[0]);
  const double area_length = norm(area);
  if (!(area_length > 0.0)) return 0.0;
  const Vec3 n = area / area_length;
  const Vec3 cpf = cf - owner;
  const Vec3 d = dot(n, cpf) * n;
  return detail::skewness_from(face, cf, cpf - d, 0.4 * norm(d));
}

// The skewness of interior face `face` between the cells with centres `owner` and `neighbour`.
inline double interior_face_skewness(const std::array<Vec3, 3>& face, const Vec3& owner, const Vec3& neighbour) {
  const Vec3 cf = (face[0] + face[1] + face[2]) / 3.0;
  const Vec3 area = cross(face[1] - face[0], face[2] - face[0]);
  const Vec3 cpf = cf - owner;
  const Vec3 d = neighbour - owner;
  const double across = dot(area, d);
  if (!(std::abs(across) > 0.0)) return 0.0;
  return detail::skewness_from(face, cf, cpf - (dot(area, cpf) / across) * d, 0.2 * norm(d));
}

}  // namespace tetfront
