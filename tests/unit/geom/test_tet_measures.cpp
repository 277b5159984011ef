// Tet measures: regular tet, the classical bad shapes (sliver, needle, cap, wedge), flat tets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "exact_oracle.hpp"
#include "geom/tet_measures.hpp"

using namespace tetfront;

namespace {

const double kRegularDihedralDeg = std::acos(1.0 / 3.0) * 180.0 / M_PI;  // 70.5288 degrees

// A regular tet (alternate corners of a cube, edge sqrt 8), positively oriented.
struct Tet {
  Vec3 a, b, c, d;
};
constexpr Tet kRegular{{1, 1, 1}, {-1, 1, -1}, {1, -1, -1}, {-1, -1, 1}};

double min_of(const std::array<double, 6>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::array<double, 6>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

TEST_CASE("regular tetrahedron: rho 1, all dihedrals 70.5288 degrees", "[geom][measures]") {
  const auto [a, b, c, d] = kRegular;
  const TetMeasures m = measure_tet(a, b, c, d);
  CHECK(m.volume == Approx(8.0 / 3.0));
  CHECK(std::fabs(m.radius_ratio - 1.0) < 1e-12);
  CHECK(std::fabs(tet_radius_ratio(a, b, c, d) - 1.0) < 1e-12);
  for (double angle : m.dihedral_deg) CHECK(angle == Approx(kRegularDihedralDeg).epsilon(1e-12));
  for (double len : m.edge_length) CHECK(len == Approx(std::sqrt(8.0)));
  // Edge length L = sqrt(8): r_in = L / sqrt(24), R = L sqrt(6) / 4.
  CHECK(m.inradius == Approx(std::sqrt(8.0) / std::sqrt(24.0)));
  CHECK(m.circumradius == Approx(std::sqrt(8.0) * std::sqrt(6.0) / 4.0));
}

// The badly shaped tets of the classification in Cheng, Dey, Edelsbrunner, Facello, Teng,
// "Sliver exudation" (J. ACM 2000), built with a small parameter h; each must have a small
// radius ratio, and its dihedral angles show its type.
TEST_CASE("sliver: four points near the corners of a square", "[geom][measures]") {
  // Diagonal pairs lifted by +-h: edges ab and cd cross over the square's centre.
  const double h = 1e-3;
  const TetMeasures m = measure_tet({1, 0, h}, {-1, 0, h}, {0, 1, -h}, {0, -1, -h});
  CHECK(m.radius_ratio < 0.01);
  CHECK(m.radius_ratio > 0.0);
  CHECK(min_of(m.dihedral_deg) < 1.0);
  CHECK(max_of(m.dihedral_deg) > 179.0);
  // Edges 0 (ab) and 5 (cd) are the diagonals: the angles near 180 are there.
  CHECK(m.dihedral_deg[0] > 179.0);
  CHECK(m.dihedral_deg[5] > 179.0);
  for (int k : {1, 2, 3, 4}) CHECK(m.dihedral_deg[k] < 1.0);
}

TEST_CASE("needle: a small well-shaped base and a far apex", "[geom][measures]") {
  // No bad dihedral angle, yet a tiny radius ratio: it needs rho, not angles, to be caught.
  const double s = 1e-3;
  const TetMeasures m = measure_tet({0, 0, 0}, {s, 0, 0}, {0.5 * s, std::sqrt(0.75) * s, 0}, {0.5 * s, 0.29 * s, 1});
  CHECK(m.volume > 0.0);
  CHECK(m.radius_ratio < 0.01);
  CHECK(min_of(m.dihedral_deg) > 55.0);
  CHECK(max_of(m.dihedral_deg) < 95.0);
}

TEST_CASE("wedge: one short edge, so one dihedral near 0", "[geom][measures]") {
  const double h = 1e-3;
  const TetMeasures m = measure_tet({0, 0, 0}, {1, 0, 0}, {0.5, 0.5, 0}, {0.5, 0.5, h});
  CHECK(m.radius_ratio < 0.01);
  CHECK(m.edge_length[5] == Approx(h));             // cd is the short edge
  CHECK(m.dihedral_deg[0] < 1.0);                   // at ab, opposite the short edge
  CHECK(m.dihedral_deg[5] == Approx(90.0).margin(0.1));  // at cd: the angle acb
  CHECK(max_of(m.dihedral_deg) < 91.0);
}

TEST_CASE("cap: a vertex close to the opposite face's interior", "[geom][measures]") {
  const double h = 1e-3;
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, std::sqrt(0.75), 0};
  const Vec3 d = (a + b + c) / 3.0 + Vec3{0, 0, h};
  const TetMeasures m = measure_tet(a, b, c, d);
  CHECK(m.radius_ratio < 0.01);
  for (int k : {2, 4, 5}) CHECK(m.dihedral_deg[k] > 179.0);  // ad, bd, cd: around the apex
  for (int k : {0, 1, 3}) CHECK(m.dihedral_deg[k] < 1.0);    // base edges
}

TEST_CASE("flat and collapsed tets: rho 0, no NaN", "[geom][measures]") {
  const std::array<std::array<Vec3, 4>, 4> flats{{
      {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}},      // coplanar square
      {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 1, 0}},      // three collinear
      {Vec3{0, 0, 0}, Vec3{1, 1, 1}, Vec3{2, 2, 2}, Vec3{3, 3, 3}},      // all collinear
      {Vec3{5, 5, 5}, Vec3{5, 5, 5}, Vec3{5, 5, 5}, Vec3{5, 5, 5}},      // one point
  }};
  for (const auto& t : flats) {
    const TetMeasures m = measure_tet(t[0], t[1], t[2], t[3]);
    CHECK(m.volume == 0.0);
    CHECK(m.radius_ratio == 0.0);
    CHECK(tet_radius_ratio(t[0], t[1], t[2], t[3]) == 0.0);
    CHECK(m.inradius == 0.0);
    CHECK(std::isinf(m.circumradius));
    for (double angle : m.dihedral_deg) {
      CHECK(!std::isnan(angle));
      CHECK(angle >= 0.0);
      CHECK(angle <= 180.0);
    }
  }
}

TEST_CASE("measures are invariant under scale, translation and orientation", "[geom][measures]") {
  const auto [a, b, c, d] = kRegular;
  const Vec3 e{0.3, -0.2, 0.9};  // make it irregular
  const double rho = tet_radius_ratio(a, b, c, e);
  REQUIRE(rho > 0.1);
  REQUIRE(rho < 0.99);
  for (double scale : {1e-200, 1e-30, 1.0, 1e30, 1e200}) {
    CHECK(tet_radius_ratio(scale * a, scale * b, scale * c, scale * e) == Approx(rho).epsilon(1e-12));
  }
  const Vec3 utm{6.5e5, 5.3e6, 0};
  CHECK(tet_radius_ratio(a + utm, b + utm, c + utm, e + utm) == Approx(rho).epsilon(1e-9));
  const TetMeasures pos = measure_tet(a, b, c, e), neg = measure_tet(b, a, c, e);
  CHECK(neg.volume == Approx(-pos.volume));
  CHECK(neg.radius_ratio == Approx(pos.radius_ratio));
  // Swapping a and b maps edge ac (1) to bc (3) and ad (2) to bd (4).
  CHECK(neg.dihedral_deg[1] == Approx(pos.dihedral_deg[3]));
  CHECK(neg.dihedral_deg[2] == Approx(pos.dihedral_deg[4]));
  (void)d;
}

TEST_CASE("radii and dihedral angles agree with independent formulas", "[geom][measures]") {
  test::Generator g(21);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p[4] = {g.point(-1, 1), g.point(-1, 1), g.point(-1, 1), g.point(-1, 1)};
    const TetMeasures m = measure_tet(p[0], p[1], p[2], p[3]);
    if (std::fabs(m.volume) < 1e-3) continue;
    // Circumcentre from the linear system 2 (p_i - p_0) . x = |p_i|^2 - |p_0|^2, solved exactly.
    using test::Q3;
    const Q3 q0(p[0]), u = Q3(p[1]) - q0, v = Q3(p[2]) - q0, w = Q3(p[3]) - q0;
    const mpq_class det = test::det3(u, v, w);
    const mpq_class ru = test::dot(u, u) / 2, rv = test::dot(v, v) / 2, rw = test::dot(w, w) / 2;
    // Cramer: x solves [u; v; w] x = (ru, rv, rw).
    const Q3 cx{ru, u.y, u.z}, cy{rv, v.y, v.z}, cz{rw, w.y, w.z};
    const mpq_class x = test::det3(cx, cy, cz) / det;
    const mpq_class y = test::det3(Q3{u.x, ru, u.z}, Q3{v.x, rv, v.z}, Q3{w.x, rw, w.z}) / det;
    const mpq_class z = test::det3(Q3{u.x, u.y, ru}, Q3{v.x, v.y, rv}, Q3{w.x, w.y, rw}) / det;
    const double radius = std::sqrt(mpq_class(x * x + y * y + z * z).get_d());
    CHECK(m.circumradius == Approx(radius).epsilon(1e-9));
    // Inradius: 3 V / area.
    const double area = 0.5 * (norm(cross(p[2] - p[1], p[3] - p[1])) + norm(cross(p[3] - p[0], p[2] - p[0])) +
                               norm(cross(p[1] - p[0], p[3] - p[0])) + norm(cross(p[2] - p[0], p[1] - p[0])));
    CHECK(m.inradius == Approx(3.0 * std::fabs(m.volume) / area).epsilon(1e-9));
    CHECK(m.radius_ratio == Approx(3.0 * m.inradius / m.circumradius).epsilon(1e-9));
    // Dihedral at edge ab: angle between the projections of c and d orthogonal to ab.
    const Vec3 ab = normalized(p[1] - p[0]);
    const Vec3 pc = (p[2] - p[0]) - dot(p[2] - p[0], ab) * ab, pd = (p[3] - p[0]) - dot(p[3] - p[0], ab) * ab;
    const double angle = std::acos(dot(pc, pd) / (norm(pc) * norm(pd))) * 180.0 / M_PI;
    CHECK(m.dihedral_deg[0] == Approx(angle).epsilon(1e-7));
  }
}
