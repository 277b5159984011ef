#include "surface/prepare.hpp"

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

TEST_CASE("prepare_surface: a soup of two glued inside-out cubes becomes one outward body", "[surface]") {
  const SurfaceMesh soup =
      test::explode(test::concatenate(test::flipped(test::cube({0, 0, 0}, 1.0)), test::cube({1, 0, 0}, 1.0)));
  StageReport report;
  const PreparedSurface p = prepare_surface(soup, {}, report);
  CHECK(p.weld.wall_facets_removed == 2);
  REQUIRE(p.ordered.shells.size() == 1);
  CHECK(report.figure("enclosed_volume") == Approx(2.0));
  CHECK(report.figure("shells_outer") == 1.0);
  CHECK(report.figure("facets") == 20.0);
}

TEST_CASE("prepare_surface: repairs run before the checks and are reported", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.triangles.pop_back();  // a 3-edge hole
  m.tags.pop_back();
  StageReport report;
  CHECK_THROWS_AS(prepare_surface(m, {}, report), InputError);
  SurfaceOptions options;
  options.repair.max_hole_edges = 3;
  StageReport repaired;
  const PreparedSurface p = prepare_surface(m, options, repaired);
  CHECK(p.repair.holes_closed == 1);
  CHECK(repaired.figure("repair_holes_closed") == 1.0);
  CHECK(repaired.notes.front().rfind("repair: closed a hole of 3 edges", 0) == 0);
  CHECK(enclosed_volume(p.ordered) == Approx(1.0));
}

TEST_CASE("prepare_surface: out-of-range options are input errors", "[surface]") {
  SurfaceOptions options;
  options.weld_tolerance_rel = 0.5;
  StageReport report;
  CHECK_THROWS_AS(prepare_surface(test::cube({0, 0, 0}, 1.0), options, report), InputError);
}
