// The front on domains with more than one shell or body, and on hard proportions: two
// disjoint cubes, a cube with a cubic cavity, an L-shaped prism (re-entrant edge), a thin
// slab, a strongly graded box.
#include <catch2/catch.hpp>

#include "mesh_checks.hpp"
#include "shapes.hpp"

using namespace tetfront;
using namespace tetfront::test;

TEST_CASE("run_front: two disjoint cubes are two regions, numbered by lowest facet", "[front]") {
  // Cells 0-1 and 3-4 along x of a 5 x 2 x 2 grid: two 2 x 2 x 2 cubes with a gap.
  const VoxelShape shape{uniform_coordinates(0, 5, 5), uniform_coordinates(0, 2, 2), uniform_coordinates(0, 2, 2),
                         [](int i, int, int) { return i != 2; }};
  const SurfaceMesh s = voxel_surface(shape);
  const FrontResult r = run_simple(s, voxel_seeds(shape), 1.0);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  REQUIRE(check.regions == 2);
  // The body holding facet 0 is region 1.
  for (std::size_t t = 0; t < r.mesh.tets.size(); ++t) {
    const auto c = r.mesh.corners(static_cast<Index>(t));
    const bool left = c[0].x + c[1].x + c[2].x + c[3].x < 4 * 2.5;
    const bool facet0_left = s.points[s.triangles[0][0]].x < 2.5;
    CHECK(r.mesh.tet_regions[t] == ((left == facet0_left) ? 1 : 2));
  }
}

TEST_CASE("run_front: a cube with a cubic cavity (inner shell facing the hole)", "[front]") {
  const VoxelShape shape{uniform_coordinates(0, 1, 5), uniform_coordinates(0, 1, 5), uniform_coordinates(0, 1, 5),
                         [](int i, int j, int k) { return !(i >= 1 && i <= 3 && j >= 1 && j <= 3 && k == 2); }};
  const SurfaceMesh s = voxel_surface(shape);
  const FrontResult r = run_simple(s, voxel_seeds(shape), 0.2);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  CHECK(check.regions == 1);
}

TEST_CASE("run_front: an L-shaped prism (re-entrant corner)", "[front]") {
  const VoxelShape shape{uniform_coordinates(0, 2, 6), uniform_coordinates(0, 2, 6), uniform_coordinates(0, 1, 3),
                         [](int i, int j, int) { return i < 3 || j < 3; }};
  const SurfaceMesh s = voxel_surface(shape);
  const FrontResult r = run_simple(s, voxel_seeds(shape), 1.0 / 3);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
}

TEST_CASE("run_front: a thin slab, thickness 1/50 of its length", "[front]") {
  const VoxelShape shape{uniform_coordinates(0, 1, 50), uniform_coordinates(0, 0.2, 10),
                         uniform_coordinates(0, 0.02, 1), [](int, int, int) { return true; }};
  const SurfaceMesh s = voxel_surface(shape);
  StageReport report;
  const FrontResult r = run_simple(s, voxel_seeds(shape), 0.02, &report);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  WARN("thin slab: " << r.mesh.tets.size() << " tets, mean rho " << r.mean_radius_ratio << ", steiner "
                     << r.steiner_points);
}

TEST_CASE("run_front: a strongly graded box (cell sizes varying 20x)", "[front]") {
  const std::vector<double> graded = graded_coordinates(0, 1, 0.025, 0.5);
  // The same grading on every axis: cells from 0.025 at the origin corner to 0.5 opposite.
  const VoxelShape cube{graded, graded, graded, [](int, int, int) { return true; }};
  const SurfaceMesh s = voxel_surface(cube);
  const std::vector<Vec3> nodes = voxel_seeds(cube);
  StageReport report;
  const auto spacing = [&graded](const Vec3& p) {
    // The local cell size along x (the grading is the same on every axis).
    double h = graded.back() - graded[graded.size() - 2];
    for (std::size_t i = 0; i + 1 < graded.size(); ++i)
      if (p.x <= graded[i + 1]) {
        h = graded[i + 1] - graded[i];
        break;
      }
    return h;
  };
  const FrontResult r = run_front(s, nodes, spacing, FrontOptions{}, report);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  WARN("graded: " << graded.size() - 1 << " cells per axis, " << r.mesh.tets.size() << " tets, mean rho "
                  << r.mean_radius_ratio << ", steiner " << r.steiner_points << ", regenerations "
                  << r.gap_regenerations);
}
