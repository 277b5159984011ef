// Malformed input: every reader reports an InputError with the file and the line (text) or the
// byte offset (binary) and what it expected, and never crashes on truncated or damaged files.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/read_mesh.hpp"
#include "io/read_surface.hpp"
#include "io/write_mesh.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

namespace {

void put(const std::filesystem::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string content(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The InputError a reader throws on `text` saved as `name`.
template <class Reader>
InputError error_of(const test::TempFolder& dir, const std::string& name, const std::string& text, Reader reader) {
  put(dir / name, text);
  try {
    reader(dir / name);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << name);
  throw std::logic_error("unreachable");
}

auto surface = [](const std::filesystem::path& p) { read_surface(p); };
auto volume = [](const std::filesystem::path& p) { read_tet_mesh(p); };

}  // namespace

TEST_CASE("malformed: OBJ vertex with 2 coordinates names line and column", "[io]") {
  test::TempFolder dir("bad_obj");
  const InputError e = error_of(dir, "a.obj", "# comment\nv 0 0 0\nv 1 2\n", surface);
  CHECK(e.where().file == (dir / "a.obj").string());
  CHECK(e.where().line == 3);
  CHECK_THAT(e.what(), Catch::Contains("a.obj:3:") && Catch::Contains("expected 3 coordinates after 'v'"));
}

TEST_CASE("malformed: OBJ face index out of range sets element_id", "[io]") {
  test::TempFolder dir("bad_obj_face");
  const InputError e = error_of(dir, "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", surface);
  CHECK(e.where().line == 5);
  CHECK(e.where().element_id == 1);
  CHECK_THAT(e.what(), Catch::Contains("face 1 refers to vertex 9 but only 3 vertices"));
}

TEST_CASE("malformed: ASCII STL with a NaN coordinate", "[io]") {
  test::TempFolder dir("bad_stl");
  const std::string text =
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 nan\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n";
  const InputError e = error_of(dir, "a.stl", text, surface);
  CHECK(e.where().line == 5);
  CHECK_THAT(e.what(), Catch::Contains("finite"));
}

TEST_CASE("malformed: ASCII STL facet with 4 vertices", "[io]") {
  test::TempFolder dir("bad_stl4");
  const std::string text =
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\nendloop\n";
  const InputError e = error_of(dir, "a.stl", text, surface);
  CHECK(e.where().line == 7);
  CHECK_THAT(e.what(), Catch::Contains("more than 3 vertices"));
}

TEST_CASE("malformed: truncated binary STL names the byte offset and sizes", "[io]") {
  test::TempFolder dir("bad_binary_stl");
  std::string bytes = content(std::string(TETFRONT_TEST_DATA) + "/io/cube_solid_header.stl");
  bytes.resize(bytes.size() - 30);
  bytes.replace(0, 5, "xolid");  // not starting with "solid": must be binary
  const InputError e = error_of(dir, "a.stl", bytes, surface);
  CHECK(e.where().byte_offset == 80);
  CHECK_THAT(e.what(), Catch::Contains("declares 12 facets") && Catch::Contains("truncated"));
}

TEST_CASE("malformed: binary STL with a NaN corner", "[io]") {
  test::TempFolder dir("nan_binary_stl");
  std::string bytes = content(std::string(TETFRONT_TEST_DATA) + "/io/cube_solid_header.stl");
  const std::uint32_t nan_bits = 0x7fc00000;
  const std::size_t at = 84 + 50 * 3 + 12 + 4;  // facet 3, corner 0, y
  std::memcpy(bytes.data() + at, &nan_bits, 4);
  const InputError e = error_of(dir, "a.stl", bytes, surface);
  CHECK(e.where().byte_offset == 84 + 50 * 3 + 12);
  CHECK(e.where().element_id == 3);
}

TEST_CASE("malformed: OFF with fewer vertices than declared", "[io]") {
  test::TempFolder dir("bad_off");
  const InputError e = error_of(dir, "a.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n# a comment longer than two more vertices\n", surface);
  CHECK_THAT(e.what(), Catch::Contains("expected 4 vertices, found 2"));
}

TEST_CASE("malformed: a huge declared count fails before allocating", "[io]") {
  test::TempFolder dir("huge_count");
  const InputError medit = error_of(dir, "a.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n4000000000\n0 0 0 0\n", surface);
  CHECK(medit.where().line == 4);
  CHECK_THAT(medit.what(), Catch::Contains("declares 4000000000 vertices") && Catch::Contains("too short"));
  const InputError msh = error_of(dir, "a.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3000000000\n1 0 0 0\n", volume);
  CHECK_THAT(msh.what(), Catch::Contains("declares 3000000000 nodes"));
}

TEST_CASE("malformed: truncated binary PLY names the byte offset", "[io]") {
  test::TempFolder dir("bad_ply");
  std::string bytes = content(std::string(TETFRONT_TEST_DATA) + "/io/cube_binary.ply");
  bytes.resize(bytes.size() - 20);
  const InputError e = error_of(dir, "a.ply", bytes, surface);
  REQUIRE(e.where().byte_offset.has_value());
  CHECK(*e.where().byte_offset > 0);
  CHECK_THAT(e.what(), Catch::Contains("truncated"));
}

TEST_CASE("malformed: Medit triangle refers to a missing point", "[io]") {
  test::TempFolder dir("bad_medit");
  const std::string text = "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 0\n"
                           "Triangles\n2\n1 2 3 1\n1 2 905 1\nEnd\n";
  const InputError e = error_of(dir, "a.mesh", text, surface);
  CHECK(e.where().line == 11);
  CHECK(e.where().element_id == 2);
  CHECK_THAT(e.what(), Catch::Contains("triangle 2 refers to point 905 but the file has 3 points"));
}

TEST_CASE("malformed: msh 2.2 element refers to a missing node", "[io]") {
  test::TempFolder dir("bad_msh");
  const std::string text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
                           "$Elements\n2\n1 2 2 1 1 1 2 3\n17 2 2 1 1 1 2 905\n$EndElements\n";
  const InputError e = error_of(dir, "a.msh", text, volume);
  CHECK(e.where().line == 13);
  CHECK(e.where().element_id == 17);
  CHECK_THAT(e.what(), Catch::Contains("triangle 17 refers to node 905"));
}

TEST_CASE("malformed: msh node count larger than the nodes given", "[io]") {
  test::TempFolder dir("bad_msh_count");
  const std::string text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n$EndNodes\n";
  const InputError e = error_of(dir, "a.msh", text, volume);
  CHECK(e.where().line == 8);
  CHECK_THAT(e.what(), Catch::Contains("node tag") && Catch::Contains("$EndNodes"));
}

TEST_CASE("malformed: msh with an infinite coordinate", "[io]") {
  test::TempFolder dir("inf_msh");
  const std::string text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 inf 0\n$EndNodes\n";
  const InputError e = error_of(dir, "a.msh", text, volume);
  CHECK(e.where().line == 6);
  CHECK(e.where().column == 5);
  CHECK_THAT(e.what(), Catch::Contains("finite"));
}

TEST_CASE("malformed: binary msh 2.2 is refused with a hint", "[io]") {
  test::TempFolder dir("binary_msh");
  const InputError e = error_of(dir, "a.msh", std::string("$MeshFormat\n2.2 1 8\n\x01\0\0\0\n$EndMeshFormat\n", 35), volume);
  CHECK_THAT(e.what(), Catch::Contains("binary .msh is only read in version 4.1") && Catch::Contains("re-save"));
}

TEST_CASE("malformed: truncated binary msh 4.1 names the byte offset", "[io]") {
  test::TempFolder dir("binary_msh41");
  std::string bytes("$MeshFormat\n4.1 1 8\n\x01\0\0\0\n$EndMeshFormat\n$Nodes\n", 47);
  const std::uint64_t header[4] = {1, 1000, 1, 1000};  // 1000 nodes declared, none given
  bytes.append(reinterpret_cast<const char*>(header), sizeof header);
  const InputError e = error_of(dir, "a.msh", bytes, volume);
  CHECK(e.where().byte_offset == 47 + 32);
  CHECK_THAT(e.what(), Catch::Contains("truncated"));
}

TEST_CASE("malformed: TetGen tet refers to a missing point", "[io]") {
  test::TempFolder dir("bad_tetgen");
  put(dir / "m.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  const InputError e = error_of(dir, "m.ele", "1 4 1\n1 1 2 3 5 1\n", volume);
  CHECK(e.where().file == (dir / "m.ele").string());
  CHECK(e.where().line == 2);
  CHECK_THAT(e.what(), Catch::Contains("refers to point 5"));
}

TEST_CASE("malformed: every reader survives truncation and damage of every format", "[io]") {
  // Cut each valid file at many lengths and flip bytes: the readers either read something or
  // throw InputError; anything else (a crash, another exception) fails the test.
  const TetMesh mesh = test::make_box_mesh(2, 1, 1);
  test::TempFolder dir("fuzz");
  const std::pair<MeshFormat, std::string> cases[] = {{MeshFormat::Msh22, "m22.msh"}, {MeshFormat::Msh41, "m41.msh"},
                                                      {MeshFormat::Vtu, "m.vtu"},     {MeshFormat::Medit, "m.mesh"},
                                                      {MeshFormat::TetGen, "m.ele"}};
  int errors = 0, reads = 0;
  for (const auto& [format, name] : cases) {
    write_tet_mesh(mesh, dir / name, format);
    const std::string good = content(dir / name);
    for (std::size_t cut = 0; cut < good.size(); cut += 1 + good.size() / 97) {
      for (int damage = 0; damage < 2; ++damage) {
        std::string bad = good.substr(0, cut);
        if (damage == 1 && !bad.empty()) bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x5a);
        put(dir / name, bad);
        try {
          read_tet_mesh(dir / name);
          ++reads;
        } catch (const InputError&) {
          ++errors;
        }
      }
    }
    put(dir / name, good);
  }
  CHECK(errors > 0);
  INFO("reads " << reads << " errors " << errors);
}

TEST_CASE("malformed: every surface reader survives truncation and damage", "[io]") {
  test::TempFolder dir("fuzz_surface");
  const char* files[] = {"cube_ascii.stl", "cube_solid_header.stl", "cube_quads.obj",  "cube.off",
                         "cube_ascii.ply", "cube_binary.ply",       "cube_surface.mesh", "cube_surface22.msh",
                         "cube_surface41.msh"};
  int errors = 0;
  for (const char* name : files) {
    const std::string good = content(std::string(TETFRONT_TEST_DATA) + "/io/" + name);
    for (std::size_t cut = 0; cut < good.size(); cut += 1 + good.size() / 61) {
      for (int damage = 0; damage < 2; ++damage) {
        std::string bad = good.substr(0, cut);
        if (damage == 1 && !bad.empty()) bad[bad.size() / 3] = static_cast<char>(bad[bad.size() / 3] ^ 0x33);
        put(dir / name, bad);
        try {
          read_surface(dir / name);
        } catch (const InputError&) {
          ++errors;
        }
      }
    }
  }
  CHECK(errors > 0);
}
