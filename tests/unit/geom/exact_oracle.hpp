// Exact rational oracles for the geom tests (GMP mpq_class: every double converts exactly), and
// the deterministic input generators shared by the predicate and intersection tests.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "geom/vec3.hpp"

namespace tetfront::test {

struct Q3 {
  mpq_class x, y, z;
  explicit Q3(const Vec3& v) : x(v.x), y(v.y), z(v.z) {}
  Q3(mpq_class x_, mpq_class y_, mpq_class z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}
  const mpq_class& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

inline Q3 operator-(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline mpq_class dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Q3 cross(const Q3& a, const Q3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline mpq_class det3(const Q3& u, const Q3& v, const Q3& w) { return dot(u, cross(v, w)); }

// Fast exact oracles: the points multiplied by one common power of two 2^k so that every
// coordinate is an integer (mpz_class, no gcd work as with mpq_class). The predicates are
// homogeneous polynomials of the coordinate differences, so the scale does not change signs.
struct Z3 {
  mpz_class x, y, z;
  const mpz_class& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};
inline Z3 operator-(const Z3& a, const Z3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline mpz_class dot(const Z3& a, const Z3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline mpz_class det3(const Z3& u, const Z3& v, const Z3& w) {
  return u.x * (v.y * w.z - v.z * w.y) + u.y * (v.z * w.x - v.x * w.z) + u.z * (v.x * w.y - v.y * w.x);
}

template <std::size_t N>
std::array<Z3, N> to_integers(const std::array<Vec3, N>& points) {
  // Every finite double is m 2^(e - 53) with an integer |m| < 2^53 (frexp's e).
  int shift = 0;
  for (const Vec3& p : points)
    for (int i = 0; i < 3; ++i) {
      if (p[i] == 0.0) continue;
      int e;
      std::frexp(p[i], &e);
      shift = std::max(shift, 53 - e);
    }
  auto convert = [shift](double v) {
    if (v == 0.0) return mpz_class(0);
    int e;
    const double m = std::ldexp(std::frexp(v, &e), 53);  // exact integer
    mpz_class z(m);
    const int left = e - 53 + shift;  // >= 0 by the choice of shift
    mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(left));
    return z;
  };
  std::array<Z3, N> out;
  for (std::size_t k = 0; k < N; ++k) out[k] = {convert(points[k].x), convert(points[k].y), convert(points[k].z)};
  return out;
}

// sign(det[b - a, c - a, d - a]): the definition in predicates.hpp.
inline int exact_orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const auto z = to_integers(std::array<Vec3, 4>{a, b, c, d});
  return sgn(det3(z[1] - z[0], z[2] - z[0], z[3] - z[0]));
}

inline int exact_edge_pair(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, const Vec3& x) {
  const auto z = to_integers(std::array<Vec3, 5>{p, q, r, s, x});
  return sgn(det3(z[1] - z[0], z[3] - z[2], z[4] - z[0]));
}

inline int exact_orient2d(const Vec3& a, const Vec3& b, const Vec3& c, int drop_axis) {
  const int i = (drop_axis + 1) % 3, j = (drop_axis + 2) % 3;
  const auto z = to_integers(std::array<Vec3, 3>{a, b, c});
  return sgn((z[1][i] - z[0][i]) * (z[2][j] - z[0][j]) - (z[1][j] - z[0][j]) * (z[2][i] - z[0][i]));
}

// insphere as the lifted determinant: -sign det of the rows (p - e, |p - e|^2), p = a, b, c, d.
inline int exact_insphere_lifted(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e) {
  const auto z = to_integers(std::array<Vec3, 5>{a, b, c, d, e});
  std::array<Z3, 4> r{z[0] - z[4], z[1] - z[4], z[2] - z[4], z[3] - z[4]};
  mpz_class det = 0;
  for (int k = 0; k < 4; ++k) {
    std::array<const Z3*, 3> rows;
    int n = 0;
    for (int m = 0; m < 4; ++m)
      if (m != k) rows[n++] = &r[m];
    // Cofactor of the lift column: sign (-1)^(k + 1 + 4) with 1-based row k + 1.
    const mpz_class term = dot(r[k], r[k]) * det3(*rows[0], *rows[1], *rows[2]);
    if (k % 2 == 0) det -= term; else det += term;
  }
  return -sgn(det);
}

// insphere from its geometric meaning, independent of the determinant: for a non-flat tet,
// sign(R^2 - |e - centre|^2) times the orientation, with the circumcentre solved exactly in
// rationals. (Slow; used to pin the lifted-determinant oracle's sign.) Flat tets: the lifted
// determinant, the only definition there.
inline int exact_insphere_geometric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e) {
  const Q3 qa(a);
  const Q3 u = Q3(b) - qa, v = Q3(c) - qa, w = Q3(d) - qa;
  const mpq_class six_v = det3(u, v, w);
  if (six_v == 0) return exact_insphere_lifted(a, b, c, d, e);
  // centre - a = (|u|^2 (v x w) + |v|^2 (w x u) + |w|^2 (u x v)) / (2 det).
  const Q3 vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const mpq_class uu = dot(u, u), vv = dot(v, v), ww = dot(w, w);
  const mpq_class two_det = 2 * six_v;
  const Q3 centre_rel{(uu * vw.x + vv * wu.x + ww * uv.x) / two_det, (uu * vw.y + vv * wu.y + ww * uv.y) / two_det,
                      (uu * vw.z + vv * wu.z + ww * uv.z) / two_det};
  const Q3 diff = (Q3(e) - qa) - centre_rel;
  const mpq_class inside = dot(centre_rel, centre_rel) - dot(diff, diff);
  return sgn(inside) * sgn(six_v);
}

// Deterministic generators.
class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  Vec3 point(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  Vec3 grid_point(int lo, int hi) {
    return {double(integer(lo, hi)), double(integer(lo, hi)), double(integer(lo, hi))};
  }
  // Moves one random coordinate by up to `max_ulps` ulps either way.
  Vec3 nudge(Vec3 p, int max_ulps) {
    const int axis = integer(0, 2);
    const int steps = integer(-max_ulps, max_ulps);
    double& v = p[axis];
    for (int k = 0; k < std::abs(steps); ++k) v = std::nextafter(v, steps > 0 ? HUGE_VAL : -HUGE_VAL);
    return p;
  }
  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace tetfront::test
