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
// Exact path, when the filter fails: adaptive, as Shewchuk's orient3dadapt / insphereadapt.
// Stage B evaluates the determinant of the rounded differences exactly (expansions,
// detail/expansion.hpp) and settles the sign when it clears its bound (always when the
// differences were exact); stage C adds the first-order effect of the differences' roundoff;
// stage D is the full exact evaluation on the exact differences (each a two-component
// expansion). orient2d_projected goes straight to the exact evaluation. The exact path is out
// of line and marked cold so that the filtered path inlines into the caller-facing function.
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
// The adaptive stages' bounds (Shewchuk 1997, section 4: o3derrboundB, o3derrboundC,
// resulterrbound, isperrboundB, isperrboundC). The C bounds are second order in eps: stage C
// adds the first-order effect of the difference roundoffs (each relatively eps) to the exact B.
constexpr double kOrient3dBoundB = (3.0 + 28.0 * kEps) * kEps;
constexpr double kOrient3dBoundC = (26.0 + 288.0 * kEps) * kEps * kEps;
constexpr double kResultBound = (3.0 + 8.0 * kEps) * kEps;
constexpr double kInsphereBoundB = (5.0 + 72.0 * kEps) * kEps;
constexpr double kInsphereBoundC = (71.0 + 1408.0 * kEps) * kEps * kEps;

constexpr Orientation to_orientation(int s) {
  return s > 0 ? Orientation::Positive : (s < 0 ? Orientation::Negative : Orientation::Zero);
}

// -1, 0 or +1. A stage's bound is zero when every monomial of the rounded differences is zero,
// and then the value it certifies is exactly zero.
constexpr int sign_of_value(double v) { return int(v > 0.0) - int(v < 0.0); }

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

// A difference vector p - q as rounded values and their roundoffs: p - q == (x + xt, ...).
struct DiffVec {
  double x, y, z, xt, yt, zt;
  bool exact() const { return xt == 0.0 && yt == 0.0 && zt == 0.0; }
};

DiffVec rounded_difference(const Vec3& p, const Vec3& q) {
  DiffVec r;
  detail::two_diff(p.x, q.x, r.x, r.xt);
  detail::two_diff(p.y, q.y, r.y, r.yt);
  detail::two_diff(p.z, q.z, r.z, r.zt);
  return r;
}

// det[u; v; w] of the rounded values exactly, expanded along z: three 2x2 minors of
// error-free products (4 components), scaled (8) and summed (24). h has room for 24.
int det3_of_doubles(const DiffVec& u, const DiffVec& v, const DiffVec& w, double* h) {
  double vw[4], wu[4], uv[4];
  detail::two_by_two_minor(v.x, w.y, v.y, w.x, vw);
  detail::two_by_two_minor(w.x, u.y, w.y, u.x, wu);
  detail::two_by_two_minor(u.x, v.y, u.y, v.x, uv);
  double t1[8], t2[8], t3[8], t12[16];
  const int n1 = detail::scale_zeroelim(vw, 4, u.z, t1);
  const int n2 = detail::scale_zeroelim(wu, 4, v.z, t2);
  const int n3 = detail::scale_zeroelim(uv, 4, w.z, t3);
  const int n12 = detail::sum_zeroelim(t1, n1, t2, n2, t12);
  return detail::sum_zeroelim(t12, n12, t3, n3, h);
}

// Room for the stage-B insphere computation (about 30 KB of stack; no allocation). The
// capacities are the worst cases before compression: a 3x3 minor has 24 components, a lift 6,
// their product 2 * 6 * 24, the sum of four products four times that.
struct InsphereScratch {
  double minor[4][24];
  double lift[4][6];
  double product[4][288];
  double spare[288];
  double pair[2][576];
  double result[1152];
  // The largest component of each 2x2 (x, y) minor: ab, bc, cd, da, ac, bd (for stage C).
  double ab3, bc3, cd3, da3, ac3, bd3;
};

// z-expansion of a 3x3 minor from three 2x2 (x, y) minors: p z1 + q z2 + r z3, compressed.
// The 2x2 minors come compressed (length in index 4 of each 5-slot array).
int minor3(const double* p, double z1, const double* q, double z2, const double* r, double z3, double* h) {
  double t1[8], t2[8], t3[8], t12[16];
  const int n1 = detail::scale_zeroelim(p, static_cast<int>(p[4]), z1, t1);
  const int n2 = detail::scale_zeroelim(q, static_cast<int>(q[4]), z2, t2);
  const int n3 = detail::scale_zeroelim(r, static_cast<int>(r[4]), z3, t3);
  const int n12 = detail::sum_zeroelim(t1, n1, t2, n2, t12);
  const int n = detail::sum_zeroelim(t12, n12, t3, n3, h);
  return detail::compress(h, n, h);
}

// |r|^2 exactly, compressed (room 6).
int lift_of(const DiffVec& r, double* h) {
  double xx[2], yy[2], zz[2], xy[4];
  detail::square(r.x, xx[1], xx[0]);
  detail::square(r.y, yy[1], yy[0]);
  detail::square(r.z, zz[1], zz[0]);
  // square() leaves zero low parts in place: drop them so the sums see clean expansions.
  auto clean = [](double* e) { return e[0] == 0.0 ? (e[0] = e[1], e[1] != 0.0 ? 1 : 0) : (e[1] != 0.0 ? 2 : 1); };
  const int nx = clean(xx), ny = clean(yy), nz = clean(zz);
  const int nxy = detail::sum_zeroelim(xx, nx, yy, ny, xy);
  const int n = detail::sum_zeroelim(xy, nxy, zz, nz, h);
  return detail::compress(h, n, h);
}

// The lifted determinant (dlift abc - clift dab) + (blift cda - alift bcd) of the rounded
// differences r[0..3] = a - e, ..., d - e, exactly, into s.result; returns its length.
int lifted_det_of_doubles(const DiffVec (&r)[4], InsphereScratch& s) {
  const DiffVec &a = r[0], &b = r[1], &c = r[2], &d = r[3];
  double ab[5], bc[5], cd[5], da[5], ac[5], bd[5];
  detail::two_by_two_minor(a.x, b.y, b.x, a.y, ab);
  detail::two_by_two_minor(b.x, c.y, c.x, b.y, bc);
  detail::two_by_two_minor(c.x, d.y, d.x, c.y, cd);
  detail::two_by_two_minor(d.x, a.y, a.x, d.y, da);
  detail::two_by_two_minor(a.x, c.y, c.x, a.y, ac);
  detail::two_by_two_minor(b.x, d.y, d.x, b.y, bd);
  s.ab3 = ab[3], s.bc3 = bc[3], s.cd3 = cd[3], s.da3 = da[3], s.ac3 = ac[3], s.bd3 = bd[3];
  for (double* m : {ab, bc, cd, da, ac, bd}) m[4] = detail::compress(m, 4, m);
  int minor_len[4], lift_len[4], product_len[4];
  minor_len[0] = minor3(bc, a.z, ac, -b.z, ab, c.z, s.minor[0]);  // abc
  minor_len[1] = minor3(cd, b.z, bd, -c.z, bc, d.z, s.minor[1]);  // bcd
  minor_len[2] = minor3(da, c.z, ac, d.z, cd, a.z, s.minor[2]);   // cda
  minor_len[3] = minor3(ab, d.z, bd, a.z, da, b.z, s.minor[3]);   // dab
  for (int k = 0; k < 4; ++k) lift_len[k] = lift_of(r[k], s.lift[k]);
  // Terms: +dlift abc, -clift dab, +blift cda, -alift bcd (negate the lift of the minus terms).
  const int lift_of_term[4] = {3, 2, 1, 0}, minor_of_term[4] = {0, 3, 2, 1};
  for (int t = 0; t < 4; ++t) {
    double* lift = s.lift[lift_of_term[t]];
    const int nl = lift_len[lift_of_term[t]];
    if (t % 2 == 1)
      for (int k = 0; k < nl; ++k) lift[k] = -lift[k];
    product_len[t] = detail::product_zeroelim(lift, nl, s.minor[minor_of_term[t]], minor_len[minor_of_term[t]],
                                              s.product[t], s.spare);
    product_len[t] = detail::compress(s.product[t], product_len[t], s.product[t]);
  }
  const int n01 = detail::sum_zeroelim(s.product[0], product_len[0], s.product[1], product_len[1], s.pair[0]);
  const int n23 = detail::sum_zeroelim(s.product[2], product_len[2], s.product[3], product_len[3], s.pair[1]);
  return detail::sum_zeroelim(s.pair[0], n01, s.pair[1], n23, s.result);
}

// Full exact evaluation (stage D): the determinant of the exact coordinate differences, each a
// two-component expansion. Reached only when a difference has a non-zero roundoff and the
// cheaper stages could not decide.
int det3_full_exact(const Vec3& u_to, const Vec3& u_from, const Vec3& v_to, const Vec3& v_from, const Vec3& w_to,
                    const Vec3& w_from) {
  return exact_det3(exact_difference(u_to, u_from), exact_difference(v_to, v_from), exact_difference(w_to, w_from))
      .sign();
}

// The sign of det[u; v; w] for u = u_to - u_from etc., after the filter failed with the given
// permanent (Shewchuk's orient3dadapt, stages B to D). Shared by orient3d and the edge pair:
// both are 3x3 determinants of independent rounded differences, so the same bounds hold.
int det3_adaptive(const Vec3& u_to, const Vec3& u_from, const Vec3& v_to, const Vec3& v_from, const Vec3& w_to,
                  const Vec3& w_from, double permanent) {
  const DiffVec u = rounded_difference(u_to, u_from);
  const DiffVec v = rounded_difference(v_to, v_from);
  const DiffVec w = rounded_difference(w_to, w_from);
  // Stage B: the determinant of the rounded differences, exactly.
  double exact[24];
  const int n = det3_of_doubles(u, v, w, exact);
  // Exact differences (Sterbenz: nearby points; lattices; integers): stage B is the answer.
  if (u.exact() && v.exact() && w.exact()) return detail::expansion_sign(exact, n);
  double det = detail::expansion_estimate(exact, n);
  double bound = kOrient3dBoundB * permanent;
  if (det >= bound || -det >= bound) return sign_of_value(det);
  // Stage C: first-order correction by the roundoffs of the differences.
  bound = kOrient3dBoundC * permanent + kResultBound * std::fabs(det);
  det += (u.z * ((v.x * w.yt + w.y * v.xt) - (v.y * w.xt + w.x * v.yt)) + u.zt * (v.x * w.y - v.y * w.x)) +
         (v.z * ((w.x * u.yt + u.y * w.xt) - (w.y * u.xt + u.x * w.yt)) + v.zt * (w.x * u.y - w.y * u.x)) +
         (w.z * ((u.x * v.yt + v.y * u.xt) - (u.y * v.xt + v.x * u.yt)) + w.zt * (u.x * v.y - u.y * v.x));
  if (det >= bound || -det >= bound) return sign_of_value(det);
  return det3_full_exact(u_to, u_from, v_to, v_from, w_to, w_from);
}

[[gnu::noinline, gnu::cold]] Orientation orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                                                        double permanent) {
  return to_orientation(det3_adaptive(b, a, c, a, d, a, permanent));
}

[[gnu::noinline, gnu::cold]] Orientation edge_pair_exact(const Vec3& p, const Vec3& q, const Vec3& r,
                                                         const Vec3& s, const Vec3& x, double permanent) {
  return to_orientation(det3_adaptive(q, p, s, r, x, p, permanent));
}

[[gnu::noinline, gnu::cold]] Orientation orient2d_exact(double ai, double aj, double bi, double bj, double ci,
                                                        double cj) {
  const Expansion det = Expansion::difference(bi, ai) * Expansion::difference(cj, aj) -
                        Expansion::difference(bj, aj) * Expansion::difference(ci, ai);
  return to_orientation(det.sign());
}

// Stage D of insphere: the 4x4 determinant D with rows (p - e, |p - e|^2) for p = a, b, c, d
// from the exact differences (two-component expansions); insphere is -sign(D) (D is positive
// for e inside when det[a-d, b-d, c-d] > 0, the opposite of our orient3d).
int insphere_full_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e) {
  const ExactVec ra = exact_difference(a, e), rb = exact_difference(b, e);
  const ExactVec rc = exact_difference(c, e), rd = exact_difference(d, e);
  auto lift = [](const ExactVec& r) { return r.x * r.x + r.y * r.y + r.z * r.z; };
  const Expansion abc = exact_det3(ra, rb, rc);
  const Expansion bcd = exact_det3(rb, rc, rd);
  const Expansion cda = exact_det3(rc, rd, ra);
  const Expansion dab = exact_det3(rd, ra, rb);
  const Expansion det = (lift(rd) * abc - lift(rc) * dab) + (lift(rb) * cda - lift(ra) * bcd);
  return -det.sign();
}

// Stage C of insphere: the first-order effect of the difference roundoffs on the lifted
// determinant, in doubles (Shewchuk's insphereadapt, the same grouping as his so that his
// isperrboundC applies).
double insphere_first_order_tails(const DiffVec (&r)[4], const InsphereScratch& s) {
  const double aex = r[0].x, aey = r[0].y, aez = r[0].z, aext = r[0].xt, aeyt = r[0].yt, aezt = r[0].zt;
  const double bex = r[1].x, bey = r[1].y, bez = r[1].z, bext = r[1].xt, beyt = r[1].yt, bezt = r[1].zt;
  const double cex = r[2].x, cey = r[2].y, cez = r[2].z, cext = r[2].xt, ceyt = r[2].yt, cezt = r[2].zt;
  const double dex = r[3].x, dey = r[3].y, dez = r[3].z, dext = r[3].xt, deyt = r[3].yt, dezt = r[3].zt;
  const double ab3 = s.ab3, bc3 = s.bc3, cd3 = s.cd3, da3 = s.da3, ac3 = s.ac3, bd3 = s.bd3;
  const double abeps = (aex * beyt + bey * aext) - (aey * bext + bex * aeyt);
  const double bceps = (bex * ceyt + cey * bext) - (bey * cext + cex * beyt);
  const double cdeps = (cex * deyt + dey * cext) - (cey * dext + dex * ceyt);
  const double daeps = (dex * aeyt + aey * dext) - (dey * aext + aex * deyt);
  const double aceps = (aex * ceyt + cey * aext) - (aey * cext + cex * aeyt);
  const double bdeps = (bex * deyt + dey * bext) - (bey * dext + dex * beyt);
  return (((bex * bex + bey * bey + bez * bez) *
               ((cez * daeps + dez * aceps + aez * cdeps) + (cezt * da3 + dezt * ac3 + aezt * cd3)) +
           (dex * dex + dey * dey + dez * dez) *
               ((aez * bceps - bez * aceps + cez * abeps) + (aezt * bc3 - bezt * ac3 + cezt * ab3))) -
          ((aex * aex + aey * aey + aez * aez) *
               ((bez * cdeps - cez * bdeps + dez * bceps) + (bezt * cd3 - cezt * bd3 + dezt * bc3)) +
           (cex * cex + cey * cey + cez * cez) *
               ((dez * abeps + aez * bdeps + bez * daeps) + (dezt * ab3 + aezt * bd3 + bezt * da3)))) +
         2.0 * (((bex * bext + bey * beyt + bez * bezt) * (cez * da3 + dez * ac3 + aez * cd3) +
                 (dex * dext + dey * deyt + dez * dezt) * (aez * bc3 - bez * ac3 + cez * ab3)) -
                ((aex * aext + aey * aeyt + aez * aezt) * (bez * cd3 - cez * bd3 + dez * bc3) +
                 (cex * cext + cey * ceyt + cez * cezt) * (dez * ab3 + aez * bd3 + bez * da3)));
}

// insphere after the filter failed (Shewchuk's insphereadapt, stages B to D): the lifted
// determinant of the rounded differences exactly; it is the answer when every difference is
// exact, and settles the sign when it clears the stage-B bound; then the first-order
// correction by the roundoffs (stage C); else the full exact evaluation (stage D).
[[gnu::noinline, gnu::cold]] Orientation insphere_exact(const Vec3& a, const Vec3& b, const Vec3& c,
                                                        const Vec3& d, const Vec3& e, double permanent) {
  const DiffVec r[4] = {rounded_difference(a, e), rounded_difference(b, e), rounded_difference(c, e),
                        rounded_difference(d, e)};
  InsphereScratch scratch;
  const int n = lifted_det_of_doubles(r, scratch);
  const double* exact = scratch.result;
  if (r[0].exact() && r[1].exact() && r[2].exact() && r[3].exact())
    return to_orientation(-detail::expansion_sign(exact, n));
  double det = detail::expansion_estimate(exact, n);
  double bound = kInsphereBoundB * permanent;
  if (det >= bound || -det >= bound) return to_orientation(-sign_of_value(det));
  bound = kInsphereBoundC * permanent + kResultBound * std::fabs(det);
  det += insphere_first_order_tails(r, scratch);
  if (det >= bound || -det >= bound) return to_orientation(-sign_of_value(det));
  return to_orientation(insphere_full_exact(a, b, c, d, e));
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
  return orient3d_exact(a, b, c, d, f.permanent);
}

Orientation orient3d_edge_pair(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s, const Vec3& x) {
  const FilteredValue f =
      det3_with_permanent(q.x - p.x, q.y - p.y, q.z - p.z, s.x - r.x, s.y - r.y, s.z - r.z, x.x - p.x, x.y - p.y, x.z - p.z);
  const int sign = certified_sign(f.value, kOrient3dBound * f.permanent);
  if (sign != 0) [[likely]] return static_cast<Orientation>(sign);
  return edge_pair_exact(p, q, r, s, x, f.permanent);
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
  return insphere_exact(a, b, c, d, e, permanent);
}

double orient3d_fast(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  return u.x * (v.y * w.z - v.z * w.y) + u.y * (v.z * w.x - v.x * w.z) + u.z * (v.x * w.y - v.y * w.x);
}

}  // namespace tetfront
