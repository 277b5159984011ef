// The adaptive exact stages of the predicates against GMP, on inputs chosen to reach each stage:
// exact coordinate differences (stage B is the answer: coplanar lattice points, cospherical
// integer points, nearby points rounded onto a sphere) and inexact differences (stages C and
// D: points rounded onto the whole sphere, coordinates mixing 1e6 and tiny values). Each family
// also checks that it really exercises the path it names: the share of inputs the filter cannot
// decide and the share with exact (zero-tail) differences. Plus the raw expansion kernels.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "exact_oracle.hpp"
#include "geom/detail/expansion.hpp"
#include "geom/predicates.hpp"

using namespace tetfront;
using tetfront::test::Generator;

namespace {

constexpr int kCases = 30000;
constexpr double kEps = 0x1p-53;

bool exact_difference(double a, double b) {
  double x, y;
  detail::two_diff(a, b, x, y);
  return y == 0.0;
}

bool exact_differences(const Vec3& p, const Vec3& q) {
  return exact_difference(p.x, q.x) && exact_difference(p.y, q.y) && exact_difference(p.z, q.z);
}

// True when the orient3d filter (bound 7 eps times the permanent) cannot certify the sign.
bool orient3d_filter_fails(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double permanent = std::fabs(u.x) * (std::fabs(v.y * w.z) + std::fabs(v.z * w.y)) +
                           std::fabs(u.y) * (std::fabs(v.z * w.x) + std::fabs(v.x * w.z)) +
                           std::fabs(u.z) * (std::fabs(v.x * w.y) + std::fabs(v.y * w.x));
  return std::fabs(orient3d_fast(a, b, c, d)) <= 8.0 * kEps * permanent;
}

// Four points of one plane of the lattice origin + h (i, j, k), computed in doubles (so only
// nearly on the plane), within a few steps of each other: the interior seeding lattice.
std::array<Vec3, 4> lattice_plane_quad(Generator& g, double h) {
  const Vec3 origin{g.uniform(-5, 5), g.uniform(-5, 5), g.uniform(-5, 5)};
  const int i0 = g.integer(-200, 200), j0 = g.integer(-200, 200), k0 = g.integer(-200, 200);
  const int plane = g.integer(0, 2);
  std::array<Vec3, 4> p;
  for (auto& q : p) {
    int i = i0 + g.integer(-3, 3), j = j0 + g.integer(-3, 3), k = k0 + g.integer(-3, 3);
    if (plane == 0) k = k0;
    if (plane == 1) j = j0;
    if (plane == 2) k = i0 + j0 + k0 - i - j;
    q = origin + Vec3{h * i, h * j, h * k};
  }
  return p;
}

// A point of the unit sphere near `around` (spread 0 < s <= 1), rounded to doubles.
Vec3 on_unit_sphere(Generator& g, const Vec3& around, double spread) {
  for (;;) {
    const Vec3 p = around + spread * g.point(-1, 1);
    if (norm(p) > 1e-3) return normalized(p);
  }
}

// Integer points of the sphere x^2 + y^2 + z^2 = r2, translated by an integer centre.
Vec3 integer_sphere_point(Generator& g, int r2, const Vec3& centre) {
  const int r = static_cast<int>(std::sqrt(double(r2)));
  for (;;) {
    const int x = g.integer(-r, r), y = g.integer(-r, r);
    const int rest = r2 - x * x - y * y;
    if (rest < 0) continue;
    const int z = static_cast<int>(std::lround(std::sqrt(double(rest))));
    if (z * z != rest) continue;
    return centre + Vec3{double(x), double(y), double(g.integer(0, 1) ? z : -z)};
  }
}

// Coordinates mixing magnitudes 1e6 and 1e-3: every difference has a non-zero roundoff.
Vec3 mixed_magnitude_point(Generator& g) {
  auto coordinate = [&] { return (g.integer(0, 1) ? 1e6 : -1e6) + g.uniform(-1, 1) * 1e-3 * g.integer(0, 1); };
  return g.integer(0, 1) ? Vec3{coordinate(), g.uniform(-1e-3, 1e-3), coordinate()}
                         : Vec3{g.uniform(-1e-3, 1e-3), coordinate(), g.uniform(-1e-3, 1e-3)};
}

struct Tally {
  int mismatches = 0, undecided_by_filter = 0, exact_tails = 0, zeros = 0;
};

}  // namespace

TEST_CASE("orient3d stage B: coplanar lattice points", "[geom][predicates][adaptive]") {
  Generator g(21);
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const double h = (i % 2) ? 0.1 : 0.37;
    const auto [a, b, c, d] = lattice_plane_quad(g, h);
    const int expected = test::exact_orient3d(a, b, c, d);
    t.zeros += expected == 0;
    t.undecided_by_filter += orient3d_filter_fails(a, b, c, d);
    t.exact_tails += exact_differences(b, a) && exact_differences(c, a) && exact_differences(d, a);
    t.mismatches += sign_of(orient3d(a, b, c, d)) != expected;
    t.mismatches += sign_of(orient3d(a, c, b, d)) != -expected;
    // The edge-pair determinant on the same plane: det[b - a, d - c, d - a].
    t.mismatches += sign_of(orient3d_edge_pair(a, b, c, d, d)) != test::exact_edge_pair(a, b, c, d, d);
  }
  INFO(t.zeros << " zeros, " << t.undecided_by_filter << " undecided by the filter, " << t.exact_tails
               << " with exact differences");
  CHECK(t.mismatches == 0);
  CHECK(t.undecided_by_filter > kCases / 2);
  CHECK(t.exact_tails > kCases / 2);
}

TEST_CASE("insphere stage B: cospherical integer points", "[geom][predicates][adaptive]") {
  Generator g(22);
  constexpr int kSquaredRadii[] = {81, 121, 169, 225, 289, 441};
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const int r2 = kSquaredRadii[i % 6];
    const Vec3 centre = g.grid_point(-100000, 100000);
    std::array<Vec3, 5> p;
    for (auto& q : p) q = integer_sphere_point(g, r2, centre);
    if (i % 4 == 0) p[4] = p[4] + Vec3{0, 0, double(g.integer(-1, 1))};  // just off, or still on
    const int expected = test::exact_insphere_lifted(p[0], p[1], p[2], p[3], p[4]);
    t.zeros += expected == 0;
    t.mismatches += sign_of(insphere(p[0], p[1], p[2], p[3], p[4])) != expected;
    t.mismatches += sign_of(insphere(p[1], p[0], p[2], p[3], p[4])) != -expected;
  }
  INFO(t.zeros << " zeros");
  CHECK(t.mismatches == 0);
  CHECK(t.zeros > kCases / 2);
}

TEST_CASE("insphere stages B to D: points rounded onto the unit sphere", "[geom][predicates][adaptive]") {
  Generator g(23);
  Tally patch, global;
  for (int i = 0; i < kCases; ++i) {
    // A small patch (nearby points, mostly exact differences) and the whole sphere (inexact).
    const bool local = i % 2 == 0;
    Tally& t = local ? patch : global;
    const Vec3 centre = on_unit_sphere(g, Vec3{}, 1.0);
    std::array<Vec3, 5> p;
    for (auto& q : p) q = local ? on_unit_sphere(g, centre, 0.05) : on_unit_sphere(g, Vec3{}, 1.0);
    if (i % 8 < 2) p[4] = g.nudge(p[4], 1);
    const int expected = test::exact_insphere_lifted(p[0], p[1], p[2], p[3], p[4]);
    bool all_exact = true;
    for (int k = 0; k < 4; ++k) all_exact = all_exact && exact_differences(p[k], p[4]);
    t.exact_tails += all_exact;
    t.mismatches += sign_of(insphere(p[0], p[1], p[2], p[3], p[4])) != expected;
  }
  INFO("patch: " << patch.exact_tails << " with exact differences; global: " << global.exact_tails);
  CHECK(patch.mismatches == 0);
  CHECK(global.mismatches == 0);
  CHECK(patch.exact_tails > kCases / 8);
  CHECK(global.exact_tails < kCases / 8);
}

TEST_CASE("orient3d and insphere stages C and D: magnitudes 1e6 and 1e-3 mixed", "[geom][predicates][adaptive]") {
  Generator g(24);
  Tally t;
  for (int i = 0; i < kCases; ++i) {
    const Vec3 a = mixed_magnitude_point(g), b = mixed_magnitude_point(g), c = mixed_magnitude_point(g);
    // Nearly coplanar: a rounded affine combination, sometimes moved by an ulp.
    Vec3 d = a + g.uniform(-1, 2) * (b - a) + g.uniform(-1, 2) * (c - a);
    if (i % 3 == 0) d = g.nudge(d, 1);
    const int expected = test::exact_orient3d(a, b, c, d);
    t.undecided_by_filter += orient3d_filter_fails(a, b, c, d);
    t.exact_tails += exact_differences(b, a) && exact_differences(c, a) && exact_differences(d, a);
    t.mismatches += sign_of(orient3d(a, b, c, d)) != expected;
    t.mismatches += sign_of(orient3d(d, b, c, a)) != -expected;
    if (i % 3 == 0) {
      const Vec3 e = (i % 2) ? mixed_magnitude_point(g) : d;
      t.mismatches += sign_of(insphere(a, b, c, d, e)) != test::exact_insphere_lifted(a, b, c, d, e);
    }
  }
  INFO(t.undecided_by_filter << " undecided by the filter, " << t.exact_tails << " with exact differences");
  CHECK(t.mismatches == 0);
  CHECK(t.undecided_by_filter > kCases / 4);
  CHECK(t.exact_tails < kCases / 10);
}

TEST_CASE("expansion kernels: compress and products keep the exact value", "[geom][expansion]") {
  Generator g(25);
  int failures = 0;
  auto value = [](const double* e, int n) {
    mpq_class s = 0;
    for (int k = 0; k < n; ++k) s += e[k];
    return s;
  };
  auto well_formed = [](const double* e, int n) {
    for (int k = 0; k < n; ++k) {
      if (e[k] == 0.0) return false;
      if (k > 0 && !(std::fabs(e[k]) > std::fabs(e[k - 1]))) return false;
    }
    return true;
  };
  for (int i = 0; i < 20000; ++i) {
    // Two 3x3-determinant-like expansions from random minors of wide-ranging doubles.
    double m1[5], m2[5];
    auto random_double = [&] { return std::ldexp(g.uniform(-1, 1), g.integer(-30, 30)); };
    detail::two_by_two_minor(random_double(), random_double(), random_double(), random_double(), m1);
    detail::two_by_two_minor(random_double(), random_double(), random_double(), random_double(), m2);
    const mpq_class v1 = value(m1, 4), v2 = value(m2, 4);
    const int n1 = detail::compress(m1, 4, m1);
    const int n2 = detail::compress(m2, 4, m2);
    failures += value(m1, n1) != v1 || value(m2, n2) != v2 || !well_formed(m1, n1) || !well_formed(m2, n2);
    double sum[8], product[32], scratch[32], scaled[16];
    const int ns = detail::sum_zeroelim(m1, n1, m2, n2, sum);
    failures += value(sum, ns) != v1 + v2 || !well_formed(sum, ns);
    failures += detail::sum_zeroelim(m1, n1, m2, 0, sum) != n1 || value(sum, n1) != v1;  // empty operand
    const int np = detail::product_zeroelim(m1, n1, m2, n2, product, scratch);
    failures += value(product, np) != v1 * v2 || !well_formed(product, np);
    const double b = random_double();
    const int nb = detail::scale_zeroelim(m2, n2, b, scaled);
    failures += value(scaled, nb) != v2 * mpq_class(b);
    double x1, x0;
    detail::square(b, x1, x0);
    failures += mpq_class(x1) + mpq_class(x0) != mpq_class(b) * mpq_class(b);
    failures += detail::expansion_sign(product, np) != sgn(v1 * v2);
  }
  CHECK(failures == 0);
}
