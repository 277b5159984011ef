// chebyshev_centre (closure's Steiner point search): the deepest point inside a set of
// half-spaces, against cases whose answer is known in closed form.
#include <catch2/catch.hpp>

#include "front/detail/chebyshev.hpp"

using namespace tetfront;
using namespace tetfront::front_detail;

namespace {

Box3 box_of(Vec3 lo, Vec3 hi) {
  Box3 b;
  b.add(lo);
  b.add(hi);
  return b;
}

}  // namespace

TEST_CASE("chebyshev_centre: the unit cube's faces give its centre at depth 1/2", "[front][closure]") {
  const std::vector<Vec3> normals{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const std::vector<double> offsets{1, 0, 1, 0, 1, 0};
  const Chebyshev c = chebyshev_centre(normals, offsets, box_of({-2, -2, -2}, {3, 3, 3}));
  CHECK(c.depth == Approx(0.5));
  CHECK(c.centre.x == Approx(0.5));
  CHECK(c.centre.y == Approx(0.5));
  CHECK(c.centre.z == Approx(0.5));
}

TEST_CASE("chebyshev_centre: a thin slab is limited by its thickness, a tetrahedron by its inradius",
          "[front][closure]") {
  // 0 <= z <= 0.2: depth 0.1 at z = 0.1, wherever x and y are in the box.
  const Chebyshev slab = chebyshev_centre({{0, 0, 1}, {0, 0, -1}}, {0.2, 0.0}, box_of({0, 0, -1}, {1, 1, 1}));
  CHECK(slab.depth == Approx(0.1));
  CHECK(slab.centre.z == Approx(0.1));
  // The corner tetrahedron x, y, z >= 0, x + y + z <= 1: inradius 1 / (3 + sqrt 3), centre on
  // the diagonal at that distance from each coordinate plane.
  const double s3 = std::sqrt(3.0), r = 1.0 / (3.0 + s3);
  const Chebyshev tet = chebyshev_centre({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {1 / s3, 1 / s3, 1 / s3}},
                                         {0, 0, 0, 1 / s3}, box_of({-1, -1, -1}, {2, 2, 2}));
  CHECK(tet.depth == Approx(r));
  CHECK(tet.centre.x == Approx(r));
  CHECK(tet.centre.y == Approx(r));
  CHECK(tet.centre.z == Approx(r));
}

TEST_CASE("chebyshev_centre: half-spaces with no common point give a negative depth", "[front][closure]") {
  // x <= 0 and x >= 1: the best point is at x = 1/2, half a unit outside both.
  const Chebyshev c = chebyshev_centre({{1, 0, 0}, {-1, 0, 0}}, {0.0, -1.0}, box_of({-3, -3, -3}, {3, 3, 3}));
  CHECK(c.depth == Approx(-0.5));
  CHECK(c.centre.x == Approx(0.5));
}
