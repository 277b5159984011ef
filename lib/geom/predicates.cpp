// Exact orient3d, insphere, orient2d_projected and orient3d_edge_pair: a semi-static
// floating-point filter, then an exact expansion evaluation when the filter cannot decide.
//
// Filter: the determinant is evaluated in doubles from rounded coordinate differences, and so
// is its "permanent" P (the same expression with every monomial taken in absolute value). If
// the longest chain of roundings in any monomial is k, then |computed - exact| <= ~k eps P
// (eps = 2^-53), so a computed value larger than that bound in magnitude has the exact sign.
// k is 3 for orient2d, 7 for the 3x3 determinants, 14 for insphere; the constants below
// (Shewchuk 1997, section 4: ccwerrboundA, o3derrboundA, isperrboundA) include the rounding of
// P itself. The bound costs a handful of fabs and multiply-adds, so the filter is cheap; it
// fails only when the true value is within about k ulps of P of zero (nearly or exactly
// degenerate input).
//
// Exact path: the determinant of the exact coordinate differences (each one a two-component
// expansion) as a full expansion (detail/expansion.hpp), non-adaptive. It is out of line and
// marked cold so that the filtered path inlines into the caller-facing function.
//
// Limits: finite inputs whose products neither overflow nor underflow (see predicates.hpp).
// Compiled with -ffp-contract=off: a fused multiply-add would invalidate the bounds.
#include "geom/predicates.hpp"

#include <cmath>

#include "geom/detail/expansion.hpp"

namespace tetfront {
namespace {

using detail::Expansion;

constexpr double kEps = 0x1p-53;  // half an ulp of 1: the unit roundoff of round-to-nearest
constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
constexpr double kInsphereBound = (16.0 + 224.0 * kEps) * kEps;

constexpr Orientation to_orientation(int s) {
  return s > 0 ? Orientation::Positive : (s < 0 ? Orientation::Negative : Orientation::Zero);
}

struct ExactVec {
  Expansion x, y, z;
};

ExactVec exact_difference(const Vec3& p, const Vec3& q) {
  return {Expansion::difference(p.x, q.x), Expansion::difference(p.y, q.y), Expansion::difference(p.z, q.z)};
}

// det[u, v, w] with u, v, w as the rows (or columns: the determinant is the same).
Expansion exact_det3(const ExactVec& u, const ExactVec& v, const ExactVec& w) {
  const Expansion minor_x = v.y * w.z - v.z * w.y;
  const Expansion minor_y = v.z * w.x - v.x * w.z;
  const Expansion minor_z = v.x * w.y - v.y * w.x;
  return u.x * minor_x + u.y * minor_y + u.z * minor_z;
}

[[gnu::noinline, gnu::cold]] Orientation orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c,
                                                        const Vec3& d) {
  return to_orientation(exact_det3(exact_difference(b, a), exact_difference(c, a), exact_difference(d, a)).sign());
}

[[gnu::noinline, gnu::cold]] Orientation edge_pair_exact(const Vec3& p, const Vec3& q, const Vec3& r,
                                                         const Vec3& s, const Vec3& x) {
  return to_orientation(exact_det3(exact_difference(q, p), exact_difference(s, r), exact_difference(x, p)).sign());
}

[[gnu::noinline, gnu::cold]] Orientation orient2d_exact(double ai, double aj, double bi, double bj, double ci,
                                                        double cj) {
  const Expansion det = Expansion::difference(bi, ai) * Expansion::difference(cj, aj) -
                        Expansion::difference(bj, aj) * Expansion::difference(ci, ai);
  return to_orientation(det.sign());
}

// The 4x4 determinant D with rows (p - e, |p - e|^2) for p = a, b, c, d; insphere is -sign(D)
// (D is positive for e inside when det[a-d, b-d, c-d] > 0, the opposite of our orient3d).
[[gnu::noinline, gnu::cold]] Orientation insphere_exact(const Vec3& a, const Vec3& b, const Vec3& c,
                                                        const Vec3& d, const Vec3& e) {
  const ExactVec ra = exact_difference(a, e), rb = exact_difference(b, e);
  const ExactVec rc = exact_difference(c, e), rd = exact_difference(d, e);
  auto lift = [](const ExactVec& r) { return r.x * r.x + r.y * r.y + r.z * r.z; };
  const Expansion abc = exact_det3(ra, rb, rc);
  const Expansion bcd = exact_det3(rb, rc, rd);
  const Expansion cda = exact_det3(rc, rd, ra);
  const Expansion dab = exact_det3(rd, ra, rb);
  const Expansion det = (lift(rd) * abc - lift(rc) * dab) + (lift(rb) * cda - lift(ra) * bcd);
  return -to_orientation(det.sign());
}

// Filtered 3x3 determinant of three difference vectors; permanent returned alongside.
struct FilteredValue {
  double value;
  double permanent;
};

inline FilteredValue det3_with_permanent(double ux, double uy, double uz, double vx, double vy, double vz,
                                         double wx, double wy, double wz) {
  const double vywz = vy * wz, vzwy = vz * wy;
  const double vzwx = vz * wx, vxwz = vx * wz;
  const double vxwy = vx * wy, vywx = vy * wx;
  const double value = ux * (vywz - vzwy) + uy * (vzwx - vxwz) + uz * (vxwy - vywx);
  const double permanent = std::fabs(ux) * (std::fabs(vywz) + std::fabs(vzwy)) +
                           std::fabs(uy) * (std::fabs(vzwx) + std::fabs(vxwz)) +
                           std::fabs(uz) * (std::fabs(vxwy) + std::fabs(vywx));
  return {value, permanent};
}

// The sign of `value` when the bound certifies it, 0 when it cannot. Branch-free on purpose:
// on random input the sign is a coin flip, and a mispredicted branch per call would cost more
// than the whole filter.
inline int certified_sign(double value, double bound) { return int(value > bound) - int(value < -bound); }

}  // namespace

Orientation orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const FilteredValue f =
      det3_with_permanent(b.x - a.x, b.y - a.y, b.z - a.z, c.x - a.x, c.y - a.y, c.z - a.z, d.x - a.x, d.y - a.y, d.z - a.z);
  const int s = certified_sign(f.value, kOrient3dBound * f.permanent);
  if (s != 0) [[likely]] return static_cast<Orientation>(s);
  return orient3d_exact(a, b, c, d);
}

Orientation orient3d_edge_pair(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, const Vec3& x) {
  const FilteredValue f =
      det3_with_permanent(q.x - p.x, q.y - p.y, q.z - p.z, s.x - r.x, s.y - r.y, s.z - r.z, x.x - p.x, x.y - p.y, x.z - p.z);
  const int sign = certified_sign(f.value, kOrient3dBound * f.permanent);
  if (sign != 0) [[likely]] return static_cast<Orientation>(sign);
  return edge_pair_exact(p, q, r, s, x);
}

Orientation orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int drop_axis) {
  const int i = (drop_axis + 1) % 3;
  const int j = (drop_axis + 2) % 3;
  const double left = (b[i] - a[i]) * (c[j] - a[j]);
  const double right = (b[j] - a[j]) * (c[i] - a[i]);
  const int s = certified_sign(left - right, kOrient2dBound * (std::fabs(left) + std::fabs(right)));
  if (s != 0) [[likely]] return static_cast<Orientation>(s);
  return orient2d_exact(a[i], a[j], b[i], b[j], c[i], c[j]);
}

Orientation insphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e) {
  const double aex = a.x - e.x, aey = a.y - e.y, aez = a.z - e.z;
  const double bex = b.x - e.x, bey = b.y - e.y, bez = b.z - e.z;
  const double cex = c.x - e.x, cey = c.y - e.y, cez = c.z - e.z;
  const double dex = d.x - e.x, dey = d.y - e.y, dez = d.z - e.z;

  // 2x2 minors of the (x, y) columns and their absolute-value counterparts.
  const double aexbey = aex * bey, bexaey = bex * aey;
  const double bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey;
  const double dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey;
  const double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
  const double ab_abs = std::fabs(aexbey) + std::fabs(bexaey), bc_abs = std::fabs(bexcey) + std::fabs(cexbey);
  const double cd_abs = std::fabs(cexdey) + std::fabs(dexcey), da_abs = std::fabs(dexaey) + std::fabs(aexdey);
  const double ac_abs = std::fabs(aexcey) + std::fabs(cexaey), bd_abs = std::fabs(bexdey) + std::fabs(dexbey);

  // 3x3 minors det[r_p; r_q; r_r] expanded along z.
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double abc_abs = std::fabs(aez) * bc_abs + std::fabs(bez) * ac_abs + std::fabs(cez) * ab_abs;
  const double bcd_abs = std::fabs(bez) * cd_abs + std::fabs(cez) * bd_abs + std::fabs(dez) * bc_abs;
  const double cda_abs = std::fabs(cez) * da_abs + std::fabs(dez) * ac_abs + std::fabs(aez) * cd_abs;
  const double dab_abs = std::fabs(dez) * ab_abs + std::fabs(aez) * bd_abs + std::fabs(bez) * da_abs;

  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;

  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
  const double permanent = dlift * abc_abs + clift * dab_abs + blift * cda_abs + alift * bcd_abs;
  const int s = certified_sign(det, kInsphereBound * permanent);
  if (s != 0) [[likely]] return static_cast<Orientation>(-s);
  return insphere_exact(a, b, c, d, e);
}

double orient3d_fast(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  return u.x * (v.y * w.z - v.z * w.y) + u.y * (v.z * w.x - v.x * w.z) + u.z * (v.x * w.y - v.y * w.x);
}

}  // namespace tetfront
