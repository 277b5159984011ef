#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.hpp"
#include "plan/detail/triangle_2d.hpp"
#include "plan/discretize.hpp"
#include "plan_cases.hpp"

using namespace tetfront;
using namespace tetfront::plan;

namespace {

double distance_to_ring(Vec2 x, const Ring& ring) {
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < ring.points.size(); ++i)
    best = std::min(best, detail::distance_to_segment(x, ring.points[i], ring.points[(i + 1) % ring.points.size()]));
  return best;
}

bool has_node(const DiscreteRing& d, Vec2 p) { return std::find(d.points.begin(), d.points.end(), p) != d.points.end(); }

}  // namespace

TEST_CASE("discretize_ring: corners kept, straight sides split evenly", "[plan]") {
  // An L: six right-angle corners.
  const Ring ring = test::ring_of({{0, 0}, {1000, 0}, {1000, 400}, {400, 400}, {400, 1000}, {0, 1000}});
  const DiscreteRing d = discretize_ring(ring, test::uniform_spacing(50.0), DiscretizeOptions{});
  for (Vec2 corner : ring.points) CHECK(has_node(d, corner));
  // Perimeter 4000 at spacing 50: 80 edges, each exactly 50 long (up to rounding).
  CHECK(d.points.size() == 80);
  for (std::size_t k = 0; k < d.points.size(); ++k)
    CHECK(detail::distance(d.points[k], d.points[(k + 1) % d.points.size()]) == Approx(50.0).epsilon(1e-9));
  CHECK(std::count_if(d.input_vertex.begin(), d.input_vertex.end(), [](std::size_t v) { return v != kNotAnInputVertex; }) == 6);
}

TEST_CASE("discretize_ring: tag changes are corners, even on a straight line", "[plan]") {
  Ring ring = test::ring_of({{0, 0}, {333, 0}, {1000, 0}, {1000, 1000}, {0, 1000}});
  ring.segment_tags = {1, 2, 1, 1, 1};
  const DiscreteRing d = discretize_ring(ring, test::uniform_spacing(100.0), DiscretizeOptions{});
  CHECK(has_node(d, {333, 0}));
  // Every edge carries the tag of the input segment it lies on.
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    const Vec2 mid = 0.5 * (d.points[k] + d.points[(k + 1) % d.points.size()]);
    const Tag expected = (mid.y == 0.0 && mid.x > 333.0) ? 2 : 1;
    CHECK(d.segment_tags[k] == expected);
  }
}

TEST_CASE("discretize_ring: smooth vertices are not kept, nodes stay on the polyline", "[plan]") {
  const Ring ring = test::blob(0, 0, 1000, 0.1, 3, 500);  // turning 0.72 deg per vertex
  const DiscreteRing d = discretize_ring(ring, test::uniform_spacing(100.0), DiscretizeOptions{});
  CHECK(std::count_if(d.input_vertex.begin(), d.input_vertex.end(), [](std::size_t v) { return v != kNotAnInputVertex; }) == 1);
  for (Vec2 p : d.points) CHECK(distance_to_ring(p, ring) < 1e-9);
  for (std::size_t k = 0; k < d.points.size(); ++k)
    CHECK(detail::distance(d.points[k], d.points[(k + 1) % d.points.size()]) == Approx(100.0).epsilon(0.05));
  SECTION("corner angle 0 (and no corner merging) keeps every turning vertex") {
    DiscretizeOptions options;
    options.corner_angle_deg = 0.0;
    options.min_corner_gap = 0.0;
    const DiscreteRing all = discretize_ring(ring, test::uniform_spacing(100.0), options);
    CHECK(all.points.size() == 500);
    for (std::size_t k = 0; k < all.points.size(); ++k) CHECK(all.input_vertex[k] != kNotAnInputVertex);
  }
}

TEST_CASE("discretize_ring: edge lengths follow a graded spacing", "[plan]") {
  const Ring ring = test::rectangle(0, 0, 4000, 4000);
  const PlanSpacing spacing = test::graded_spacing({0, 0}, 20.0, 0.05);
  const DiscreteRing d = discretize_ring(ring, spacing, DiscretizeOptions{});
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    const Vec2 a = d.points[k], b = d.points[(k + 1) % d.points.size()];
    const double ratio = detail::distance(a, b) / spacing(0.5 * (a + b));
    CHECK(ratio > 0.8);
    CHECK(ratio < 1.25);
  }
}

TEST_CASE("discretize_ring: a tiny island still gets three edges", "[plan]") {
  const DiscreteRing smooth = discretize_ring(test::blob(0, 0, 1, 0.0, 1, 40), test::uniform_spacing(100.0), {});
  CHECK(smooth.points.size() == 3);
  const DiscreteRing triangle =
      discretize_ring(test::ring_of({{0, 0}, {1, 0}, {0, 1}}), test::uniform_spacing(100.0), {});
  CHECK(triangle.points.size() == 3);
}

TEST_CASE("discretize_ring: a bad spacing is an input error", "[plan]") {
  CHECK_THROWS_AS(discretize_ring(test::rectangle(0, 0, 1, 1), [](Vec2) { return 0.0; }, {}), InputError);
  CHECK_THROWS_AS(discretize_ring(test::rectangle(0, 0, 1, 1), [](Vec2) { return std::nan(""); }, {}), InputError);
}

TEST_CASE("discretize_ring: angle corners closer than half the spacing merge; tag changes stay", "[plan]") {
  // A square with a raster jog on its bottom side: two right-angle turns 4 apart, at spacing
  // 20. Kept as corners they made a 4-long edge (a wall strip 4 wide under a tall column).
  const Ring ring = test::ring_of({{0, 0}, {500, 0}, {500, 4}, {1000, 4}, {1000, 1000}, {0, 1000}});
  const DiscreteRing d = discretize_ring(ring, test::uniform_spacing(20.0), DiscretizeOptions{});
  double shortest = HUGE_VAL;
  for (std::size_t k = 0; k < d.points.size(); ++k)
    shortest = std::min(shortest, detail::distance(d.points[k], d.points[(k + 1) % d.points.size()]));
  CHECK(shortest >= 10.0);
  // One of the jog's corners stays (the ring's shape there is kept within half a spacing); the
  // square's four corners all stay.
  CHECK(has_node(d, {500, 0}) != has_node(d, {500, 4}));
  for (Vec2 corner : {Vec2{0, 0}, Vec2{1000, 4}, Vec2{1000, 1000}, Vec2{0, 1000}}) CHECK(has_node(d, corner));
  for (Vec2 p : d.points) CHECK(distance_to_ring(p, ring) < 1e-9);

  // The same jog where the tag changes at both of its corners: both are kept.
  Ring tagged = ring;
  tagged.segment_tags = {1, 2, 1, 1, 1, 1};
  const DiscreteRing t = discretize_ring(tagged, test::uniform_spacing(20.0), DiscretizeOptions{});
  CHECK(has_node(t, {500, 0}));
  CHECK(has_node(t, {500, 4}));
}
