#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>

#include "perturbed_box.hpp"
#include "quality/quality_stats.hpp"
#include "quality/validate.hpp"
#include "repair/repair.hpp"
#include "repair/tet_quality.hpp"

using namespace tetfront;

namespace {

using test::require_same_boundary;
using test::require_valid;

double worst_quality(const TetMesh& mesh) {
  double worst = 2.0;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    worst = std::min(worst, repair::tet_quality(c[0], c[1], c[2], c[3]));
  }
  return worst;
}

// The faces that only one tet has become the boundary, tag 1.
void set_boundary_from_faces_used_once(TetMesh& mesh) {
  std::map<FaceKey, int> uses;
  for (const TetIds& t : mesh.tets)
    for (int f = 0; f < 4; ++f) ++uses[face_key(tet_face(t, f))];
  for (const TetIds& t : mesh.tets)
    for (int f = 0; f < 4; ++f)
      if (uses[face_key(tet_face(t, f))] == 1) mesh.boundary.push_back(tet_face(t, f));
  mesh.boundary_tags.assign(mesh.boundary.size(), 1);
}

}  // namespace

TEST_CASE("tet_quality: 1 for the regular tet, small for a sliver and a needle", "[repair]") {
  const Vec3 a{1, 1, 1}, b{1, -1, -1}, c{-1, -1, 1}, d{-1, 1, -1};
  CHECK(repair::tet_quality(a, b, c, d) == Approx(1.0).epsilon(1e-12));
  // A sliver: four points near a square, lifted alternately.
  CHECK(repair::tet_quality({0, 0, 0}, {1, 0, 0.01}, {0, 1, 0.01}, {1, 1, 0}) < 0.05);
  CHECK(repair::tet_quality({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}) == repair::kInvertedQuality);
  const repair::TetShape needle = repair::tet_shape({0, 0, 0}, {1, 0, 0}, {0.5, 0.8, 0}, {0.5, 0.3, 20});
  CHECK(needle.quality < 0.3);
}

TEST_CASE("repair_mesh: a perturbed box comes out valid, boundary kept, worst quality raised", "[repair]") {
  const TetMesh input = test::perturbed_box_mesh(6, 0.45, 7);
  const SurfaceMesh surface = boundary_surface(input);
  require_valid(input, surface);
  const double worst_before = worst_quality(input);
  REQUIRE(worst_before < 0.2);  // the field makes bad tets, or the test means nothing

  deck::RepairOptions options;
  repair::RepairReport report;
  const TetMesh output = repair::repair_mesh(input, options, report);
  require_valid(output, surface);
  require_same_boundary(output, input);
  const double worst_after = worst_quality(output);
  INFO("worst quality " << worst_before << " -> " << worst_after << ", slivers " << report.slivers_before << " -> "
                        << report.slivers_after << ", ops " << report.rounds_record.operations.total());
  CHECK(worst_after > worst_before);
  CHECK(report.worst_quality_after == Approx(worst_after));
  CHECK(report.slivers_after < report.slivers_before + 1);
  CHECK(report.below_target_after < report.below_target_before);
  CHECK(report.rounds_record.operations.total() > 0);
  const auto& removed = report.rounds_record.slivers_removed;
  // Every sliver that went is credited to the pass it went in.
  CHECK(removed.flips + removed.moves + removed.removals + removed.insertions >=
        report.slivers_before - report.slivers_after);
}

TEST_CASE("repair_mesh: each operation alone keeps the mesh valid and never lowers the worst", "[repair]") {
  const TetMesh input = test::perturbed_box_mesh(5, 0.45, 11);
  const SurfaceMesh surface = boundary_surface(input);
  const double worst_before = worst_quality(input);
  for (int kind = 0; kind < 4; ++kind) {
    repair::Improver improver(input, deck::RepairOptions{}.target_quality);
    repair::OperationCounts done;
    switch (kind) {
      case 0: done = improver.flip_pass(0.45); break;
      case 1: done = improver.smooth_pass(repair::MoveRule::Optimize, 0.45); break;
      case 2: done = improver.smooth_pass(repair::MoveRule::Laplacian, 2.0); break;
      default: done = improver.insert_pass(0.45); break;
    }
    const TetMesh output = std::move(improver).finish();
    INFO("operation kind " << kind << ": " << done.total() << " changes");
    CHECK(done.total() > 0);
    require_valid(output, surface);
    CHECK(worst_quality(output) >= worst_before);
  }
}

TEST_CASE("repair_mesh: a good mesh comes back unchanged, bit for bit", "[repair]") {
  const TetMesh box = test::box_mesh(4);  // Kuhn tets: quality 0.72, above the target
  deck::RepairOptions options;
  repair::RepairReport report;
  const TetMesh output = repair::repair_mesh(box, options, report);
  CHECK(report.rounds_record.operations.total() == 0);
  CHECK(output.tets == box.tets);
  CHECK(output.points == box.points);
}

TEST_CASE("repair_mesh: the same input gives the same output", "[repair]") {
  const TetMesh input = test::perturbed_box_mesh(5, 0.45, 3);
  deck::RepairOptions options;
  repair::RepairReport first_report, second_report;
  const TetMesh first = repair::repair_mesh(input, options, first_report);
  const TetMesh second = repair::repair_mesh(input, options, second_report);
  CHECK(first.tets == second.tets);
  CHECK(first.points == second.points);
}

TEST_CASE("find_slivers: a sliver at a boundary edge whose faces are both boundary is forced", "[repair]") {
  // One flat tet alone: all four faces are boundary, every edge has two boundary faces.
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0.02}, {0, 1, 0.02}, {1, 1, 0}};
  mesh.tets = {{0, 1, 2, 3}};
  if (orient3d(mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]) != Orientation::Positive)
    std::swap(mesh.tets[0][2], mesh.tets[0][3]);
  mesh.tet_regions = {1};
  for (int f = 0; f < 4; ++f) mesh.boundary.push_back(tet_face(mesh.tets[0], f));
  mesh.boundary_tags.assign(4, 1);
  const std::vector<repair::Sliver> slivers = repair::find_slivers(mesh, 10.0);
  REQUIRE(slivers.size() == 1);
  CHECK(slivers[0].forced_by_surface);
  CHECK(slivers[0].min_dihedral_deg < 10.0);
}

TEST_CASE("find_slivers: a sliver on a skinny boundary facet is forced, the same tet inside is not", "[repair]") {
  // Facet ABC has a 5.1 deg angle at A; D stands above A, so the dihedral at AD (not a boundary
  // edge) is that same 5.1 deg, and no apex over ABC would open it far.
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {10, 0, 0}, {10, 0.9, 0}, {0, 0, 5}};
  mesh.tets = {{0, 1, 2, 3}};
  if (orient3d(mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]) != Orientation::Positive)
    std::swap(mesh.tets[0][2], mesh.tets[0][3]);
  mesh.tet_regions = {1};
  mesh.boundary = {{0, 1, 2}};
  mesh.boundary_tags = {1};
  std::vector<repair::Sliver> slivers = repair::find_slivers(mesh, 10.0);
  REQUIRE(slivers.size() == 1);
  CHECK(slivers[0].min_dihedral_deg < 6.0);
  CHECK(slivers[0].forced_by_surface);
  CHECK(slivers[0].facets[0] == 0);
  CHECK(slivers[0].facets[1] == kNoIndex);
  // The same tet inside the domain (no boundary facet of its own): nothing forces it.
  mesh.boundary.clear();
  mesh.boundary_tags.clear();
  slivers = repair::find_slivers(mesh, 10.0);
  REQUIRE(slivers.size() == 1);
  CHECK_FALSE(slivers[0].forced_by_surface);
}

TEST_CASE("remove_pass: a vertex squeezed against the boundary is collapsed away", "[repair]") {
  TetMesh mesh = test::box_mesh(2);
  const Index v = (1 * 3 + 1) * 3 + 1;  // (1, 1, 1), the only interior point
  REQUIRE(mesh.points[v] == Vec3{1, 1, 1});
  // Towards the bottom face, as far as every tet stays positive: a thin layer under it.
  for (double z = 0.02; z < 1.0; z *= 1.5) {
    mesh.points[v] = {1, 1, z};
    bool positive = true;
    for (Index t = 0; t < mesh.tets.size(); ++t) {
      const auto c = mesh.corners(t);
      positive = positive && orient3d(c[0], c[1], c[2], c[3]) == Orientation::Positive;
    }
    if (positive) break;
  }
  const SurfaceMesh surface = boundary_surface(mesh);
  require_valid(mesh, surface);
  const double worst_before = worst_quality(mesh);
  REQUIRE(worst_before < 0.2);
  repair::Improver improver(mesh, 0.45);
  const repair::OperationCounts done = improver.remove_pass(0.45);
  CHECK(done.removals == 1);
  const TetMesh output = std::move(improver).finish();
  require_valid(output, surface);
  CHECK(output.points.size() == mesh.points.size() - 1);
  CHECK(worst_quality(output) > worst_before);
}

TEST_CASE("remove_face: two flat tets on a triangle become three around their apexes' axis", "[repair]") {
  TetMesh mesh;
  mesh.points = {{1, 0, 0}, {-0.5, 0.8660254037844386, 0}, {-0.5, -0.8660254037844386, 0}, {0, 0, -0.3}, {0, 0, 0.3}};
  mesh.tets = {{0, 1, 2, 4}, {0, 2, 1, 3}};
  for (const TetIds& t : mesh.tets)
    REQUIRE(orient3d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) ==
            Orientation::Positive);
  mesh.tet_regions = {1, 1};
  for (Index t = 0; t < 2; ++t)
    for (int f = 0; f < 4; ++f)
      if (f != 3) mesh.boundary.push_back(tet_face(mesh.tets[t], f));  // face 3 is the shared (0, 1, 2)
  mesh.boundary_tags.assign(mesh.boundary.size(), 1);
  const SurfaceMesh surface = boundary_surface(mesh);
  require_valid(mesh, surface);
  repair::Improver improver(mesh, 0.45);
  REQUIRE(improver.remove_face(0, 3));
  const TetMesh output = std::move(improver).finish();
  CHECK(output.tets.size() == 3);
  require_valid(output, surface);
  CHECK(worst_quality(output) > worst_quality(mesh));
}

TEST_CASE("remove_face: the fan of a hexagon between two apexes becomes six tets around their axis", "[repair]") {
  // Multi-face removal: four faces sandwiched between a and b (a fan of skinny triangles from
  // ring point 0) and their eight tets give way to the edge ab and one tet per hexagon edge.
  TetMesh mesh;
  for (int k = 0; k < 6; ++k) mesh.points.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0});
  const Index a = 6, b = 7;
  mesh.points.push_back({0.0, 0.0, 0.8});
  mesh.points.push_back({0.0, 0.0, -0.8});
  for (Index k = 1; k + 1 < 6; ++k) {
    mesh.tets.push_back({0, k, k + 1, a});
    mesh.tets.push_back({0, k + 1, k, b});
  }
  for (const TetIds& t : mesh.tets)
    REQUIRE(orient3d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) ==
            Orientation::Positive);
  mesh.tet_regions.assign(mesh.tets.size(), 1);
  set_boundary_from_faces_used_once(mesh);
  REQUIRE(mesh.boundary.size() == 12);
  const SurfaceMesh surface = boundary_surface(mesh);
  require_valid(mesh, surface);

  repair::Improver improver(mesh, 0.45);
  REQUIRE(improver.remove_face(0, 3));  // tet (0, 1, 2, a), its face (0, 1, 2)
  const TetMesh output = std::move(improver).finish();
  CHECK(output.tets.size() == 6);
  for (const TetIds& t : output.tets) {
    CHECK(std::count(t.begin(), t.end(), a) == 1);
    CHECK(std::count(t.begin(), t.end(), b) == 1);
  }
  require_valid(output, surface);
  CHECK(worst_quality(output) > worst_quality(mesh));
}

TEST_CASE("remove_face: the faces around a vertex are never all taken (it would be orphaned)", "[repair]") {
  // The same hexagon with a vertex c near its centre: the six faces around c are all sandwiched
  // between a and b. Taking all six would leave c in no tet; a subset may go (c stays on the
  // new tets' outer edges). Every face of every live tet is tried: the mesh stays valid and c
  // stays in use.
  TetMesh mesh;
  for (int k = 0; k < 6; ++k) mesh.points.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0});
  const Index c = 6, a = 7, b = 8;
  mesh.points.push_back({0.05, 0.02, 0.0});
  mesh.points.push_back({0.0, 0.0, 0.8});
  mesh.points.push_back({0.0, 0.0, -0.8});
  for (Index k = 0; k < 6; ++k) {
    mesh.tets.push_back({c, k, (k + 1) % 6, a});
    mesh.tets.push_back({c, (k + 1) % 6, k, b});
  }
  mesh.tet_regions.assign(mesh.tets.size(), 1);
  set_boundary_from_faces_used_once(mesh);
  const SurfaceMesh surface = boundary_surface(mesh);
  require_valid(mesh, surface);
  repair::Improver improver(mesh, 0.45);
  for (int sweep = 0; sweep < 3; ++sweep)
    for (Index t = 0; t < improver.complex().slot_count(); ++t)
      for (int f = 0; f < 4; ++f)
        if (improver.complex().alive(t)) improver.remove_face(t, f);
  const TetMesh output = std::move(improver).finish();
  require_valid(output, surface);
  CHECK(output.points.size() == mesh.points.size());  // c still in use
}
