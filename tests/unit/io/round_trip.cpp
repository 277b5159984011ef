#include <bit>
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "io/read_mesh.hpp"
#include "io/read_surface.hpp"
#include "io/write_mesh.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

namespace {

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

void check_same_mesh(const TetMesh& a, const TetMesh& b) {
  REQUIRE(a.points.size() == b.points.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) differing += same_bits(a.points[i], b.points[i]) ? 0 : 1;
  CHECK(differing == 0);
  CHECK(a.tets == b.tets);
  CHECK(a.tet_regions == b.tet_regions);
  CHECK(a.boundary == b.boundary);
  CHECK(a.boundary_tags == b.boundary_tags);
  CHECK(a.region_names == b.region_names);
  CHECK(a.boundary_names == b.boundary_names);
}

std::string content(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct FormatCase {
  MeshFormat format;
  const char* file;
};
constexpr FormatCase kFormats[] = {{MeshFormat::Msh22, "box22.msh"},
                                   {MeshFormat::Msh41, "box41.msh"},
                                   {MeshFormat::Vtu, "box.vtu"},
                                   {MeshFormat::Medit, "box.mesh"},
                                   {MeshFormat::TetGen, "box.node"}};

}  // namespace

TEST_CASE("write_tet_mesh/read_tet_mesh: round trip is exact in every format", "[io]") {
  const TetMesh mesh = test::make_box_mesh(3, 2, 2);
  REQUIRE(mesh.tets.size() == 72);
  REQUIRE(mesh.boundary.size() == 2 * (6 + 6 + 4 + 4 + 6 + 6));
  test::TempFolder dir("round_trip");
  for (const FormatCase& c : kFormats) {
    SECTION(c.file) {
      write_tet_mesh(mesh, dir / c.file, c.format);
      check_same_mesh(mesh, read_tet_mesh(dir / c.file));
      // Deterministic: the same mesh gives the same bytes.
      const std::string first = content(dir / c.file);
      write_tet_mesh(mesh, dir / c.file, c.format);
      CHECK(content(dir / c.file) == first);
    }
  }
}

TEST_CASE("write_tet_mesh: unnamed tags get tag<N> / region<N> in Gmsh files", "[io]") {
  TetMesh mesh = test::make_box_mesh(2, 1, 1);
  mesh.boundary_names.erase(3);
  mesh.region_names.clear();
  test::TempFolder dir("unnamed");
  write_tet_mesh(mesh, dir / "m.msh", MeshFormat::Msh22);
  const TetMesh back = read_tet_mesh(dir / "m.msh");
  CHECK(back.boundary_names.at(3) == "tag3");
  CHECK(back.region_names.at(1) == "region1");
  CHECK(back.region_names.at(2) == "region2");
}

TEST_CASE("write_surface_mesh/read_surface: round trip through msh 2.2, msh 4.1 and Medit", "[io]") {
  const TetMesh mesh = test::make_box_mesh(2, 2, 1);
  const SurfaceMesh surface = boundary_surface(mesh);
  test::TempFolder dir("surface_round_trip");
  const std::pair<MeshFormat, const char*> cases[] = {
      {MeshFormat::Msh22, "s22.msh"}, {MeshFormat::Msh41, "s41.msh"}, {MeshFormat::Medit, "s.mesh"}};
  for (const auto& [format, name] : cases) {
    write_surface_mesh(surface, dir / name, format);
    const SurfaceMesh back = read_surface(dir / name);
    INFO(name);
    CHECK(back.points == surface.points);
    CHECK(back.triangles == surface.triangles);
    CHECK(back.tags == surface.tags);
    CHECK(back.tag_names == surface.tag_names);
  }
  // VTU surfaces read back as the boundary of an (empty) tet mesh.
  write_surface_mesh(surface, dir / "s.vtu", MeshFormat::Vtu);
  const TetMesh back = read_tet_mesh(dir / "s.vtu");
  CHECK(back.tets.empty());
  CHECK(back.boundary == surface.triangles);
  CHECK(back.boundary_tags == surface.tags);
  CHECK(back.boundary_names == surface.tag_names);
  CHECK_THROWS_AS(write_surface_mesh(surface, dir / "s.node", MeshFormat::TetGen), InputError);
}

TEST_CASE("write_points_vtu: vertices with a point scalar", "[io]") {
  test::TempFolder dir("points");
  const std::vector<Vec3> points{{0, 0, 0}, {1, 0.5, 0.25}, {0.1, 0.2, 0.3}};
  write_points_vtu(points, {1.0, 2.0, 3.0}, "spacing", dir / "p.vtu");
  const std::string text = content(dir / "p.vtu");
  CHECK_THAT(text, Catch::Contains("Name=\"spacing\"") && Catch::Contains("NumberOfPoints=\"3\""));
  const TetMesh back = read_tet_mesh(dir / "p.vtu");  // vertex cells are skipped, points kept
  CHECK(back.points == points);
  CHECK(back.tets.empty());
  CHECK_THROWS_AS(write_points_vtu(points, {1.0}, "spacing", dir / "q.vtu"), InternalError);
  CHECK_FALSE(std::filesystem::exists(dir / "q.vtu"));
}

TEST_CASE("format_from_path: extensions and explicit names", "[io]") {
  CHECK(format_from_path("a.msh") == MeshFormat::Msh22);
  CHECK(format_from_path("a.MSH") == MeshFormat::Msh22);
  CHECK(format_from_path("a.msh", "msh41") == MeshFormat::Msh41);
  CHECK(format_from_path("a.msh", "msh4") == MeshFormat::Msh41);
  CHECK(format_from_path("a.vtu") == MeshFormat::Vtu);
  CHECK(format_from_path("a.mesh") == MeshFormat::Medit);
  CHECK(format_from_path("a.node") == MeshFormat::TetGen);
  CHECK(format_from_path("a.ele") == MeshFormat::TetGen);
  CHECK_THROWS_WITH(format_from_path("a.xyz"), Catch::Contains("a.xyz") && Catch::Contains(".vtu"));
  CHECK_THROWS_WITH(format_from_path("a.msh", "stl"), Catch::Contains("msh41"));
}

TEST_CASE("write_tet_mesh: a tag below 1 is a bug, reported before any file is made", "[io]") {
  TetMesh mesh = test::make_box_mesh(1, 1, 1);
  mesh.tet_regions[2] = 0;
  test::TempFolder dir("bad_tag");
  CHECK_THROWS_AS(write_tet_mesh(mesh, dir / "m.msh", MeshFormat::Msh22), InternalError);
  CHECK(dir.entries().empty());
}
