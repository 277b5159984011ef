#include "surface/shapes.hpp"

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "surface/check.hpp"
#include "surface/orient.hpp"
#include "surface/stats.hpp"
#include "shape_specs.hpp"

using namespace tetfront;
using namespace tetfront::shape_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Closed, valid, one outward shell; returns its stats.
SurfaceStats valid_single_shell(const SurfaceMesh& m, double h) {
  REQUIRE_NOTHROW(check_surface(m));
  const OrderedSurface o = order_surface(m);
  REQUIRE(o.shells.size() == 1);
  CHECK(o.facets_flipped == 0);  // the mesher already orients outward
  CHECK(o.shells[0].genus == 0);
  return surface_stats(m, h);
}

}  // namespace

TEST_CASE("mesh_shape: boxes are closed, outward, at the spacing, angles >= 25 deg", "[surface]") {
  for (const double h : {0.3, 0.17, 0.5}) {
    const ShapeSpec s = box({-1, -0.5, 0}, {1.2, 0.5, 0.35});
    const SurfaceMesh m = mesh_shape(s, h);
    const SurfaceStats st = valid_single_shell(m, h);
    INFO("h = " << h << " min angle " << st.min_angle_deg);
    CHECK(st.min_angle_deg >= 25.0);
    CHECK(enclosed_volume(m) == Approx(2.2 * 1.0 * 0.35));
    CHECK(st.edge_max <= 2.0 * h * std::sqrt(2.0));
  }
}

TEST_CASE("mesh_shape: spheres converge to the ball's volume with good angles", "[surface]") {
  double previous_error = 1.0;
  for (const double h : {0.4, 0.2, 0.1}) {
    const SurfaceMesh m = mesh_shape(sphere({1, 2, 3}, 1.0), h);
    const SurfaceStats st = valid_single_shell(m, h);
    INFO("h = " << h << " min angle " << st.min_angle_deg << " within " << st.edges_within_factor_1_5);
    CHECK(st.min_angle_deg >= 25.0);
    CHECK(st.edges_within_factor_1_5 >= 0.95);
    const double error = std::fabs(enclosed_volume(m) - 4.0 / 3.0 * kPi) / (4.0 / 3.0 * kPi);
    CHECK(error < previous_error);
    previous_error = error;
    for (const Vec3& p : m.points) CHECK(distance(p, {1, 2, 3}) == Approx(1.0).epsilon(1e-12));
  }
  CHECK(previous_error < 0.02);
}

TEST_CASE("mesh_shape: cylinders along any axis are closed with good angles", "[surface]") {
  for (const Vec3 axis : {Vec3{0, 0, 2}, Vec3{1, 1, 0.3}, Vec3{-0.2, 3, 0}}) {
    for (const double h : {0.25, 0.1}) {
      const SurfaceMesh m = mesh_shape(cylinder({0.5, 0, 0}, axis, 0.6), h);
      const SurfaceStats st = valid_single_shell(m, h);
      INFO("axis " << axis.x << "," << axis.y << "," << axis.z << " h = " << h << " min angle " << st.min_angle_deg
                   << " within " << st.edges_within_factor_1_5);
      CHECK(st.min_angle_deg >= 25.0);
      CHECK(st.edges_within_factor_1_5 >= 0.9);
      const double exact = kPi * 0.36 * norm(axis);
      CHECK(enclosed_volume(m) == Approx(exact).epsilon(0.03));
    }
  }
}

TEST_CASE("mesh_shapes: a box with two spherical cavities orders into 1 outer + 2 inner", "[surface]") {
  const SurfaceMesh m =
      mesh_shapes({box({-1, -1, -1}, {1, 1, 1}, 1), sphere({-0.5, 0, 0}, 0.4, 2), sphere({0.5, 0, 0}, 0.4, 3)}, 0.1);
  REQUIRE_NOTHROW(check_surface(m));
  const OrderedSurface o = order_surface(m);
  REQUIRE(o.shells.size() == 3);
  CHECK(o.shells[0].kind == ShellKind::Outer);
  CHECK(o.shells[1].kind == ShellKind::Inner);
  CHECK(o.shells[2].kind == ShellKind::Inner);
  const double ball = 4.0 / 3.0 * kPi * 0.064;
  CHECK(enclosed_volume(o) == Approx(8.0 - 2 * ball).epsilon(0.005));
  StageReport report;
  report_surface(o, 0.1, report);
  CHECK(report.figure("shells_inner") == 2.0);
  CHECK(report.figure("facets_tag_2") == static_cast<double>(o.shells[1].facet_count));
  CHECK(report.figure("enclosed_volume") == Approx(enclosed_volume(o.mesh)));
  CHECK(report.notes.size() == 3);
}

TEST_CASE("mesh_shapes: a body in a cavity and a disjoint body", "[surface]") {
  const SurfaceMesh m = mesh_shapes({box({0, 0, 0}, {4, 4, 4}), sphere({2, 2, 2}, 1.5), cylinder({2, 2, 1.5}, {0, 0, 1}, 0.5),
                                     sphere({7, 0, 0}, 1.0)},
                                    0.25);
  REQUIRE_NOTHROW(check_surface(m));
  const OrderedSurface o = order_surface(m);
  REQUIRE(o.shells.size() == 4);
  CHECK(o.shells[1].kind == ShellKind::Inner);
  CHECK(o.shells[2].kind == ShellKind::Outer);
  CHECK(o.shells[2].nesting_depth == 2);
  CHECK(o.shells[3].kind == ShellKind::Outer);
  CHECK(o.shells[3].nesting_depth == 0);
  CHECK(enclosed_volume(o) == Approx(enclosed_volume(o.mesh)));
}

TEST_CASE("mesh_shape: invalid specs are input errors naming the shape", "[surface]") {
  std::vector<ShapeSpec> shapes{box({0, 0, 0}, {1, 1, 1}), sphere({0, 0, 0}, -1.0)};
  try {
    mesh_shapes(shapes, 0.1);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.where().element_id == 1);
    CHECK_THAT(e.what(), Catch::Contains("radius"));
  }
  CHECK_THROWS_AS(mesh_shape(cylinder({0, 0, 0}, {0, 0, 0}, 1.0), 0.1), InputError);
  CHECK_THROWS_AS(mesh_shape(box({0, 0, 0}, {1, 0, 1}), 0.1), InputError);
  CHECK_THROWS_AS(mesh_shape(box({0, 0, 0}, {1, 1, 1}), 0.0), InputError);
}
