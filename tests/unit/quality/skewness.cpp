#include "quality/skewness.hpp"

#include <catch2/catch.hpp>

#include "geom/predicates.hpp"

using namespace tetfront;

namespace {
// The base face (0,0,0) (1,0,0) (0,1,0), centre (1/3, 1/3, 0): its extent from the centre along
// -x is 2/3 (the vertex at x = 1).
const std::array<Vec3, 3> kBase{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
Vec3 centroid_with(const Vec3& apex) { return tet_centroid(kBase[0], kBase[1], kBase[2], apex); }
}  // namespace

TEST_CASE("boundary_face_skewness: the owner's centroid beside the face, over its extent", "[quality][skewness]") {
  // Apex above the face centre: no tangential offset.
  CHECK(boundary_face_skewness(kBase, centroid_with({1.0 / 3, 1.0 / 3, 1})) == Approx(0.0).margin(1e-12));
  // Apex 4 to the side: the centroid 1 off in x, the face 2/3 wide that way (0.4 |d| = 0.1 less).
  CHECK(boundary_face_skewness(kBase, centroid_with({1.0 / 3 + 4, 1.0 / 3, 1})) == Approx(1.5).epsilon(1e-12));
  // A tall tet: 0.4 |d| = 1 is the larger denominator.
  CHECK(boundary_face_skewness(kBase, centroid_with({1.0 / 3 + 4, 1.0 / 3, 10})) == Approx(1.0).epsilon(1e-12));
  // The thin flat tet of a stretched mesh mapped back: 40 to the side, skewness 15 > 4.
  CHECK(boundary_face_skewness(kBase, centroid_with({1.0 / 3 + 40, 1.0 / 3, 1})) == Approx(15.0).epsilon(1e-12));
}

TEST_CASE("interior_face_skewness: where the centres' line crosses the face, from its centre", "[quality][skewness]") {
  const Vec3 owner = centroid_with({1.0 / 3, 1.0 / 3, 1});
  CHECK(interior_face_skewness(kBase, owner, centroid_with({1.0 / 3, 1.0 / 3, -1})) == Approx(0.0).margin(1e-12));
  // Centres (1/3, 1/3, 1/4) and (4/3, 1/3, -1/4): the line crosses z = 0 at x = 5/6, 1/2 from
  // the centre; the face is 2/3 wide that way (0.2 |d| = 0.22 less).
  CHECK(interior_face_skewness(kBase, owner, centroid_with({1.0 / 3 + 4, 1.0 / 3, -1})) == Approx(0.75).epsilon(1e-12));
}

TEST_CASE("face_skewness: a mesh's largest boundary and interior skewness and the faces over 4", "[quality][skewness]") {
  TetMesh mesh;
  // Above the base face a thin tet leaning 40 to the side, below it a tall one: the line between
  // their centres, (10 1/3, 1/3, 1/4) and (1/3, 1/3, -5/2), crosses the face's plane 9.1 from its
  // centre, where 0.2 x their distance is 2.07: skewness 4.38.
  mesh.points = {kBase[0], kBase[1], kBase[2], {1.0 / 3 + 40, 1.0 / 3, 1}, {1.0 / 3, 1.0 / 3, -10}};
  mesh.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  for (TetIds& t : mesh.tets)
    if (orient3d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) != Orientation::Positive)
      std::swap(t[2], t[3]);
  mesh.tet_regions = {1, 1};
  const SkewnessStats s = face_skewness(mesh);
  CHECK(s.interior_max == Approx(4.38).epsilon(1e-3));
  CHECK(s.interior_over_limit == 1);
  CHECK(s.boundary_over_limit == 0);
  CHECK(s.boundary_max < 1.0);
  // Without the tet below, the base face is a boundary face, 15 (above).
  mesh.tets.pop_back();
  mesh.tet_regions.pop_back();
  const SkewnessStats alone = face_skewness(mesh);
  CHECK(alone.boundary_max == Approx(15.0).epsilon(1e-12));
  CHECK(alone.boundary_over_limit == 1);
  CHECK(alone.worst_boundary_face.x == Approx(1.0 / 3));
  CHECK(alone.interior_max == 0.0);
}
