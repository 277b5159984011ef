#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "seed/column_inside.hpp"
#include "seed/facet_grid.hpp"
#include "seed/seed_interior.hpp"
#include "sizing/courant.hpp"
#include "test_surfaces.hpp"

using namespace tetfront;

namespace {

// Brute-force nearest-neighbour ratios (independent of PointGrid): sorted ratios.
std::vector<double> brute_ratios(const SurfaceMesh& s, const SeedResult& r) {
  std::vector<double> ratio;
  for (std::size_t i = 0; i < r.nodes.size(); ++i) {
    double best = HUGE_VAL;
    for (const Vec3& q : s.points) best = std::min(best, squared_distance(r.nodes[i], q));
    for (std::size_t j = 0; j < r.nodes.size(); ++j)
      if (j != i) best = std::min(best, squared_distance(r.nodes[i], r.nodes[j]));
    ratio.push_back(std::sqrt(best) / r.target_spacing[i]);
  }
  std::sort(ratio.begin(), ratio.end());
  return ratio;
}

double min_distance_to_surface(const SurfaceMesh& s, const Vec3& p) {
  double best = HUGE_VAL;
  for (Index t = 0; t < s.size(); ++t) {
    const auto [a, b, c] = s.corners(t);
    best = std::min(best, squared_distance_to_triangle(p, a, b, c));
  }
  return std::sqrt(best);
}

// The checks every seeded case must pass, with the figures printed for the report.
void check_seeding(const char* name, const SurfaceMesh& s, const SizingField& field, const SeedOptions& options) {
  StageReport report;
  const SeedResult r = seed_interior(s, field, options, report);
  REQUIRE(r.nodes.size() > 100);
  REQUIRE(r.target_spacing.size() == r.nodes.size());
  const std::vector<double> ratio = brute_ratios(s, r);
  const double median = ratio[ratio.size() / 2];
  UNSCOPED_INFO(name << ": " << r.nodes.size() << " nodes, nn/target median " << median << " min "
                     << ratio.front() << " p5 " << r.ratio.p5 << " p95 " << r.ratio.p95);
  CHECK(median >= 0.85);
  CHECK(median <= 1.15);
  CHECK(ratio.front() >= 0.5);
  // The grid-based statistics agree with brute force.
  CHECK(r.ratio.min == Approx(ratio.front()));
  CHECK(std::fabs(r.ratio.median - median) <= 0.02);
  CHECK(report.figure("interior nodes") == static_cast<double>(r.nodes.size()));
  CHECK(report.figure("nn ratio median") == r.ratio.median);
  // Every node strictly inside and at least the clearance away from the surface.
  const ColumnInsideTest inside(s);
  std::size_t outside = 0, too_close = 0;
  for (std::size_t i = 0; i < r.nodes.size(); ++i) {
    if (inside.classify(r.nodes[i]) != Side::Inside) ++outside;
    if (i % 7 == 0 && min_distance_to_surface(s, r.nodes[i]) < options.boundary_clearance * r.target_spacing[i])
      ++too_close;
  }
  CHECK(outside == 0);
  CHECK(too_close == 0);
}

}  // namespace

TEST_CASE("seed_interior: uniform spacing in the corpus sphere follows the target", "[seed]") {
  const SurfaceMesh sphere = test::read_corpus_stl("sphere");
  check_seeding("sphere uniform 0.1", sphere, SizingField::uniform(0.1), {});
}

TEST_CASE("seed_interior: uniform spacing in the corpus torus and boxcav follows the target", "[seed]") {
  check_seeding("torus uniform 0.08", test::read_corpus_stl("torus"), SizingField::uniform(0.08), {});
  check_seeding("boxcav uniform 0.15", test::read_corpus_stl("boxcav"), SizingField::uniform(0.15), {});
}

TEST_CASE("seed_interior: the basin with its own facet sizes", "[seed]") {
  const SurfaceMesh basin = test::read_corpus_stl("basin");
  StageReport size_report;
  const SizingField field = SizingField::build(basin, {}, {}, {}, size_report);
  check_seeding("basin facet-size field", basin, field, {});
}

TEST_CASE("seed_interior: a Courant clustering node grades the nodes around it", "[seed]") {
  const SurfaceMesh sphere = test::icosphere(0.5, 3);  // edge ~ 0.066
  const double courant = courant_spacing(1.0, 9.81, 0.001, 0.3);  // sqrt(0.00981) * 0.3 = 0.0297
  const std::vector<SpacingNode> clustering = {{{0.0, 0.0, 0.0}, courant}};
  StageReport size_report;
  const SizingField field = SizingField::build(sphere, clustering, {}, {}, size_report);
  check_seeding("icosphere + Courant node", sphere, field, {});

  StageReport report;
  const SeedResult r = seed_interior(sphere, field, {}, report);
  // Nodes within two Courant spacings of the clustering node: their nearest-neighbour
  // distance matches the Courant spacing.
  std::vector<double> near;
  for (std::size_t i = 0; i < r.nodes.size(); ++i) {
    if (norm(r.nodes[i]) > 2.0 * courant) continue;
    double best = HUGE_VAL;
    for (std::size_t j = 0; j < r.nodes.size(); ++j)
      if (j != i) best = std::min(best, distance(r.nodes[i], r.nodes[j]));
    near.push_back(best);
  }
  REQUIRE(near.size() >= 10);
  std::sort(near.begin(), near.end());
  const double median = near[near.size() / 2];
  UNSCOPED_INFO("Courant node: " << near.size() << " nodes near, median nn " << median << " vs " << courant);
  CHECK(std::fabs(median / courant - 1.0) < 0.10);
  // ... and far from it the nodes follow the surface's coarser spacing.
  double far_spacing = 0.0;
  std::size_t far_count = 0;
  for (std::size_t i = 0; i < r.nodes.size(); ++i)
    if (norm(r.nodes[i]) > 0.3) far_spacing += r.target_spacing[i], ++far_count;
  REQUIRE(far_count > 0);
  CHECK(far_spacing / static_cast<double>(far_count) > 1.5 * courant);
}

namespace {

// The box [0, 2]^3, with the spacing 0.03 at its corner (0, 0, 0) and 0.45 at the other seven:
// trilinear grading, the fine lattice 45 times finer than the spacing over most of the box.
SizingField corner_graded_field() {
  std::vector<SpacingNode> nodes;
  for (int c = 0; c < 8; ++c)
    nodes.push_back({{2.0 * (c & 1), 2.0 * ((c >> 1) & 1), 2.0 * (c >> 2)}, c == 0 ? 0.03 : 0.45});
  StageReport report;
  return SizingField::from_nodes(nodes, {}, {}, report);
}

}  // namespace

TEST_CASE("seed_interior: on a strongly graded field the adaptive lattice visits a small fraction of the fine one",
          "[seed]") {
  const SurfaceMesh box = test::box_surface({0, 0, 0}, {2, 2, 2}, 24);
  const SizingField field = corner_graded_field();
  StageReport report;
  const SeedResult r = seed_interior(box, field, {}, report);
  const double fine = report.figure("fine lattice points");
  UNSCOPED_INFO("graded box: " << r.interrogation_points << " of " << fine << " fine points, coarsest interval "
                               << r.coarsest_interval << ", " << r.nodes.size() << " nodes");
  CHECK(fine == Approx(std::pow(std::floor(2.0 / r.interval) + 1.0, 3.0)));
  CHECK(static_cast<double>(r.interrogation_points) < 0.1 * fine);
  CHECK(r.coarsest_interval == 4.0 * r.interval);
  CHECK(report.figure("interrogation points") == static_cast<double>(r.interrogation_points));
  check_seeding("graded box, adaptive", box, field, {});
  // The full fine lattice gives nodes of the same distribution.
  SeedOptions full;
  full.max_level = 0;
  StageReport full_report;
  const SeedResult f = seed_interior(box, field, full, full_report);
  CHECK(static_cast<double>(f.interrogation_points) == fine);
  UNSCOPED_INFO("full lattice: " << f.nodes.size() << " nodes, nn median " << f.ratio.median << "; adaptive "
                                 << r.ratio.median);
  CHECK(std::fabs(r.ratio.median - f.ratio.median) < 0.1);
  CHECK(std::fabs(double(r.nodes.size()) / double(f.nodes.size()) - 1.0) < 0.25);
}

TEST_CASE("seed_interior: a uniform field gives exactly the nodes of the full fine lattice", "[seed]") {
  SeedOptions full;
  full.max_level = 0;
  for (const char* name : {"torus", "boxcav"}) {
    const SurfaceMesh s = test::read_corpus_stl(name);
    StageReport a, b;
    const SeedResult adaptive = seed_interior(s, SizingField::uniform(0.1), {}, a);
    const SeedResult level0 = seed_interior(s, SizingField::uniform(0.1), full, b);
    REQUIRE(adaptive.nodes.size() > 100);
    CHECK(adaptive.nodes == level0.nodes);
    CHECK(adaptive.target_spacing == level0.target_spacing);
    CHECK(adaptive.coarsest_interval == adaptive.interval);
  }
}

TEST_CASE("seed_interior: adaptive nodes are strictly inside and clear of every earlier point", "[seed]") {
  const SurfaceMesh box = test::box_surface({0, 0, 0}, {2, 2, 2}, 24);
  const SizingField field = corner_graded_field();
  SeedOptions options;
  options.jitter_fraction = 0.0;  // the nodes are the lattice points the rule was tested at
  StageReport report;
  const SeedResult r = seed_interior(box, field, options, report);
  REQUIRE(r.nodes.size() > 100);
  const ColumnInsideTest inside(box);
  std::size_t outside = 0, excluded = 0;
  for (std::size_t i = 0; i < r.nodes.size(); ++i) {
    if (inside.classify(r.nodes[i]) != Side::Inside) ++outside;
    const double radius2 = std::pow(options.exclusion_fraction * r.target_spacing[i], 2);
    for (const Vec3& q : box.points)
      if (squared_distance(q, r.nodes[i]) < radius2) ++excluded;
    for (std::size_t j = 0; j < i; ++j)
      if (squared_distance(r.nodes[j], r.nodes[i]) < radius2) ++excluded;
  }
  CHECK(outside == 0);
  CHECK(excluded == 0);
}

TEST_CASE("seed_interior: deterministic, and the report has every figure", "[seed]") {
  const SurfaceMesh sphere = test::icosphere(1.0, 3);
  StageReport a, b;
  const SeedResult first = seed_interior(sphere, SizingField::uniform(0.2), {}, a);
  const SeedResult second = seed_interior(sphere, SizingField::uniform(0.2), {}, b);
  CHECK(first.nodes == second.nodes);
  for (const char* figure : {"interval", "coarsest interval", "fine lattice points",
                             "interrogation points", "inside points", "interior nodes", "target spacing min",
                             "target spacing mean", "target spacing max", "nn ratio min", "nn ratio p5",
                             "nn ratio median", "nn ratio p95", "interpolation fallbacks", "inside test seconds",
                             "sweep seconds"})
    CHECK(a.figure(figure, -1.0) >= 0.0);
  CHECK(a.figure("interval") == Approx(0.2 / 3.0));
  CHECK(a.figure("target spacing mean") == Approx(0.2));
}

TEST_CASE("seed_interior: bad options and empty input", "[seed]") {
  const SurfaceMesh sphere = test::icosphere(1.0, 1);
  StageReport report;
  SeedOptions bad;
  bad.exclusion_fraction = 0.0;
  CHECK_THROWS_AS(seed_interior(sphere, SizingField::uniform(0.2), bad, report), InternalError);
  bad = {};
  bad.interval = -1.0;
  CHECK_THROWS_AS(seed_interior(sphere, SizingField::uniform(0.2), bad, report), InternalError);
  // The message names the stage, the option and its value and range (the CLI exits 4 with it).
  CHECK_THROWS_WITH(seed_interior(sphere, SizingField::uniform(0.2), bad, report),
                    Catch::Contains("seed: option interval = -1 is out of [0, inf)"));
  const SeedResult none = seed_interior(SurfaceMesh{}, SizingField::uniform(0.2), {}, report);
  CHECK(none.nodes.empty());
  CHECK(!report.notes.empty());
}
