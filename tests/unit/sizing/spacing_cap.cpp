// The raster spacing cap and its gradation limiter: the bound holds after limiting, values only
// decrease, the result is the brute-force min over the raster of s(q) + g d(p, q) (d the
// chamfer metric), fields already graded stay as they are, and the cost is linear.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/error.hpp"
#include "sizing/spacing_cap.hpp"

using namespace tetfront;

namespace {

std::vector<double> random_field(std::size_t nx, std::size_t ny, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(lo, hi);
  std::vector<double> v(nx * ny);
  for (double& x : v) x = value(rng);
  return v;
}

// The 8-neighbour chamfer distance between raster points a cell offset (a, b) apart.
double chamfer(std::size_t a, std::size_t b, double dx, double dy) {
  const double diagonal = std::hypot(dx, dy);
  return a >= b ? static_cast<double>(b) * diagonal + static_cast<double>(a - b) * dx
                : static_cast<double>(a) * diagonal + static_cast<double>(b - a) * dy;
}

std::size_t gap(std::size_t a, std::size_t b) { return a > b ? a - b : b - a; }

}  // namespace

TEST_CASE("limit_gradation: equals the brute-force min of s(q) + g d(p, q) on a random field", "[sizing]") {
  const std::size_t nx = 23, ny = 17;
  const double dx = 2.0, dy = 3.0, g = 0.3;
  const std::vector<double> original = random_field(nx, ny, 1.0, 40.0, 7);
  std::vector<double> limited = original;
  limit_gradation(limited, nx, ny, dx, dy, g);
  std::size_t lowered = 0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      double expected = original[j * nx + i];
      for (std::size_t q = 0; q < ny; ++q)
        for (std::size_t p = 0; p < nx; ++p)
          expected = std::min(expected, original[q * nx + p] + g * chamfer(gap(i, p), gap(j, q), dx, dy));
      INFO("point " << i << ", " << j);
      CHECK(limited[j * nx + i] == Approx(expected).epsilon(1e-12));
      CHECK(limited[j * nx + i] <= original[j * nx + i]);  // values only decrease
      lowered += limited[j * nx + i] < original[j * nx + i];
    }
  CHECK(lowered > nx * ny / 2);  // a random field is far from graded: the test limits something
}

TEST_CASE("limit_gradation: the gradient bound holds between neighbours and between any two points",
          "[sizing]") {
  const std::size_t nx = 60, ny = 45;
  const double dx = 1.5, dy = 1.5, g = 0.2;
  std::vector<double> v = random_field(nx, ny, 0.5, 100.0, 11);
  limit_gradation(v, nx, ny, dx, dy, g);
  const auto s = [&](std::size_t i, std::size_t j) { return v[j * nx + i]; };
  double worst_neighbour = 0.0, worst_any = 0.0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      if (i + 1 < nx) worst_neighbour = std::max(worst_neighbour, std::fabs(s(i + 1, j) - s(i, j)) / dx);
      if (j + 1 < ny) worst_neighbour = std::max(worst_neighbour, std::fabs(s(i, j + 1) - s(i, j)) / dy);
      if (i + 1 < nx && j + 1 < ny)
        worst_neighbour = std::max(worst_neighbour, std::fabs(s(i + 1, j + 1) - s(i, j)) / std::hypot(dx, dy));
      // Against every point of a few rows (all pairs would be 7M): the chamfer excess bound.
      if (j % 11 == 0)
        for (std::size_t q = 0; q < ny; ++q)
          for (std::size_t p = 0; p < nx; ++p)
            if (p != i || q != j) {
              const double d = std::hypot(dx * static_cast<double>(gap(i, p)), dy * static_cast<double>(gap(j, q)));
              worst_any = std::max(worst_any, std::fabs(s(p, q) - s(i, j)) / d);
            }
    }
  CHECK(worst_neighbour <= g * (1.0 + 1e-12));
  CHECK(worst_neighbour > 0.9 * g);  // the bound is active somewhere
  CHECK(worst_any <= g * 1.0824 * (1.0 + 1e-9));
}

TEST_CASE("limit_gradation: exact on a constant field and on a field already graded", "[sizing]") {
  const std::size_t nx = 31, ny = 19;
  std::vector<double> constant(nx * ny, 12.5);
  limit_gradation(constant, nx, ny, 4.0, 2.0, 0.3);
  CHECK(std::all_of(constant.begin(), constant.end(), [](double v) { return v == 12.5; }));

  // A cone of slope g / 2 around a point: graded already, kept bit for bit.
  std::vector<double> cone(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i)
      cone[j * nx + i] = 3.0 + 0.15 * std::hypot(4.0 * (static_cast<double>(i) - 9.0), 2.0 * (static_cast<double>(j) - 7.0));
  std::vector<double> limited = cone;
  limit_gradation(limited, nx, ny, 4.0, 2.0, 0.3);
  CHECK(limited == cone);

  // g = 0 makes every value the global minimum.
  std::vector<double> flat = random_field(nx, ny, 2.0, 9.0, 3);
  const double lowest = *std::min_element(flat.begin(), flat.end());
  limit_gradation(flat, nx, ny, 1.0, 1.0, 0.0);
  CHECK(std::all_of(flat.begin(), flat.end(), [lowest](double v) { return v == lowest; }));
}

TEST_CASE("limit_gradation: one small value pulls a cone of slope g into a large field", "[sizing]") {
  const std::size_t n = 41;
  std::vector<double> v(n * n, 100.0);
  v[20 * n + 20] = 2.0;
  limit_gradation(v, n, n, 1.0, 1.0, 0.5);
  CHECK(v[20 * n + 20] == 2.0);
  CHECK(v[20 * n + 30] == Approx(2.0 + 0.5 * 10.0));             // along an axis
  CHECK(v[30 * n + 30] == Approx(2.0 + 0.5 * 10.0 * std::sqrt(2.0)));  // along a diagonal
  CHECK(v[0] == Approx(2.0 + 0.5 * 20.0 * std::sqrt(2.0)));
}

TEST_CASE("limit_gradation: linear cost, a 1000 x 1000 raster in a fraction of a second", "[sizing][perf]") {
  const std::size_t n = 1000;
  std::vector<double> v = random_field(n, n, 1.0, 50.0, 5);
  const auto start = std::chrono::steady_clock::now();
  limit_gradation(v, n, n, 10.0, 10.0, 0.3);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("1000 x 1000 in " << seconds << " s");
  // Two sweeps of 4 neighbours each; the bound is for Release builds (Debug is ~10x slower).
#ifdef NDEBUG
  CHECK(seconds < 0.2);
#else
  CHECK(seconds < 2.0);
#endif
  for (std::size_t k = 1; k < n; ++k) CHECK(std::fabs(v[k] - v[k - 1]) <= 0.3 * 10.0 * (1.0 + 1e-12));
}

TEST_CASE("SpacingCap: bilinear between raster points, clamped outside, checked inputs", "[sizing]") {
  // Values 1, 2 on the south row and 3, 5 on the north row of a 2 x 2 raster at (10, 20), 4 x 2.
  const SpacingCap cap(10.0, 20.0, 4.0, 2.0, 2, 2, {1.0, 2.0, 3.0, 5.0});
  CHECK(cap.at(10.0, 20.0) == 1.0);
  CHECK(cap.at(14.0, 22.0) == 5.0);
  CHECK(cap.at(12.0, 20.0) == Approx(1.5));
  CHECK(cap.at(12.0, 21.0) == Approx(0.5 * (1.5 + 4.0)));
  CHECK(cap.at(-100.0, 20.0) == 1.0);   // west of the box: the border value
  CHECK(cap.at(100.0, 100.0) == 5.0);   // north-east of it
  CHECK(cap.minimum() == 1.0);
  CHECK(cap.maximum() == 5.0);
  const SpacingCap single(0.0, 0.0, 1.0, 1.0, 1, 1, {7.0});
  CHECK(single.at(3.0, -4.0) == 7.0);

  CHECK_THROWS_AS(SpacingCap(0.0, 0.0, 1.0, 1.0, 2, 2, {1.0, 2.0, 3.0}), InternalError);
  CHECK_THROWS_AS(SpacingCap(0.0, 0.0, 1.0, 1.0, 2, 1, {1.0, 0.0}), InternalError);
  CHECK_THROWS_AS(SpacingCap(0.0, 0.0, 0.0, 1.0, 1, 1, {1.0}), InternalError);
  std::vector<double> v{1.0, 2.0};
  CHECK_THROWS_AS(limit_gradation(v, 2, 1, 1.0, 1.0, -0.1), InternalError);
  CHECK_THROWS_AS(limit_gradation(v, 3, 1, 1.0, 1.0, 0.1), InternalError);
}
