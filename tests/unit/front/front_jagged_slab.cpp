// Closure on the failure class of the archipelago reproducer (/tmp/front-repro, 14 312 facets,
// z x 8): a thin slab whose seabed is steep and jagged, so that the facets are far from
// Delaunay and the front leaves closed pockets no node can fill. Before the bounded closure
// (closure.hpp) this 480-facet slab ran 98 s in Release (1152 regenerations, 340 927 tets dug
// out, and still Unclosed); it must now close with a few regenerations and Steiner points.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>

#include "mesh_checks.hpp"

using namespace tetfront;
using namespace tetfront::test;

namespace {

// n x n plan cells of side `cell`; top at z = 0, seabed at a hashed depth in [shallow, deep]
// per plan vertex (the rim at `shallow`), vertical walls; normals out.
SurfaceMesh jagged_slab(int n, double cell, double shallow, double deep, std::uint32_t seed) {
  SurfaceMesh s;
  const auto depth = [&](int i, int j) {
    std::uint32_t h = seed ^ (static_cast<std::uint32_t>(i) * 73856093u) ^ (static_cast<std::uint32_t>(j) * 19349663u);
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return shallow + (deep - shallow) * static_cast<double>(h % 1000) / 999.0;
  };
  const int m = n + 1;
  const auto top = [&](int i, int j) { return static_cast<Index>(i * m + j); };
  const auto bottom = [&](int i, int j) { return static_cast<Index>(m * m + i * m + j); };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) s.points.push_back({i * cell, j * cell, 0.0});
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const bool rim = i == 0 || j == 0 || i == n || j == n;
      s.points.push_back({i * cell, j * cell, -(rim ? shallow : depth(i, j))});
    }
  const auto tri = [&](Index a, Index b, Index c) {
    s.triangles.push_back({a, b, c});
    s.tags.push_back(1);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if ((i + j) % 2 == 0) {
        tri(top(i, j), top(i + 1, j), top(i + 1, j + 1));
        tri(top(i, j), top(i + 1, j + 1), top(i, j + 1));
        tri(bottom(i, j), bottom(i + 1, j + 1), bottom(i + 1, j));
        tri(bottom(i, j), bottom(i, j + 1), bottom(i + 1, j + 1));
      } else {
        tri(top(i, j), top(i + 1, j), top(i, j + 1));
        tri(top(i + 1, j), top(i + 1, j + 1), top(i, j + 1));
        tri(bottom(i, j), bottom(i, j + 1), bottom(i + 1, j));
        tri(bottom(i + 1, j), bottom(i, j + 1), bottom(i + 1, j + 1));
      }
    }
  const auto wall = [&](int i0, int j0, int i1, int j1) {  // outward quad, split in two
    const Index a = top(i0, j0), b = top(i1, j1), c = bottom(i1, j1), d = bottom(i0, j0);
    tri(a, c, d);
    tri(a, b, c);
  };
  for (int i = 0; i < n; ++i) {
    wall(i + 1, 0, i, 0);
    wall(i, n, i + 1, n);
  }
  for (int j = 0; j < n; ++j) {
    wall(0, j, 0, j + 1);
    wall(n, j + 1, n, j);
  }
  return s;
}

// A lattice of spacing h kept 0.4 h above the shallowest seabed corner of its plan cell.
std::vector<Vec3> slab_nodes(const SurfaceMesh& s, int n, double cell, double h) {
  std::vector<Vec3> nodes;
  const double side = n * cell;
  const Index m = static_cast<Index>(n + 1);
  for (double x = 0.5 * h; x < side - 0.3 * h; x += h)
    for (double y = 0.5 * h; y < side - 0.3 * h; y += h) {
      const int i = std::min(n - 1, static_cast<int>(x / cell)), j = std::min(n - 1, static_cast<int>(y / cell));
      double shallowest = HUGE_VAL;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          shallowest = std::min(shallowest, -s.points[m * m + static_cast<Index>(i + a) * m + static_cast<Index>(j + b)].z);
      for (double z = -0.5 * h; -z < shallowest - 0.4 * h; z -= h) nodes.push_back({x, y, z});
    }
  return nodes;
}

// A closed slab mesh: valid, with bounded regeneration and its Steiner points strictly inside.
void check_closed_slab(const FrontResult& r, const SurfaceMesh& s, const StageReport& report, double side) {
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  // Bounded closure: a few small regenerations, never more tets dug out than the mesh holds.
  const double tets = static_cast<double>(r.mesh.tets.size());
  CHECK(report.figure("gap_regenerations") <= 10.0);
  CHECK(report.figure("regeneration_tets_removed") <= tets);
  CHECK(report.figure("regeneration_tets_removed") <= report.figure("gap_regenerations") * tets);
  // Steiner points (after the surface points and the nodes used) strictly inside the slab's
  // box, under its top: never on the walls or the free surface.
  for (std::size_t p = s.points.size() + static_cast<std::size_t>(report.figure("interior_nodes_used"));
       p < r.mesh.points.size(); ++p) {
    const Vec3& x = r.mesh.points[p];
    CHECK((x.x > 0.0 && x.x < side && x.y > 0.0 && x.y < side && x.z < 0.0));
  }
  CHECK(report.figure("steiner_points") == static_cast<double>(r.steiner_points));
}

// The budget tests' slab of 10 x 10 cells of 15 (12 to 120 deep, `seed`), its nodes, and the
// report of its front run with the default options, which must close: the reference the capped
// run is measured against.
struct ClosedSlab {
  SurfaceMesh surface;
  std::vector<Vec3> nodes;
  StageReport report;
};
ClosedSlab closed_slab(std::uint32_t seed) {
  ClosedSlab slab;
  slab.surface = jagged_slab(10, 15.0, 12.0, 120.0, seed);
  slab.nodes = slab_nodes(slab.surface, 10, 15.0, 15.0);
  REQUIRE(run_simple(slab.surface, slab.nodes, 15.0, &slab.report).status == FrontStatus::Closed);
  return slab;
}

}  // namespace

TEST_CASE("run_front: a thin slab with a jagged steep seabed closes with bounded regeneration", "[front]") {
  // 10 x 10 cells of 15, seabed 12 to 120 deep (the archipelago's channel after the x8
  // stretch: drops of ~100 over 15 of plan), nodes at spacing 15.
  const int n = 10;
  const double cell = 15.0, h = 15.0;
  const SurfaceMesh s = jagged_slab(n, cell, 12.0, 120.0, 1);
  REQUIRE(s.size() == 480);
  const std::vector<Vec3> nodes = slab_nodes(s, n, cell, h);
  REQUIRE(nodes.size() > 50);
  StageReport report;
  const FrontResult r = run_simple(s, nodes, h, &report);
  // The ordinary front does leave gaps here: this is the case closure is for.
  CHECK(report.figure("parked_faces") > 0.0);
  REQUIRE(r.status == FrontStatus::Closed);
  check_closed_slab(r, s, report, n * cell);
}

TEST_CASE("run_front: partial Steiner fans close jagged slabs whose pockets no single point sees", "[front]") {
  // Seeds whose last pockets are neither fillable by one Steiner fan nor by digging: before
  // the partial fans they were left unclosed (so were 24 of 60 seeds; 13 after, none with the
  // grown cavities).
  for (std::uint32_t seed : {36u, 38u, 47u}) {
    INFO("seed " << seed);
    const SurfaceMesh s = jagged_slab(10, 15.0, 12.0, 120.0, seed);
    StageReport report;
    const FrontResult r = run_simple(s, slab_nodes(s, 10, 15.0, 15.0), 15.0, &report);
    REQUIRE(r.status == FrontStatus::Closed);
    CHECK(report.figure("steiner_points") >= 2.0);
    check_closed_slab(r, s, report, 10 * 15.0);
  }
}

TEST_CASE("run_front: grown Steiner cavities close jagged slabs where partial fans stall", "[front]") {
  // Seeds whose last pockets (24-54 faces, 0-4 input facets, empty kernel) the partial fans
  // left unclosed: a Steiner point at the pocket's Chebyshev centre takes in the tets (and the
  // other pockets) behind the faces it does not see and fans the cavity (3, 17: whole; 35: in
  // part, an input facet it cannot see left to the front). Of the 11 seeds this closes, these
  // are the ones that dig out fewer tets than the mesh holds (check_closed_slab's bound; the
  // others stay within the budget, up to ~4000).
  for (std::uint32_t seed : {3u, 17u, 35u}) {
    INFO("seed " << seed);
    const SurfaceMesh s = jagged_slab(10, 15.0, 12.0, 120.0, seed);
    StageReport report;
    const FrontResult r = run_simple(s, slab_nodes(s, 10, 15.0, 15.0), 15.0, &report);
    REQUIRE(r.status == FrontStatus::Closed);
    check_closed_slab(r, s, report, 10 * 15.0);
  }
}

TEST_CASE("run_front: the hardest jagged slabs close within the dig budget", "[front]") {
  // The two seeds that closed last (they needed more than 64 rounds of closure): closed and
  // valid, with at most the budget (max(4096, 0.25 x tets)) dug out. (A failure, which names its
  // regions, is tested on the Schönhardt prism without Steiner points, front_closure.cpp.)
  for (std::uint32_t seed : {8u, 48u}) {
    INFO("seed " << seed);
    const SurfaceMesh s = jagged_slab(10, 15.0, 12.0, 120.0, seed);
    StageReport report;
    const FrontResult r = run_simple(s, slab_nodes(s, 10, 15.0, 15.0), 15.0, &report);
    CHECK(report.figure("regeneration_tets_removed") <= 4096.0);
    REQUIRE(r.status == FrontStatus::Closed);
    const CheckedMesh check = check_front_output(r, s);
    INFO(check.problems);
    CHECK(check.valid);
  }
}

TEST_CASE("run_front: a closure past its work budget stops at once and names what is left", "[front]") {
  // Seed 48 needs about 30 x its front's work in closure; with the budget at the front's own
  // (no floor) closure stops early: Unclosed, each region named, and the work barely past it.
  const ClosedSlab full = closed_slab(48);
  const SurfaceMesh& s = full.surface;
  const std::vector<Vec3>& nodes = full.nodes;
  const StageReport& full_report = full.report;
  FrontOptions options;
  options.closure_min_work = 0;
  options.closure_work_factor = 1.0;
  StageReport report;
  const FrontResult r = run_simple(s, nodes, 15.0, &report, options);
  CHECK(r.status == FrontStatus::Unclosed);
  REQUIRE_FALSE(r.unclosed.empty());
  for (const UnclosedRegion& region : r.unclosed) CHECK(region.faces_left > 0);
  // Work = candidates given the exact checks (candidates_per_tet x tets); the capped run does a
  // fraction of the full one's.
  const double full_work = full_report.figure("candidates_per_tet") * full_report.figure("tets");
  const double work = report.figure("candidates_per_tet") * report.figure("tets");
  INFO("work " << work << " against " << full_work << " uncapped");
  CHECK(work < 0.5 * full_work);
}

TEST_CASE("run_front: a front past its own work budget stops, skips closure and names what is left", "[front]") {
  // The default budget (20 candidates per expected tet, at least 1,000,000) leaves an ordinary
  // front alone, and it bounds only the ordinary front: closure, which does most of this
  // slab's work, has its own. With the floor removed and 1 per expected tet the front stops
  // part way: Unclosed, every face left in a named region, no closure work (no regeneration,
  // no Steiner point), and the figure says why.
  const ClosedSlab full = closed_slab(8);
  const SurfaceMesh& s = full.surface;
  const std::vector<Vec3>& nodes = full.nodes;
  const StageReport& full_report = full.report;
  CHECK(full_report.figure("front_stopped_at_budget") == 0.0);

  FrontOptions options;
  options.front_min_work = 0;
  options.front_work_factor = 1.0;
  StageReport report;
  const FrontResult r = run_simple(s, nodes, 15.0, &report, options);
  CHECK(report.figure("front_stopped_at_budget") == 1.0);
  CHECK(r.status == FrontStatus::Unclosed);
  REQUIRE_FALSE(r.unclosed.empty());
  std::size_t faces_left = 0;
  for (const UnclosedRegion& region : r.unclosed) faces_left += region.faces_left;
  CHECK(faces_left > 0);
  CHECK(report.figure("gap_regenerations") == 0.0);
  CHECK(report.figure("steiner_points") == 0.0);
  CHECK(report.figure("tets") < full_report.figure("tets"));
}
