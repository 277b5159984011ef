#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "sizing/courant.hpp"
#include "sizing/sizing_field.hpp"
#include "test_surfaces.hpp"

using namespace tetfront;
using test::box_surface;

TEST_CASE("SizingField::uniform: the same spacing everywhere", "[sizing]") {
  const SizingField f = SizingField::uniform(0.25);
  CHECK(f.spacing_at({0, 0, 0}) == 0.25);
  CHECK(f.spacing_at({1e6, -3, 2}) == 0.25);
  CHECK(f.minimum() == 0.25);
  CHECK(f.maximum() == 0.25);
  CHECK_THROWS_AS(SizingField::uniform(0.0), InternalError);
  CHECK_THROWS_AS(SizingField::uniform(-1.0), InternalError);
}

TEST_CASE("surface_spacing_nodes: mean length of the incident edges, each edge once", "[sizing]") {
  SurfaceMesh tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 5, 5}};  // point 4 unused
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  tet.tags = {1, 1, 1, 1};
  const auto nodes = surface_spacing_nodes(tet);
  REQUIRE(nodes.size() == 4);
  CHECK(nodes[0].spacing == Approx(1.0));
  const double other = (1.0 + 2.0 * std::sqrt(2.0)) / 3.0;
  CHECK(nodes[1].spacing == Approx(other));
  CHECK(nodes[2].spacing == Approx(other));
  CHECK(nodes[3].spacing == Approx(other));
}

TEST_CASE("SizingField: a constant node field gives that constant everywhere, also outside", "[sizing]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<SpacingNode> nodes;
  for (int i = 0; i < 300; ++i) nodes.push_back({{u(rng), u(rng), u(rng)}, 0.2});
  StageReport report;
  const SizingField f = SizingField::from_nodes(nodes, {}, {}, report);
  std::uniform_real_distribution<double> w(-3.0, 3.0);
  for (int i = 0; i < 1000; ++i) CHECK(f.spacing_at({w(rng), w(rng), w(rng)}) == 0.2);
  CHECK(f.stats().lattice_points > 1000);
  CHECK(report.figure("lattice points") == static_cast<double>(f.stats().lattice_points));
}

TEST_CASE("SizingField: values stay within the nodes' range; lattice points match the direct pass",
          "[sizing]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0), s(0.1, 0.4);
  std::vector<SpacingNode> nodes;
  for (int i = 0; i < 300; ++i) nodes.push_back({{u(rng), u(rng), u(rng)}, s(rng)});
  StageReport report;
  SizingOptions options;
  options.coarse_interval = 0.1;
  const SizingField f = SizingField::from_nodes(nodes, {}, options, report);
  const InversePowerInterpolator direct(nodes, {});
  std::uniform_real_distribution<double> w(-1.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const double v = f.spacing_at({w(rng), w(rng), w(rng)});
    CHECK(v >= direct.min_spacing());
    CHECK(v <= direct.max_spacing());
    CHECK(v >= f.minimum());
    CHECK(v <= f.maximum());
  }
  // At a lattice point the trilinear pass returns the coarse pass's value.
  const Vec3 origin = direct.bounds().lo;
  const double h = f.stats().coarse_interval;
  CHECK(h == 0.1);
  for (int i = 0; i < 50; ++i) {
    const Vec3 p{origin.x + (i % 7) * h, origin.y + (i % 5) * h, origin.z + (i % 11) * h};
    CHECK(f.spacing_at(p) == Approx(direct.evaluate(p)).epsilon(1e-9));
  }
}

TEST_CASE("SizingField: clamps and refinement regions", "[sizing]") {
  const std::vector<SpacingNode> nodes = {
      {{0, 0, 0}, 0.1}, {{1, 0, 0}, 0.5}, {{0, 1, 0}, 0.5}, {{0, 0, 1}, 0.5}, {{1, 1, 1}, 0.9}};
  StageReport report;
  SizingOptions options;
  options.min_spacing = 0.2;
  options.max_spacing = 0.6;
  const std::vector<RefinementRegion> regions = {
      RefinementRegion::box({0.6, 0.6, 0.6}, {1, 1, 1}, 0.3),
      RefinementRegion::sphere({0.5, 0, 0}, 0.1, 0.05),  // below the clamp: the clamp wins
  };
  const SizingField f = SizingField::from_nodes(nodes, regions, options, report);
  CHECK(f.spacing_at({0, 0, 0}) == 0.2);     // node 0.1 raised to the lower clamp
  CHECK(f.spacing_at({1, 1, 1}) <= 0.3);     // node 0.9, then box 0.3
  CHECK(f.spacing_at({0.5, 0, 0}) == 0.2);   // sphere 0.05, raised to the clamp
  CHECK(f.spacing_at({0.9, 0.95, 0.95}) == 0.3);
  const SizingField unbounded = SizingField::from_nodes(nodes, {}, {}, report);
  CHECK(unbounded.spacing_at({1, 1, 1}) == 0.9);
  CHECK(unbounded.spacing_at({0, 0, 0}) == 0.1);
  for (double t = 0.0; t <= 1.0; t += 0.05) {
    const double v = f.spacing_at({t, 1 - t, t * t});
    CHECK(v >= 0.2);
    CHECK(v <= 0.6);
  }
}

TEST_CASE("SizingField::build: a Courant clustering node sets the spacing near it", "[sizing]") {
  const SurfaceMesh box = box_surface({0, 0, 0}, {400, 400, 400}, 8);  // facets 50 m x 50 m
  const double target = courant_spacing(1.0, 9.81, 10.0, 1.0);          // 9.90 m
  const std::vector<SpacingNode> clustering = {{{200, 200, 200}, target}};
  StageReport report;
  const SizingField f = SizingField::build(box, clustering, {}, {}, report);
  CHECK(report.figure("clustering nodes") == 1.0);
  CHECK(report.figure("surface nodes") == static_cast<double>(box.points.size()));
  CHECK(std::fabs(f.spacing_at({200, 200, 200}) / target - 1.0) < 0.10);
  CHECK(std::fabs(f.spacing_at({205, 197, 208}) / target - 1.0) < 0.10);
  // Far from it the surface's 50 m (the mean incident edge is a bit above 50 m) dominates.
  CHECK(f.spacing_at({20, 20, 20}) > 40.0);
}

TEST_CASE("SizingField::build: clustering_growth keeps a clustering node in charge of a thin layer",
          "[sizing]") {
  // 20 m of water under 50 m facets: the seabed and free-surface nodes lie 10 m from the node.
  const SurfaceMesh basin = box_surface({0, 0, -20}, {400, 400, 0}, 8);
  const double target = courant_spacing(1.0, 9.81, 10.0, 1.0);
  const std::vector<SpacingNode> clustering = {{{200, 200, -10}, target}};
  StageReport report;
  const SizingField pure = SizingField::build(basin, clustering, {}, {}, report);
  SizingOptions options;
  options.clustering_growth = 0.2;
  const SizingField graded = SizingField::build(basin, clustering, {}, options, report);
  const Vec3 near{205, 197, -8};
  CHECK(pure.spacing_at(near) > 1.5 * target);  // the interpolation alone: surface dominates
  CHECK(std::fabs(graded.spacing_at({200, 200, -10}) / target - 1.0) < 0.10);
  // 6.2 m away the cap is target + 0.2 x 6.2 m (12 % above), blurred by the lattice.
  CHECK(graded.spacing_at(near) < 1.25 * target);
  SizingOptions bad;
  bad.clustering_growth = -1.0;
  CHECK_THROWS_AS(SizingField::build(basin, clustering, {}, bad, report), InternalError);
}

TEST_CASE("SizingField::build: a clustering node far finer than the lattice keeps its spacing and grading",
          "[sizing]") {
  // 20 m of water under 50 m facets, a 1 m node in the middle: the global lattice (25 m along
  // x and y, 5 m across z) cannot resolve it; its nested lattices (1, 2, 4, 8, 16 m) do.
  const SurfaceMesh basin = box_surface({0, 0, -20}, {400, 400, 0}, 8);
  const SpacingNode node{{200, 200, -10}, 1.0};
  StageReport report;
  const SizingField f = SizingField::build(basin, std::vector<SpacingNode>{node}, {}, {}, report);
  CHECK(f.stats().cluster_lattices == 5);
  CHECK(f.stats().cluster_lattice_points > 0);
  CHECK(report.figure("cluster lattice points") == static_cast<double>(f.stats().cluster_lattice_points));
  CHECK(f.spacing_at(node.position) == Approx(1.0));
  CHECK(f.minimum() == Approx(1.0));
  // Against the paper's interpolation evaluated directly, within 8 m of the node (in the
  // mean: the direct field itself jumps where the selection switches between an enclosing
  // set and the fallback, which no lattice follows point by point).
  std::vector<SpacingNode> nodes = surface_spacing_nodes(basin);
  nodes.push_back(node);
  const InversePowerInterpolator direct(nodes, {});
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  double error_sum = 0.0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p = node.position + Vec3{u(rng), u(rng), u(rng)};
    error_sum += std::fabs(f.spacing_at(p) / direct.evaluate(p) - 1.0);
  }
  CHECK(error_sum / 300 < 0.1);
  // Monotone growth away from the node along x (the node dominates its neighbourhood).
  double previous = f.spacing_at(node.position);
  for (double dx = 0.5; dx <= 30.0; dx += 0.5) {
    const double v = f.spacing_at(node.position + Vec3{dx, 0, 0});
    CHECK(v >= previous - 1e-9);
    previous = v;
  }
}

TEST_CASE("SizingField::build: a nearly uniform field uses the n nearest on the lattice, counted", "[sizing]") {
  const SurfaceMesh box = box_surface({0, 0, 0}, {4, 4, 4}, 8);  // node spacings within ~1.3x
  StageReport report;
  const SizingField f = SizingField::build(box, {}, {}, {}, report);
  const SizingStats& st = f.stats();
  CHECK(st.uniform_shortcut);
  CHECK(st.nearest_only == st.lattice_points);
  CHECK(st.fallbacks == st.lattice_points);
  CHECK(report.figure("interpolation fallbacks") == static_cast<double>(st.lattice_points));
  // Still the interpolation of the nodes: within their range and close to the direct value.
  const InversePowerInterpolator direct(surface_spacing_nodes(box), {});
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const double v = f.spacing_at(p);
    CHECK(v >= direct.min_spacing());
    CHECK(v <= direct.max_spacing());
    CHECK(std::fabs(v / direct.evaluate(p) - 1.0) < 0.2);
  }
  // Not with a clustering node, a refinement region, or uniform_ratio = 1.
  const std::vector<SpacingNode> clustering = {{{2, 2, 2}, 0.4}};
  CHECK_FALSE(SizingField::build(box, clustering, {}, {}, report).stats().uniform_shortcut);
  const std::vector<RefinementRegion> regions = {RefinementRegion::sphere({2, 2, 2}, 0.5, 0.1)};
  CHECK_FALSE(SizingField::build(box, {}, regions, {}, report).stats().uniform_shortcut);
  SizingOptions strict;
  strict.uniform_ratio = 1.0;
  const SizingField full = SizingField::build(box, {}, {}, strict, report);
  CHECK_FALSE(full.stats().uniform_shortcut);
  CHECK(full.stats().nearest_only == 0);
  CHECK(full.stats().fallbacks < full.stats().lattice_points);
  SizingOptions bad;
  bad.uniform_ratio = 0.5;
  CHECK_THROWS_AS(SizingField::build(box, {}, {}, bad, report), InternalError);
  bad = {};
  bad.lattice_search_budget = 4;
  CHECK_THROWS_AS(SizingField::build(box, {}, {}, bad, report), InternalError);
}

TEST_CASE("clustering_in_reach: issue 13 D4, a node whose influence cannot reach the domain is dropped",
          "[sizing]") {
  // 11^3 = 1331 surface-like nodes of spacing 0.1 in the unit cube (more than search_budget).
  std::vector<SpacingNode> surface;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k) surface.push_back({{0.1 * i, 0.1 * j, 0.1 * k}, 0.1});
  SizingOptions options;
  options.clustering_growth = 0.3;
  const std::vector<SpacingNode> clustering{{{50.0, 0.0, 0.0}, 1e-6},   // far: dropped
                                            {{0.5, 0.5, 0.5}, 1e-3},    // inside: kept
                                            {{3.0, 0.0, 0.0}, 1e-6}};   // within 2 diagonals: kept
  StageReport report;
  const std::vector<SpacingNode> kept = clustering_in_reach(surface, clustering, options, report);
  REQUIRE(kept.size() == 2);
  CHECK(kept[0].position.x == 0.5);
  CHECK(kept[1].position.x == 3.0);
  CHECK(report.figures.size() == 1);
  REQUIRE(report.notes.size() == 1);
  CHECK(report.notes[0].find("(50, 0, 0)") != std::string::npos);

  SECTION("growth off: every node is kept (its influence is not bounded)") {
    options.clustering_growth = 0.0;
    StageReport none;
    CHECK(clustering_in_reach(surface, clustering, options, none).size() == 3);
    CHECK(none.notes.empty());
  }
  SECTION("too few surface nodes to be sure: every node is kept") {
    StageReport none;
    CHECK(clustering_in_reach(std::span(surface).first(100), clustering, options, none).size() == 3);
  }
}

TEST_CASE("SizingField: issue 13 D4, the clustering lattices grow linearly with small-influence nodes",
          "[sizing]") {
  // A 40 m cube of spacing-1 nodes and N clustering nodes of spacing 0.7, far apart, growth
  // 0.3: each node's cap passes the largest spacing 1 m from it, so its lattices hold a few
  // dozen points, not (2 x 8 + 1)^3 per level as lattices of a fixed half_cells would.
  std::vector<SpacingNode> background;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k) background.push_back({{4.0 * i, 4.0 * j, 4.0 * k}, 1.0});
  SizingOptions options;
  options.clustering_growth = 0.3;
  options.coarse_interval = 2.0;
  for (int n : {8, 27, 64}) {
    const int side = static_cast<int>(std::lround(std::cbrt(n)));
    std::vector<SpacingNode> clustering;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k) {
          const double step = 40.0 / side;
          clustering.push_back({{step * (i + 0.37), step * (j + 0.41), step * (k + 0.43)}, 0.7});
        }
    StageReport report;
    const SizingField field = SizingField::from_nodes(background, {}, options, report, clustering);
    const SizingStats& stats = field.stats();
    CHECK(stats.cluster_lattices == clustering.size());  // one level each: it holds the reach
    CHECK(stats.cluster_lattice_points <= 125 * clustering.size());
    for (const SpacingNode& c : clustering) CHECK(field.spacing_at(c.position) == Approx(0.7));
  }
}

TEST_CASE("SizingField: issue 13 D4, with growth the spacing matches the direct evaluation near the nodes",
          "[sizing]") {
  // The field without the lattices: min(inverse-power interpolation, s_c + g |p - c|), evaluated
  // directly. The lattices keep it within the documented smoothing: at the nodes exactly, and
  // in the mean within 10 % (sizing_field.hpp, "Limits") inside each node's reach, where its
  // lattices now end.
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SpacingNode> nodes;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j)
      for (int k = 0; k <= 8; ++k) nodes.push_back({{0.125 * i, 0.125 * j, 0.125 * k}, 0.1});
  std::vector<SpacingNode> clustering;
  for (int i = 0; i < 20; ++i) clustering.push_back({{0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng)}, 0.01 + 0.04 * u(rng)});
  SizingOptions options;
  options.clustering_growth = 0.25;
  StageReport report;
  const SizingField field = SizingField::from_nodes(nodes, {}, options, report, clustering);
  std::vector<SpacingNode> all = nodes;
  all.insert(all.end(), clustering.begin(), clustering.end());
  const InversePowerInterpolator interpolation(all, {});
  auto direct = [&](const Vec3& p) {
    double v = interpolation.evaluate(p);
    for (const SpacingNode& c : clustering) v = std::min(v, c.spacing + 0.25 * distance(p, c.position));
    return v;
  };
  double error_sum = 0.0;
  int samples = 0;
  double node_error = 0.0;
  for (const SpacingNode& c : clustering) {
    node_error += std::fabs(field.spacing_at(c.position) / c.spacing - 1.0);
    const double reach = clustering_reach(c.spacing, 0.25, interpolation.max_spacing());
    for (int i = 0; i < 50; ++i) {
      const Vec3 d{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      const Vec3 p = c.position + (reach * u(rng)) * normalized(d);
      error_sum += std::fabs(field.spacing_at(p) / direct(p) - 1.0);
      ++samples;
    }
  }
  CHECK(error_sum / samples < 0.1);  // measured: 1.1 %
  // At a node's own position a finer level of a nearby node may answer (its interpolation
  // between its own points): measured 7 % in the mean.
  CHECK(node_error / static_cast<double>(clustering.size()) < 0.15);
}

TEST_CASE("SizingField: issue 13 D4, a clustering node far outside the domain does not set its smallest spacing",
          "[sizing]") {
  // A small surface (fewer nodes than the search budget, so the node is kept): its lattice
  // around (50, 0, 0) holds 1e-6, but no query inside the domain can reach it.
  const SurfaceMesh surface = box_surface({0, 0, 0}, {1, 1, 1}, 4);
  SizingOptions options;
  options.clustering_growth = 0.3;
  StageReport report;
  const std::vector<SpacingNode> far{{{50.0, 0.0, 0.0}, 1e-6}};
  const SizingField field = SizingField::build(surface, far, {}, options, report);
  CHECK(field.minimum() > 0.1);
  CHECK(field.spacing_at({0.5, 0.5, 0.5}) >= field.minimum());
  // A node inside the domain still sets it.
  const std::vector<SpacingNode> inside{{{0.5, 0.5, 0.5}, 1e-3}};
  StageReport inside_report;
  const SizingField near = SizingField::build(surface, inside, {}, options, inside_report);
  CHECK(near.minimum() == Approx(1e-3).epsilon(0.5));
  CHECK(near.minimum() <= near.spacing_at({0.5, 0.5, 0.5}));
}

TEST_CASE("SizingField: issue 13 D4, clustering lattice points inside the hull never exhaust the search budget",
          "[sizing]") {
  // Nodes on a unit sphere (spacing 0.05) and clustering nodes, half on it and half inside
  // (spacings 0.01-0.05, growth 0.25): the deck of issue 13 D4, smaller. Every rule search at a
  // clustering lattice point must end within its budget, in a bounded number of steps: counted
  // by SizingStats, not timed. A search that explores until the budget runs out (the cost the
  // issue measured) fails here.
  std::mt19937 rng(43);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SpacingNode> surface;
  for (int i = 0; i < 2000; ++i) surface.push_back({normalized(Vec3{g(rng), g(rng), g(rng)}), 0.05});
  std::vector<SpacingNode> clustering;
  for (int i = 0; i < 40; ++i) {
    const Vec3 d = normalized(Vec3{g(rng), g(rng), g(rng)});
    clustering.push_back({i % 2 == 0 ? d : (0.1 + 0.85 * u(rng)) * d, 0.01 + 0.04 * u(rng)});
  }
  SizingOptions options;
  options.clustering_growth = 0.25;
  StageReport report;
  const SizingField field = SizingField::from_nodes(surface, {}, options, report, clustering);
  const SizingStats& stats = field.stats();
  const PointKdTree::SearchCounters& searches = stats.cluster_searches;
  REQUIRE(stats.cluster_lattice_points > 10000);
  CHECK(searches.searches > 1000);
  CHECK(searches.exhausted == 0);
  // Measured: ~140 steps per search (32 k searches at 55 k points); the budget is 1024.
  CHECK(static_cast<double>(searches.steps) / static_cast<double>(searches.searches) < 300.0);
  CHECK(searches.steps < 300 * stats.cluster_lattice_points);
}

TEST_CASE("SizingField::minimum_over: a lower bound of spacing_at over every box, tight on small boxes",
          "[sizing][seed]") {
  // A graded field (fine corner, coarse elsewhere) with a Courant-like clustering node and a
  // refinement sphere, so that the bound goes through the global lattice, a clustering lattice
  // and a region.
  std::vector<SpacingNode> nodes;
  for (int c = 0; c < 8; ++c) nodes.push_back({{double(c & 1), double((c >> 1) & 1), double(c >> 2)}, c == 0 ? 0.02 : 0.3});
  const std::vector<SpacingNode> clustering = {{{0.7, 0.3, 0.5}, 0.01}};
  const std::vector<RefinementRegion> regions = {RefinementRegion::sphere({0.2, 0.8, 0.8}, 0.1, 0.05)};
  StageReport report;
  const SizingField f = SizingField::from_nodes(nodes, regions, {}, report, clustering);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-0.1, 1.1), size(0.0, 0.3);
  double tightness = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    Box3 box;
    box.add({unit(random), unit(random), unit(random)});
    box.add(box.lo + Vec3{size(random), size(random), size(random)});
    const double bound = f.minimum_over(box);
    double smallest = HUGE_VAL;
    for (int s = 0; s < 200; ++s) {
      std::uniform_real_distribution<double> x(box.lo.x, box.hi.x), y(box.lo.y, box.hi.y), z(box.lo.z, box.hi.z);
      smallest = std::min(smallest, f.spacing_at({x(random), y(random), z(random)}));
    }
    smallest = std::min({smallest, f.spacing_at(box.lo), f.spacing_at(box.hi)});
    REQUIRE(bound <= smallest);
    tightness += bound / smallest / 400.0;
  }
  UNSCOPED_INFO("mean bound / sampled minimum " << tightness);
  CHECK(tightness > 0.7);
  CHECK(SizingField::uniform(0.25).minimum_over(Box3{{0, 0, 0}, {1, 1, 1}}) == 0.25);
}
