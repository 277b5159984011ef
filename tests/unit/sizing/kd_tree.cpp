#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "sizing/kd_tree.hpp"

using namespace tetfront;

TEST_CASE("PointKdTree: k nearest equal a brute-force sort, ties by id", "[sizing]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 2000; ++i) points.push_back({u(rng), u(rng), u(rng)});
  // Exact duplicates and a coarse lattice make ties.
  for (int i = 0; i < 50; ++i) points.push_back(points[static_cast<std::size_t>(i) * 3]);
  for (int i = 0; i < 125; ++i) points.push_back({0.5 * (i % 5) - 1.0, 0.5 * (i / 5 % 5) - 1.0, 0.5 * (i / 25) - 1.0});
  const PointKdTree tree(points);
  std::vector<PointKdTree::Neighbour> got;
  for (int q = 0; q < 300; ++q) {
    const Vec3 p = q % 3 == 0 ? points[static_cast<std::size_t>(q)] : Vec3{u(rng), u(rng), u(rng)};
    const std::size_t k = 1 + static_cast<std::size_t>(q % 40);
    tree.nearest(p, k, got);
    std::vector<PointKdTree::Neighbour> all;
    for (Index i = 0; i < points.size(); ++i) all.push_back({i, squared_distance(p, points[i])});
    std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
      return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.id < b.id);
    });
    REQUIRE(got.size() == k);
    for (std::size_t i = 0; i < k; ++i) {
      CHECK(got[i].id == all[i].id);
      CHECK(got[i].squared_distance == all[i].squared_distance);
    }
  }
}

TEST_CASE("PointKdTree: fewer points than k returns them all", "[sizing]") {
  const PointKdTree tree({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}});
  std::vector<PointKdTree::Neighbour> got;
  tree.nearest({0.1, 0, 0}, 10, got);
  REQUIRE(got.size() == 3);
  CHECK(got[0].id == 0);
  CHECK(got[1].id == 1);
  CHECK(got[2].id == 2);
}
