#include <catch2/catch.hpp>

#include "../quality/box_mesh.hpp"
#include "geom/predicates.hpp"
#include "quality/validate.hpp"
#include "repair/tet_complex.hpp"

using namespace tetfront;
using repair::TetComplex;

TEST_CASE("TetComplex: stars, fixed vertices and a round trip of the box mesh", "[repair]") {
  const TetMesh box = test::box_mesh(3);
  TetComplex complex(box);
  // Point (1, 1, 1) is interior, so free; its star is every tet that lists it.
  const Index v = (1 * 4 + 1) * 4 + 1;
  REQUIRE(box.points[v] == Vec3{1, 1, 1});
  CHECK_FALSE(complex.fixed(v));
  CHECK(complex.fixed(0));
  std::size_t expected = 0;
  for (const TetIds& t : box.tets) expected += std::count(t.begin(), t.end(), v);
  std::vector<Index> star;
  complex.star(v, star);
  CHECK(star.size() == expected);
  const TetMesh back = std::move(complex).to_mesh();
  CHECK(back.tets == box.tets);
  CHECK(back.points == box.points);
  CHECK(back.boundary == box.boundary);
}

TEST_CASE("TetComplex: edge rings of interior edges close, boundary edges do not", "[repair]") {
  const TetMesh box = test::box_mesh(2);
  TetComplex complex(box);
  // The main diagonal of the cube at the origin, (0,0,0)-(1,1,1), runs from a boundary corner
  // into the interior: none of its faces is a boundary face, so its ring (the cube's six Kuhn
  // tets) is closed even though one endpoint is fixed.
  const Index a = 0, b = (1 * 3 + 1) * 3 + 1;
  Index start = kNoTet;
  for (Index t = 0; t < box.tets.size() && start == kNoTet; ++t)
    if (complex.local_index(t, a) >= 0 && complex.local_index(t, b) >= 0) start = t;
  REQUIRE(start != kNoTet);
  std::vector<Index> tets, ring;
  REQUIRE(complex.edge_ring(a, b, start, tets, ring));
  CHECK(tets.size() == 6);
  CHECK(ring.size() == 6);
  for (std::size_t k = 0; k < ring.size(); ++k)
    CHECK(orient3d(box.points[a], box.points[b], box.points[ring[k]], box.points[ring[(k + 1) % ring.size()]]) ==
          Orientation::Positive);
  // (0,0,0)-(1,0,0) lies on two boundary faces' planes: its ring is not closed.
  const Index c = 1;
  for (Index t = 0; t < box.tets.size(); ++t)
    if (complex.local_index(t, a) >= 0 && complex.local_index(t, c) >= 0) {
      CHECK_FALSE(complex.edge_ring(a, c, t, tets, ring));
      break;
    }
}

TEST_CASE("TetComplex: replace() rebuilds adjacency; a 3-2 then 2-3 flip gives a valid mesh", "[repair]") {
  // Three tets around the edge (a, b) of a triangular bipyramid.
  TetMesh mesh;
  mesh.points = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {-0.5, 0.8, 0}, {-0.5, -0.8, 0}};
  mesh.tets = {{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 2}};
  for (const TetIds& t : mesh.tets)
    REQUIRE(orient3d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) ==
            Orientation::Positive);
  mesh.tet_regions = {1, 1, 1};
  mesh.boundary = {{2, 3, 1}, {3, 4, 1}, {4, 2, 1}, {3, 2, 0}, {4, 3, 0}, {2, 4, 0}};
  mesh.boundary_tags.assign(6, 1);
  REQUIRE(validate_mesh(mesh, nullptr).valid());
  TetComplex complex(mesh);
  std::vector<Index> tets, ring;
  REQUIRE(complex.edge_ring(0, 1, 0, tets, ring));
  CHECK(ring.size() == 3);
  const std::vector<Index> made = complex.replace(tets, {{2, 3, 4, 1}, {2, 4, 3, 0}}, 1);
  CHECK(made.size() == 2);
  CHECK(complex.live_count() == 2);
  // Face 0 of (2, 3, 4, 1) is (3, 4, 1), on the boundary; face 3, (2, 3, 4), is shared with
  // face 3 of (2, 4, 3, 0).
  CHECK(complex.neighbor(4 * made[0] + 0) == kNoIndex);
  CHECK(complex.neighbor(4 * made[0] + 3) == 4 * made[1] + 3);
  const TetMesh after = std::move(complex).to_mesh();
  const ValidationReport report = validate_mesh(after, nullptr);
  INFO(report.summary());
  CHECK(report.valid());
}
