// Exact predicates against GMP rationals on random, nearly degenerate, exactly degenerate, tiny,
// huge and large-offset inputs; the sign convention; the expansion primitives.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

#include "exact_oracle.hpp"
#include "geom/detail/expansion.hpp"
#include "geom/predicates.hpp"

using namespace tetfront;
using tetfront::test::Generator;

namespace {

// Per predicate and input family this many cases; 7 families, so > 10^5 per predicate.
constexpr int kCasesPerFamily = 15000;

enum class Family { Random, NearPlane, ExactPlane, Tiny, Huge, Offset, OffsetNearPlane };
constexpr Family kFamilies[] = {Family::Random, Family::NearPlane, Family::ExactPlane, Family::Tiny,
                                Family::Huge,   Family::Offset,    Family::OffsetNearPlane};

std::string name(Family f) {
  switch (f) {
    case Family::Random: return "random";
    case Family::NearPlane: return "near-degenerate";
    case Family::ExactPlane: return "exactly degenerate";
    case Family::Tiny: return "tiny";
    case Family::Huge: return "huge";
    case Family::Offset: return "offset";
    case Family::OffsetNearPlane: return "offset near-degenerate";
  }
  return "?";
}

// A point of the plane through a, b, c, rounded to doubles: off the plane by about an ulp.
Vec3 rounded_affine(Generator& g, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double s = g.uniform(-1.0, 2.0), t = g.uniform(-1.0, 2.0);
  return a + s * (b - a) + t * (c - a);
}

// Points exactly on a common plane or line, or coincident: integer grids on z = k, on
// x + y + z = k, on a line, and repeated points, scaled by a power of two (exact).
std::array<Vec3, 4> exactly_degenerate_quad(Generator& g) {
  std::array<Vec3, 4> p;
  const double scale = std::ldexp(1.0, g.integer(-20, 20));
  const int kind = g.integer(0, 3);
  const double k = g.integer(-50, 50);
  for (auto& q : p) {
    const double x = g.integer(-100, 100), y = g.integer(-100, 100);
    switch (kind) {
      case 0: q = {x, y, k}; break;
      case 1: q = {x, y, k - x - y}; break;
      case 2: {
        const double t = g.integer(-20, 20);
        q = {3 * t + k, -2 * t, 5 * t - 1};
        break;
      }
      default: q = g.grid_point(-3, 3); break;
    }
    q = scale * q;
  }
  if (kind == 3) {  // two coincident points
    const int i = g.integer(0, 3);
    p[i] = p[(i + g.integer(1, 3)) % 4];
  }
  return p;
}

std::array<Vec3, 4> quad(Generator& g, Family f) {
  switch (f) {
    case Family::Random: return {g.point(-1, 1), g.point(-1, 1), g.point(-1, 1), g.point(-1, 1)};
    case Family::NearPlane: {
      const Vec3 a = g.point(-1, 1), b = g.point(-1, 1), c = g.point(-1, 1);
      return {a, b, c, g.nudge(rounded_affine(g, a, b, c), 2)};
    }
    case Family::ExactPlane: return exactly_degenerate_quad(g);
    case Family::Tiny: {
      const Vec3 a = 1e-30 * g.point(-1, 1), b = 1e-30 * g.point(-1, 1), c = 1e-30 * g.point(-1, 1);
      return {a, b, c, g.nudge(rounded_affine(g, a, b, c), 1)};
    }
    case Family::Huge: {
      const Vec3 a = 1e30 * g.point(-1, 1), b = 1e30 * g.point(-1, 1), c = 1e30 * g.point(-1, 1);
      return {a, b, c, g.nudge(rounded_affine(g, a, b, c), 1)};
    }
    case Family::Offset: {
      const Vec3 o{6.5e5, 5.3e6, 1e3};  // UTM-like easting/northing
      return {o + g.point(0, 100), o + g.point(0, 100), o + g.point(0, 100), o + g.point(0, 100)};
    }
    case Family::OffsetNearPlane: {
      const Vec3 o{6.5e5, 5.3e6, 0.0};
      const Vec3 a = o + g.point(0, 100), b = o + g.point(0, 100), c = o + g.point(0, 100);
      return {a, b, c, g.nudge(rounded_affine(g, a, b, c), 3)};
    }
  }
  return {};
}

// Five points for insphere: the family's quad plus a fifth point which, for the degenerate
// families, is on or near the circumsphere.
std::array<Vec3, 5> quint(Generator& g, Family f) {
  if (f == Family::ExactPlane) {
    // Integer points on the sphere x^2 + y^2 + z^2 = 81 (exactly cospherical), translated and
    // scaled exactly; sometimes a fifth point off the sphere by one grid step.
    constexpr int kR2 = 81;
    std::array<Vec3, 5> p;
    const Vec3 centre = g.grid_point(-1000, 1000);
    const double scale = std::ldexp(1.0, g.integer(-10, 10));
    for (auto& q : p) {
      for (;;) {
        const int x = g.integer(-9, 9), y = g.integer(-9, 9);
        const int rest = kR2 - x * x - y * y;
        if (rest < 0) continue;
        const int z = static_cast<int>(std::lround(std::sqrt(double(rest))));
        if (z * z != rest) continue;
        q = scale * (centre + Vec3{double(x), double(y), double(g.integer(0, 1) ? z : -z)});
        break;
      }
    }
    if (g.integer(0, 3) == 0) p[4].x += scale;
    return p;
  }
  const auto q = quad(g, f);
  if (f == Family::Random || f == Family::Offset) {
    return {q[0], q[1], q[2], q[3], f == Family::Random ? g.point(-1, 1) : q[0] + g.point(0, 100)};
  }
  // Near-cospherical: a rounded point of the circumsphere of a random tet.
  const double scale = f == Family::Tiny ? 1e-30 : (f == Family::Huge ? 1e30 : 1.0);
  const Vec3 offset = (f == Family::OffsetNearPlane) ? Vec3{6.5e5, 5.3e6, 0.0} : Vec3{};
  const double spread = (f == Family::OffsetNearPlane) ? 100.0 : 1.0;
  const Vec3 centre = offset + scale * spread * g.point(-1, 1);
  const double radius = scale * spread * g.uniform(0.5, 1.0);
  std::array<Vec3, 5> p;
  for (auto& s : p) {
    Vec3 dir = g.point(-1, 1);
    dir = normalized(dir);
    s = g.nudge(centre + radius * dir, 1);
  }
  return p;
}

}  // namespace

TEST_CASE("sign convention: the unit tetrahedron is positive", "[geom][predicates]") {
  const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  CHECK(orient3d(o, x, y, z) == Orientation::Positive);
  CHECK(orient3d(o, y, x, z) == Orientation::Negative);
  CHECK(orient3d(o, x, y, Vec3{0.5, 0.5, 0}) == Orientation::Zero);
  CHECK(orient3d_fast(o, x, y, z) == 1.0);
  // Inside the circumsphere (centre 0.5, 0.5, 0.5) of the positive unit tet: positive.
  CHECK(insphere(o, x, y, z, Vec3{0.25, 0.25, 0.25}) == Orientation::Positive);
  CHECK(insphere(o, x, y, z, Vec3{2, 2, 2}) == Orientation::Negative);
  CHECK(insphere(o, x, y, z, Vec3{1, 1, 1}) == Orientation::Zero);
  CHECK(insphere(o, y, x, z, Vec3{0.25, 0.25, 0.25}) == Orientation::Negative);
  // orient2d_projected: counter-clockwise in (y,z), (z,x), (x,y) is positive.
  CHECK(orient2d_projected(o, y, z, 0) == Orientation::Positive);
  CHECK(orient2d_projected(o, z, x, 1) == Orientation::Positive);
  CHECK(orient2d_projected(o, x, y, 2) == Orientation::Positive);
  CHECK(orient2d_projected(o, y, x, 2) == Orientation::Negative);
  CHECK(orient2d_projected(o, x, Vec3{2, 0, 7}, 2) == Orientation::Zero);
  // Edge pair: det[q - p, s - r, x - p].
  CHECK(orient3d_edge_pair(o, x, Vec3{5, 5, 5}, Vec3{5, 6, 5}, z) == Orientation::Positive);
  CHECK(orient3d_edge_pair(o, x, Vec3{5, 5, 5}, Vec3{6, 5, 5}, z) == Orientation::Zero);  // parallel
}

TEST_CASE("orient3d agrees with exact rationals", "[geom][predicates]") {
  Generator g(11);
  for (Family f : kFamilies) {
    int mismatches = 0, zeros = 0;
    for (int i = 0; i < kCasesPerFamily; ++i) {
      const auto [a, b, c, d] = quad(g, f);
      const int expected = test::exact_orient3d(a, b, c, d);
      zeros += expected == 0;
      if (sign_of(orient3d(a, b, c, d)) != expected) ++mismatches;
      // The predicate's own symmetry: an odd permutation flips the sign.
      if (sign_of(orient3d(b, a, c, d)) != -expected) ++mismatches;
    }
    INFO(name(f) << ": " << zeros << " exact zeros");
    CHECK(mismatches == 0);
    if (f == Family::ExactPlane) CHECK(zeros == kCasesPerFamily);
  }
}

TEST_CASE("orient3d_edge_pair agrees with exact rationals", "[geom][predicates]") {
  Generator g(12);
  for (Family f : kFamilies) {
    int mismatches = 0;
    for (int i = 0; i < kCasesPerFamily; ++i) {
      const auto [p, q, r, x] = quad(g, f);
      // s is chosen so that s - r is exactly or nearly parallel to q - p or to the plane.
      const Vec3 s = (i % 3 == 0) ? r + (q - p) : (i % 3 == 1 ? x + (x - p) : quad(g, f)[0]);
      if (sign_of(orient3d_edge_pair(p, q, r, s, x)) != test::exact_edge_pair(p, q, r, s, x)) ++mismatches;
    }
    INFO(name(f));
    CHECK(mismatches == 0);
  }
}

TEST_CASE("orient2d_projected agrees with exact rationals", "[geom][predicates]") {
  Generator g(13);
  for (Family f : kFamilies) {
    int mismatches = 0;
    for (int i = 0; i < kCasesPerFamily; ++i) {
      const auto q = quad(g, f);
      // The fourth point of the degenerate families is (nearly) coplanar with the first three,
      // so (a, b, d) projected is about as degenerate as (a, b, c) itself is not; use both.
      const int axis = i % 3;
      const Vec3 c = (i % 2 == 0) ? q[2] : q[3];
      const Vec3 line_point = q[0] + g.uniform(-2, 2) * (q[1] - q[0]);  // rounded: near-collinear
      if (sign_of(orient2d_projected(q[0], q[1], c, axis)) != test::exact_orient2d(q[0], q[1], c, axis)) ++mismatches;
      if (sign_of(orient2d_projected(q[0], q[1], line_point, axis)) !=
          test::exact_orient2d(q[0], q[1], line_point, axis))
        ++mismatches;
    }
    INFO(name(f));
    CHECK(mismatches == 0);
  }
}

TEST_CASE("insphere agrees with exact rationals", "[geom][predicates]") {
  Generator g(14);
  for (Family f : kFamilies) {
    int mismatches = 0, zeros = 0;
    for (int i = 0; i < kCasesPerFamily; ++i) {
      const auto [a, b, c, d, e] = quint(g, f);
      const int expected = test::exact_insphere_lifted(a, b, c, d, e);
      // Pin the lifted oracle to the geometric definition on a sample (the latter is slow).
      if (i % 50 == 0) REQUIRE(test::exact_insphere_geometric(a, b, c, d, e) == expected);
      zeros += expected == 0;
      if (sign_of(insphere(a, b, c, d, e)) != expected) ++mismatches;
    }
    INFO(name(f) << ": " << zeros << " exact zeros");
    CHECK(mismatches == 0);
    if (f == Family::ExactPlane) CHECK(zeros > kCasesPerFamily / 2);
  }
}

TEST_CASE("insphere on flat and coincident configurations", "[geom][predicates]") {
  // Four coplanar points and a fifth anywhere: the lifted determinant is still defined.
  Generator g(15);
  int mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto q = exactly_degenerate_quad(g);
    const Vec3 e = (i % 2) ? g.grid_point(-100, 100) : q[g.integer(0, 3)];
    if (sign_of(insphere(q[0], q[1], q[2], q[3], e)) != test::exact_insphere_lifted(q[0], q[1], q[2], q[3], e)) ++mismatches;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("expansion primitives are error-free", "[geom][expansion]") {
  using detail::Expansion;
  Generator g(16);
  int failures = 0;
  for (int i = 0; i < 20000; ++i) {
    const double a = std::ldexp(g.uniform(-1, 1), g.integer(-60, 60));
    const double b = std::ldexp(g.uniform(-1, 1), g.integer(-60, 60));
    double x, y;
    detail::two_sum(a, b, x, y);
    failures += mpq_class(x) + mpq_class(y) != mpq_class(a) + mpq_class(b);
    detail::two_diff(a, b, x, y);
    failures += mpq_class(x) + mpq_class(y) != mpq_class(a) - mpq_class(b);
    detail::two_product(a, b, x, y);
    failures += mpq_class(x) + mpq_class(y) != mpq_class(a) * mpq_class(b);
    // Compound: (a - b)(a + b) - (a^2 - b^2) == 0, evaluated in expansions.
    const Expansion lhs = Expansion::difference(a, b) * (Expansion(a) + Expansion(b));
    const Expansion rhs = Expansion::product(a, a) - Expansion::product(b, b);
    failures += (lhs - rhs).sign() != 0;
    mpq_class sum = 0;
    for (double t : lhs.terms()) sum += t;
    failures += sum != (mpq_class(a) - mpq_class(b)) * (mpq_class(a) + mpq_class(b));
    // Components increase strictly in magnitude and none is zero.
    for (std::size_t k = 0; k < lhs.terms().size(); ++k) {
      failures += lhs.terms()[k] == 0.0;
      if (k > 0) failures += !(std::fabs(lhs.terms()[k]) > std::fabs(lhs.terms()[k - 1]));
    }
  }
  CHECK(failures == 0);
}
