// The uniform grid module (grid_layout.hpp, cell_lists.hpp, box_pairs.hpp) against brute force
// on random points and boxes (fixed seeds), with degenerate boxes, points on cell borders and
// empty input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "geom/box_pairs.hpp"

using namespace tetfront;

namespace {

Box3 unit_box(double side) {
  Box3 box;
  box.add({0, 0, 0});
  box.add({side, side, side});
  return box;
}

// Random boxes with corners on a lattice of step 0.25 (so on cell borders of a 0.5 grid), a
// third of them points or flat.
std::vector<Box3> random_boxes(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<int> at(-2, 16), size(0, 3), kind(0, 2);
  std::vector<Box3> boxes(n);
  for (Box3& b : boxes) {
    const Vec3 lo{0.25 * at(rng), 0.25 * at(rng), 0.25 * at(rng)};
    Vec3 hi{lo.x + 0.25 * size(rng), lo.y + 0.25 * size(rng), lo.z + 0.25 * size(rng)};
    const int k = kind(rng);
    if (k == 1) hi = lo;    // a point
    if (k == 2) hi.z = lo.z;  // flat
    b.add(lo);
    b.add(hi);
  }
  return boxes;
}

}  // namespace

TEST_CASE("GridLayout: fit_grid, clamped coordinates and cells on borders", "[geom][grid]") {
  const GridLayout g = fit_grid(unit_box(1.0), 0.25, 1000);
  CHECK(g.dims == std::array<std::size_t, 3>{5, 5, 5});  // the far faces fall inside the grid
  CHECK(g.coordinate(0.0, 0) == 0);
  CHECK(g.coordinate(0.25, 0) == 1);  // a border belongs to the upper cell
  CHECK(g.coordinate(1.0, 1) == 4);
  CHECK(g.coordinate(-7.0, 2) == 0);  // clamped
  CHECK(g.coordinate(1e300, 2) == 4);
  CHECK(g.coordinate(std::nan(""), 0) == 0);
  CHECK(g.signed_coordinate(-0.3, 0) == -2);
  CHECK(g.cell_of({0.3, 0.6, 0.9}) == g.linear(1, 2, 3));
  const GridLayout capped = fit_grid(unit_box(1.0), 0.01, 64);
  CHECK(capped.cell_count() <= 64);
  CHECK(capped.cell > 0.01);
  const GridLayout flat = fit_grid(Box3{{0, 0, 0}, {1, 1, 0}}, 0.5, 100);
  CHECK(flat.dims[2] == 1);
}

TEST_CASE("CellLists: each point in its cell, in increasing id; empty input", "[geom][grid]") {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> at(0, 8);
  std::vector<Vec3> points(500);
  for (Vec3& p : points) p = {0.125 * at(rng), 0.125 * at(rng), 0.125 * at(rng)};  // many on borders
  const GridLayout g = fit_grid(unit_box(1.0), 0.25, 1000);
  const CellLists lists = bucket_points(g, points);
  REQUIRE(lists.entry_count() == points.size());
  std::vector<int> seen(points.size(), 0);
  for (std::size_t c = 0; c < lists.cell_count(); ++c) {
    const auto items = lists.items(c);
    CHECK(std::is_sorted(items.begin(), items.end()));
    for (std::uint32_t i : items) {
      CHECK(g.cell_of(points[i]) == c);
      ++seen[i];
    }
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));

  const CellLists none = bucket_points(g, {});
  CHECK(none.entry_count() == 0);
  CHECK(none.cell_count() == g.cell_count());
  CHECK(CellLists().cell_count() == 1);
  CHECK(CellLists().items(0).empty());
}

TEST_CASE("bucket_boxes: a box query meets every box that meets it", "[geom][grid]") {
  std::mt19937 rng(5);
  const std::vector<Box3> boxes = random_boxes(rng, 300);
  const GridLayout g = fit_grid(unit_box(4.0), 0.5, 1 << 12);
  const CellLists lists = bucket_boxes(g, boxes);
  for (const Box3& q : random_boxes(rng, 100)) {
    std::set<std::uint32_t> found;
    g.for_each_cell(q.lo, q.hi, [&](std::size_t c) {
      for (std::uint32_t i : lists.items(c)) found.insert(i);
    });
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
      if (boxes[i].overlaps(q)) REQUIRE(found.count(i) == 1);
  }
}

TEST_CASE("for_each_box_pair: every meeting pair once, as brute force finds them", "[geom][grid]") {
  std::mt19937 rng(3);
  for (double cell : {0.1, 0.5, 2.0, 100.0}) {
    const std::vector<Box3> boxes = random_boxes(rng, 400);
    Box3 all;
    for (const Box3& b : boxes) all.add(b.lo), all.add(b.hi);
    const GridLayout g = fit_grid(all, cell, 1 << 16);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for_each_box_pair(g, boxes, [&](std::uint32_t a, std::uint32_t b) { pairs.emplace_back(a, b); });
    std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (std::uint32_t a = 0; a < boxes.size(); ++a)
      for (std::uint32_t b = a + 1; b < boxes.size(); ++b)
        if (boxes[a].overlaps(boxes[b])) expected.emplace_back(a, b);
    REQUIRE(!expected.empty());
    for (const auto& [a, b] : pairs) CHECK(a < b);
    std::sort(pairs.begin(), pairs.end());
    CHECK(pairs == expected);  // each once: no duplicates survive the comparison

    // A stricter test: the interiors meet (touching boxes, flat ones and points drop out).
    auto interiors_meet = [](const Box3& a, const Box3& b) {
      return a.lo.x < b.hi.x && b.lo.x < a.hi.x && a.lo.y < b.hi.y && b.lo.y < a.hi.y && a.lo.z < b.hi.z &&
             b.lo.z < a.hi.z;
    };
    std::vector<std::pair<std::uint32_t, std::uint32_t>> strict, strict_expected;
    for_each_box_pair(g, boxes, [&](std::uint32_t a, std::uint32_t b) { strict.emplace_back(a, b); }, interiors_meet);
    for (const auto& [a, b] : expected)
      if (interiors_meet(boxes[a], boxes[b])) strict_expected.emplace_back(a, b);
    REQUIRE(!strict_expected.empty());
    REQUIRE(strict_expected.size() < expected.size());
    std::sort(strict.begin(), strict.end());
    CHECK(strict == strict_expected);
  }
  int calls = 0;
  for_each_box_pair(fit_grid(unit_box(1.0), 0.5, 100), {}, [&](std::uint32_t, std::uint32_t) { ++calls; });
  for_each_box_pair(fit_grid(unit_box(1.0), 0.5, 100), {unit_box(1.0)}, [&](std::uint32_t, std::uint32_t) { ++calls; });
  CHECK(calls == 0);
}

TEST_CASE("ChunkedCellLists: inserts and erases agree with a reference", "[geom][grid]") {
  std::mt19937 rng(9);
  constexpr std::size_t kCells = 17;
  ChunkedCellLists<std::uint32_t, 3> lists(kCells);
  std::vector<std::multiset<std::uint32_t>> reference(kCells);
  std::uniform_int_distribution<std::size_t> cell(0, kCells - 1);
  std::uniform_int_distribution<std::uint32_t> value(0, 40);
  for (int step = 0; step < 20000; ++step) {
    const std::size_t c = cell(rng);
    const std::uint32_t v = value(rng);
    if (rng() % 3 == 0) {
      const bool erased = lists.erase(c, [&](std::uint32_t e) { return e == v; });
      const auto it = reference[c].find(v);
      REQUIRE(erased == (it != reference[c].end()));
      if (erased) reference[c].erase(it);
    } else {
      lists.insert(c, v);
      reference[c].insert(v);
    }
    if (step % 997 == 0)
      for (std::size_t k = 0; k < kCells; ++k) {
        std::multiset<std::uint32_t> got;
        lists.for_each(k, [&](std::uint32_t e) { got.insert(e); });
        REQUIRE(got == reference[k]);
      }
  }
}

TEST_CASE("LinkedCellLists: each item in the cell it was pushed to, newest first; find", "[geom][grid]") {
  std::mt19937 rng(13);
  constexpr std::size_t kCells = 11;
  LinkedCellLists lists(kCells);
  std::vector<std::vector<std::uint32_t>> reference(kCells);
  std::uniform_int_distribution<std::size_t> cell(0, kCells - 1);
  for (std::uint32_t i = 0; i < 500; ++i) {
    const std::size_t c = cell(rng);
    REQUIRE(lists.push(c) == i);
    reference[c].insert(reference[c].begin(), i);
  }
  CHECK(lists.size() == 500);
  for (std::size_t c = 0; c < kCells; ++c) {
    std::vector<std::uint32_t> got;
    lists.for_each(c, [&](std::uint32_t i) { got.push_back(i); });
    CHECK(got == reference[c]);
    const std::uint32_t odd = lists.find(c, [](std::uint32_t i) { return i % 2 == 1; });
    const auto expected = std::find_if(reference[c].begin(), reference[c].end(), [](std::uint32_t i) { return i % 2 == 1; });
    CHECK(odd == (expected == reference[c].end() ? LinkedCellLists::kNone : *expected));
  }
  CHECK(LinkedCellLists(3).find(1, [](std::uint32_t) { return true; }) == LinkedCellLists::kNone);
}

TEST_CASE("GridLayout walks: ball, Chebyshev rings, 2D segments", "[geom][grid]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.5, 2.5);
  const GridLayout g = fit_grid(unit_box(2.0), 0.3, 1000);

  SECTION("every point in the ball lies in a visited cell") {
    for (int q = 0; q < 100; ++q) {
      const Vec3 centre{u(rng), u(rng), u(rng)};
      const double radius = 0.4 * std::fabs(u(rng));
      std::set<std::size_t> cells;
      g.for_each_cell_in_ball(centre, radius, [&](std::size_t c) { cells.insert(c); });
      for (int s = 0; s < 200; ++s) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        if (distance(p, centre) <= radius) REQUIRE(cells.count(g.cell_of(p)) == 1);
      }
    }
  }
  SECTION("the rings around a cell cover the grid once, at their Chebyshev distance") {
    for (const std::array<long, 3>& c : {std::array<long, 3>{0, 0, 0}, {3, 4, 5}, {-2, 9, 3}}) {
      std::vector<int> seen(g.cell_count(), 0);
      for (long r = 0; r <= g.ring_reach(c); ++r)
        g.for_each_cell_in_ring(c, r, [&](std::size_t cell) {
          ++seen[cell];
          const long i = static_cast<long>(cell % g.dims[0]), j = static_cast<long>(cell / g.dims[0] % g.dims[1]),
                     k = static_cast<long>(cell / (g.dims[0] * g.dims[1]));
          CHECK(std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) == r);
        });
      CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
    }
  }
  SECTION("a segment's cells hold every point of it, in 2D") {
    const GridLayout flat = fit_grid(Box3{{0, 0, 0}, {2, 2, 0}}, 0.25, 1000);
    for (int q = 0; q < 200; ++q) {
      Vec3 a{u(rng), u(rng), 0.0}, b{u(rng), u(rng), 0.0};
      if (q % 10 == 0) b.y = a.y;            // horizontal
      if (q % 10 == 1) b.x = a.x;            // vertical
      if (q % 10 == 2) a = {0.5, 0.25, 0}, b = {1.0, 1.5, 0};  // through cell corners
      std::set<std::size_t> cells;
      flat.for_each_cell_on_segment(a, b, [&](std::size_t c) { cells.insert(c); });
      for (int s = 0; s <= 400; ++s) {
        const double t = s / 400.0;
        REQUIRE(cells.count(flat.cell_of(a + t * (b - a))) == 1);
      }
    }
  }
}
