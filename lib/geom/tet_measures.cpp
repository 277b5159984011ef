// Tetrahedron shape measures in floating point.
//
// Radius ratio rho = 3 r_in / R_circ with
//   r_in   = 3 |V| / (sum of the four face areas),
//   R_circ = | |u|^2 (v x w) + |v|^2 (w x u) + |w|^2 (u x v) | / (12 |V|),  u, v, w = b-a, c-a, d-a
// (the circumcentre is a + that vector / (12 V)), hence rho = 108 V^2 / (A_total |n|), which has
// no division by the volume: it is 0 for a flat tet and never NaN. It is computed on the tet
// translated to a and scaled by its longest edge, so it neither overflows nor underflows for any
// finite input, and is clamped to [0, 1] against rounding.
//
// Dihedral angle at edge k = pi - angle between the outward normals of the two faces sharing it,
// via atan2(|n_i x n_j|, -n_i . n_j): accurate near 0 and 180 degrees (slivers), where acos of a
// dot product is not, and 0 (not NaN) when a face normal vanishes.
//
// Cost: a few dozen flops per call. Limits: measures, not predicates; for exact orientation use
// orient3d.
#include "geom/tet_measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.hpp"

namespace tetfront {
namespace {

constexpr double kRadToDeg = 57.295779513082320876798154814105;

// Edges (pairs of local vertices) and, for each edge, the two faces that share it (the faces
// opposite the two vertices not on the edge).
constexpr int kEdgeVertex[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
constexpr int kEdgeFaces[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};

// The tet translated to its first vertex and scaled by its longest edge (scale 0 if all four
// vertices coincide).
struct NormalizedTet {
  Vec3 v[4];
  double scale = 0.0;
};

NormalizedTet normalize(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 in[4] = {a, b, c, d};
  NormalizedTet t;
  for (const auto& e : kEdgeVertex) {
    const Vec3 diff = in[e[1]] - in[e[0]];
    // Max-norm first so that squaring cannot overflow.
    t.scale = std::max({t.scale, std::fabs(diff.x), std::fabs(diff.y), std::fabs(diff.z)});
  }
  const double inv = t.scale > 0.0 ? 1.0 / t.scale : 0.0;
  for (int i = 0; i < 4; ++i) t.v[i] = (in[i] - a) * inv;
  return t;
}

// Right-hand normals of faces 0..3 as listed in tet_measures.hpp (outward for a positive tet),
// of length twice the face area.
void face_normals(const Vec3 (&v)[4], Vec3 (&n)[4]) {
  n[0] = cross(v[2] - v[1], v[3] - v[1]);  // (b, c, d)
  n[1] = cross(v[3] - v[0], v[2] - v[0]);  // (a, d, c)
  n[2] = cross(v[1] - v[0], v[3] - v[0]);  // (a, b, d)
  n[3] = cross(v[2] - v[0], v[1] - v[0]);  // (a, c, b)
}

// |u|^2 (v x w) + |v|^2 (w x u) + |w|^2 (u x v) for the edge vectors from vertex 0.
Vec3 circumcentre_numerator(const Vec3 (&v)[4]) {
  const Vec3 u = v[1] - v[0], s = v[2] - v[0], w = v[3] - v[0];
  return squared_norm(u) * cross(s, w) + squared_norm(s) * cross(w, u) + squared_norm(w) * cross(u, s);
}

double six_volume(const Vec3 (&v)[4]) { return orient3d_fast(v[0], v[1], v[2], v[3]); }

double ratio_from(double six_v, double total_area, double numerator_norm) {
  // rho = 108 V^2 / (A |n|) with V = six_v / 6.
  const double denominator = total_area * numerator_norm;
  if (!(denominator > 0.0)) return 0.0;
  return std::clamp(3.0 * six_v * six_v / denominator, 0.0, 1.0);
}

}  // namespace

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return orient3d_fast(a, b, c, d) / 6.0;
}

double triangle_min_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(norm(cross(u, v)), dot(u, v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / 3.14159265358979323846;
}

double tet_radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const NormalizedTet t = normalize(a, b, c, d);
  Vec3 n[4];
  face_normals(t.v, n);
  const double total_area = 0.5 * (norm(n[0]) + norm(n[1]) + norm(n[2]) + norm(n[3]));
  return ratio_from(six_volume(t.v), total_area, norm(circumcentre_numerator(t.v)));
}

TetMeasures measure_tet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 in[4] = {a, b, c, d};
  TetMeasures m;
  m.volume = tet_volume(a, b, c, d);
  for (int k = 0; k < 6; ++k) m.edge_length[k] = distance(in[kEdgeVertex[k][0]], in[kEdgeVertex[k][1]]);

  const NormalizedTet t = normalize(a, b, c, d);
  Vec3 n[4];
  face_normals(t.v, n);
  const double total_area = 0.5 * (norm(n[0]) + norm(n[1]) + norm(n[2]) + norm(n[3]));
  const double six_v = six_volume(t.v);
  const double numerator_norm = norm(circumcentre_numerator(t.v));

  m.radius_ratio = ratio_from(six_v, total_area, numerator_norm);
  m.inradius = total_area > 0.0 ? (0.5 * std::fabs(six_v) / total_area) * t.scale : 0.0;
  m.circumradius = six_v != 0.0 ? numerator_norm / (2.0 * std::fabs(six_v)) * t.scale
                                : std::numeric_limits<double>::infinity();
  for (int k = 0; k < 6; ++k) {
    const Vec3& ni = n[kEdgeFaces[k][0]];
    const Vec3& nj = n[kEdgeFaces[k][1]];
    m.dihedral_deg[k] = std::atan2(norm(cross(ni, nj)), -dot(ni, nj)) * kRadToDeg;
  }
  return m;
}

}  // namespace tetfront
