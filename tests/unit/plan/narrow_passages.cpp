// Narrow passages (plan/narrow_passages.hpp): a channel one spacing wide between an island and
// the coast is found from one bank, named by its narrowest point and width, and the spacing
// limited there gives two elements across and no triangle under 25 deg; a plain corner is no
// passage.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/stage_report.hpp"
#include "plan/mesh_plan.hpp"
#include "plan/narrow_passages.hpp"
#include "plan/plan_quality.hpp"
#include "plan_cases.hpp"

using namespace tetfront;
using namespace tetfront::plan;

namespace {

// 3 km x 2 km of water, an island from (500, 800) to (2500, 1850): a channel 150 m wide along
// the north side (one cell of a 150 m grid), 800 m of water to the south.
PlanDomain one_cell_channel() {
  return arrange_rings({test::rectangle(0, 0, 3000, 2000), test::rectangle(500, 800, 2500, 1850, 2)},
                       {{1, "land"}, {2, "island"}}, "channel");
}

// Interior nodes strictly inside the channel (not on its banks).
std::size_t interior_nodes_in_channel(const PlanMesh& mesh) {
  std::vector<char> boundary(mesh.points.size(), 0);
  for (const BoundaryLoop& loop : mesh.loops)
    for (Index v : loop.nodes) boundary[v] = 1;
  std::size_t inside = 0;
  for (Index v = 0; v < mesh.points.size(); ++v) {
    const Vec2 p = mesh.points[v];
    inside += !boundary[v] && p.y > 1850.0 + 1.0 && p.y < 2000.0 - 1.0 && p.x > 600.0 && p.x < 2400.0;
  }
  return inside;
}

}  // namespace

TEST_CASE("narrow passages: a one-cell channel is found once, with its width", "[plan][narrow]") {
  const PlanDomain domain = one_cell_channel();
  const PlanSpacing spacing = [](Vec2) { return 300.0; };
  const NarrowPassages narrow = find_narrow_passages(domain, spacing);
  REQUIRE(narrow.passages.size() == 1);
  const NarrowPassage& p = narrow.passages[0];
  CHECK(p.width == Approx(150.0).margin(1e-6));
  CHECK(p.target == Approx(75.0).margin(1e-6));
  CHECK(p.spacing == 300.0);
  CHECK_FALSE(p.floored);
  CHECK(p.at.x > 500.0);
  CHECK(p.at.x < 2500.0);
  CHECK(p.length > 1500.0);
  CHECK(p.length < 2600.0);
  // Both banks' samples limit the spacing.
  CHECK(narrow.samples.size() > 20);
  const PassageLimit limit(narrow.samples, 0.3);
  // On a bank: within a half sample step (37.5) of a sample.
  CHECK(limit.at({1500.0, 2000.0}, 300.0) <= 75.0 + 0.3 * 37.5 + 1e-9);
  CHECK(limit.at({1500.0, 2000.0}, 300.0) >= 75.0);
  CHECK(limit.at({1500.0, 1925.0}, 300.0) == Approx(75.0 + 0.3 * 75.0).margin(0.3 * 37.5));  // graded to mid-channel
  CHECK(limit.at({1500.0, 400.0}, 300.0) == 300.0);  // far from it: unchanged
  CHECK(limit.at({1500.0, 1925.0}, 50.0) == 50.0);   // never raised
}

TEST_CASE("narrow passages: the limited spacing meshes the channel two elements across above 25 deg",
          "[plan][narrow]") {
  const PlanDomain domain = one_cell_channel();
  const PlanSpacing coarse = [](Vec2) { return 300.0; };
  const PassageLimit limit(find_narrow_passages(domain, coarse).samples, 0.3);
  const PlanSpacing limited = [&limit](Vec2 p) { return limit.at(p, 300.0); };
  StageReport before_report, after_report;
  const PlanMesh before = mesh_plan(domain, coarse, PlanMeshOptions{}, before_report);
  const PlanMesh after = mesh_plan(domain, limited, PlanMeshOptions{}, after_report);
  const double before_angle = measure_plan_mesh(before, coarse).min_angle_away_from_sharp_corners_deg;
  const double after_angle = measure_plan_mesh(after, limited).min_angle_away_from_sharp_corners_deg;
  INFO("plan min angle " << before_angle << " deg at the coarse spacing, " << after_angle << " limited; interior "
                         << "nodes in the channel " << interior_nodes_in_channel(before) << " -> "
                         << interior_nodes_in_channel(after));
  CHECK(interior_nodes_in_channel(before) == 0);  // one element across
  CHECK(interior_nodes_in_channel(after) > 10);   // two or more
  CHECK(after_angle >= 25.0);
  CHECK(after_report.figure("plan_forced_corners") == 0.0);
}

TEST_CASE("narrow passages: a square, an L-shaped bay and a wide channel have none", "[plan][narrow]") {
  const PlanSpacing spacing = [](Vec2) { return 100.0; };
  CHECK(find_narrow_passages(test::square_domain(1000.0), spacing).passages.empty());
  const PlanDomain bay = arrange_rings({test::ring_of({{0, 0}, {2000, 0}, {2000, 500}, {500, 500}, {500, 2000}, {0, 2000}})},
                                       {{1, "land"}}, "L");
  CHECK(find_narrow_passages(bay, spacing).passages.empty());
  CHECK(find_narrow_passages(one_cell_channel(), [](Vec2) { return 140.0; }).passages.empty());  // 150 > 140
}

TEST_CASE("narrow passages: a channel under a quarter of the spacing is floored and says so", "[plan][narrow]") {
  // At 1000 the 500 m sides and the 800 m south are narrow too, but only the channel is floored.
  const NarrowPassages narrow = find_narrow_passages(one_cell_channel(), [](Vec2) { return 1000.0; });
  std::size_t floored = 0;
  for (const NarrowPassage& p : narrow.passages) {
    floored += p.floored;
    if (p.floored) CHECK(p.width == Approx(150.0).margin(1e-6));
    if (p.floored) CHECK(p.target == Approx(125.0));
  }
  CHECK(floored == 1);
}
