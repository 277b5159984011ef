// The bed over the data's edge (Bathymetry::elevation_near) and the lifted bed under raised wall
// feet (coastal/seabed.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "coastal/bathymetry.hpp"
#include "coastal/seabed.hpp"

using namespace tetfront;
using namespace tetfront::coastal;

namespace {

// 8 x 2 cells of 10 centred at x = 0, 10, ..., 70 and y = 0, 10: depths 10, 20, 30, 40 at
// x = 0..30 on the south row and 5, 10, 15, 20 on the north row, no data from x = 40 on (land,
// or a dropped islet).
Bathymetry ramp_to_land() {
  Bathymetry grid;
  grid.x0 = 0.0;
  grid.y0 = 0.0;
  grid.dx = grid.dy = 10.0;
  grid.nx = 8;
  grid.ny = 2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  grid.z = {-10, -20, -30, -40, nan, nan, nan, nan, -5, -10, -15, -20, nan, nan, nan, nan};
  grid.source = "ramp";
  return grid;
}

}  // namespace

TEST_CASE("elevation_near: the data extended over its edge ring by ring, continuous", "[coastal][seabed]") {
  const Bathymetry grid = ramp_to_land();
  // Ring 1 (x = 40) takes the mean of its neighbours with data, the cells at x = 30 of both
  // rows: (-40 - 20) / 2; ring 2 (x = 50) the mean of ring 1's: the same.
  CHECK(grid.elevation_near(40.0, 0.0, 2) == Approx(-30.0));
  CHECK(grid.elevation_near(40.0, 10.0, 2) == Approx(-30.0));
  CHECK(grid.elevation_near(50.0, 5.0, 2) == Approx(-30.0));
  CHECK(std::isnan(grid.elevation_near(60.0, 0.0, 2)));  // ring 3: beyond the reach
  // Inside the data it is elevation_at.
  CHECK(grid.elevation_near(15.0, 5.0, 2) == grid.elevation_at(15.0, 5.0));
  // Continuous beyond the data's edge: across the line y = 5 at x = 45 the nearest-cell rule
  // it replaced jumped from the south row's -40 to the north row's -20.
  double largest_step = 0.0;
  for (double y = 0.0; y < 10.0; y += 0.25)
    largest_step = std::max(largest_step, std::fabs(grid.elevation_near(45.0, y + 0.25, 2) - grid.elevation_near(45.0, y, 2)));
  CHECK(largest_step < 1.0);
  for (double x = 20.0; x < 50.0; x += 0.25)
    largest_step = std::max(largest_step, std::fabs(grid.elevation_near(x + 0.25, 3.0, 2) - grid.elevation_near(x, 3.0, 2)));
  CHECK(largest_step < 1.0);
}

TEST_CASE("elevation_near: a point outside the centres' hull takes the hull's nearest point", "[coastal][seabed]") {
  const Bathymetry grid = ramp_to_land();
  CHECK(grid.elevation_near(-5.0, 5.0, 2) == Approx(grid.elevation_at(0.0, 5.0)));
  CHECK(grid.elevation_near(15.0, -7.0, 2) == Approx(grid.elevation_at(15.0, 0.0)));
  CHECK(std::isnan(grid.elevation_near(-25.0, 5.0, 2)));  // more than 2 cells out
}

TEST_CASE("Seabed: a raised foot lifts the bed around it, tapering to the bathymetry", "[coastal][seabed]") {
  Bathymetry flat;
  flat.x0 = flat.y0 = 0.0;
  flat.dx = flat.dy = 10.0;
  flat.nx = flat.ny = 11;
  flat.z.assign(flat.nx * flat.ny, -50.0);
  const auto grid = std::make_shared<const Bathymetry>(flat);
  // A foot at (20, 50) raised by 30, a taper of 1 per unit: the bed is lifted by 30 - d there.
  const Seabed bed(grid, 0.0, 2.0, {{{20.0, 50.0}}, {0}, {30.0}}, 1.0);
  CHECK(bed.z(20.0, 50.0) == Approx(-20.0));
  CHECK(bed.z(30.0, 50.0) == Approx(-30.0));
  CHECK(bed.lift(20.0, 62.0) == Approx(18.0));
  CHECK(bed.z(60.0, 50.0) == Approx(-50.0));  // beyond the reach of 30
  CHECK(bed.largest_raise() == 30.0);
  // Never above the free surface less min_depth.
  const Seabed high(grid, 0.0, 2.0, {{{20.0, 50.0}}, {0}, {60.0}}, 1.0);
  CHECK(high.z(20.0, 50.0) == Approx(-2.0));
  // A foot of loop 1 near it takes loop 0's lift, a foot of loop 0 its own raise only.
  CHECK(bed.foot_z(25.0, 50.0, 1, 0.0) == Approx(-25.0));
  CHECK(bed.foot_z(25.0, 50.0, 0, 3.0) == Approx(-47.0));
}
