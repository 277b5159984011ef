// Closure: the Schönhardt prism (no tetrahedrization without a Steiner point), the Unclosed
// outcome when Steiner points are not allowed, and gap regeneration forced by options that
// starve the ordinary front.
#include <catch2/catch.hpp>

#include "geom/predicates.hpp"
#include "mesh_checks.hpp"
#include "shapes.hpp"

using namespace tetfront;
using namespace tetfront::test;

namespace {
// The witness that the prism is twisted the Schönhardt way: the diagonal of each side quad
// that the facets do not use runs outside the solid (its midpoint is on the outer side of a
// facet), so every tet on the six vertices has an edge outside and no tetrahedrization
// without extra points exists.
bool convex_diagonals_outside(const SurfaceMesh& s) {
  for (Index i = 0; i < 3; ++i) {
    const Index a = i, b = (i + 1) % 3, ta = 3 + i, tb = 3 + (i + 1) % 3;
    // The diagonal not used by the facets.
    bool uses_a_tb = false;
    for (const TriangleIds& f : s.triangles) {
      int hits = 0;
      for (Index v : f) hits += (v == a || v == tb);
      uses_a_tb = uses_a_tb || hits == 2;
    }
    const Vec3 m = uses_a_tb ? 0.5 * (s.points[b] + s.points[ta]) : 0.5 * (s.points[a] + s.points[tb]);
    // The midpoint of the unused diagonal must be outside: on the positive side of a facet
    // of its quad.
    bool outside = false;
    for (const TriangleIds& f : s.triangles)
      outside = outside || orient3d(s.points[f[0]], s.points[f[1]], s.points[f[2]], m) == Orientation::Positive;
    if (!outside) return false;
  }
  return true;
}

// One candidate checked per face, no ball growth and no deferral: many faces get stuck and
// closure has to do the work.
FrontOptions starved_front() {
  FrontOptions options;
  options.max_candidates_checked = 1;
  options.search_radius_growths = 0;
  options.max_deferrals = 0;
  options.search_radius_factor = 0.5;
  return options;
}
}  // namespace

TEST_CASE("run_front: the Schönhardt prism is meshed with a Steiner point inside", "[front]") {
  const SurfaceMesh s = schonhardt_prism(30.0);
  REQUIRE(s.points.size() == 6);
  REQUIRE(s.size() == 8);
  REQUIRE(convex_diagonals_outside(s));
  StageReport report;
  const FrontResult r = run_simple(s, {}, 1.0, &report);
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  REQUIRE(r.steiner_points >= 1);
  CHECK(report.figure("steiner_points") == static_cast<double>(r.steiner_points));
  // Steiner points come after the surface points, strictly inside: never on the boundary.
  for (std::size_t p = s.points.size(); p < r.mesh.points.size(); ++p)
    for (const TriangleIds& f : s.triangles)
      CHECK(orient3d(s.points[f[0]], s.points[f[1]], s.points[f[2]], r.mesh.points[p]) == Orientation::Negative);
}

TEST_CASE("run_front: without Steiner points the Schönhardt prism comes back Unclosed", "[front]") {
  const SurfaceMesh s = schonhardt_prism(30.0);
  FrontOptions options;
  options.allow_steiner = false;
  options.gap_regeneration_attempts = 1;
  StageReport report;
  const FrontResult r = run_simple(s, {}, 1.0, &report, options);
  REQUIRE(r.status == FrontStatus::Unclosed);
  REQUIRE(r.unclosed.size() == 1);
  CHECK(r.unclosed[0].faces_left > 0);
  CHECK(r.unclosed[0].radius > 0.0);
  CHECK(report.figure("unclosed_regions") == 1.0);
  CHECK(r.steiner_points == 0);
}

TEST_CASE("run_front: a starved front still closes by regeneration and Steiner points", "[front]") {
  const VoxelShape shape{uniform_coordinates(0, 1, 4), uniform_coordinates(0, 1, 4), uniform_coordinates(0, 1, 4),
                         [](int, int, int) { return true; }};
  const SurfaceMesh s = voxel_surface(shape);
  StageReport report;
  const FrontResult r = run_simple(s, voxel_seeds(shape), 0.25, &report, starved_front());
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  CHECK(report.figure("parked_faces") > 0.0);
  CHECK(report.figure("gap_regenerations") > 0.0);
}

TEST_CASE("run_front: a star cavity whose fan fails the exact checks gives its faces back (issue 10)", "[front]") {
  // A 3 x 3 x 3 block with its middle cell a cavity, no interior nodes, a starved front and no
  // regeneration: the outer shell's pocket is star-shaped around points inside the inner cube,
  // so fill_star_cavity finds a P that sees it whole, but the fan crosses the inner shell and
  // fails fan_is_valid. Those faces must go back into the queue (they were un-parked and left
  // out of it before; the sanitizer build's paranoid check after the branch names such a face),
  // and the block still closes, valid.
  const VoxelShape shape{uniform_coordinates(0, 3, 3), uniform_coordinates(0, 3, 3), uniform_coordinates(0, 3, 3),
                         [](int i, int j, int k) { return !(i == 1 && j == 1 && k == 1); }};
  const SurfaceMesh s = voxel_surface(shape);
  FrontOptions options = starved_front();
  options.gap_regeneration_attempts = 0;
  StageReport report;
  const FrontResult r = run_simple(s, {}, 1.0, &report, options);
  CHECK(report.figure("star_fans_rejected") > 0.0);  // the branch is reached
  const CheckedMesh check = check_front_output(r, s);
  INFO(check.problems);
  REQUIRE(check.valid);
  CHECK(check.regions == 1);
}
