// The defective-surface corpus (tests/data/surface/*.off, each described in its header
// comment): every defect gets its own error naming the right element.
#include <catch2/catch.hpp>

#ifdef TETFRONT_HAVE_IO

#include "core/error.hpp"
#include "io/read_surface.hpp"
#include "surface/check.hpp"
#include "surface/weld.hpp"

using namespace tetfront;

namespace {

SurfaceMesh load(const std::string& name) {
  WeldReport weld;
  return weld_surface(read_surface(std::string(TETFRONT_TEST_DATA) + "/surface/" + name), 0.0, weld);
}

struct Caught {
  std::string what;
  std::int64_t element = -1;
};

Caught check_error(const SurfaceMesh& m) {
  try {
    check_surface(m);
  } catch (const InputError& e) {
    return {e.what(), e.where().element_id.value_or(-1)};
  }
  FAIL("check_surface found nothing");
  return {};
}

}  // namespace

TEST_CASE("defects: hole.off is an open surface naming a facet on the hole", "[surface][defects]") {
  const SurfaceMesh m = load("hole.off");
  const Caught c = check_error(m);
  CHECK_THAT(c.what, Catch::Contains("3 open edges"));
  CHECK_THAT(c.what, Catch::Contains("(1, 0, 1)"));  // a coordinate of the hole
  // The cube's facet (0 5 4) is missing; the first open edge, 0-4, belongs to facet 7 of the
  // file, (0 4 6).
  CHECK(c.element == 7);
}

TEST_CASE("defects: nonmanifold_edge.off names the edge shared by four facets", "[surface][defects]") {
  const SurfaceMesh m = load("nonmanifold_edge.off");
  const Caught c = check_error(m);
  CHECK_THAT(c.what, Catch::Contains("1 non-manifold edges"));
  CHECK_THAT(c.what, Catch::Contains("(1, 1, 0)"));
  const TriangleIds& f = m.triangles[static_cast<std::size_t>(c.element)];
  CHECK(((f[0] == 3 || f[1] == 3 || f[2] == 3) && (f[0] == 7 || f[1] == 7 || f[2] == 7)));
}

TEST_CASE("defects: nonmanifold_vertex.off names the shared corner", "[surface][defects]") {
  const SurfaceMesh m = load("nonmanifold_vertex.off");
  const Caught c = check_error(m);
  CHECK_THAT(c.what, Catch::Contains("1 non-manifold vertices"));
  CHECK(c.element == 7);
  CHECK(m.points[7] == Vec3{1, 1, 1});
}

TEST_CASE("defects: zero_area.off names facet 13", "[surface][defects]") {
  const Caught c = check_error(load("zero_area.off"));
  CHECK_THAT(c.what, Catch::Contains("1 zero-area facets"));
  CHECK(c.element == 13);
}

TEST_CASE("defects: self_intersection.off names a bottom facet", "[surface][defects]") {
  const Caught c = check_error(load("self_intersection.off"));
  CHECK_THAT(c.what, Catch::Contains("intersects itself"));
  CHECK((c.element == 0 || c.element == 1));
}

TEST_CASE("defects: crossing_shells.off says which shells cross", "[surface][defects]") {
  const Caught c = check_error(load("crossing_shells.off"));
  CHECK_THAT(c.what, Catch::Contains("the shell of facet 0 crosses the shell of facet 12"));
  CHECK(c.element < 12);
}

#endif
