// remesh_surface: the region option (only the facets in a box change, the others come out bit
// for bit), determinism, option and input errors, and a speed figure ([.bench], Release).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "remesh_support.hpp"

using namespace tetfront;
using namespace tetfront::remesh_test;

namespace {

using FacetKey = std::array<double, 10>;  // 9 coordinates + tag

FacetKey key_of(const SurfaceMesh& m, Index t) {
  const auto c = m.corners(t);
  return {c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z, static_cast<double>(m.tags[t])};
}

}  // namespace

TEST_CASE("remesh_surface: region, only the facets in the box change", "[surface][remesh]") {
  SurfaceMesh in = icosphere_320();
  for (Index t = 0; t < in.size(); ++t) in.tags[t] = 7;
  in.tag_names[7] = "hull";
  RemeshRegion region;
  region.box.add({0.3, -2, -2});
  region.box.add({2, 2, 2});
  const double s = mean_edge_length(in) / 3.0;
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(in, [s](const Vec3&) { return s; }, RemeshOptions{}, region, report);
  INFO("facets " << out.size() << " min angle " << report.min_angle_deg);
  const OrderedSurface ordered = require_valid(out);
  CHECK(ordered.facets_flipped == 0);
  CHECK(out.tag_names == in.tag_names);

  std::vector<FacetKey> output_keys;
  for (Index t = 0; t < out.size(); ++t) output_keys.push_back(key_of(out, t));
  std::sort(output_keys.begin(), output_keys.end());
  std::size_t kept = 0, inside = 0;
  for (Index t = 0; t < in.size(); ++t) {
    const auto c = in.corners(t);
    const Vec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
    if (centroid.x >= 0.3) {
      ++inside;
      continue;
    }
    ++kept;
    REQUIRE(std::binary_search(output_keys.begin(), output_keys.end(), key_of(in, t)));
  }
  REQUIRE(kept > 0);
  REQUIRE(inside > 0);
  // The remeshed part is finer: about 9x the facets of the region, all beyond the border.
  const std::size_t changed = out.size() - kept;
  CHECK(changed > 5 * inside);
  for (Index t = 0; t < out.size(); ++t) {
    if (std::binary_search(output_keys.begin(), output_keys.end(), key_of(out, t))) {
      const auto c = out.corners(t);
      if (((c[0] + c[1] + c[2]) / 3.0).x < 0.3) continue;
    }
    const auto c = out.corners(t);
    CHECK(std::max({c[0].x, c[1].x, c[2].x}) > 0.2);
  }
}

TEST_CASE("remesh_surface: two runs give the same mesh", "[surface][remesh]") {
  const SurfaceMesh in = icosphere_320();
  const auto spacing = [](const Vec3& p) { return 0.08 + 0.1 * std::abs(p.z); };
  RemeshReport r1, r2;
  const SurfaceMesh a = remesh_surface(in, spacing, RemeshOptions{}, std::nullopt, r1);
  const SurfaceMesh b = remesh_surface(in, spacing, RemeshOptions{}, std::nullopt, r2);
  REQUIRE(a.points.size() == b.points.size());
  CHECK(a.points == b.points);
  CHECK(a.triangles == b.triangles);
  CHECK(a.tags == b.tags);
  CHECK(r1.splits == r2.splits);
  CHECK(r1.flips == r2.flips);
}

TEST_CASE("remesh_surface: bad options, spacing and input are input errors", "[surface][remesh]") {
  const SurfaceMesh in = icosphere_320();
  const auto uniform = [](const Vec3&) { return 0.3; };
  RemeshReport report;
  RemeshOptions o;
  o.feature_angle_deg = 0.0;
  CHECK_THROWS_AS(remesh_surface(in, uniform, o, std::nullopt, report), InputError);
  o = RemeshOptions{};
  o.iterations = 0;
  CHECK_THROWS_AS(remesh_surface(in, uniform, o, std::nullopt, report), InputError);
  CHECK_THROWS_AS(remesh_surface(in, [](const Vec3& p) { return p.x > 0.5 ? 0.0 : 0.3; }, RemeshOptions{},
                                 std::nullopt, report),
                  InputError);
  SurfaceMesh open = in;
  open.triangles.pop_back();
  open.tags.pop_back();
  CHECK_THROWS_AS(remesh_surface(open, uniform, RemeshOptions{}, std::nullopt, report), InputError);
  CHECK_NOTHROW(remesh_surface(in, uniform, RemeshOptions{}, std::nullopt, report));
}

TEST_CASE("remesh_surface: speed on ~100k output facets", "[surface][remesh][.bench]") {
  const SurfaceMesh in = icosphere_320();
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(in, [](const Vec3&) { return 0.0165; }, RemeshOptions{}, std::nullopt, report);
  const Measures q = measure(out, [](const Vec3&) { return 0.0165; });
  WARN("facets " << out.size() << " in " << report.seconds << " s: " << out.size() / report.seconds
                 << " facets/s; min angle " << q.min_angle_deg << ", within 1.5 " << q.within_1_5 << ", splits "
                 << report.splits << " collapses " << report.collapses << " flips " << report.flips);
  CHECK(out.size() > 50000);
  CHECK(q.within_1_5 >= 0.95);
}

TEST_CASE("remesh_surface: region by tag, only the chosen tag's facets change", "[surface][remesh]") {
  // The box with one tag per face; only face 2 (z = 0.5) is remeshed, the other faces keep their
  // two facets each.
  const SurfaceMesh in = skinny_box(true);
  RemeshRegion region;
  region.tags = {2};
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(in, [](const Vec3&) { return 0.1; }, RemeshOptions{}, region, report);
  require_valid(out);
  std::size_t on_face_2 = 0;
  for (Index t = 0; t < out.size(); ++t) on_face_2 += out.tags[t] == 2;
  CHECK(out.size() - on_face_2 == 10);
  CHECK(on_face_2 > 100);
  CHECK(enclosed_volume(out) == Approx(1.5).epsilon(1e-9));
  for (Index t = 0; t < in.size(); ++t) {
    if (in.tags[t] == 2) continue;
    const FacetKey k = key_of(in, t);
    bool found = false;
    for (Index u = 0; u < out.size() && !found; ++u) found = key_of(out, u) == k;
    CHECK(found);
  }
}
