// The front's data structures on their own: face table, grids, shape measures.
#include <catch2/catch.hpp>

#include <map>
#include <random>

#include "front/detail/face_table.hpp"
#include "front/detail/node_grid.hpp"
#include "front/detail/shape.hpp"

using namespace tetfront;
using namespace tetfront::front_detail;

TEST_CASE("sorted_triple: any rotation or orientation gives one key", "[front]") {
  const SortedTriple k = sorted_triple(7, 3, 5);
  CHECK(k == SortedTriple{3, 5, 7});
  CHECK(sorted_triple(5, 7, 3) == k);
  CHECK(sorted_triple(3, 7, 5) == k);
}

TEST_CASE("FaceTable: agrees with std::map over many inserts and erases", "[front]") {
  FaceTable table;
  std::map<SortedTriple, Index> reference;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<Index> vertex(0, 60);
  for (Index step = 0; step < 200000; ++step) {
    const SortedTriple key = sorted_triple(vertex(rng), vertex(rng), vertex(rng));
    const auto it = reference.find(key);
    REQUIRE(table.find(key) == (it == reference.end() ? kNoIndex : it->second));
    if (it == reference.end()) {
      table.insert(key, step);
      reference[key] = step;
    } else {
      table.erase(key);
      reference.erase(it);
    }
    REQUIRE(table.size() == reference.size());
  }
  for (const auto& [key, face] : reference) CHECK(table.find(key) == face);
}

TEST_CASE("NodeGrid: a box query reports every point in the box", "[front]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 3.0);
  std::vector<Vec3> points(2000);
  for (Vec3& p : points) p = {u(rng), u(rng), u(rng)};
  Box3 box;
  for (const Vec3& p : points) box.add(p);
  const NodeGrid grid(points, fit_grid(box, 0.3, 100000));
  for (int q = 0; q < 50; ++q) {
    const Vec3 lo{u(rng), u(rng), u(rng)};
    const Vec3 hi = lo + Vec3{0.7, 0.4, 1.1};
    std::vector<char> seen(points.size(), 0);
    grid.for_each_near(lo, hi, [&](Index i) { seen[i] = 1; });
    for (Index i = 0; i < points.size(); ++i) {
      const Vec3& p = points[i];
      const bool in = p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
      if (in) REQUIRE(seen[i]);
    }
  }
}

TEST_CASE("radius_ratio_fast: 1 for the regular tet, 0 when inverted or flat", "[front]") {
  const Vec3 a{1, 1, 1}, b{1, -1, -1}, c{-1, 1, -1}, d{-1, -1, 1};
  const double rho = radius_ratio_fast(a, b, c, d) > 0 ? radius_ratio_fast(a, b, c, d) : radius_ratio_fast(a, c, b, d);
  CHECK(rho == Approx(1.0).epsilon(1e-12));
  CHECK(radius_ratio_fast(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}) > 0.5);
  CHECK(radius_ratio_fast(Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}) == 0.0);
  CHECK(radius_ratio_fast(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1, 1, 0}) == 0.0);
}

TEST_CASE("future_ratio: best for an equilateral face of the reference length", "[front]") {
  const double s = std::sqrt(3.0) / 2.0;
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, s, 0};
  CHECK(future_ratio(a, b, c, 1.0) == Approx(1.0).epsilon(1e-9));
  CHECK(future_ratio(a, b, c, 3.0) < 0.8);                            // face too small for the spacing
  CHECK(future_ratio(a, b, Vec3{0.5, 0.05, 0}, 1.0) < 0.4);           // needle-shaped face
}
