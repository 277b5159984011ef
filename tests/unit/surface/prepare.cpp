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

TEST_CASE("prepare_surface: a multi-piece soup with flipped pieces and an overlapping seam", "[surface]") {
  // A torus cut into two patches (tags 1 and 2); patch 2 is inside out, and its first row of
  // facets is repeated in patch 1 (an overlap at the seam, as when pieces are exported with
  // their boundary row).
  const SurfaceMesh t = test::torus(1.0, 0.35, 32, 16);
  const std::size_t half = t.triangles.size() / 2;
  SurfaceMesh soup;
  soup.points = t.points;
  for (std::size_t k = 0; k < half + 32; ++k) {  // patch 1, with 32 facets of patch 2
    soup.triangles.push_back(t.triangles[k]);
    soup.tags.push_back(1);
  }
  for (std::size_t k = half; k < t.triangles.size(); ++k) {  // patch 2, inside out
    const TriangleIds& f = t.triangles[k];
    soup.triangles.push_back({f[0], f[2], f[1]});
    soup.tags.push_back(2);
  }
  soup.tag_names = {{1, "piece_a"}, {2, "piece_b"}};
  StageReport report;
  const PreparedSurface p = prepare_surface(test::explode(soup), {}, report);
  CHECK(p.weld.duplicate_facets_removed == 32);
  CHECK(p.weld.wall_facets_removed == 0);
  REQUIRE(p.ordered.shells.size() == 1);
  CHECK(p.ordered.shells[0].genus == 1);
  CHECK(report.figure("facets_tag_1") == static_cast<double>(half + 32));  // seam copies keep tag 1
  CHECK(report.figure("facets_tag_2") == static_cast<double>(half - 32));
  CHECK(enclosed_volume(p.ordered) == Approx(enclosed_volume(t)));
  CHECK(enclosed_volume(t) > 0.0);
}
