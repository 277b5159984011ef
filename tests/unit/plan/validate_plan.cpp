// The validator must catch each kind of defect it claims to.
#include <catch2/catch.hpp>

#include "plan/mesh_plan.hpp"
#include "plan/validate_plan.hpp"
#include "plan_cases.hpp"

using namespace tetfront;
using namespace tetfront::plan;
using Catch::Matchers::Contains;

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const auto& line : lines) all += line + "\n";
  return all;
}

}  // namespace

TEST_CASE("validate_plan_mesh: finds flipped, missing, overlapping triangles and wrong loops", "[plan]") {
  const PlanDomain domain = test::square_domain(100.0);
  StageReport report;
  const PlanMesh good = mesh_plan(domain, test::uniform_spacing(20.0), PlanMeshOptions{}, report);
  REQUIRE(validate_plan_mesh(domain, good).empty());

  SECTION("an inverted triangle") {
    PlanMesh bad = good;
    std::swap(bad.triangles[3][0], bad.triangles[3][1]);
    CHECK_THAT(joined(validate_plan_mesh(domain, bad)), Contains("inverted"));
  }
  SECTION("a missing triangle") {
    PlanMesh bad = good;
    bad.triangles.pop_back();
    bad.triangle_region.pop_back();
    const std::string defects = joined(validate_plan_mesh(domain, bad));
    CHECK_THAT(defects, Contains("hole"));
    CHECK_THAT(defects, Contains("the loops enclose"));
  }
  SECTION("a duplicated triangle") {
    PlanMesh bad = good;
    bad.triangles.push_back(bad.triangles[0]);
    bad.triangle_region.push_back(0);
    CHECK_FALSE(validate_plan_mesh(domain, bad).empty());
  }
  SECTION("a moved boundary node") {
    PlanMesh bad = good;
    bad.points[bad.loops[0].nodes[1]].y += 0.5;
    CHECK_THAT(joined(validate_plan_mesh(domain, bad)), Contains("not on its ring"));
  }
  SECTION("a wrong segment tag") {
    PlanMesh bad = good;
    bad.loops[0].segment_tags[0] = 9;
    CHECK_THAT(joined(validate_plan_mesh(domain, bad)), Contains("tag"));
  }
  SECTION("a reversed loop") {
    PlanMesh bad = good;
    std::reverse(bad.loops[0].nodes.begin(), bad.loops[0].nodes.end());
    CHECK_FALSE(validate_plan_mesh(domain, bad).empty());
  }
}
