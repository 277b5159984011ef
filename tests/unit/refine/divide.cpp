#include <algorithm>
#include <set>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "refine/detail/split_patterns.hpp"
#include "../repair/perturbed_box.hpp"
#include "refine_checks.hpp"

using namespace tetfront;
using refine::DivideOptions;
using refine::DivideReport;
using refine::LeafView;

namespace {

Vec3 centroid(const std::array<Vec3, 4>& c) { return 0.25 * ((c[0] + c[1]) + (c[2] + c[3])); }

bool inside_box(const Vec3& p, double lo, double hi) {
  return p.x > lo && p.x < hi && p.y > lo && p.y < hi && p.z > lo && p.z < hi;
}

double longest_edge(const std::array<Vec3, 4>& c) {
  double longest = 0.0;
  for (const auto& e : refine::detail::kEdgeVertex) longest = std::max(longest, distance(c[e[0]], c[e[1]]));
  return longest;
}

double mean_edge(const std::array<Vec3, 4>& c) {
  double sum = 0.0;
  for (const auto& e : refine::detail::kEdgeVertex) sum += distance(c[e[0]], c[e[1]]);
  return sum / 6.0;
}

// Target: `depth` for the leaves whose centroid lies in the box (lo, hi)^3, 0 elsewhere.
refine::TargetDepth box_target(double lo, double hi, int depth) {
  return [=](const LeafView& leaf) { return inside_box(centroid(leaf.corners), lo, hi) ? depth : 0; };
}

// The edges two tets share, as a count.
int shared_edges(const TetIds& a, const TetIds& b) {
  int count = 0;
  for (const auto& e : refine::detail::kEdgeVertex) {
    const bool has_p = std::find(b.begin(), b.end(), a[e[0]]) != b.end();
    const bool has_q = std::find(b.begin(), b.end(), a[e[1]]) != b.end();
    count += has_p && has_q;
  }
  return count;
}

}  // namespace

TEST_CASE("divide: one tet split 1:8", "[refine]") {
  const TetMesh mesh = test::single_tet();
  DivideReport report;
  const TetMesh out = refine::divide(mesh, [](const LeafView&) { return 1; }, DivideOptions{}, report);
  test::require_division_of(out, mesh);
  CHECK(out.tets.size() == 8);
  CHECK(out.points.size() == 4 + 6);
  REQUIRE(out.boundary.size() == 16);
  // Each input face became 4 faces in its place, with its tag.
  for (std::size_t b = 0; b < 16; ++b) CHECK(out.boundary_tags[b] == static_cast<Tag>(1 + b / 4));
  REQUIRE(report.steps.size() == 1);
  CHECK(report.steps[0].flagged == 1);
  CHECK(report.steps[0].regular == 1);
  CHECK(report.steps[0].halves + report.steps[0].quarters + report.steps[0].centroidal == 0);
  CHECK(report.steps[0].tets_after == 8);
  CHECK(report.tets_before == 1);
  CHECK(report.tets_after == 8);
  CHECK(report.points_after == 10);
  CHECK(report.boundary_before == 4);
  CHECK(report.boundary_after == 16);
  // The octahedron is cut along its shortest diagonal: its two ends are in 2 corner children and
  // the 4 around the diagonal, every other midpoint in 2 and 2.
  const int diagonal = refine::detail::shortest_diagonal(mesh.corners(0));
  const auto& children = refine::detail::regular_children(diagonal);
  std::array<int, 11> uses{};
  for (const auto& child : children)
    for (auto node : child) ++uses[node];
  for (int e = 0; e < 6; ++e) CHECK(uses[4 + e] == (e == diagonal || e == 5 - diagonal ? 6 : 4));
}

TEST_CASE("divide: a target of 0 everywhere returns the mesh as it was", "[refine]") {
  const TetMesh mesh = test::box_mesh(2);
  DivideReport report;
  const TetMesh out = refine::divide(mesh, [](const LeafView&) { return 0; }, DivideOptions{}, report);
  CHECK(out.points == mesh.points);
  CHECK(out.tets == mesh.tets);
  CHECK(out.tet_regions == mesh.tet_regions);
  CHECK(out.boundary == mesh.boundary);
  CHECK(out.boundary_tags == mesh.boundary_tags);
  CHECK(report.steps.empty());
}

TEST_CASE("divide: 1:4 closure of the neighbour across a face", "[refine]") {
  const TetMesh mesh = test::bipyramid();
  DivideReport report;
  const TetMesh out =
      refine::divide(mesh, [](const LeafView& leaf) { return leaf.origin == 0 ? 1 : 0; }, DivideOptions{}, report);
  test::require_division_of(out, mesh);
  REQUIRE(report.steps.size() == 1);
  CHECK(report.steps[0].flagged == 1);
  CHECK(report.steps[0].regular == 1);
  CHECK(report.steps[0].quarters == 1);
  CHECK(report.steps[0].halves == 0);
  CHECK(report.steps[0].centroidal == 0);
  CHECK(out.tets.size() == 8 + 4);
  // Each of the lower tet's three outer faces has one edge on the shared face: cut in half.
  CHECK(out.boundary.size() == 12 + 3 * 2);
}

TEST_CASE("divide: 1:2, 1:4 and centroidal closure around one split tet of a box", "[refine]") {
  const TetMesh mesh = test::box_mesh(3);
  // A tet at the box's centre cube: its neighbours share 0 to 3 of its edges.
  Index flagged = 0;
  for (Index t = 0; t < mesh.tets.size(); ++t)
    if (inside_box(centroid(mesh.corners(t)), 1, 2)) {
      flagged = t;
      break;
    }
  std::size_t halves = 0, quarters = 0, centroidal = 0;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    if (t == flagged) continue;
    const int shared = shared_edges(mesh.tets[t], mesh.tets[flagged]);
    halves += shared == 1;
    quarters += shared == 3;  // three shared edges are a shared face
    centroidal += shared == 2;
  }
  REQUIRE(halves > 0);
  REQUIRE(quarters == 4);
  DivideReport report;
  const TetMesh out = refine::divide(
      mesh, [flagged](const LeafView& leaf) { return leaf.origin == flagged ? 1 : 0; }, DivideOptions{}, report);
  test::require_division_of(out, mesh);
  REQUIRE(report.steps.size() == 1);
  CHECK(report.steps[0].regular == 1);
  CHECK(report.steps[0].halves == halves);
  CHECK(report.steps[0].quarters == quarters);
  CHECK(report.steps[0].centroidal == centroidal);
  CHECK(report.steps[0].tets_after == out.tets.size());
}

TEST_CASE("divide: a face with two split edges is cut the same from both sides", "[refine]") {
  // Two flagged tets sharing no face, each splitting one edge of an interior face whose two tets
  // are not flagged: both of those tets get a centroidal closure and must agree on the face.
  const TetMesh mesh = test::box_mesh(3);
  const FaceTets faces = build_face_tets(mesh);
  std::set<std::array<Index, 2>> found;
  std::array<Index, 2> pair{kNoTet, kNoTet};
  for (std::size_t f = 0; f < faces.face_count() && pair[0] == kNoTet; ++f) {
    if (faces.degree(f) != 2) continue;
    const FaceKey& key = faces.faces[f];
    const Index t0 = faces.tet_faces[faces.offsets[f]] / 4, t1 = faces.tet_faces[faces.offsets[f] + 1] / 4;
    // A tet with edge (key[0], key[1]) but not key[2], and one with (key[1], key[2]) but not
    // key[0], neither t0 nor t1, and not sharing a face with each other: the face's third edge
    // (key[0], key[2]) stays whole.
    const auto has = [&mesh](Index t, Index v) {
      return std::find(mesh.tets[t].begin(), mesh.tets[t].end(), v) != mesh.tets[t].end();
    };
    for (Index a = 0; a < mesh.tets.size() && pair[0] == kNoTet; ++a) {
      if (a == t0 || a == t1 || !has(a, key[0]) || !has(a, key[1]) || has(a, key[2])) continue;
      for (Index b = 0; b < mesh.tets.size(); ++b) {
        if (b == t0 || b == t1 || !has(b, key[1]) || !has(b, key[2]) || has(b, key[0])) continue;
        if (shared_edges(mesh.tets[a], mesh.tets[b]) >= 3) continue;
        pair = {a, b};
        break;
      }
    }
  }
  REQUIRE(pair[0] != kNoTet);
  DivideReport report;
  const TetMesh out = refine::divide(
      mesh, [pair](const LeafView& leaf) { return leaf.origin == pair[0] || leaf.origin == pair[1] ? 1 : 0; },
      DivideOptions{}, report);
  test::require_division_of(out, mesh);
  REQUIRE(report.steps.size() == 1);
  CHECK(report.steps[0].regular == 2);
  CHECK(report.steps[0].centroidal >= 2);
}

TEST_CASE("divide: many scattered flagged tets, every closure pattern, valid and conforming", "[refine]") {
  const TetMesh mesh = test::perturbed_box_mesh(4, 0.3, 11);
  DivideReport report;
  const TetMesh out = refine::divide(
      mesh, [](const LeafView& leaf) { return leaf.origin % 7 == 3 && !leaf.closure ? 1 : 0; }, DivideOptions{},
      report);
  test::require_division_of(out, mesh);
  REQUIRE(report.steps.size() == 1);
  CHECK(report.steps[0].halves > 0);
  CHECK(report.steps[0].quarters > 0);
  CHECK(report.steps[0].centroidal > 0);
}

TEST_CASE("divide: levels inside a box", "[refine]") {
  const TetMesh mesh = test::box_mesh(8);  // 3072 tets
  constexpr double lo = 3, hi = 5;
  std::vector<double> mean_edges;
  for (int depth = 1; depth <= 3; ++depth) {
    DivideReport report;
    test::LeafLog log;
    const auto inner = box_target(lo, hi, depth);
    const auto target = [&](const LeafView& leaf) {
      log.calls.push_back(leaf);
      return inner(leaf);
    };
    const TetMesh out = refine::divide(mesh, target, DivideOptions{}, report);
    INFO("depth " << depth);
    test::require_division_of(out, mesh);
    const std::vector<LeafView> leaves = log.last(out.tets.size());
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t t = 0; t < out.tets.size(); ++t) {
      const auto corners = out.corners(static_cast<Index>(t));
      REQUIRE(leaves[t].corners == corners);
      if (!inside_box(centroid(corners), lo, hi)) continue;
      // Every leaf inside reached the depth: its longest edge is the Kuhn tet's (sqrt 3) halved.
      REQUIRE(leaves[t].depth >= depth);
      CHECK(longest_edge(corners) <= std::sqrt(3.0) / (1 << depth) * (1 + 1e-12));
      sum += mean_edge(corners);
      ++count;
    }
    mean_edges.push_back(sum / static_cast<double>(count));

    // Far from the box (two cubes away), the input tets are untouched and keep their order.
    std::vector<TetIds> far_in, far_out;
    for (Index t = 0; t < mesh.tets.size(); ++t)
      if (!inside_box(centroid(mesh.corners(t)), lo - 2, hi + 2)) far_in.push_back(mesh.tets[t]);
    const std::set<TetIds> far_set(far_in.begin(), far_in.end());
    for (const TetIds& t : out.tets)
      if (far_set.count(t)) far_out.push_back(t);
    CHECK(far_out == far_in);

    // The family invariant: a closure leaf is a closure child of a red tet of its own depth, so
    // its corners are nodes (corners, edge midpoints, centroid) of one of the red descendants
    // of its input tet at that depth. A closure of a closure child would not be.
    for (const LeafView& leaf : leaves) {
      if (!leaf.closure) continue;
      std::vector<std::array<Vec3, 4>> level{mesh.corners(leaf.origin)}, next;
      for (int l = 0; l < leaf.depth; ++l) {
        next.clear();
        for (const auto& t : level)
          for (const auto& child : refine::detail::regular_children_corners(t, refine::detail::shortest_diagonal(t)))
            next.push_back(child);
        level.swap(next);
      }
      bool found = false;
      for (const auto& t : level) {
        std::vector<Vec3> nodes(t.begin(), t.end());
        for (const auto& e : refine::detail::kEdgeVertex) nodes.push_back(0.5 * (t[e[0]] + t[e[1]]));
        nodes.push_back(centroid(t));
        const auto is_node = [&nodes](const Vec3& p) { return std::find(nodes.begin(), nodes.end(), p) != nodes.end(); };
        found = found || std::all_of(leaf.corners.begin(), leaf.corners.end(), is_node);
      }
      REQUIRE(found);
    }

    // The same input gives the same output.
    DivideReport again;
    const TetMesh second = refine::divide(mesh, inner, DivideOptions{}, again);
    CHECK(second.points == out.points);
    CHECK(second.tets == out.tets);
    CHECK(second.boundary == out.boundary);
    CHECK(second.boundary_tags == out.boundary_tags);
    CHECK(report.steps.size() >= static_cast<std::size_t>(depth));
  }
  // The mean edge inside halves per level, within 10 %.
  for (std::size_t k = 0; k + 1 < mean_edges.size(); ++k) {
    INFO("level " << k + 1 << " mean edge " << mean_edges[k] << ", next " << mean_edges[k + 1]);
    CHECK(mean_edges[k] / mean_edges[k + 1] == Approx(2.0).epsilon(0.1));
  }
}

TEST_CASE("divide: a flagged closure leaf makes its family's parent split 1:8", "[refine]") {
  const TetMesh mesh = test::bipyramid();
  // Step 1 splits tet 0 and closes tet 1 (1:4); step 2 flags tet 1's closure leaves.
  const auto target = [](const LeafView& leaf) { return leaf.origin == 0 || leaf.closure ? 1 : 0; };
  DivideReport report;
  const TetMesh out = refine::divide(mesh, target, DivideOptions{}, report);
  test::require_division_of(out, mesh);
  REQUIRE(report.steps.size() == 2);
  CHECK(report.steps[0].quarters == 1);
  CHECK(report.steps[1].flagged == 4);
  CHECK(report.steps[1].upgraded == 1);
  CHECK(report.steps[1].regular == 1);
  CHECK(out.tets.size() == 16);
}

TEST_CASE("divide: a neighbour two levels finer upgrades the closure between them", "[refine]") {
  // Tet 0 to depth 2, tet 1 never flagged: step 2 splits edges of tet 1's 1:4 closure children
  // that are not its parent's edges, so its parent is split 1:8 and the children on the
  // shared face are closed at once.
  const TetMesh mesh = test::bipyramid();
  const auto target = [](const LeafView& leaf) { return leaf.origin == 0 ? 2 : 0; };
  DivideReport report;
  const TetMesh out = refine::divide(mesh, target, DivideOptions{}, report);
  test::require_division_of(out, mesh);
  REQUIRE(report.steps.size() == 2);
  CHECK(report.steps[1].upgraded == 1);
  CHECK(report.steps[1].regular == 8 + 1);
  CHECK(report.steps[1].quarters + report.steps[1].centroidal + report.steps[1].halves > 0);

  // The same on a box, with the finer region three levels deep.
  const TetMesh box = test::box_mesh(4);
  const TetMesh graded = refine::divide(box, box_target(1.2, 2.8, 3), DivideOptions{}, report);
  test::require_division_of(graded, box);
  std::size_t upgraded = 0;
  for (const auto& step : report.steps) upgraded += step.upgraded;
  CHECK(upgraded > 0);
}

TEST_CASE("divide: max_depth caps the depth", "[refine]") {
  const TetMesh mesh = test::box_mesh(1);
  DivideReport report;
  DivideOptions options;
  options.max_depth = 1;
  const TetMesh out = refine::divide(mesh, [](const LeafView&) { return 5; }, options, report);
  test::require_division_of(out, mesh);
  CHECK(report.steps.size() == 1);
  CHECK(out.tets.size() == 8 * mesh.tets.size());
  options.max_depth = 0;
  const TetMesh same = refine::divide(mesh, [](const LeafView&) { return 5; }, options, report);
  CHECK(same.tets == mesh.tets);
  options.max_depth = 11;
  CHECK_THROWS_AS(refine::divide(mesh, [](const LeafView&) { return 5; }, options, report), InternalError);
}

TEST_CASE("divide: an internal boundary between two regions is subdivided once, as listed", "[refine]") {
  TetMesh mesh = test::bipyramid();
  mesh.tet_regions = {1, 2};
  mesh.region_names = {{1, "upper"}, {2, "lower"}};
  mesh.boundary.push_back({0, 1, 2});  // the shared face, normal up (out of the lower tet)
  mesh.boundary_tags.push_back(9);
  DivideReport report;
  const TetMesh out = refine::divide(mesh, [](const LeafView& leaf) { return leaf.origin == 1 ? 1 : 0; },
                                     DivideOptions{}, report);
  // The validator knows no internal faces; check the pieces directly.
  std::vector<TriangleIds> internal;
  for (std::size_t b = 0; b < out.boundary.size(); ++b)
    if (out.boundary_tags[b] == 9) internal.push_back(out.boundary[b]);
  REQUIRE(internal.size() == 4);
  Vec3 area{};
  for (const auto& f : internal) area += test::area_vector(out.points[f[0]], out.points[f[1]], out.points[f[2]]);
  const Vec3 listed = test::area_vector(mesh.points[0], mesh.points[1], mesh.points[2]);
  CHECK(norm(area - listed) <= 1e-14);
  CHECK(out.tet_regions.size() == out.tets.size());
  CHECK(std::count(out.tet_regions.begin(), out.tet_regions.end(), 2) == 8);
}

TEST_CASE("divide: a child made flat by rounding names its input tet", "[refine]") {
  // A tet one ulp high at z = 1: the midpoints of its edges to the apex round down onto the
  // base plane (2 + 2^-52 is not a double), so the corner child at a base vertex is flat.
  TetMesh mesh;
  mesh.points = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {0.25, 0.25, 1 + 0x1p-52}};
  mesh.tets = {{0, 1, 2, 3}};
  mesh.tet_regions = {1};
  for (int i = 0; i < 4; ++i) {
    mesh.boundary.push_back(tet_face(mesh.tets[0], i));
    mesh.boundary_tags.push_back(1);
  }
  REQUIRE(orient3d(mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]) == Orientation::Positive);
  DivideReport report;
  try {
    (void)refine::divide(mesh, [](const LeafView&) { return 1; }, DivideOptions{}, report);
    FAIL("no MeshingError");
  } catch (const MeshingError& error) {
    CHECK(std::string(error.what()).find("input tet 0") != std::string::npos);
  }
}

TEST_CASE("divide: neighbouring input tets with targets 0 to 3 at random, on a perturbed box", "[refine]") {
  const TetMesh mesh = test::perturbed_box_mesh(3, 0.3, 5);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto target = [seed](const LeafView& leaf) {
      std::uint64_t z = (leaf.origin + 1) * 0x9e3779b97f4a7c15ULL + seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z ^= z >> 27;
      return static_cast<int>(z % 4);
    };
    DivideReport report;
    const TetMesh out = refine::divide(mesh, target, DivideOptions{}, report);
    INFO("seed " << seed);
    test::require_division_of(out, mesh);
    std::size_t upgraded = 0, centroidal = 0;
    for (const auto& step : report.steps) {
      upgraded += step.upgraded;
      centroidal += step.centroidal;
    }
    CHECK(upgraded > 0);
    CHECK(centroidal > 0);
  }
}
