#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "sizing/cluster_lattices.hpp"
#include "sizing/lattice_layout.hpp"
#include "sizing/spacing_lattice.hpp"

using namespace tetfront;

namespace {

Box3 box_of(Vec3 lo, Vec3 hi) {
  Box3 b;
  b.add(lo);
  b.add(hi);
  return b;
}

}  // namespace

TEST_CASE("SpacingLattice: trilinear interpolation reproduces a linear field, per-axis intervals", "[sizing]") {
  const SpacingLattice empty_check({0, 0, 0}, {2, 2, 2}, 1.0);
  CHECK(empty_check.interval() == 1.0);
  SpacingLattice lattice({-1, 2, 0.5}, {7, 4, 3}, Vec3{0.5, 2.0, 0.25});
  CHECK(lattice.interval() == 2.0);
  auto linear = [](const Vec3& p) { return 3.0 + 0.5 * p.x - 0.25 * p.y + 2.0 * p.z; };
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t i = 0; i < 7; ++i) lattice.set(i, j, k, linear(lattice.point(i, j, k)));
  const Vec3 hi = lattice.far_corner();
  CHECK(hi.x == 2.0);
  CHECK(hi.y == 8.0);
  CHECK(hi.z == 1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    const Vec3 p{-1 + 3 * u(rng), 2 + 6 * u(rng), 0.5 + 0.5 * u(rng)};
    CHECK(lattice.interpolate(p) == Approx(linear(p)).epsilon(1e-12));
  }
  // Outside the box: clamped onto it.
  CHECK(lattice.interpolate({-5, 2, 0.5}) == Approx(linear({-1, 2, 0.5})));
  CHECK(lattice.interpolate({2.5, 9, 3}) == Approx(linear(hi)));
}

TEST_CASE("SpacingLattice: a single point per axis degenerates to lower dimensions", "[sizing]") {
  SpacingLattice flat({0, 0, 0}, {3, 1, 1}, 1.0);
  flat.set(0, 0, 0, 1.0);
  flat.set(1, 0, 0, 2.0);
  flat.set(2, 0, 0, 4.0);
  CHECK(flat.interpolate({0.5, 7, -3}) == Approx(1.5));
  CHECK(flat.interpolate({1.5, 0, 0}) == Approx(3.0));
  CHECK(flat.interpolate({9, 0, 0}) == 4.0);
}

TEST_CASE("global_lattice_layout: automatic interval from the median spacing, thin axes, cap", "[sizing]") {
  // A cube of side 10 with median spacing 0.25: h = min(0.5, 10 / 16) = 0.5, 20 cells, exact fit.
  const LatticeLayout cube = global_lattice_layout(box_of({0, 0, 0}, {10, 10, 10}), 0.0, 0.25, 1 << 16);
  CHECK(cube.counts == std::array<std::size_t, 3>{21, 21, 21});
  CHECK(cube.intervals.x == Approx(0.5));
  CHECK(cube.far_corner().z == Approx(10.0));
  CHECK_FALSE(cube.enlarged);
  // Few, coarse nodes: at least 16 intervals along the longest side.
  const LatticeLayout coarse = global_lattice_layout(box_of({0, 0, 0}, {10, 5, 5}), 0.0, 4.0, 1 << 16);
  CHECK(coarse.counts[0] == 17);
  CHECK(coarse.intervals.x == Approx(10.0 / 16));
  // The basin: 1000 x 600 x 20 m, 10 m spacing: 20 m along x and y, 4 cells (5 m) across z.
  const LatticeLayout basin = global_lattice_layout(box_of({0, 0, -20}, {1000, 600, 0}), 0.0, 10.0, 1 << 16);
  CHECK(basin.counts == std::array<std::size_t, 3>{51, 31, 5});
  CHECK(basin.intervals.z == Approx(5.0));
  CHECK(basin.intervals.x == Approx(20.0));
  CHECK(basin.far_corner().z == Approx(0.0));
  // An explicit interval is kept on the axes it divides into >= 4 cells; the lattice may end
  // past the box by less than one interval.
  const LatticeLayout given = global_lattice_layout(box_of({0, 0, -20}, {1000, 600, 0}), 30.0, 10.0, 1 << 16);
  CHECK(given.intervals.x == 30.0);
  CHECK(given.counts[0] == 35);  // ceil(1000 / 30) = 34 cells
  CHECK(given.far_corner().x >= 1000.0);
  CHECK(given.far_corner().x < 1030.0);
  CHECK(given.intervals.z == Approx(5.0));
  // The cap: enlarged until it fits.
  const LatticeLayout capped = global_lattice_layout(box_of({0, 0, 0}, {10, 10, 10}), 0.01, 0.01, 4096);
  CHECK(capped.points() <= 4096);
  CHECK(capped.enlarged);
  CHECK(capped.intervals.x > 0.01);
}

TEST_CASE("cluster_lattice_layouts: nested levels centred on the node, clipped to the box", "[sizing]") {
  const LatticeLayout global = global_lattice_layout(box_of({0, 0, -20}, {1000, 600, 0}), 0.0, 10.0, 1 << 16);
  const SpacingNode node{{500, 300, -10}, 2.0};
  const auto levels = cluster_lattice_layouts(node, global, 8);
  // Intervals 2, 4, 8, 16 (< the 20 m global interval); across z at most the global 5 m.
  REQUIRE(levels.size() == 4);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const double step = 2.0 * std::pow(2.0, static_cast<double>(l));
    CHECK(levels[l].intervals.x == step);
    CHECK(levels[l].intervals.z == std::min(step, 5.0));
    CHECK(levels[l].counts[0] == 17);
    // The node is a lattice point of every level.
    for (int a = 0; a < 3; ++a) {
      const double steps = (node.position[a] - levels[l].origin[a]) / levels[l].intervals[a];
      CHECK(steps == Approx(std::round(steps)));
    }
    // Clipped to the 20 m thickness, rounded outward to whole intervals.
    CHECK(levels[l].origin.z >= -20.0 - levels[l].intervals.z);
    CHECK(levels[l].far_corner().z <= levels[l].intervals.z);
  }
  // A node not finer than the global interval needs no level.
  CHECK(cluster_lattice_layouts({{500, 300, -10}, 25.0}, global, 8).empty());
}

TEST_CASE("ClusterLattices::finest_containing: the finest level of the nearby nodes, else none", "[sizing]") {
  const LatticeLayout global = global_lattice_layout(box_of({0, 0, 0}, {100, 100, 100}), 10.0, 10.0, 1 << 16);
  const std::vector<SpacingNode> nodes = {{{20, 20, 20}, 1.0}, {{24, 20, 20}, 0.5}, {{80, 80, 80}, 4.0}};
  const ClusterLattices lattices(nodes, global, 4);
  REQUIRE_FALSE(lattices.empty());
  // Node 0 (levels 1, 2, 4, 8 m, 4 intervals each way) reaches 32 m, node 2 (4, 8 m) too.
  CHECK(lattices.finest_containing({5, 95, 50}) == nullptr);
  REQUIRE(lattices.finest_containing({50, 50, 50}) != nullptr);
  CHECK(lattices.finest_containing({50, 50, 50})->interval() == 8.0);
  const SpacingLattice* at_second = lattices.finest_containing({24, 20, 20});
  REQUIRE(at_second != nullptr);
  CHECK(at_second->interval() == 0.5);
  const SpacingLattice* between = lattices.finest_containing({21, 20, 20});  // 1 from node 0, 3 from node 1
  REQUIRE(between != nullptr);
  CHECK(between->interval() == 1.0);
  const SpacingLattice* far_one = lattices.finest_containing({100, 80, 80});
  REQUIRE(far_one != nullptr);
  CHECK(far_one->interval() == 8.0);  // level 0 reaches 16 m, level 1 (8 m) reaches 32 m
  CHECK(lattices.finest_containing({95, 80, 80})->interval() == 4.0);
}

TEST_CASE("cluster_lattice_layouts: issue 13 D4, the levels end one interval past the node's reach", "[sizing]") {
  const LatticeLayout global = global_lattice_layout(box_of({0, 0, 0}, {100, 100, 100}), 0.0, 10.0, 1 << 16);
  const SpacingNode node{{50, 50, 50}, 1.0};
  // Without a reach: 8 intervals each way on every level (1, 2, 4 m; the global 6.25 m).
  const auto unlimited = cluster_lattice_layouts(node, global, 8);
  REQUIRE(unlimited.size() == 3);
  CHECK(unlimited[0].points() == 17 * 17 * 17);
  // Growth 0.3 up to a largest spacing of 2.05: the cap passes it 3.5 m from the node.
  const double reach = clustering_reach(node.spacing, 0.3, 2.05);
  CHECK(reach == Approx(3.5));
  const auto levels = cluster_lattice_layouts(node, global, 8, 16, reach);
  // 1 m: 4 intervals each way, holding the whole reach: no coarser level.
  REQUIRE(levels.size() == 1);
  for (const LatticeLayout& level : levels)
    for (int a = 0; a < 3; ++a) {
      CHECK(node.position[a] - level.origin[a] <= reach + level.intervals[a]);
      CHECK(level.far_corner()[a] - node.position[a] <= reach + level.intervals[a]);
    }
  CHECK(levels[0].points() == 9 * 9 * 9);
  // A node whose spacing is the largest: one interval each way.
  const auto flat = cluster_lattice_layouts({{50, 50, 50}, 2.2}, global, 8, 16, clustering_reach(2.2, 0.3, 2.2));
  REQUIRE(flat.size() == 1);
  CHECK(flat[0].points() == 27);
  // Growth off: no limit.
  CHECK(clustering_reach(1.0, 0.0, 2.2) == HUGE_VAL);
}
