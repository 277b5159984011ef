// remesh_surface on a surface with sharp features: a 3 x 1 x 0.5 box given as 12 long skinny
// triangles, remeshed at 1/10 of its unit side. Its edges are creases and its corners feature
// corners: they must come out exactly (every facet inside one face plane, the 8 corners present,
// the volume exact), and with one tag per face the tags must stay on their faces.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "remesh_support.hpp"

using namespace tetfront;
using namespace tetfront::remesh_test;

namespace {

constexpr double kX = 3.0, kY = 1.0, kZ = 0.5;

// The face (1..6, numbered as skinny_box's tags) whose plane holds p to `tol`, or 0.
int face_of(const Vec3& p, double tol) {
  const double planes[6][2] = {{2, 0}, {2, kZ}, {1, 0}, {1, kY}, {0, 0}, {0, kX}};
  for (int q = 0; q < 6; ++q)
    if (std::abs(p[static_cast<int>(planes[q][0])] - planes[q][1]) <= tol) return q + 1;
  return 0;
}

bool on_face(const Vec3& p, int face, double tol) {
  const double planes[6][2] = {{2, 0}, {2, kZ}, {1, 0}, {1, kY}, {0, 0}, {0, kX}};
  return std::abs(p[static_cast<int>(planes[face - 1][0])] - planes[face - 1][1]) <= tol;
}

void check_box(bool tags_per_face) {
  const SurfaceMesh in = skinny_box(tags_per_face);
  const double s = 0.1;
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(in, [s](const Vec3&) { return s; }, RemeshOptions{}, std::nullopt, report);
  INFO("tags per face " << tags_per_face << ": facets " << out.size() << " min angle " << report.min_angle_deg
                        << " off features " << report.min_angle_deg_off_features << " below 25 " << report.facets_below_25_deg << " within 1.5 "
                        << report.edges_within_1_5 << " seconds " << report.seconds);
  CHECK(report.feature_edges == 12);
  CHECK(report.feature_corners == 8);
  const OrderedSurface ordered = require_valid(out);
  CHECK(ordered.facets_flipped == 0);
  REQUIRE(ordered.shells.size() == 1);

  const double tol = 1e-12 * kX;
  for (const Vec3& p : out.points) {
    REQUIRE(face_of(p, tol) != 0);
    REQUIRE(p.x >= -tol);
    REQUIRE(p.x <= kX + tol);
    REQUIRE(p.y >= -tol);
    REQUIRE(p.y <= kY + tol);
    REQUIRE(p.z >= -tol);
    REQUIRE(p.z <= kZ + tol);
  }
  // Every facet lies in one face plane (no facet cuts a box edge), with that face's tag.
  for (Index t = 0; t < out.size(); ++t) {
    const auto c = out.corners(t);
    const Vec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
    const int face = face_of(centroid, tol);
    REQUIRE(face != 0);
    REQUIRE(on_face(c[0], face, tol));
    REQUIRE(on_face(c[1], face, tol));
    REQUIRE(on_face(c[2], face, tol));
    if (tags_per_face) REQUIRE(out.tags[t] == face);
  }
  for (const Vec3& corner : in.points) CHECK(std::count(out.points.begin(), out.points.end(), corner) == 1);
  CHECK(enclosed_volume(out) == Approx(kX * kY * kZ).epsilon(1e-9));

  const Measures q = measure(out, [s](const Vec3&) { return s; });
  CHECK(q.within_1_5 >= 0.95);
  // Away from the creases the target holds; next to them a few facets may fall short of it.
  CHECK(report.min_angle_deg_off_features >= 25.0);
  CHECK(report.facets_below_25_deg * 100 <= out.size());
  CHECK(q.min_angle_deg >= 20.0);
}

}  // namespace

TEST_CASE("remesh_surface: box of 12 skinny facets, creases and corners kept exactly", "[surface][remesh]") {
  check_box(false);
}

TEST_CASE("remesh_surface: box with one tag per face, tags kept per face", "[surface][remesh]") { check_box(true); }

TEST_CASE("remesh_surface: cylinder rims stay sharp and round", "[surface][remesh]") {
  // A coarse cylinder (16 points per rim: turning by 22.5 degrees, under the feature angle, so
  // the rims are corner-free feature loops), remeshed 3x finer: the rims are creases whose curve
  // goes through the input polyline smoothly, so the new rim nodes lie near the true circle,
  // much nearer than the chords' sagitta, and exactly in the caps' planes.
  ShapeSpec spec;
  spec.kind = ShapeKind::Cylinder;
  spec.radius = 1.0;
  spec.axis = {0, 0, 2};
  const SurfaceMesh in = mesh_shape(spec, 2 * kPi / 16);
  const double s = 2 * kPi / 48;
  RemeshReport report;
  const SurfaceMesh out = remesh_surface(in, [s](const Vec3&) { return s; }, RemeshOptions{}, std::nullopt, report);
  INFO("facets " << out.size() << " min angle " << report.min_angle_deg << " off features "
                 << report.min_angle_deg_off_features << " within 1.5 " << report.edges_within_1_5);
  CHECK(report.feature_corners == 0);
  const OrderedSurface ordered = require_valid(out);
  CHECK(ordered.facets_flipped == 0);
  // Rim nodes: the ends of the output edges between a cap facet (all corners in the cap plane,
  // to rounding: the patches reproduce a plane up to a few ulps) and a side facet.
  const auto in_plane = [](const Vec3& p, double z) { return std::abs(p.z - z) <= 1e-12; };
  const auto in_cap = [&](Index t) {
    const auto c = out.corners(t);
    return (in_plane(c[0], 0) && in_plane(c[1], 0) && in_plane(c[2], 0)) ||
           (in_plane(c[0], 2) && in_plane(c[1], 2) && in_plane(c[2], 2));
  };
  const EdgeTriangles et = build_edge_triangles(out);
  std::vector<Index> rim;
  for (std::size_t k = 0; k < et.edge_count(); ++k)
    if (in_cap(et.triangles[et.offsets[k]]) != in_cap(et.triangles[et.offsets[k] + 1]))
      rim.insert(rim.end(), et.edges[k].begin(), et.edges[k].end());
  std::sort(rim.begin(), rim.end());
  rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  double rim_error = 0.0;
  for (const Index v : rim) rim_error = std::max(rim_error, std::abs(std::hypot(out.points[v].x, out.points[v].y) - 1.0));
  const std::size_t rim_nodes = rim.size();
  const double chord_sagitta = 1.0 - std::cos(kPi / 16);
  INFO("rim nodes " << rim_nodes << " max |r - 1| " << rim_error << " chord sagitta " << chord_sagitta);
  CHECK(rim_nodes >= 2 * 40);
  CHECK(rim_error < chord_sagitta / 4);
  CHECK(report.edges_within_1_5 >= 0.95);
  CHECK(report.min_angle_deg_off_features >= 25.0);
}
