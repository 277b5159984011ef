#include "surface/check.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "geom/intersect.hpp"
#include "surface/shapes.hpp"

#include "core/error.hpp"
#include "surface/orient.hpp"
#include "surface/weld.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

namespace {

// The element id of the InputError `f` throws (fails the test when it throws nothing).
template <typename F>
std::int64_t error_element(F&& f, const std::string& expected_text) {
  try {
    f();
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK_THAT(e.what(), Catch::Contains(expected_text));
    REQUIRE(e.where().element_id.has_value());
    return *e.where().element_id;
  }
  FAIL("no InputError");
  return -1;
}

}  // namespace

TEST_CASE("check_surface: closed good surfaces pass", "[surface]") {
  CHECK_NOTHROW(check_surface(test::cube({0, 0, 0}, 1.0)));
  CHECK_NOTHROW(check_surface(test::torus(1.0, 0.35, 48, 24)));
  WeldReport report;
  const SurfaceMesh glued =
      weld_surface(test::concatenate(test::cube({0, 0, 0}, 1.0), test::cube({1, 0, 0}, 1.0)), 0.0, report);
  CHECK_NOTHROW(check_surface(glued));
  // A cavity strictly inside is not a crossing.
  CHECK_NOTHROW(check_surface(test::concatenate(test::cube({0, 0, 0}, 3.0), test::cube({1, 1, 1}, 1.0))));
}

TEST_CASE("check_edges: a hole names a facet along it", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.triangles.erase(m.triangles.begin() + 5);
  m.tags.erase(m.tags.begin() + 5);
  const auto id = error_element([&] { check_edges(m); }, "3 open edges");
  // Facet 5 was (0, 5, 4): its neighbours across 0-5, 5-4, 4-0 are now facets 4, 1... (shifted ids).
  const TriangleIds& f = m.triangles[static_cast<std::size_t>(id)];
  int on_hole = 0;
  for (Index v : f) on_hole += (v == 0 || v == 4 || v == 5);
  CHECK(on_hole >= 2);
}

TEST_CASE("check_vertices: two cubes sharing a corner make a non-manifold vertex", "[surface]") {
  WeldReport report;
  const SurfaceMesh m =
      weld_surface(test::concatenate(test::cube({0, 0, 0}, 1.0), test::cube({1, 1, 1}, 1.0)), 0.0, report);
  REQUIRE_NOTHROW(check_edges(m));
  const auto id = error_element([&] { check_vertices(m); }, "non-manifold vertices");
  CHECK(m.points[static_cast<std::size_t>(id)] == Vec3{1, 1, 1});
}

TEST_CASE("check_zero_area: exact, even for a flat facet far from the origin", "[surface]") {
  SurfaceMesh m = test::cube({1e6, 2e6, 0}, 1.0);
  m.points.push_back({1e6, 2e6 + 0.5, 0});
  const Index c = 8;
  m.triangles[0] = {0, c, 3};
  m.triangles.push_back({c, 2, 3});
  m.triangles.push_back({2, c, 0});
  m.tags.resize(m.triangles.size(), 1);
  REQUIRE_NOTHROW(check_edges(m));
  CHECK(error_element([&] { check_zero_area(m); }, "1 zero-area facets") == 13);
  // Nudging the middle point by one ulp off the line makes the facet valid.
  m.points[c].x = std::nextafter(m.points[c].x, 0.0);
  CHECK_NOTHROW(check_zero_area(m));
}

TEST_CASE("repair_surface: a zero-area facet is removed and the surface stays closed", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.points.push_back({0, 0.5, 0});
  m.triangles[0] = {0, 8, 3};
  m.triangles.push_back({8, 2, 3});
  m.triangles.push_back({2, 8, 0});
  m.tags.resize(m.triangles.size(), 1);
  RepairReport report;
  RepairOptions options;
  options.drop_zero_area_facets = true;
  const SurfaceMesh r = repair_surface(m, options, report);
  CHECK(report.zero_area_facets_removed == 1);
  CHECK(report.facets_split == 1);
  CHECK(report.changes.size() == 1);
  CHECK(r.triangles.size() == m.triangles.size());  // one removed, one split into two
  CHECK_NOTHROW(check_surface(r));
  CHECK(enclosed_volume(order_surface(r)) == Approx(1.0));
}

TEST_CASE("repair_surface: holes up to the limit are closed, larger ones left", "[surface]") {
  SurfaceMesh m = test::torus(1.0, 0.35, 24, 12);
  // A 4-edge hole (two triangles of one quad) and a larger one (a 2 x 2 patch of quads).
  std::vector<char> drop(m.triangles.size(), 0);
  drop[0] = drop[1] = 1;
  for (int i : {10, 11}) for (int j : {6, 7}) drop[2 * (i * 12 + j)] = drop[2 * (i * 12 + j) + 1] = 1;
  SurfaceMesh holed;
  holed.points = m.points;
  for (Index t = 0; t < m.triangles.size(); ++t)
    if (!drop[t]) {
      holed.triangles.push_back(m.triangles[t]);
      holed.tags.push_back(1);
    }
  RepairOptions options;
  options.max_hole_edges = 4;
  RepairReport report;
  const SurfaceMesh r = repair_surface(holed, options, report);
  CHECK(report.holes_closed == 1);
  CHECK(report.holes_left_open == 1);
  CHECK(report.facets_added == 2);
  CHECK_THROWS_WITH(check_edges(r), Catch::Contains("8 open edges"));
  options.max_hole_edges = 8;
  const SurfaceMesh all = repair_surface(holed, options, report);
  CHECK(report.holes_closed == 2);
  CHECK_NOTHROW(check_surface(all));
  const OrderedSurface o = order_surface(all);
  CHECK(o.shells[0].genus == 1);
}

TEST_CASE("check_intersections: a corner pushed through a face is a self-intersection", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.points[7] = {0.5, 0.5, -0.5};
  const auto id = error_element([&] { check_intersections(m); }, "intersects itself");
  CHECK((id == 0 || id == 1));  // the bottom face z = 0
}

TEST_CASE("check_intersections: two overlapping cubes are crossing shells", "[surface]") {
  const SurfaceMesh m = test::concatenate(test::cube({0, 0, 0}, 1.0), test::cube({0.5, 0.5, 0.5}, 1.0));
  const auto id = error_element([&] { check_intersections(m); }, "crosses the shell");
  CHECK(id < 12);
}

TEST_CASE("check_intersections: facets touching without sharing ids are caught", "[surface]") {
  // A small cube resting on the big one's top face: touching, not crossing.
  const SurfaceMesh m = test::concatenate(test::cube({0, 0, 0}, 2.0), test::cube({0.5, 0.5, 2.0}, 0.5));
  CHECK_THROWS_AS(check_intersections(m), InputError);
  const std::vector<FacetPair> pairs = find_intersecting_pairs(m);
  REQUIRE_FALSE(pairs.empty());
  for (const FacetPair& p : pairs) CHECK((p.first < 12 && p.second >= 12));
}

TEST_CASE("find_intersecting_pairs: the grid and its fast paths agree with all pairs", "[surface]") {
  // A sphere with a few points thrown through it to the far side (fixed seed): their fans
  // cross the sphere, most facets do not.
  ShapeSpec s;
  s.kind = ShapeKind::Sphere;
  s.radius = 1.0;
  SurfaceMesh m = mesh_shape(s, 0.3);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, m.points.size() - 1);
  std::uniform_real_distribution<double> scale(1.1, 1.8);
  for (int i = 0; i < 4; ++i) {
    Vec3& p = m.points[pick(rng)];
    p = -scale(rng) * p;
  }
  std::vector<FacetPair> brute;
  for (Index a = 0; a < m.triangles.size(); ++a)
    for (Index b = a + 1; b < m.triangles.size(); ++b) {
      int shared = 0;
      for (Index u : m.triangles[a])
        for (Index v : m.triangles[b]) shared += u == v;
      const Contact c = classify_triangles(m.corners(a), m.corners(b));
      const bool ok = (shared == 0 && c == Contact::Disjoint) || (shared == 1 && c == Contact::SharedVertex) ||
                      (shared == 2 && c == Contact::SharedEdge);
      if (!ok) brute.push_back({a, b});
    }
  REQUIRE(brute.size() >= 5);
  CHECK(find_intersecting_pairs(m) == brute);
  // And the good sphere: nothing, by both.
  CHECK(find_intersecting_pairs(mesh_shape(s, 0.3)).empty());
}

TEST_CASE("find_intersecting_pairs: a flat folded pair (coplanar overlap across a shared edge)", "[surface]") {
  SurfaceMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 0.2, 0}, {3, 3, 3}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  m.tags = {1, 1, 1};
  const std::vector<FacetPair> pairs = find_intersecting_pairs(m);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0] == FacetPair{0, 1});
}
