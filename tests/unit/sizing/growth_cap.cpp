// GrowthCap (issue 13 D4): the growth bound over the nodes near a point equals the brute-force
// min over all nodes, and evaluates far fewer terms than nodes x points.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "sizing/growth_cap.hpp"
#include "sizing/sizing_field.hpp"

using namespace tetfront;

namespace {

double brute_force(const std::vector<SpacingNode>& nodes, double growth, const Vec3& p, double value) {
  for (const SpacingNode& n : nodes) value = std::min(value, n.spacing + growth * distance(p, n.position));
  return value;
}

}  // namespace

TEST_CASE("GrowthCap: the brute-force min over every node, from the nodes near the point", "[sizing]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0), spacing(0.005, 0.05), value(0.0, 0.3);
  for (const std::size_t count : {std::size_t{1}, std::size_t{7}, std::size_t{400}}) {
    std::vector<SpacingNode> nodes(count);
    for (SpacingNode& n : nodes) n = {{u(rng), u(rng), 0.2 * u(rng)}, spacing(rng)};  // a flat cloud
    for (const double growth : {0.05, 0.3, 2.0}) {
      GrowthCap cap(nodes, growth);
      for (int q = 0; q < 500; ++q) {
        const Vec3 p{1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)};  // some outside the nodes' box
        const double v = value(rng);
        REQUIRE(cap.apply(p, v) == brute_force(nodes, growth, p, v));
      }
      // On a node: its own spacing (or less).
      CHECK(cap.apply(nodes[0].position, 1.0) <= nodes[0].spacing);
    }
  }
  GrowthCap none({}, 0.3);
  CHECK(none.apply({0, 0, 0}, 0.7) == 0.7);
  CHECK(none.terms() == 0);
}

TEST_CASE("GrowthCap: a point evaluates the nodes near it, not all of them", "[sizing]") {
  // 20^3 nodes 1 apart, spacing 0.1, growth 0.3; at value 0.5 only nodes within 4/3 matter.
  std::vector<SpacingNode> nodes;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) nodes.push_back({{1.0 * i, 1.0 * j, 1.0 * k}, 0.1});
  GrowthCap cap(nodes, 0.3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 19.0);
  const int queries = 200;
  for (int q = 0; q < queries; ++q) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    REQUIRE(cap.apply(p, 0.5) == brute_force(nodes, 0.3, p, 0.5));
  }
  CHECK(cap.terms() < queries * 100);  // brute force: queries * 8000
  cap.apply({5, 5, 5}, 0.1);           // nothing can go below the smallest spacing: no terms
  CHECK(cap.terms() < queries * 100);
}

TEST_CASE("SizingField: the growth cap's terms grow with the nodes near each lattice point, not with all nodes",
          "[sizing]") {
  // 8 x 8 x 8 clustering nodes 1.25 m apart in a 10 m cube of coarse nodes (spacing 1), growth
  // 2: a lattice point's value (<= 1) is within reach of the clustering nodes less than 0.5 m
  // away, a few of the 512.
  std::vector<SpacingNode> coarse;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      for (int k = 0; k <= 4; ++k) coarse.push_back({{2.5 * i, 2.5 * j, 2.5 * k}, 1.0});
  std::vector<SpacingNode> clustering;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) clustering.push_back({{0.6 + 1.25 * i, 0.6 + 1.25 * j, 0.6 + 1.25 * k}, 0.05});
  SizingOptions options;
  options.clustering_growth = 2.0;
  options.cluster_half_cells = 2;
  StageReport report;
  const SizingField field = SizingField::from_nodes(coarse, {}, options, report, clustering);
  const SizingStats& stats = field.stats();
  const double points = static_cast<double>(stats.lattice_points + stats.cluster_lattice_points);
  REQUIRE(stats.cluster_lattice_points > 0);
  CHECK(static_cast<double>(stats.growth_terms) < 0.1 * points * static_cast<double>(clustering.size()));
  CHECK(std::count_if(report.figures.begin(), report.figures.end(),
                      [](const auto& f) { return f.first == "growth terms"; }) == 1);
}
