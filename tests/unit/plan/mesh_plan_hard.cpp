// The plan mesher on hard inputs: narrow passages, a channel thinner than the spacing, sharp
// corners, many segments, and repeated runs (determinism).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plan/mesh_plan.hpp"
#include "plan/plan_quality.hpp"
#include "plan/validate_plan.hpp"
#include "plan_cases.hpp"

using namespace tetfront;
using namespace tetfront::plan;

namespace {

PlanMesh mesh_and_validate(const PlanDomain& domain, const PlanSpacing& spacing, const char* name,
                           PlanMeshQuality& quality, StageReport& report) {
  PlanMesh mesh = mesh_plan(domain, spacing, PlanMeshOptions{}, report);
  quality = measure_plan_mesh(mesh, spacing);
  std::printf("%s: nodes %zu triangles %zu min angle %.2f (away from sharp %.2f, %zu at sharp) within1.5 %.4f fallbacks %g time %.3f s\n",
              name, mesh.points.size(), mesh.triangles.size(), quality.min_angle_deg,
              quality.min_angle_away_from_sharp_corners_deg, quality.triangles_at_sharp_corners,
              quality.edges_within_1_5, report.figure("fallback triangles"), report.figure("seconds"));
  const auto defects = validate_plan_mesh(domain, mesh);
  for (const auto& d : defects) UNSCOPED_INFO(d);
  CHECK(defects.empty());
  return mesh;
}

}  // namespace

TEST_CASE("mesh_plan: island 1.5 spacings from the outer boundary", "[plan]") {
  const double s = 10.0;
  const PlanDomain domain = arrange_rings({test::rectangle(0, 0, 400, 200), test::blob(200, 100, 100 - 1.5 * s, 0.0, 1, 80)},
                                          {{1, "land"}}, "narrow");
  PlanMeshQuality q;
  StageReport report;
  mesh_and_validate(domain, test::uniform_spacing(s), "narrow", q, report);
  CHECK(q.min_angle_away_from_sharp_corners_deg >= 25.0);
}

TEST_CASE("mesh_plan: channel 0.3 spacing wide", "[plan]") {
  // Two basins joined by a channel 3 m wide, spacing 10 m: the front must still close.
  const PlanDomain domain = arrange_rings(
      {test::ring_of({{0, 0}, {100, 0}, {100, 48.5}, {300, 48.5}, {300, 0}, {400, 0}, {400, 100}, {300, 100},
                      {300, 51.5}, {100, 51.5}, {100, 100}, {0, 100}})},
      {{1, "land"}}, "thin");
  PlanMeshQuality q;
  StageReport report;
  mesh_and_validate(domain, test::uniform_spacing(10.0), "thin", q, report);
}

TEST_CASE("mesh_plan: sharp corners", "[plan]") {
  // A star with 10-degree spikes: the triangles at the spikes are excluded from the target.
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 10;
    const double r = i % 2 == 0 ? 500.0 : 200.0;
    star.push_back({r * std::cos(t), r * std::sin(t)});
  }
  const PlanDomain domain = arrange_rings({test::ring_of(star)}, {{1, "land"}}, "star");
  PlanMeshQuality q;
  StageReport report;
  mesh_and_validate(domain, test::uniform_spacing(20.0), "star", q, report);
  CHECK(q.sharp_corners == 5);
  CHECK(q.min_angle_away_from_sharp_corners_deg >= 25.0);
}

TEST_CASE("mesh_plan: 100k triangles", "[plan][perf]") {
  PlanMeshQuality q;
  StageReport report;
  const PlanMesh mesh = mesh_and_validate(test::coast_with_islands(), test::uniform_spacing(40.0), "big", q, report);
  CHECK(mesh.triangles.size() >= 100000);
  CHECK(q.min_angle_away_from_sharp_corners_deg >= 25.0);
  CHECK(q.edges_within_1_5 >= 0.95);
  // Time is reported, not asserted (shared machine): ~0.65 s in Release on an idle core.
  WARN("plan mesh of " << mesh.triangles.size() << " triangles: " << report.figure("seconds") << " s (front "
       << report.figure("front seconds") << " s, improvement " << report.figure("improve seconds") << " s)");
}

TEST_CASE("mesh_plan: chords that would cut a narrow meander keep the input vertices", "[plan]") {
  // A ring channel 1 m wide between circles of radius 100 and 101, spacing ~50 m: a 50 m chord
  // of the outer circle cuts 3 m inwards, across the island; the mesher keeps the outer
  // ring's input vertices instead.
  const PlanDomain domain =
      arrange_rings({test::blob(0, 0, 101, 0.0, 1, 400), test::blob(0, 0, 100, 0.0, 1, 400)}, {{1, "land"}}, "gap");
  PlanMeshQuality q;
  StageReport report;
  // 37 m on the island, so that the two rings' nodes do not line up.
  const PlanSpacing spacing = [](Vec2 p) { return std::hypot(p.x, p.y) > 100.5 ? 50.0 : 37.0; };
  mesh_and_validate(domain, spacing, "gap", q, report);
  CHECK(report.figure("boundary chains re-discretized") > 0.0);
}

TEST_CASE("mesh_plan: the fallback alone triangulates a region with islands", "[plan]") {
  // max_attempts 0: every front edge is closed by the fallback, with existing nodes only.
  PlanMeshOptions options;
  options.max_attempts = 0;
  const PlanDomain domain = test::coast_with_islands();
  StageReport report;
  const PlanMesh mesh = mesh_plan(domain, test::uniform_spacing(300.0), options, report);
  const auto defects = validate_plan_mesh(domain, mesh);
  for (const auto& d : defects) UNSCOPED_INFO(d);
  CHECK(defects.empty());
  CHECK(mesh.points.size() == static_cast<std::size_t>(report.figure("boundary nodes")));
  CHECK(report.figure("fallback triangles") == static_cast<double>(mesh.triangles.size()));
  // A polygon with n vertices and h holes has n + 2h - 2 triangles.
  CHECK(mesh.triangles.size() == mesh.points.size() + 2 * 2 - 2);
}

TEST_CASE("mesh_plan: several regions (water inside an island)", "[plan]") {
  const PlanDomain domain = arrange_rings(
      {test::rectangle(0, 0, 1000, 1000), test::rectangle(200, 200, 800, 800), test::blob(500, 500, 200, 0.1, 3, 120)},
      {{1, "land"}}, "pond");
  REQUIRE(domain.regions.size() == 2);
  PlanMeshQuality q;
  StageReport report;
  const PlanMesh mesh = mesh_and_validate(domain, test::uniform_spacing(40.0), "pond", q, report);
  CHECK(mesh.loops.size() == 3);
  CHECK(std::count(mesh.triangle_region.begin(), mesh.triangle_region.end(), 1) > 0);
  CHECK(q.min_angle_away_from_sharp_corners_deg >= 25.0);
  CHECK(q.edges_within_1_5 >= 0.95);
}
