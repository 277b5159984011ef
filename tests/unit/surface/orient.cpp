#include "surface/orient.hpp"

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "geom/predicates.hpp"
#include "mesh/adjacency.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

namespace {

// Every edge traversed once in each direction: the orientation is consistent.
bool consistently_oriented(const SurfaceMesh& m) {
  std::vector<std::pair<Index, Index>> directed;
  for (const TriangleIds& f : m.triangles)
    for (int i = 0; i < 3; ++i) directed.push_back({f[i], f[(i + 1) % 3]});
  std::sort(directed.begin(), directed.end());
  return std::adjacent_find(directed.begin(), directed.end()) == directed.end();
}

}  // namespace

TEST_CASE("order_surface: an inside-out cube is turned outward", "[surface]") {
  const OrderedSurface o = order_surface(test::flipped(test::cube({0, 0, 0}, 2.0)));
  REQUIRE(o.shells.size() == 1);
  CHECK(o.shells[0].kind == ShellKind::Outer);
  CHECK(o.shells[0].genus == 0);
  CHECK(o.shells[0].nesting_depth == 0);
  CHECK(o.facets_flipped == 12);
  CHECK(enclosed_volume(o) == Approx(8.0));
  CHECK(enclosed_volume(o.mesh) == Approx(8.0));
}

TEST_CASE("order_surface: randomly flipped facets are made consistent", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  for (Index t : {1u, 4u, 5u, 9u}) std::swap(m.triangles[t][0], m.triangles[t][1]);
  const OrderedSurface o = order_surface(m);
  CHECK(consistently_oriented(o.mesh));
  CHECK(o.facets_flipped == 4);
  CHECK(enclosed_volume(o) == Approx(1.0));
}

TEST_CASE("order_surface: nested cubes alternate outer, cavity, body in the cavity", "[surface]") {
  // Outer 3^3 (inside out), a 2^3 cavity given outward, a 1^3 body inside the cavity.
  SurfaceMesh m = test::concatenate(test::flipped(test::cube({0, 0, 0}, 3.0, 1)), test::cube({0.5, 0.5, 0.5}, 2.0, 2));
  m = test::concatenate(m, test::cube({1, 1, 1}, 1.0, 3));
  const OrderedSurface o = order_surface(m);
  REQUIRE(o.shells.size() == 3);
  CHECK(o.shells[0].nesting_depth == 0);
  CHECK(o.shells[1].nesting_depth == 1);
  CHECK(o.shells[2].nesting_depth == 2);
  CHECK(o.shells[0].kind == ShellKind::Outer);
  CHECK(o.shells[1].kind == ShellKind::Inner);
  CHECK(o.shells[2].kind == ShellKind::Outer);
  CHECK(o.shells[1].enclosing_shell == 0);
  CHECK(o.shells[2].enclosing_shell == 1);
  CHECK(o.shells[1].signed_volume == Approx(-8.0));
  CHECK(enclosed_volume(o) == Approx(27.0 - 8.0 + 1.0));
  CHECK(enclosed_volume(o.mesh) == Approx(20.0));
  CHECK(consistently_oriented(o.mesh));
}

TEST_CASE("order_surface: disjoint bodies are both outer, whatever the bounding boxes say", "[surface]") {
  // The second cube sits inside the first one's bounding box only partly: disjoint.
  const SurfaceMesh m = test::concatenate(test::cube({0, 0, 0}, 1.0), test::flipped(test::cube({2, 0, 0}, 1.0)));
  const OrderedSurface o = order_surface(m);
  REQUIRE(o.shells.size() == 2);
  for (const ShellInfo& s : o.shells) {
    CHECK(s.kind == ShellKind::Outer);
    CHECK(s.signed_volume == Approx(1.0));
  }
}

TEST_CASE("order_surface: a torus has genus 1 and its volume", "[surface]") {
  const SurfaceMesh t = test::flipped(test::torus(1.0, 0.35, 64, 32));
  const OrderedSurface o = order_surface(t);
  REQUIRE(o.shells.size() == 1);
  CHECK(o.shells[0].genus == 1);
  CHECK(o.shells[0].signed_volume > 0.0);
  CHECK(o.shells[0].point_count == 64 * 32);
}

TEST_CASE("order_surface: a Klein bottle is not orientable", "[surface]") {
  CHECK_THROWS_WITH(order_surface(test::torus(1.0, 0.35, 16, 8, true)), Catch::Contains("not orientable"));
}

TEST_CASE("order_surface: an open surface is refused", "[surface]") {
  SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  m.triangles.pop_back();
  m.tags.pop_back();
  CHECK_THROWS_AS(order_surface(m), InputError);
}

TEST_CASE("point_inside_shell: exact on points near the faces and on rays through edges", "[surface]") {
  const SurfaceMesh m = test::cube({0, 0, 0}, 1.0);
  std::vector<Index> all(m.triangles.size());
  for (Index t = 0; t < all.size(); ++t) all[t] = t;
  CHECK(point_inside_shell(m, all, {0.5, 0.5, 0.5}));
  CHECK(point_inside_shell(m, all, {1e-300, 0.5, 0.5}));
  CHECK_FALSE(point_inside_shell(m, all, {-1e-300, 0.5, 0.5}));
  CHECK_FALSE(point_inside_shell(m, all, {std::nextafter(1.0, 2.0), 0.5, 0.5}));
  CHECK(point_inside_shell(m, all, {std::nextafter(1.0, 0.0), std::nextafter(1.0, 0.0), 0.5}));
  CHECK_THROWS_AS(point_inside_shell(m, all, {1.0, 0.5, 0.5}), InputError);
}

TEST_CASE("order_surface: exact nesting far from the origin (UTM-like coordinates)", "[surface]") {
  // A 1 m cavity 1 mm inside a 3 m cube's wall, at x = 500 km, y = 6000 km.
  const Vec3 o{500000.0, 6000000.0, 10.0};
  const SurfaceMesh m = test::concatenate(test::cube(o, 3.0), test::cube(o + Vec3{0.001, 1, 1}, 1.0));
  const OrderedSurface r = order_surface(m);
  REQUIRE(r.shells.size() == 2);
  CHECK(r.shells[1].kind == ShellKind::Inner);
  CHECK(enclosed_volume(r) == Approx(26.0));
}
