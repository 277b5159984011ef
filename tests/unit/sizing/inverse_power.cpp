#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "geom/predicates.hpp"
#include "sizing/inverse_power.hpp"

using namespace tetfront;

namespace {

NodeSelection select(const Vec3& p, const std::vector<Vec3>& nodes) {
  return select_enclosing_nodes(p, PointKdTree(nodes));
}

std::vector<SpacingNode> random_nodes(std::mt19937& rng, int count, double lo_spacing, double hi_spacing) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), s(lo_spacing, hi_spacing);
  std::vector<SpacingNode> nodes;
  for (int i = 0; i < count; ++i) nodes.push_back({{u(rng), u(rng), u(rng)}, s(rng)});
  return nodes;
}

// Barycentric coordinates of p in the tetrahedron t, by Cramer's rule (independent of the
// predicates under test; used only on well-conditioned configurations).
std::array<double, 4> barycentric(const Vec3& p, const std::array<Vec3, 4>& t) {
  auto det = [](Vec3 a, Vec3 b, Vec3 c) { return dot(a, cross(b, c)); };
  const double v = det(t[1] - t[0], t[2] - t[0], t[3] - t[0]);
  const double l1 = det(p - t[0], t[2] - t[0], t[3] - t[0]) / v;
  const double l2 = det(t[1] - t[0], p - t[0], t[3] - t[0]) / v;
  const double l3 = det(t[1] - t[0], t[2] - t[0], p - t[0]) / v;
  return {1.0 - l1 - l2 - l3, l1, l2, l3};
}

}  // namespace

TEST_CASE("inverse power: a constant field is reproduced exactly everywhere", "[sizing]") {
  std::mt19937 rng(11);
  std::vector<SpacingNode> nodes = random_nodes(rng, 400, 0.3, 0.3);
  for (auto& n : nodes) n.spacing = 0.37;
  const InversePowerInterpolator f(nodes, {});
  std::uniform_real_distribution<double> u(-2.0, 2.0);  // inside and outside the node hull
  for (int i = 0; i < 2000; ++i) CHECK(f.evaluate({u(rng), u(rng), u(rng)}) == 0.37);
}

TEST_CASE("inverse power: values stay within the range of the nodes used", "[sizing]") {
  std::mt19937 rng(12);
  const std::vector<SpacingNode> nodes = random_nodes(rng, 500, 0.1, 0.5);
  const InversePowerInterpolator f(nodes, {});
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::size_t enclosing = 0, deep_inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const bool deep = std::fabs(p.x) < 0.8 && std::fabs(p.y) < 0.8 && std::fabs(p.z) < 0.8;
    deep_inside += deep;
    SelectionOutcome outcome{};
    const double value = f.evaluate(p, &outcome);
    CHECK(value >= f.min_spacing());
    CHECK(value <= f.max_spacing());
    const NodeSelection s = f.select(p);
    if (s.outcome == SelectionOutcome::Enclosing) {
      enclosing += deep;
      double lo = HUGE_VAL, hi = 0.0;
      for (Index id : s.ids) lo = std::min(lo, nodes[id].spacing), hi = std::max(hi, nodes[id].spacing);
      CHECK(value >= lo);
      CHECK(value <= hi);
    }
  }
  // Well inside the nodes' hull nearly every point finds an enclosing tetrahedron.
  CHECK(static_cast<double>(enclosing) > 0.9 * static_cast<double>(deep_inside));
}

TEST_CASE("inverse power: the selected tetrahedron encloses the point", "[sizing]") {
  std::mt19937 rng(13);
  const std::vector<SpacingNode> nodes = random_nodes(rng, 300, 0.1, 0.5);
  const InversePowerInterpolator f(nodes, {});
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const NodeSelection s = f.select(p);
    if (s.outcome != SelectionOutcome::Enclosing) continue;
    const auto l = barycentric(p, {nodes[s.ids[0]].position, nodes[s.ids[1]].position,
                                   nodes[s.ids[2]].position, nodes[s.ids[3]].position});
    for (double li : l) CHECK(li >= -1e-12);
  }
}

TEST_CASE("inverse power: a query at a node returns that node's spacing", "[sizing]") {
  std::mt19937 rng(14);
  const std::vector<SpacingNode> nodes = random_nodes(rng, 100, 0.1, 0.5);
  const InversePowerInterpolator f(nodes, {});
  for (const SpacingNode& n : nodes) {
    SelectionOutcome outcome{};
    CHECK(f.evaluate(n.position, &outcome) == n.spacing);
    CHECK(outcome == SelectionOutcome::Coincident);
  }
}

TEST_CASE("select_enclosing_nodes: rules 1-4 on a hand-built configuration", "[sizing]") {
  const Vec3 p{0, 0, 0};
  const std::vector<Vec3> nodes = {
      {1.0, 0.0, 0.0},     // 0 A: nearest (rule 1)
      {0.6, 0.85, 0.1},    // 1 B: second nearest, but acute with A: not rule 2, outside region 3
      {-1.1, 0.2, 0.1},    // 2 C: nearest with r01.r02 <= 0 (rule 2)
      {0.1, 1.2, 0.0},     // 3 D: nearer than E but |a1 + a2 + a3| > 1
      {0.05, -1.25, 0.1},  // 4 E: in the back-extension region (rule 3)
      {0.1, 0.1, 1.3},     // 5 F: nearer than G but on the same side of ACE as p's far side
      {0.0, 0.0, -1.4},    // 6 G: closes a tetrahedron around p (rule 4)
  };
  const NodeSelection s = select(p, nodes);
  REQUIRE(s.outcome == SelectionOutcome::Enclosing);
  CHECK(s.ids == std::array<Index, 4>{0, 2, 4, 6});
  const auto l = barycentric(p, {nodes[0], nodes[2], nodes[4], nodes[6]});
  for (double li : l) CHECK(li > 0.0);
  // Rule 2 alone: dot products as documented.
  CHECK(dot(nodes[0] - p, nodes[1] - p) > 0.0);
  CHECK(dot(nodes[0] - p, nodes[2] - p) <= 0.0);
  // Rule 3 alone.
  const Vec3 a12 = normalized(nodes[0]) + normalized(nodes[2]);
  CHECK(norm(a12 + normalized(nodes[3])) > 1.0);
  CHECK(norm(a12 + normalized(nodes[4])) <= 1.0);
}

TEST_CASE("select_enclosing_nodes: coplanar point, the two-sided perturbation keeps the smaller tet",
          "[sizing]") {
  const Vec3 p{0, 0, 0};
  const std::vector<Vec3> nodes = {
      {1.0, 0.0, 0.0},     // 0 A
      {0.6, 0.85, 0.0},    // 1 B (acute with A)
      {-1.1, 0.2, 0.0},    // 2 C
      {0.05, -1.25, 0.0},  // 3 E: p lies on the plane z = 0 of A, C, E
      {0.0, 0.0, -1.4},    // 4 G: nearest below, height 1.4
      {0.9, 0.0, 1.2},     // 5 F: farther, above, height 1.2: the smaller tetrahedron
  };
  REQUIRE(norm(nodes[4]) < norm(nodes[5]));  // G is nearer than F
  const NodeSelection s = select(p, nodes);
  REQUIRE(s.outcome == SelectionOutcome::EnclosingCoplanar);
  CHECK(s.ids == std::array<Index, 4>{0, 2, 3, 5});

  // Only one side available: that side is taken.
  std::vector<Vec3> below(nodes.begin(), nodes.end() - 1);
  const NodeSelection t = select(p, below);
  REQUIRE(t.outcome == SelectionOutcome::EnclosingCoplanar);
  CHECK(t.ids == std::array<Index, 4>{0, 2, 3, 4});
}

TEST_CASE("select_enclosing_nodes: no enclosing set gives Fallback", "[sizing]") {
  // All nodes on one side of p: rule 2 finds nothing.
  const std::vector<Vec3> nodes = {{1, 0, 0}, {1, 1, 0}, {1, 0, 1}, {2, 1, 1}, {3, 0, 0}};
  const Vec3 p{0, 0, 0};
  CHECK(select(p, nodes).outcome == SelectionOutcome::Fallback);
  // A coplanar point outside the triangle of the first three: no tetrahedron can enclose it.
  const std::vector<Vec3> flat = {{1, 0, 0}, {-1, 0.1, 0}, {-0.2, -2, 0}, {0, 0, 3}, {0, 0, -3}};
  const Vec3 q{0, 0.5, 0};
  CHECK(select(q, flat).outcome == SelectionOutcome::Fallback);
}

TEST_CASE("inverse power: the fallback is plain inverse-square weighting of the n nearest", "[sizing]") {
  const std::vector<SpacingNode> nodes = {
      {{1, 0, 0}, 1.0}, {{1, 1, 0}, 2.0}, {{1, 0, 1}, 3.0}, {{2, 1, 1}, 4.0}, {{3, 0, 0}, 5.0}};
  InversePowerOptions options;
  options.points = 4;
  const InversePowerInterpolator f(nodes, options);
  SelectionOutcome outcome{};
  const double value = f.evaluate({0, 0, 0}, &outcome);
  CHECK(outcome == SelectionOutcome::Fallback);
  // Squared distances 1, 2, 2, 6 -> weights 1, 1/2, 1/2, 1/6.
  const double expected = (1.0 + 2.0 / 2 + 3.0 / 2 + 4.0 / 6) / (1.0 + 0.5 + 0.5 + 1.0 / 6);
  CHECK(value == Approx(expected).epsilon(1e-14));
}

TEST_CASE("select_enclosing_nodes: nodes only on a sphere still enclose interior points", "[sizing]") {
  // The obtuse partner of an interior point lies across the sphere, far beyond its nearest
  // nodes: the rules search all nodes, so the selection succeeds.
  std::mt19937 rng(15);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> nodes;
  for (int i = 0; i < 3000; ++i) nodes.push_back(normalized(Vec3{g(rng), g(rng), g(rng)}));
  const PointKdTree tree(nodes);
  std::uniform_real_distribution<double> u(-0.55, 0.55);
  int enclosing = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const NodeSelection s = select_enclosing_nodes(p, tree);
    if (s.outcome != SelectionOutcome::Enclosing) continue;
    ++enclosing;
    const auto l = barycentric(p, {nodes[s.ids[0]], nodes[s.ids[1]], nodes[s.ids[2]], nodes[s.ids[3]]});
    for (double li : l) CHECK(li >= -1e-12);
  }
  CHECK(enclosing == 300);
}

TEST_CASE("PointKdTree::nearest_if: the nearest accepted point, as brute force", "[sizing]") {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> nodes;
  for (int i = 0; i < 2000; ++i) nodes.push_back({u(rng), u(rng), u(rng)});
  const PointKdTree tree(nodes);
  for (int q = 0; q < 200; ++q) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const Vec3 dir{u(rng), u(rng), u(rng)};
    // Accept the half-space dir . (x - p) <= 0, pruned with the exact region's box test.
    const auto got = tree.nearest_if(
        p, [&](Index id) { return dot(dir, nodes[id] - p) <= 0.0; },
        [&](const Box3& b) {
          double lowest = 0.0;
          for (int a = 0; a < 3; ++a) lowest += dir[a] * ((dir[a] > 0.0 ? b.lo[a] : b.hi[a]) - p[a]);
          return lowest <= 1e-12;
        });
    Index best = kNoIndex;
    double best_d2 = HUGE_VAL;
    for (Index i = 0; i < nodes.size(); ++i)
      if (dot(dir, nodes[i] - p) <= 0.0 && squared_distance(p, nodes[i]) < best_d2)
        best = i, best_d2 = squared_distance(p, nodes[i]);
    CHECK(got.id == best);
  }
}

TEST_CASE("InversePowerInterpolator: invalid input is rejected", "[sizing]") {
  CHECK_THROWS_AS(InversePowerInterpolator({}, {}), InternalError);
  CHECK_THROWS_AS(InversePowerInterpolator({{{0, 0, 0}, 0.0}}, {}), InternalError);
  CHECK_THROWS_WITH(InversePowerInterpolator({{{0, 0, 0}, 0.0}}, {}),
                    Catch::Contains("the spacing node at (0, 0, 0) has spacing 0"));
  InversePowerOptions bad;
  bad.power = 0;
  CHECK_THROWS_AS(InversePowerInterpolator({{{0, 0, 0}, 1.0}}, bad), InternalError);
}

TEST_CASE("inverse power: the outside-hull shortcut gives what the selection gives", "[sizing]") {
  // Nodes on a unit sphere and inside it; points inside, just outside and far outside. The
  // shortcut must never change a value or an outcome: where the full selection (no shortcut)
  // falls back, evaluate() returns the fallback; elsewhere the selection's value.
  std::mt19937 rng(13);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> s(0.1, 0.5), r(0.0, 1.0);
  std::vector<SpacingNode> nodes;
  for (int i = 0; i < 600; ++i) {
    const Vec3 d = normalized(Vec3{g(rng), g(rng), g(rng)});
    nodes.push_back({i % 3 == 0 ? std::cbrt(r(rng)) * d : d, s(rng)});
  }
  const InversePowerInterpolator f(nodes, {});
  std::size_t outside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 d = normalized(Vec3{g(rng), g(rng), g(rng)});
    const double radius = i % 2 == 0 ? 0.9 + 0.2 * r(rng) : 1.0 + 2.0 * r(rng);
    const Vec3 p = radius * d;
    SelectionOutcome outcome{};
    const double value = f.evaluate(p, &outcome);
    const NodeSelection full = f.select(p);  // the selection alone, never the shortcut
    if (full.outcome == SelectionOutcome::Fallback) {
      CHECK(outcome == SelectionOutcome::Fallback);
      CHECK(value == f.evaluate_nearest(p));
      if (radius > 1.02) ++outside;
    } else {
      CHECK(outcome == full.outcome);
    }
  }
  CHECK(outside > 1000);  // the far points: outside the hull, all fall back
}
