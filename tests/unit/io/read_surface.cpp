#include "io/read_surface.hpp"

#include <catch2/catch.hpp>
#include <map>

using namespace tetfront;

namespace {

const std::string kData = std::string(TETFRONT_TEST_DATA) + "/io/";

// The hand-written cube files all describe the closed unit cube with outward normals.
void check_unit_cube(const SurfaceMesh& s, std::size_t expected_points) {
  CHECK(s.points.size() == expected_points);
  CHECK(s.triangles.size() == 12);
  CHECK(s.tags.size() == 12);
  CHECK(enclosed_volume(s) == Approx(1.0).epsilon(1e-12));
  for (Tag t : s.tags) CHECK(t >= 1);
}

}  // namespace

TEST_CASE("read_surface: ASCII STL is a soup of 3 points per facet, tag 1", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_ascii.stl");
  check_unit_cube(s, 36);
  CHECK(s.triangles[5] == TriangleIds{15, 16, 17});
  CHECK(s.tags == std::vector<Tag>(12, 1));
}

TEST_CASE("read_surface: binary STL whose header starts with 'solid'", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_solid_header.stl");
  check_unit_cube(s, 36);
  CHECK(s.points[1] == Vec3{0, 1, 0});
  CHECK(s.tags == std::vector<Tag>(12, 1));
}

TEST_CASE("read_surface: OBJ with quads, v/vt/vn forms and negative indices", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_quads.obj");
  check_unit_cube(s, 8);
  // Fan triangulation of "f -8//1 -7//1 -3//1 -4//1" (vertices 1 2 6 5, 0-based 0 1 5 4).
  CHECK(s.triangles[4] == TriangleIds{0, 1, 5});
  CHECK(s.triangles[5] == TriangleIds{0, 5, 4});
}

TEST_CASE("read_surface: OFF with quads and face colours", "[io]") {
  check_unit_cube(read_surface(kData + "cube.off"), 8);
}

TEST_CASE("read_surface: PLY ascii with an extra vertex property", "[io]") {
  check_unit_cube(read_surface(kData + "cube_ascii.ply"), 8);
}

TEST_CASE("read_surface: PLY binary little endian, double coordinates, extra element", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_binary.ply");
  check_unit_cube(s, 8);
  CHECK(s.points[6] == Vec3{1, 1, 1});
}

TEST_CASE("read_surface: Medit refs are tags, ref 0 becomes a new tag", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_surface.mesh");
  check_unit_cube(s, 8);
  std::map<Tag, int> count;
  for (Tag t : s.tags) ++count[t];
  CHECK(count == std::map<Tag, int>{{1, 2}, {2, 2}, {3, 8}});
}

TEST_CASE("read_surface: Gmsh 2.2 with sparse node tags, names, skipped element types", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_surface22.msh");
  check_unit_cube(s, 8);
  CHECK(s.tags == std::vector<Tag>{1, 1, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3});
  CHECK(s.tag_names == TagNames{{1, "seabed"}, {2, "free surface"}, {3, "walls"}});
  CHECK(s.triangles[0] == TriangleIds{0, 3, 2});
}

TEST_CASE("read_surface: Gmsh 4.1 with node blocks, entity physicals, element order by tag", "[io]") {
  const SurfaceMesh s = read_surface(kData + "cube_surface41.msh");
  check_unit_cube(s, 8);
  CHECK(s.tags == std::vector<Tag>{7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8});
  CHECK(s.triangles[0] == TriangleIds{0, 3, 2});  // element 1 comes last in the file
  CHECK(s.tag_names == TagNames{{7, "seabed"}, {8, "walls"}});
}

TEST_CASE("read_surface: the corpus sphere (binary STL, 12,180 facets)", "[io]") {
  const SurfaceMesh soup = read_surface(std::string(TETFRONT_TEST_DATA) + "/corpus/sphere.stl");
  REQUIRE(soup.triangles.size() == 12180);
  REQUIRE(soup.points.size() == 3 * 12180);
  // Naive welding: identical coordinates become one point.
  std::map<std::array<double, 3>, Index> ids;
  SurfaceMesh welded;
  std::vector<Index> map(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const Vec3& p = soup.points[i];
    const auto [it, inserted] = ids.emplace(std::array<double, 3>{p.x, p.y, p.z}, static_cast<Index>(welded.points.size()));
    if (inserted) welded.points.push_back(p);
    map[i] = it->second;
  }
  for (const TriangleIds& f : soup.triangles) welded.triangles.push_back({map[f[0]], map[f[1]], map[f[2]]});
  welded.tags = soup.tags;
  // A closed genus-0 triangulation: V - E + F = 2 with E = 3F/2.
  CHECK(welded.points.size() == 12180 / 2 + 2);
  CHECK(std::abs(enclosed_volume(welded)) == Approx(4.18498).epsilon(1e-5));
}

TEST_CASE("read_surface: unknown extension names the known ones", "[io]") {
  CHECK_THROWS_WITH(read_surface(kData + "cube.xyz"), Catch::Contains(".stl") && Catch::Contains("cube.xyz"));
  CHECK_THROWS_WITH(read_surface(kData + "missing.stl"), Catch::Contains("file not found"));
}
