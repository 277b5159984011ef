// XYZ soundings: parsing (line:column errors) and inverse-distance gridding.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <sstream>

#include <fmt/format.h>

#include "coastal/bathymetry.hpp"
#include "coastal_test_support.hpp"
#include "core/error.hpp"

using namespace tetfront;
using namespace tetfront::coastal;
using Catch::Matchers::Contains;

namespace {

// Soundings on a jittered 40 x 30 lattice of spacing 10 (deterministic LCG jitter of +-3),
// z = f(x, y), written as "x y z" with a comment and a header.
template <class F>
std::string jittered_soundings(F f) {
  std::ostringstream out;
  out << "# survey\nx y z\n";
  std::uint64_t state = 12345;
  const auto jitter = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 6.0;
  };
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i) {
      const double x = 10.0 * i + jitter(), y = 10.0 * j + jitter();
      out << fmt::format("{:.17g} {:.17g} {:.17g}\n", x, y, f(x, y));
    }
  return out.str();
}

InputError read_error(const std::filesystem::path& file) {
  try {
    read_bathymetry(file, BathymetrySign::Depth);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << file);
  throw;  // not reached
}

}  // namespace

TEST_CASE("read_bathymetry XYZ: a constant is reproduced in every gridded cell", "[coastal]") {
  const auto dir = test::scratch_dir("xyz_constant");
  const auto file = test::write_text(dir / "constant.xyz", jittered_soundings([](double, double) { return 7.5; }));
  const Bathymetry grid = read_bathymetry(file, BathymetrySign::Elevation);
  REQUIRE(grid.valid_count() > 0);
  // Automatic cell size: sqrt(box area / soundings), the mean sounding spacing (~10).
  CHECK(grid.dx == Approx(10.0).epsilon(0.05));
  CHECK(grid.dx == grid.dy);
  for (double z : grid.z)
    if (!std::isnan(z)) CHECK(z == Approx(7.5).epsilon(1e-14));
  // Every cell has soundings within reach on this dense survey.
  CHECK(grid.nodata_count() == 0);
}

TEST_CASE("read_bathymetry XYZ: a plane's error is bounded by the gradient times the search radius", "[coastal]") {
  const auto dir = test::scratch_dir("xyz_plane");
  const auto plane = [](double x, double y) { return 0.03 * x - 0.02 * y + 5.0; };
  const Bathymetry grid = read_bathymetry(test::write_text(dir / "plane.csv", jittered_soundings(plane)),
                                          BathymetrySign::Elevation, 5.0);
  CHECK(grid.dx == 5.0);
  const double gradient = std::hypot(0.03, 0.02);
  double worst = 0.0, interior_sum = 0.0;
  std::size_t interior = 0;
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const double z = grid.at(i, j);
      if (std::isnan(z)) continue;
      const plan::Vec2 c = grid.centre(i, j);
      const double error = std::fabs(z - plane(c.x, c.y));
      worst = std::max(worst, error);
      if (c.x > 30 && c.x < 360 && c.y > 30 && c.y < 260) interior_sum += error, ++interior;
    }
  // A convex combination of soundings within 3 cells: never off by more than |grad| * 3 cells.
  CHECK(worst <= gradient * 3.0 * grid.dx);
  // Surrounded by soundings, the error is much smaller (about a tenth of that).
  REQUIRE(interior > 0);
  CHECK(interior_sum / static_cast<double>(interior) < 0.3 * gradient * grid.dx);
}

TEST_CASE("read_bathymetry XYZ: soundings on cell centres are kept exactly; cells out of reach are NODATA", "[coastal]") {
  const auto dir = test::scratch_dir("xyz_reach");
  std::string text;
  // Two clusters of soundings on the 1-cell lattice, 20 cells apart; commas and a trailing comment.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      text += fmt::format("{},{},{}  # west\n", i, j, i + 3 * j);
      text += fmt::format("{},{},{}\n", 20 + i, j, 100 + i + 3 * j);
    }
  const Bathymetry grid = read_bathymetry(test::write_text(dir / "clusters.txt", text), BathymetrySign::Depth, 1.0);
  REQUIRE(grid.nx == 23);
  REQUIRE(grid.ny == 3);
  CHECK(grid.x0 == 0.0);
  CHECK(grid.at(2, 1) == -5.0);     // depth 5 on the centre (2, 1): elevation -5
  CHECK(grid.at(21, 2) == -107.0);
  CHECK_FALSE(std::isnan(grid.at(5, 1)));  // 3 cells east of the west cluster: in reach
  CHECK(std::isnan(grid.at(6, 1)));         // 4 cells: out of reach
  CHECK(std::isnan(grid.at(11, 0)));
  CHECK_FALSE(std::isnan(grid.at(17, 0)));
}

TEST_CASE("read_bathymetry XYZ: errors carry line and column", "[coastal]") {
  const auto dir = test::scratch_dir("xyz_errors");
  SECTION("a bad number") {
    const InputError e = read_error(test::write_text(dir / "bad.xyz", "0 0 1\n1 0 1\n# note\n2 1.5.3 1\n"));
    CHECK(e.where().line == 4);
    CHECK(e.where().column == 3);
    CHECK_THAT(e.message(), Contains("1.5.3"));
  }
  SECTION("a word in place of a number") {
    const InputError e = read_error(test::write_text(dir / "word.xyz", "0 0 1\n1 0 deep\n"));
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 5);
    CHECK_THAT(e.message(), Contains("deep"));
  }
  SECTION("NaN and infinity") {
    const InputError nan = read_error(test::write_text(dir / "nan.xyz", "0 0 1\n1 0 nan\n"));
    CHECK(nan.where().line == 2);
    CHECK(nan.where().column == 5);
    CHECK_THAT(nan.message(), Contains("finite"));
    const InputError inf = read_error(test::write_text(dir / "inf.xyz", "0 0 1\n-inf 0 1\n"));
    CHECK(inf.where().line == 2);
    CHECK(inf.where().column == 1);
  }
  SECTION("a wrong field count") {
    const InputError e = read_error(test::write_text(dir / "four.xyz", "0 0 1\n1 0 1 9\n"));
    CHECK(e.where().line == 2);
    CHECK(e.where().column == 7);
  }
  SECTION("fewer than 3 soundings") {
    const InputError e = read_error(test::write_text(dir / "two.xyz", "0 0 1\n1 0 1\n"));
    CHECK_THAT(e.message(), Contains("at least 3"));
    CHECK(e.where().file == (dir / "two.xyz").string());
  }
  SECTION("all soundings at one point") {
    CHECK_THROWS_WITH(read_bathymetry(test::write_text(dir / "one.xyz", "1 1 1\n1 1 2\n1 1 3\n"), BathymetrySign::Depth),
                      Contains("same point"));
  }
  SECTION("a cell size that makes too many cells") {
    CHECK_THROWS_WITH(read_bathymetry(test::write_text(dir / "big.xyz", "0 0 1\n1e6 0 1\n0 1e6 1\n"), BathymetrySign::Depth, 1.0),
                      Contains("larger XYZ cell size"));
  }
}
