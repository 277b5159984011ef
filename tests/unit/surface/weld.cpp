#include "surface/weld.hpp"

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

TEST_CASE("weld_surface: an exploded cube welds back to 8 points and 12 facets", "[surface]") {
  const SurfaceMesh soup = test::explode(test::cube({0, 0, 0}, 1.0));
  WeldReport report;
  const SurfaceMesh m = weld_surface(soup, 0.0, report);
  CHECK(m.points.size() == 8);
  CHECK(m.triangles.size() == 12);
  CHECK(report.points_in == 36);
  CHECK(report.points_merged == 28);
  CHECK(report.unused_points_removed == 0);
  CHECK(enclosed_volume(m) == Approx(1.0));
  const EdgeTriangles et = build_edge_triangles(m);
  CHECK(et.edge_count() == 18);
  for (std::size_t k = 0; k < et.edge_count(); ++k) CHECK(et.degree(k) == 2);
}

TEST_CASE("weld_surface: points within the tolerance merge, the lowest id keeps its coordinates", "[surface]") {
  SurfaceMesh soup = test::explode(test::cube({0, 0, 0}, 1.0));
  // Jitter every copy but the first of each corner by less than the tolerance.
  std::vector<int> seen(8, 0);
  for (Vec3& p : soup.points) {
    const int corner = int(p.x) + 2 * int(p.y) + 4 * int(p.z);
    if (seen[corner]++ > 0) p += Vec3{1e-7 * seen[corner], -2e-7, 3e-8};
  }
  WeldReport report;
  const SurfaceMesh m = weld_surface(soup, 1e-5, report);
  REQUIRE(m.points.size() == 8);
  for (const Vec3& p : m.points) {
    CHECK((p.x == 0.0 || p.x == 1.0));
    CHECK((p.y == 0.0 || p.y == 1.0));
    CHECK((p.z == 0.0 || p.z == 1.0));
  }
  // A tolerance below the jitter keeps the copies apart.
  const SurfaceMesh apart = weld_surface(soup, 1e-9, report);
  CHECK(apart.points.size() > 8);
}

TEST_CASE("weld_surface: duplicate facets of either orientation collapse to the lowest id", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.triangles.push_back(m.triangles[3]);                                            // same orientation
  m.triangles.push_back({m.triangles[5][0], m.triangles[5][2], m.triangles[5][1]});  // reversed
  m.tags.push_back(7);
  m.tags.push_back(7);
  WeldReport report;
  const SurfaceMesh w = weld_surface(m, 0.0, report);
  CHECK(w.triangles.size() == 12);
  CHECK(report.duplicate_facets_removed == 2);
  CHECK(report.wall_facets_removed == 0);
  for (Tag t : w.tags) CHECK(t == 1);  // the kept copies are the originals
  CHECK(enclosed_volume(w) == Approx(1.0));
}

TEST_CASE("weld_surface: the wall between two glued cubes is removed", "[surface]") {
  const SurfaceMesh soup = test::concatenate(test::cube({0, 0, 0}, 1.0), test::cube({1, 0, 0}, 1.0));
  WeldReport report;
  const SurfaceMesh w = weld_surface(soup, 0.0, report);
  CHECK(report.wall_facets_removed == 2);
  CHECK(report.duplicate_facets_removed == 2);
  CHECK(w.triangles.size() == 20);
  CHECK(w.points.size() == 12);
  CHECK(enclosed_volume(w) == Approx(2.0));
  const EdgeTriangles et = build_edge_triangles(w);
  for (std::size_t k = 0; k < et.edge_count(); ++k) CHECK(et.degree(k) == 2);
}

TEST_CASE("weld_surface: degenerate facets and unused points are removed", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.points.push_back({5, 5, 5});         // unused
  m.points.push_back({1, 1, 1});         // duplicate of point 7
  m.triangles.push_back({7, 9, 0});      // degenerate once 9 welds to 7
  m.tags.push_back(1);
  WeldReport report;
  const SurfaceMesh w = weld_surface(m, 0.0, report);
  CHECK(report.degenerate_facets_removed == 1);
  CHECK(report.points_merged == 1);
  CHECK(report.unused_points_removed == 1);
  CHECK(w.points.size() == 8);
  CHECK(w.triangles.size() == 12);
}

TEST_CASE("weld_surface: a point id out of range is an input error naming the facet", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.triangles[4][1] = 99;
  WeldReport report;
  try {
    weld_surface(m, 0.0, report);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.where().element_id == 4);
  }
}

TEST_CASE("weld_surface: clustering is greedy against the representative, not transitive", "[surface]") {
  // Points 0, 1, 2 on a line, 0.6 tolerance apart: 1 joins 0, 2 is 1.2 from 0 and stays.
  SurfaceMesh soup;
  soup.points = {{0, 0, 0}, {0.6, 0, 0}, {1.2, 0, 0}, {0, 5, 0}, {0, 0, 5}};
  soup.triangles = {{0, 3, 4}, {1, 3, 4}, {2, 3, 4}};
  WeldReport report;
  const SurfaceMesh w = weld_surface(soup, 1.0, report);
  CHECK(report.points_merged == 1);
  CHECK(w.points.size() == 4);
  CHECK(w.points[0] == Vec3{0, 0, 0});
  CHECK(w.points[1] == Vec3{1.2, 0, 0});
  CHECK(report.duplicate_facets_removed == 1);  // facets 0 and 1 became the same face
  CHECK(w.tags == std::vector<Tag>{1, 1});
}
