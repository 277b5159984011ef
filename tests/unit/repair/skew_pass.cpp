#include <catch2/catch.hpp>

#include "mesh/adjacency.hpp"
#include "perturbed_box.hpp"
#include "quality/skewness.hpp"
#include "repair/improver.hpp"

using namespace tetfront;

namespace {

// The tets as given (each made positive), their faces with one tet as the boundary, tag 1.
TetMesh closed(std::vector<Vec3> points, std::vector<TetIds> tets) {
  TetMesh mesh;
  mesh.points = std::move(points);
  for (TetIds& t : tets)
    if (orient3d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) != Orientation::Positive)
      std::swap(t[2], t[3]);
  mesh.tets = std::move(tets);
  mesh.tet_regions.assign(mesh.tets.size(), 1);
  for_each_face(mesh, [&](const FaceKey&, std::span<const Index> entries) {
    if (entries.size() != 1) return;
    mesh.boundary.push_back(tet_face(mesh.tets[entries[0] / 4], static_cast<int>(entries[0] % 4)));
    mesh.boundary_tags.push_back(1);
  });
  return mesh;
}

}  // namespace

TEST_CASE("skew_pass: a boundary face whose tet leans far to the side gets the vertex above it", "[repair][skew]") {
  // Base face a b c at z = 0; its tet's fourth vertex p is 9 to the side (skewness 7), and the
  // tet across (b, c, p) has q above the face's centre: the 2-3 flip gives the face q.
  const TetMesh input = closed({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-9, -9, 1}, {1.0 / 3, 1.0 / 3, 1}},
                               {{0, 1, 2, 3}, {1, 2, 3, 4}});
  const SkewnessStats before = face_skewness(input);
  REQUIRE(before.boundary_max > 4.0);
  repair::Improver improver(input, 0.45);
  const repair::Improver::SkewPass pass = improver.skew_pass(1.0, 3.5, 0.0);
  CHECK(pass.faces_above_before >= 1);
  CHECK(pass.max_before == Approx(before.boundary_max));
  CHECK(pass.operations.face_removals == 1);
  const TetMesh output = std::move(improver).finish();
  CHECK(output.tets.size() == 3);
  test::require_valid(output, boundary_surface(input));
  test::require_same_boundary(output, input);
  const SkewnessStats after = face_skewness(output);
  CHECK(after.boundary_max == Approx(pass.max_after));
  CHECK(after.boundary_max < before.boundary_max);
}

TEST_CASE("skew_pass: with z stretched, the skewness is measured with z divided back", "[repair][skew]") {
  // The same two tets with z x 8 are what the pass sees in a stretched run: the faces' skewness
  // in true coordinates is the one above, and the flip is the same.
  const TetMesh stretched = closed({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-9, -9, 8}, {1.0 / 3, 1.0 / 3, 8}},
                                   {{0, 1, 2, 3}, {1, 2, 3, 4}});
  const TetMesh true_z = closed({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-9, -9, 1}, {1.0 / 3, 1.0 / 3, 1}},
                                {{0, 1, 2, 3}, {1, 2, 3, 4}});
  repair::Improver improver(stretched, 0.45);
  const repair::Improver::SkewPass pass = improver.skew_pass(8.0, 3.5, 0.0);
  CHECK(pass.max_before == Approx(face_skewness(true_z).boundary_max));  // not the 4.1 of z x 8
  CHECK(face_skewness(stretched).boundary_max < pass.max_before);
  CHECK(pass.faces_above_before >= 1);
  CHECK(pass.operations.face_removals == 1);
  // Nothing above the bound: nothing changes.
  repair::Improver again(std::move(improver).finish(), 0.45);
  const repair::Improver::SkewPass second = again.skew_pass(8.0, 1e6, 0.0);
  CHECK(second.faces_above_before == 0);
  CHECK(second.operations.total() == 0);
}
