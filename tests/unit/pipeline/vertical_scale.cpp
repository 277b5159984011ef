// The vertical stretch is exact: a power of two, so coordinates come back bit for bit and
// orientations decided in the stretched space hold in true coordinates.
#include <catch2/catch.hpp>

#include <random>

#include "geom/predicates.hpp"
#include "pipeline/vertical_scale.hpp"

using namespace tetfront;

TEST_CASE("exact_vertical_scale: the nearest power of two in log scale", "[pipeline]") {
  CHECK(exact_vertical_scale(1.0) == 1.0);
  CHECK(exact_vertical_scale(8.0) == 8.0);
  CHECK(exact_vertical_scale(5.0) == 4.0);     // log2 5 = 2.32
  CHECK(exact_vertical_scale(6.0) == 8.0);     // log2 6 = 2.58
  CHECK(exact_vertical_scale(1000.0) == 1024.0);
  CHECK(exact_vertical_scale(0.3) == 0.25);
}

TEST_CASE("stretch_z: there and back is the identity, and orientation is kept", "[pipeline]") {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-1e4, 1e4);
  for (double scale : {8.0, 1024.0, 0.25}) {
    for (int k = 0; k < 10000; ++k) {
      const Vec3 p{coordinate(random), coordinate(random), coordinate(random) * 1e-3};
      const Vec3 back = stretch_z(stretch_z(p, scale), 1.0 / scale);
      REQUIRE(back == p);
    }
    // A nearly flat tet: the sign of its exact orientation does not change.
    for (int k = 0; k < 1000; ++k) {
      const Vec3 a{coordinate(random), coordinate(random), 0.0}, b{coordinate(random), coordinate(random), 0.0},
          c{coordinate(random), coordinate(random), 0.0};
      const Vec3 d{coordinate(random), coordinate(random), coordinate(random) * 1e-12};
      REQUIRE(orient3d(a, b, c, d) ==
              orient3d(stretch_z(a, scale), stretch_z(b, scale), stretch_z(c, scale), stretch_z(d, scale)));
    }
  }
}
