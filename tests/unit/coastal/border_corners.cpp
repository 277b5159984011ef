// Sharp corners where the traced shoreline meets the grid border: cut into two corners of
// 90 + theta / 2 deg where the wedge of water is one cell wide; the rings stay simple; corners
// that are not sharp, and corners that another ring is too close to, are left alone.
#include <catch2/catch.hpp>

#include <cmath>

#include "coastal/detail/border_corners.hpp"
#include "coastal/shoreline.hpp"
#include "coastal_test_support.hpp"

#ifdef TETFRONT_HAVE_PLAN
#include "core/stage_report.hpp"
#include "plan/arrange.hpp"
#include "plan/mesh_plan.hpp"
#endif

using namespace tetfront;
using plan::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 60 x 30 grid of 10 m cells whose water is the wedge south-east of a shore line rising at
// `angle_deg` from the point (100, 0) on the south border: the shore meets the border (the row
// of centres y = 0) at that angle on the water side.
coastal::Bathymetry wedge_grid(double angle_deg) {
  coastal::Bathymetry grid;
  grid.dx = grid.dy = 10.0;
  grid.nx = 60;
  grid.ny = 30;
  grid.source = "wedge";
  const double slope = std::tan(angle_deg * kPi / 180.0);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const Vec2 c = grid.centre(i, j);
      grid.z.push_back(c.y - slope * (c.x - 100.0) + 0.37);  // elevation: water below the line
    }
  return grid;
}

double area(const plan::Ring& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.points.size(); ++k)
    twice += plan::cross(ring.points[k], ring.points[(k + 1) % ring.points.size()]);
  return 0.5 * twice;
}

double sharpest_border_corner(const plan::Ring& ring, Tag open) {
  double sharpest = 180.0;
  const std::size_t n = ring.points.size();
  for (std::size_t k = 0; k < n; ++k)
    if ((ring.segment_tags[(k + n - 1) % n] == open) != (ring.segment_tags[k] == open))
      sharpest = std::min(sharpest, coastal::detail::water_side_angle_deg(ring, k));
  return sharpest;
}

}  // namespace

TEST_CASE("water_side_angle_deg: the angle on the left of a ring at a vertex", "[coastal]") {
  plan::Ring square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {1, 1, 1, 1}};
  for (std::size_t k = 0; k < 4; ++k) CHECK(coastal::detail::water_side_angle_deg(square, k) == Approx(90.0));
  plan::Ring notch{{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}}, {1, 1, 1, 1, 1}};
  CHECK(coastal::detail::water_side_angle_deg(notch, 2) == Approx(270.0));  // reflex
  plan::Ring thin{{{0, 0}, {10, 0}, {0, 1}}, {1, 1, 1}};
  CHECK(coastal::detail::water_side_angle_deg(thin, 1) == Approx(std::atan(0.1) * 180.0 / kPi));
}

TEST_CASE("shoreline: a shore meeting the grid border at 14 deg is cut to two corners of 97 deg", "[coastal]") {
  const coastal::Bathymetry grid = wedge_grid(14.0);
  coastal::ShorelineReport report;
  const coastal::Outline outline = coastal::shoreline_from_bathymetry(grid, 0.0, 0.0, 0.5, "land", "open", &report);
  REQUIRE(outline.rings.size() == 1);
  const plan::Ring& ring = outline.rings[0];
  Tag open = 0;
  for (const auto& [id, name] : outline.tag_names)
    if (name == "open") open = id;
  INFO("sharpest before " << report.sharpest_border_corner_before_deg);
  // The contour crosses the border's lattice edges a little off the line; the corner is sharp.
  CHECK(report.sharpest_border_corner_before_deg < 20.0);
  CHECK(report.border_corners == 2);  // the sharp one, and the 76 deg one at the east border
  CHECK(report.border_corners_cut == 1);
  CHECK(report.border_corners_left_sharp == 0);
  CHECK(report.sharpest_border_corner_deg == Approx(90.0 - 14.0));  // now the east corner
  CHECK(sharpest_border_corner(ring, open) == Approx(report.sharpest_border_corner_deg));
  std::size_t at_97 = 0;
  for (std::size_t k = 0; k < ring.points.size(); ++k)
    at_97 += std::fabs(coastal::detail::water_side_angle_deg(ring, k) - 97.0) < 0.01;
  CHECK(at_97 == 2);
  CHECK(coastal::test::count_bad_contacts(outline.rings) == 0);
  // The water removed is the wedge's tip up to one cell wide: c^2 sin(theta) / 2 with
  // c = 10 / (2 sin 7 deg) = 41 m, about 200 m^2 of the wedge's ~29,700 (the contour of a
  // linear field is exact: the wedge from x = 100 + 0.37 / s to the east border at x = 590).
  const double s = std::tan(14.0 * kPi / 180.0);
  const double wedge = 0.5 * (490.0 - 0.37 / s) * (490.0 * s - 0.37);
  const double tip = 0.5 * std::pow(10.0 / (2.0 * std::sin(7.0 * kPi / 180.0)), 2) * std::sin(14.0 * kPi / 180.0);
  CHECK(area(ring) == Approx(wedge - tip).epsilon(0.002));
#ifdef TETFRONT_HAVE_PLAN
  // The plan mesh of the cut wedge keeps its angles (before: the corner's ~14 deg).
  StageReport plan_report;
  const plan::PlanDomain domain = plan::arrange_rings(outline.rings, outline.tag_names, outline.source);
  const plan::PlanMesh mesh = plan::mesh_plan(domain, [](Vec2) { return 15.0; }, plan::PlanMeshOptions{}, plan_report);
  double min_angle = 0.0;
  for (const auto& [key, value] : plan_report.figures)
    if (key == "min angle deg") min_angle = value;
  CHECK(min_angle >= 25.0);
#endif
}

TEST_CASE("cut_sharp_border_corners: corners of 30 deg and more, and non-border corners, stay", "[coastal]") {
  // A triangle of water: open along the south, shore elsewhere; the west corner is 35 deg.
  const double t35 = std::tan(35.0 * kPi / 180.0);
  std::vector<plan::Ring> rings{{{{0, 0}, {100, 0}, {100, 100 * t35}}, {2, 1, 1}}};
  const auto before = rings;
  const coastal::detail::BorderCornerReport report = coastal::detail::cut_sharp_border_corners(rings, 2, 10.0);
  CHECK(report.corners == 2);
  CHECK(report.cut == 0);
  CHECK(report.sharpest_before_deg == Approx(35.0));
  CHECK(rings[0].points == before[0].points);
  // The same triangle all shore: its 35 deg corner is no border corner, nothing is counted.
  std::vector<plan::Ring> shore{{{{0, 0}, {100, 0}, {100, 100 * t35}}, {1, 1, 1}}};
  CHECK(coastal::detail::cut_sharp_border_corners(shore, 2, 10.0).corners == 0);
}

TEST_CASE("cut_sharp_border_corners: the cut's size, its tags, and an island in the way", "[coastal]") {
  // Water wedge of 10 deg at the origin: open along the south (tag 2), shore (tag 1) back.
  const double t10 = std::tan(10.0 * kPi / 180.0);
  const plan::Ring wedge{{{0, 0}, {400, 0}, {400, 400 * t10}}, {2, 1, 1}};
  std::vector<plan::Ring> rings{wedge};
  const auto report = coastal::detail::cut_sharp_border_corners(rings, 2, 10.0);
  REQUIRE(report.cut == 1);
  const plan::Ring& cut = rings[0];
  REQUIRE(cut.points.size() == 4);
  // c = 10 / (2 sin 5 deg) = 57.37 along each segment; the chord is 10 long and is shore.
  const double c = 10.0 / (2.0 * std::sin(5.0 * kPi / 180.0));
  const Vec2 q_in = cut.points[0], q_out = cut.points[1];
  CHECK(std::hypot(q_in.x, q_in.y) == Approx(c));
  CHECK(std::hypot(q_out.x, q_out.y) == Approx(c));
  CHECK(std::hypot(q_out.x - q_in.x, q_out.y - q_in.y) == Approx(10.0));
  CHECK(cut.segment_tags == std::vector<Tag>{1, 2, 1, 1});
  CHECK(coastal::detail::water_side_angle_deg(cut, 0) == Approx(95.0));
  CHECK(coastal::detail::water_side_angle_deg(cut, 1) == Approx(95.0));
  CHECK(report.sharpest_after_deg == Approx(90.0));  // the east corner, between border and shore

  // An islet whose vertex lies in the tip to be cut: nothing is cut, the corner is counted.
  std::vector<plan::Ring> blocked{wedge, {{{30, 1}, {30, 3}, {32, 2}}, {1, 1, 1}}};
  const auto kept = coastal::detail::cut_sharp_border_corners(blocked, 2, 10.0);
  CHECK(kept.cut == 0);
  CHECK(kept.left_sharp == 1);
  CHECK(blocked[0].points == wedge.points);
}
