#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "plan/mesh_plan.hpp"
#include "plan/plan_quality.hpp"
#include "plan/validate_plan.hpp"
#include "plan_cases.hpp"

using namespace tetfront;
using namespace tetfront::plan;

namespace {

struct Measured {
  PlanMesh mesh;
  StageReport report;
  PlanMeshQuality quality;
};

Measured run(const PlanDomain& domain, const PlanSpacing& spacing, const char* name) {
  Measured m;
  m.mesh = mesh_plan(domain, spacing, PlanMeshOptions{}, m.report);
  m.quality = measure_plan_mesh(m.mesh, spacing);
  std::printf("%s: nodes %zu triangles %zu min angle %.2f (away from sharp %.2f) within1.5 %.4f mean ratio %.3f fallbacks %g deferred %g time %.3f s\n",
              name, m.mesh.points.size(), m.mesh.triangles.size(), m.quality.min_angle_deg,
              m.quality.min_angle_away_from_sharp_corners_deg, m.quality.edges_within_1_5,
              m.quality.mean_edge_ratio, m.report.figure("fallback triangles"), m.report.figure("deferred edges"),
              m.report.figure("seconds"));
  const auto defects = validate_plan_mesh(domain, m.mesh);
  for (const auto& d : defects) UNSCOPED_INFO(d);
  CHECK(defects.empty());
  // The targets of the plan mesher (triangles at boundary corners under 50 degrees excluded).
  CHECK(m.quality.min_angle_away_from_sharp_corners_deg >= 25.0);
  CHECK(m.quality.edges_within_1_5 >= 0.95);
  CHECK(m.report.figure("fallback triangles", -1.0) == 0.0);
  return m;
}

}  // namespace

TEST_CASE("mesh_plan: square", "[plan]") {
  const PlanDomain domain = test::square_domain();
  const Measured m = run(domain, test::uniform_spacing(50.0), "square");
  // 1000 x 1000 at spacing 50: 80 boundary edges, and about area / (sqrt(3)/4 s^2) triangles.
  CHECK(m.report.figure("boundary nodes") == 80.0);
  CHECK(m.mesh.loops.size() == 1);
  CHECK(m.mesh.triangles.size() == Approx(1000.0 * 1000.0 / (0.433 * 50.0 * 50.0)).epsilon(0.2));
  // Loop k's segment tags follow the square's sides: 20 edges per side.
  const BoundaryLoop& loop = m.mesh.loops[0];
  CHECK(std::count(loop.segment_tags.begin(), loop.segment_tags.end(), 2) == 20);
  CHECK(std::count(loop.segment_tags.begin(), loop.segment_tags.end(), 3) == 20);
}

TEST_CASE("mesh_plan: two runs give identical arrays", "[plan]") {
  const PlanDomain domain = test::coast_with_islands();
  const PlanSpacing spacing = test::graded_spacing({1000, 0}, 60.0, 0.05);
  StageReport first_report, second_report;
  const PlanMesh first = mesh_plan(domain, spacing, PlanMeshOptions{}, first_report);
  const PlanMesh second = mesh_plan(domain, spacing, PlanMeshOptions{}, second_report);
  REQUIRE(first.points.size() == second.points.size());
  CHECK(std::memcmp(first.points.data(), second.points.data(), first.points.size() * sizeof(Vec2)) == 0);
  CHECK(first.triangles == second.triangles);
  CHECK(first.triangle_region == second.triangle_region);
  REQUIRE(first.loops.size() == second.loops.size());
  for (std::size_t l = 0; l < first.loops.size(); ++l) CHECK(first.loops[l].nodes == second.loops[l].nodes);
}

TEST_CASE("mesh_plan: boundary nodes are the discretized rings, in order", "[plan]") {
  const PlanDomain domain = test::coast_with_islands();
  const PlanSpacing spacing = test::uniform_spacing(150.0);
  StageReport report;
  const PlanMesh mesh = mesh_plan(domain, spacing, PlanMeshOptions{}, report);
  REQUIRE(mesh.loops.size() == 3);
  CHECK(mesh.loops[0].outer);
  CHECK_FALSE(mesh.loops[1].outer);
  CHECK_FALSE(mesh.loops[2].outer);
  const Ring* rings[] = {&domain.regions[0].outer, &domain.regions[0].holes[0], &domain.regions[0].holes[1]};
  for (std::size_t l = 0; l < 3; ++l) {
    const DiscreteRing d = discretize_ring(*rings[l], spacing, DiscretizeOptions{});
    REQUIRE(d.points.size() == mesh.loops[l].nodes.size());
    for (std::size_t k = 0; k < d.points.size(); ++k) CHECK(mesh.points[mesh.loops[l].nodes[k]] == d.points[k]);
    CHECK(d.segment_tags == mesh.loops[l].segment_tags);
  }
}

TEST_CASE("mesh_plan: coast with two islands", "[plan]") {
  run(test::coast_with_islands(), test::uniform_spacing(150.0), "coast");
}

TEST_CASE("mesh_plan: river reach", "[plan]") {
  run(test::river_reach(), test::uniform_spacing(50.0), "river");
}

TEST_CASE("mesh_plan: graded", "[plan]") {
  // s = 20 + 0.02 x distance from a corner of a 9 km square: 20 m to 275 m (13.7 x).
  const Measured m = run(test::square_domain(9000.0), test::graded_spacing({0, 0}, 20.0, 0.02), "graded");
  CHECK(m.quality.mean_edge_ratio == Approx(1.0).epsilon(0.1));
}
