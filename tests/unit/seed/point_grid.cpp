#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "seed/facet_grid.hpp"
#include "seed/point_grid.hpp"

using namespace tetfront;

TEST_CASE("PointGrid: any_within and nearest agree with brute force", "[seed]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Box3 box;
  box.add({-1, -1, -1});
  box.add({1, 1, 1});
  PointGrid grid(box, 0.1, 1 << 16);
  std::vector<Vec3> points;
  for (int i = 0; i < 3000; ++i) {
    points.push_back({u(rng), u(rng), u(rng)});
    grid.insert(points.back());
  }
  for (int q = 0; q < 500; ++q) {
    const Vec3 p{1.3 * u(rng), 1.3 * u(rng), 1.3 * u(rng)};  // some outside the box
    const double r = 0.02 + 0.2 * (u(rng) + 1.0);
    bool brute_any = false;
    Index brute_nearest = kNoIndex;
    double brute_d2 = HUGE_VAL;
    for (Index i = 0; i < points.size(); ++i) {
      const double d2 = squared_distance(p, points[i]);
      brute_any |= d2 < r * r;
      if (d2 < brute_d2) brute_d2 = d2, brute_nearest = i;
    }
    CHECK(grid.any_within(p, r) == brute_any);
    double d2 = 0.0;
    CHECK(grid.nearest(p, kNoIndex, d2) == brute_nearest);
    CHECK(d2 == brute_d2);
  }
  double d2 = 0.0;
  const Index other = grid.nearest(points[7], 7, d2);
  CHECK(other != 7);
  CHECK(d2 > 0.0);
}

TEST_CASE("PointGrid: any_within with a hint gives the brute-force answer and names a witness", "[seed]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Box3 box;
  box.add({-1, -1, -1});
  box.add({1, 1, 1});
  PointGrid grid(box, 0.15, 1 << 16);
  std::vector<Vec3> points;
  for (int i = 0; i < 3000; ++i) {
    points.push_back({u(rng), u(rng), u(rng)});
    grid.insert(points.back());
  }
  // A walk of close queries (the seeding's sweep), with a hint carried from one to the next; a
  // stale or out-of-range hint must not change the answer.
  Index hint = kNoIndex;
  std::size_t found = 0, misses = 0;
  for (int q = 0; q < 2000; ++q) {
    const Vec3 p{-1.0 + 0.001 * q, 0.3 * std::sin(0.01 * q), 0.0};
    const double r = q % 3 == 0 ? 0.02 : 0.12;
    if (q == 1000) hint = 100000;  // not a point id
    bool brute_any = false;
    for (const Vec3& x : points) brute_any |= squared_distance(p, x) < r * r;
    const bool any = grid.any_within(p, r, hint);
    CHECK(any == brute_any);
    if (any) {
      ++found;
      REQUIRE(hint < points.size());
      CHECK(squared_distance(points[hint], p) < r * r);
    } else {
      ++misses;
    }
  }
  CHECK(found > 100);
  CHECK(misses > 100);
}

TEST_CASE("squared_distance_to_triangle: face, edge and vertex regions", "[seed]") {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  CHECK(squared_distance_to_triangle({0.2, 0.2, 0.5}, a, b, c) == Approx(0.25));
  CHECK(squared_distance_to_triangle({0.5, -1, 0}, a, b, c) == Approx(1.0));
  CHECK(squared_distance_to_triangle({-1, -1, 1}, a, b, c) == Approx(3.0));
  CHECK(squared_distance_to_triangle({1, 1, 0}, a, b, c) == Approx(0.5));
  CHECK(squared_distance_to_triangle({2, 0, 0}, a, b, c) == Approx(1.0));
}
