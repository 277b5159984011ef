#include <catch2/catch.hpp>
#include <cstdio>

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
  return m;
}

}  // namespace

TEST_CASE("mesh_plan: square", "[plan]") {
  const PlanDomain domain = test::square_domain();
  run(domain, test::uniform_spacing(50.0), "square");
}

TEST_CASE("mesh_plan: coast with two islands", "[plan]") {
  run(test::coast_with_islands(), test::uniform_spacing(150.0), "coast");
}

TEST_CASE("mesh_plan: river reach", "[plan]") {
  run(test::river_reach(), test::uniform_spacing(50.0), "river");
}

TEST_CASE("mesh_plan: graded", "[plan]") {
  run(test::square_domain(4000.0), test::graded_spacing({0, 0}, 20.0, 0.05), "graded");
}
