// The front on convex domains: the orientation convention, a cube, a subdivided cube with a
// lattice of interior nodes, an icosphere; determinism.
#include <catch2/catch.hpp>

#include <cmath>

#include "geom/predicates.hpp"
#include "mesh_checks.hpp"
#include "quality/quality_stats.hpp"
#include "shapes.hpp"

using namespace tetfront;
using namespace tetfront::test;

namespace {
VoxelShape solid_box(int n, double side = 1.0) {
  return {uniform_coordinates(0, side, n), uniform_coordinates(0, side, n), uniform_coordinates(0, side, n),
          [](int, int, int) { return true; }};
}
}  // namespace

TEST_CASE("run_front: the unit tet's four faces give one tet, on the inner side of each", "[front]") {
  const SurfaceMesh s = single_tet();
  const FrontResult r = run_simple(s, {}, 1.0);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  REQUIRE(r.mesh.tets.size() == 1);
  // The convention the front relies on: the fourth point of the tet built on an outward facet
  // (c1, c2, c3) makes orient3d(c1, c2, c3, P) Negative.
  for (std::size_t f = 0; f < s.size(); ++f) {
    const TriangleIds& v = s.triangles[f];
    const Index apex = 6 - v[0] - v[1] - v[2];
    CHECK(orient3d(s.points[v[0]], s.points[v[1]], s.points[v[2]], s.points[apex]) == Orientation::Negative);
  }
  const auto c = r.mesh.corners(0);
  CHECK(orient3d(c[0], c[1], c[2], c[3]) == Orientation::Positive);
  CHECK(r.mesh.region_names.at(1) == "region1");
  CHECK(r.mesh.boundary_names == s.tag_names);
}

TEST_CASE("run_front: a cube of 12 facets without interior nodes", "[front]") {
  const SurfaceMesh s = voxel_surface(solid_box(1));
  REQUIRE(s.size() == 12);
  const FrontResult r = run_simple(s, {}, 1.0);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  CHECK(r.mesh.tets.size() >= 5);
  CHECK(r.mesh.tets.size() <= 6);
  CHECK(r.steiner_points == 0);
  CHECK(r.mesh.points.size() == 8);
}

TEST_CASE("run_front: subdivided cube with a body-centred lattice", "[front]") {
  const int n = GENERATE(2, 5);
  const VoxelShape shape = solid_box(n);
  const SurfaceMesh s = voxel_surface(shape);
  const std::vector<Vec3> nodes = voxel_seeds(shape);
  StageReport report;
  const FrontResult r = run_simple(s, nodes, 1.0 / n, &report);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  CHECK(check.regions == 1);
  CHECK(report.figure("interior_nodes_used") == static_cast<double>(nodes.size()));
  CHECK(report.figure("tets") == static_cast<double>(r.mesh.tets.size()));
  CHECK(r.mesh.points.size() == s.points.size() + nodes.size());
}

TEST_CASE("run_front: icosphere level 3 with lattice nodes, quality straight out of the front", "[front]") {
  const SurfaceMesh s = icosphere(3, 1.0);
  const double h = 0.16;
  const std::vector<Vec3> nodes = lattice_seeds(s, h, 0.6 * h, [](const Vec3& p) { return norm(p) < 1.0; });
  StageReport report;
  const FrontResult r = run_simple(s, nodes, h, &report);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  const QualityStats q = compute_quality(r.mesh);
  WARN("icosphere: " << r.mesh.tets.size() << " tets, mean rho " << q.rho_mean << ", min rho " << q.rho_min
                     << ", min dihedral " << q.dihedral_min_deg << ", slivers " << q.sliver_count << ", steiner "
                     << r.steiner_points << ", regenerations " << r.gap_regenerations << ", tets/s "
                     << report.figure("tets_per_second") << ", bytes/tet " << report.figure("bytes_per_tet"));
  CHECK(q.rho_mean >= 0.7);
  CHECK(r.mean_radius_ratio == Approx(q.rho_mean).epsilon(1e-9));
}

TEST_CASE("run_front: the same input twice gives identical meshes", "[front]") {
  const SurfaceMesh s = icosphere(2, 1.0);
  const std::vector<Vec3> nodes = lattice_seeds(s, 0.3, 0.18, [](const Vec3& p) { return norm(p) < 1.0; });
  const FrontResult a = run_simple(s, nodes, 0.3);
  const FrontResult b = run_simple(s, nodes, 0.3);
  REQUIRE(check_front_output(a, s).valid);
  CHECK(a.mesh.points == b.mesh.points);
  CHECK(a.mesh.tets == b.mesh.tets);
  CHECK(a.mesh.tet_regions == b.mesh.tet_regions);
}
