// remesh_surface on a curved surface without features: a coarse 320-facet icosphere remeshed
// finer and coarser than its facets, and a graded spacing. The new nodes must lie on the smooth
// (PN-triangle) surface, far closer to the true sphere than the flat facets would put them.
#include <catch2/catch.hpp>

#include <cmath>

#include "remesh_support.hpp"

using namespace tetfront;
using namespace tetfront::remesh_test;

namespace {

double max_radial_error(const SurfaceMesh& m) {
  double e = 0.0;
  for (const Vec3& p : m.points) e = std::max(e, std::abs(norm(p) - 1.0));
  return e;
}

struct SphereRun {
  SurfaceMesh out;
  RemeshReport report;
};

SphereRun run(double s, bool smooth) {
  const SurfaceMesh in = icosphere_320();
  RemeshOptions o;
  o.smooth_geometry = smooth;
  SphereRun r;
  r.out = remesh_surface(in, [s](const Vec3&) { return s; }, o, std::nullopt, r.report);
  return r;
}

// Lower bound of the volume of a closed polyhedron whose vertices lie on the unit sphere (within
// radial_error) and whose edges are at most `longest`: every facet's plane is at least
// sqrt(1 - longest^2 / 3) - radial_error from the centre (the circumradius of a triangle with
// edges <= L is at most L / sqrt(3) when it is acute; we take the bound for the equilateral one
// and a margin of 10 %), so the polyhedron contains that ball.
double volume_lower_bound(double longest, double radial_error) {
  const double d = std::sqrt(std::max(0.0, 1.0 - 1.1 * longest * longest / 3.0)) - radial_error;
  return 4.0 / 3.0 * kPi * d * d * d;
}

void check_sphere(double factor) {
  const SurfaceMesh in = icosphere_320();
  REQUIRE(in.size() == 320);
  const double s = factor * mean_edge_length(in);
  const SphereRun smooth = run(s, true), flat = run(s, false);
  const SurfaceMesh& out = smooth.out;
  INFO("factor " << factor << " spacing " << s << " facets " << out.size() << " seconds " << smooth.report.seconds);

  const OrderedSurface ordered = require_valid(out);
  REQUIRE(ordered.shells.size() == 1);
  CHECK(ordered.facets_flipped == 0);
  CHECK(ordered.shells[0].genus == 0);
  CHECK(enclosed_volume(out) > 0.0);

  const Measures q = measure(out, [s](const Vec3&) { return s; });
  INFO("min angle " << q.min_angle_deg << " within 1.5 " << q.within_1_5);
  CHECK(q.min_angle_deg >= 25.0);
  CHECK(q.within_1_5 >= 0.95);
  CHECK(smooth.report.min_angle_deg == Approx(q.min_angle_deg).margin(1e-9));
  CHECK(smooth.report.edges_within_1_5 == Approx(q.within_1_5).margin(1e-12));

  // Nodes on the Bezier surface: close to the sphere, and much closer than on the flat facets,
  // whose sagitta (centre of a facet) is ~ L^2 / 6 for edge L on the unit sphere.
  const double bezier_error = max_radial_error(out), flat_error = max_radial_error(flat.out);
  INFO("max |r - 1|: bezier " << bezier_error << " flat " << flat_error);
  CHECK(bezier_error < 0.02 * s);
  CHECK(bezier_error * 5.0 < flat_error);

  const double exact = 4.0 / 3.0 * kPi;
  const double volume = enclosed_volume(out);
  INFO("volume " << volume << " relative error " << (volume - exact) / exact);
  CHECK(volume < exact * (1.0 + 1e-3));
  CHECK(volume > volume_lower_bound(1.5 * s, bezier_error));
  if (factor < 1.0) CHECK(std::abs(volume - exact) < 0.01 * exact);
}

}  // namespace

TEST_CASE("remesh_surface: icosphere at half its edge length, nodes on the smooth surface", "[surface][remesh]") {
  check_sphere(0.5);
}

TEST_CASE("remesh_surface: icosphere at twice its edge length", "[surface][remesh]") { check_sphere(2.0); }

TEST_CASE("remesh_surface: a graded spacing is followed", "[surface][remesh]") {
  const SurfaceMesh in = icosphere_320();
  const auto spacing = [](const Vec3& p) { return 0.05 + 0.15 * std::abs(p.x); };
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(in, spacing, RemeshOptions{}, std::nullopt, report);
  INFO("facets " << out.size() << " seconds " << report.seconds);
  const OrderedSurface ordered = require_valid(out);
  CHECK(ordered.facets_flipped == 0);
  const Measures q = measure(out, spacing);
  INFO("min angle " << q.min_angle_deg << " within 1.5 " << q.within_1_5 << " ratio " << q.min_ratio << ".."
                    << q.max_ratio << " mean " << q.mean_ratio);
  CHECK(q.within_1_5 >= 0.95);
  CHECK(q.min_angle_deg >= 25.0);
  CHECK(q.mean_ratio == Approx(1.0).margin(0.15));
  // The grading shows in the lengths: edges near x = 0 are ~4x shorter than near |x| = 1.
  double near_sum = 0, far_sum = 0;
  int near_count = 0, far_count = 0;
  for (const EdgeKey& e : build_edge_triangles(out).edges) {
    const Vec3 a = out.points[e[0]], b = out.points[e[1]];
    const double x = std::abs(0.5 * (a.x + b.x)), l = distance(a, b);
    if (x < 0.1) near_sum += l, ++near_count;
    if (x > 0.9) far_sum += l, ++far_count;
  }
  REQUIRE(near_count > 0);
  REQUIRE(far_count > 0);
  const double ratio = (far_sum / far_count) / (near_sum / near_count);
  INFO("far/near mean edge " << ratio);
  CHECK(ratio > 2.5);
  CHECK(max_radial_error(out) < 0.01);
}
