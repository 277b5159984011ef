#include <catch2/catch.hpp>
#include <chrono>
#include <string>

#include "core/error.hpp"
#include "plan/arrange.hpp"
#include "plan_cases.hpp"

using namespace tetfront;
using namespace tetfront::plan;
using Catch::Matchers::Contains;

namespace {

double signed_area(const Ring& ring) {
  double area = 0.0;
  for (std::size_t i = 0; i < ring.points.size(); ++i)
    area += 0.5 * cross(ring.points[i], ring.points[(i + 1) % ring.points.size()]);
  return area;
}

// The tag of the segment between p and q (either direction), or 0.
Tag tag_between(const Ring& ring, Vec2 p, Vec2 q) {
  const std::size_t n = ring.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring.points[i], b = ring.points[(i + 1) % n];
    if ((a == p && b == q) || (a == q && b == p)) return ring.segment_tags[i];
  }
  return 0;
}

Ring reversed_points(Ring ring) {
  std::reverse(ring.points.begin(), ring.points.end());
  return ring;
}

// The InputError arrange_rings throws for these rings (fails the test if none).
InputError arrange_error(std::vector<Ring> rings) {
  try {
    arrange_rings(std::move(rings), {{1, "land"}}, "shore.txt");
  } catch (const InputError& error) {
    return error;
  }
  FAIL("arrange_rings accepted the rings");
  return InputError(location_in(""), "");
}

}  // namespace

TEST_CASE("arrange_rings: nesting by depth, orientation, deterministic order", "[plan]") {
  // Lake (given clockwise) > island (ccw) > pond on the island (cw) > islet in the pond (ccw),
  // plus a second lake beside the first; given in a scrambled order.
  const Ring lake = reversed_points(test::rectangle(0, 0, 100, 100));
  const Ring island = test::rectangle(20, 20, 80, 80);
  const Ring pond = reversed_points(test::rectangle(30, 30, 70, 70));
  const Ring islet = test::rectangle(40, 40, 50, 50);
  const Ring other = test::rectangle(200, -10, 300, 50);
  const PlanDomain domain = arrange_rings({islet, other, pond, lake, island}, {{1, "land"}}, "nested");
  REQUIRE(domain.regions.size() == 3);
  // By the outer ring's lowest vertex: the second lake (y = -10), the lake, the pond.
  CHECK(std::min_element(domain.regions[0].outer.points.begin(), domain.regions[0].outer.points.end(),
                         [](Vec2 a, Vec2 b) { return a.y < b.y; })->y == -10.0);
  CHECK(domain.regions[1].outer.points.size() == 4);
  CHECK(domain.regions[1].holes.size() == 1);
  CHECK(domain.regions[2].holes.size() == 1);
  CHECK(domain.regions[0].holes.empty());
  for (const PlanRegion& region : domain.regions) {
    CHECK(signed_area(region.outer) > 0.0);
    for (const Ring& hole : region.holes) CHECK(signed_area(hole) < 0.0);
  }
  CHECK(signed_area(domain.regions[1].outer) == Approx(100.0 * 100.0));
  CHECK(signed_area(domain.regions[1].holes[0]) == Approx(-60.0 * 60.0));
  CHECK(signed_area(domain.regions[2].outer) == Approx(40.0 * 40.0));
  CHECK(signed_area(domain.regions[2].holes[0]) == Approx(-10.0 * 10.0));
}

TEST_CASE("arrange_rings: a reversed ring keeps each segment's tag", "[plan]") {
  Ring square = reversed_points(test::rectangle(0, 0, 10, 10));  // clockwise: (0,10) (10,10) (10,0) (0,0)
  square.segment_tags = {1, 2, 3, 4};
  const Ring input = square;
  const PlanDomain domain = arrange_rings({square}, {{1, "a"}, {2, "b"}, {3, "c"}, {4, "d"}}, "tags");
  const Ring& outer = domain.regions[0].outer;
  REQUIRE(signed_area(outer) > 0.0);
  for (std::size_t i = 0; i < 4; ++i)
    CHECK(tag_between(outer, input.points[i], input.points[(i + 1) % 4]) == input.segment_tags[i]);
  CHECK(outer.points[0] == input.points[0]);
}

TEST_CASE("arrange_rings: repeated vertices dropped, missing tag names filled", "[plan]") {
  Ring ring = test::ring_of({{0, 0}, {0, 0}, {10, 0}, {10, 10}, {10, 10}, {0, 10}, {0, 0}}, 7);
  const PlanDomain domain = arrange_rings({ring}, {}, "repeats");
  CHECK(domain.regions[0].outer.points.size() == 4);
  CHECK(domain.regions[0].outer.segment_tags.size() == 4);
  CHECK(domain.tag_names.at(7) == "boundary_7");
}

TEST_CASE("arrange_rings: a self-crossing ring names the crossing point", "[plan]") {
  const InputError error = arrange_error({test::ring_of({{0, 0}, {2, 0}, {0, 2}, {2, 2}})});
  CHECK(error.where().file == "shore.txt");
  CHECK(error.where().element_id == 0);
  CHECK_THAT(error.message(), Contains("(1, 1)"));
  CHECK_THAT(error.message(), Contains("ring 0 segment 1"));
  CHECK_THAT(error.message(), Contains("ring 0 segment 3"));
  CHECK_FALSE(error.hint().empty());
}

TEST_CASE("arrange_rings: crossing rings, touching rings and a fold-back are errors", "[plan]") {
  SECTION("an island crossing the coast") {
    const InputError error = arrange_error({test::rectangle(0, 0, 10, 10), test::rectangle(8, 4, 12, 6)});
    CHECK_THAT(error.message(), Contains("ring 1"));
    CHECK_THAT(error.message(), Contains("(10, 4)"));
  }
  SECTION("an island touching the coast at a vertex") {
    const InputError error =
        arrange_error({test::rectangle(0, 0, 10, 10), test::ring_of({{5, 0}, {6, 2}, {4, 2}})});
    CHECK_THAT(error.message(), Contains("(5, 0)"));
  }
  SECTION("two islands sharing an edge") {
    const InputError error = arrange_error(
        {test::rectangle(0, 0, 10, 10), test::rectangle(2, 2, 4, 4), test::rectangle(4, 2, 6, 4)});
    CHECK_THAT(error.message(), Contains("ring 1"));
    CHECK_THAT(error.message(), Contains("ring 2"));
  }
  SECTION("a spike folding back on its own segment") {
    const InputError error = arrange_error({test::ring_of({{0, 0}, {10, 0}, {5, 0}, {5, 5}})});
    CHECK(error.where().element_id == 0);
  }
  SECTION("a ring through the same point twice") {
    const InputError error = arrange_error({test::ring_of({{0, 0}, {4, 0}, {2, 2}, {4, 4}, {0, 4}, {2, 2}})});
    CHECK_THAT(error.message(), Contains("(2, 2)"));
  }
}

TEST_CASE("arrange_rings: degenerate rings are errors", "[plan]") {
  SECTION("two distinct vertices") {
    const InputError error = arrange_error({test::rectangle(0, 0, 10, 10), test::ring_of({{1, 1}, {2, 2}, {2, 2}})});
    CHECK(error.where().element_id == 1);
    CHECK_THAT(error.message(), Contains("2 distinct"));
  }
  SECTION("zero area") {
    const InputError error = arrange_error({test::ring_of({{0, 0}, {1, 1}, {3, 3}})});
    CHECK_THAT(error.message(), Contains("zero area"));
  }
  SECTION("tags do not match the points") {
    Ring ring = test::rectangle(0, 0, 1, 1);
    ring.segment_tags.pop_back();
    CHECK_THAT(arrange_error({ring}).message(), Contains("3 segment tags"));
  }
  SECTION("tag 0") {
    Ring ring = test::rectangle(0, 0, 1, 1);
    ring.segment_tags[2] = 0;
    CHECK_THAT(arrange_error({ring}).message(), Contains("segment 2 has tag 0"));
  }
}

TEST_CASE("arrange_rings: nesting is exact for a vertex a hair inside", "[plan]") {
  // The island's first vertex sits 1 ulp-scale inside a long slanted coast edge.
  const Ring coast = test::ring_of({{0, 0}, {1, 0}, {1, 1}});
  const double x = 0.75, y = std::nextafter(0.75, 0.0);  // just below the diagonal y = x
  const Ring island = test::ring_of({{x, y}, {x, 0.5}, {0.9, 0.5}});
  const PlanDomain domain = arrange_rings({coast, island}, {{1, "land"}}, "hair");
  REQUIRE(domain.regions.size() == 1);
  CHECK(domain.regions[0].holes.size() == 1);
}

TEST_CASE("arrange_rings: 1e5 segments in well under a second", "[plan][perf]") {
  std::vector<Ring> rings{test::blob(0, 0, 10000, 0.05, 7, 60000)};
  for (int i = 0; i < 40; ++i) rings.push_back(test::blob(-6000 + 300.0 * i, 0, 120, 0.1, 3, 1000, i % 2 == 0));
  const auto start = std::chrono::steady_clock::now();
  const PlanDomain domain = arrange_rings(rings, {{1, "land"}}, "big");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WARN("arrange_rings on 100000 segments: " << seconds << " s");
  CHECK(domain.regions.size() == 1);
  CHECK(domain.regions[0].holes.size() == 40);
#ifdef NDEBUG
  CHECK(seconds < 1.0);  // ~0.1 s in Release on an idle core; Debug and sanitizer builds only report
#endif
}
