#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "sizing/courant.hpp"

using namespace tetfront;

TEST_CASE("courant_spacing: dl = sqrt(g h) dt / C against hand-computed values", "[sizing]") {
  // g h = 9.81 * 10 = 98.1, sqrt = 9.90454441, dt = 2 s, C = 1: 19.80908882 m.
  CHECK(courant_spacing(1.0, 9.81, 10.0, 2.0) == Approx(19.809088823063).epsilon(1e-12));
  // g = 10, h = 2.5: sqrt(25) = 5 m/s; dt = 0.5 s, C = 0.5: 5 * 0.5 / 0.5 = 5 m.
  CHECK(courant_spacing(0.5, 10.0, 2.5, 0.5) == Approx(5.0).epsilon(1e-15));
  // g = 9.81, h = 40: sqrt(392.4) = 19.80908882; dt = 1 s, C = 4: 4.952272206 m.
  CHECK(courant_spacing(4.0, 9.81, 40.0, 1.0) == Approx(4.952272205766).epsilon(1e-12));
}

TEST_CASE("courant_spacing: deeper water gives a larger spacing (not the paper's misprint)", "[sizing]") {
  // The paper's printed dt / (C sqrt(g h)) would shrink with depth.
  CHECK(courant_spacing(1.0, 9.81, 20.0, 1.0) > courant_spacing(1.0, 9.81, 5.0, 1.0));
  CHECK(courant_spacing(1.0, 9.81, 20.0, 1.0) == Approx(2.0 * courant_spacing(1.0, 9.81, 5.0, 1.0)));
}

TEST_CASE("courant_spacing: a non-positive or non-finite parameter is an input error", "[sizing]") {
  CHECK_THROWS_AS(courant_spacing(1.0, 9.81, 0.0, 1.0), InputError);
  CHECK_THROWS_AS(courant_spacing(1.0, 9.81, -3.0, 1.0), InputError);
  CHECK_THROWS_AS(courant_spacing(0.0, 9.81, 3.0, 1.0), InputError);
  CHECK_THROWS_AS(courant_spacing(1.0, 9.81, 3.0, -1.0), InputError);
  CHECK_THROWS_AS(courant_spacing(1.0, NAN, 3.0, 1.0), InputError);
}
