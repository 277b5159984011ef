// Interoperability: the files tetfront writes are read by gmsh and meshio (the tools users
// open them with), and tetfront reads the files gmsh writes. These tests need gmsh and
// /usr/bin/python3 with meshio (Debian packages gmsh, python3-meshio); if one is missing they
// FAIL and say to run scripts/setup, they do not skip.
#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <sys/wait.h>

#include "geom/tet_measures.hpp"
#include "io/read_mesh.hpp"
#include "io/read_surface.hpp"
#include "io/write_mesh.hpp"
#include "test_meshes.hpp"

using namespace tetfront;

namespace {

struct Run {
  int status = -1;
  std::string output;
};

// Runs a shell command, capturing stdout and stderr.
Run run(const std::string& command) {
  Run result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> chunk{};
  while (std::fgets(chunk.data(), static_cast<int>(chunk.size()), pipe) != nullptr) result.output += chunk.data();
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

void require_gmsh() {
  if (run("command -v gmsh").status != 0) FAIL("gmsh is not installed: run scripts/setup (Debian package gmsh)");
}

void require_meshio() {
  if (run("/usr/bin/python3 -c 'import meshio'").status != 0)
    FAIL("/usr/bin/python3 cannot import meshio: run scripts/setup (Debian package python3-meshio)");
}

// (tag -> count) of tets and of boundary triangles.
std::map<Tag, int> count_by_tag(const std::vector<Tag>& tags) {
  std::map<Tag, int> count;
  for (Tag t : tags) ++count[t];
  return count;
}

// meshio's view of a file: lines "cells <type> <n>", "tag <type> <tag> <n>", "field <name> <tag> <dim>".
constexpr const char* kMeshioScript = R"(
import sys, collections, meshio
m = meshio.read(sys.argv[1], file_format=sys.argv[3] if len(sys.argv) > 3 else None)
key = sys.argv[2]
for i, block in enumerate(m.cells):
    print("cells", block.type, len(block.data))
    if key in m.cell_data:
        for tag, n in sorted(collections.Counter(int(t) for t in m.cell_data[key][i]).items()):
            print("tag", block.type, tag, n)
for name, value in sorted(m.field_data.items()):
    v = [int(x) for x in list(value.flatten())]
    print("field", name.replace(" ", "_"), v[0], v[1])
print("points", len(m.points))
)";

std::map<std::string, long> meshio_summary(const test::TempFolder& dir, const std::filesystem::path& file,
                                           const std::string& tag_key, const std::string& format = {}) {
  const auto script = dir / "summary.py";
  std::ofstream(script) << kMeshioScript;
  const Run r = run("/usr/bin/python3 " + script.string() + " " + file.string() + " " + tag_key + " " + format);
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::map<std::string, long> summary;
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string kind, a, b, c;
    words >> kind >> a >> b >> c;
    if (kind == "cells" || kind == "points") summary[kind + " " + a] += std::stol(kind == "points" ? a : b);
    if (kind == "tag") summary["tag " + a + " " + b] += std::stol(c);
    if (kind == "field") summary["field " + a + " " + b + " " + c] = 1;
  }
  return summary;
}

// What meshio should report for `mesh` (tags per cell type; names when the format has them).
std::map<std::string, long> expected_summary(const TetMesh& mesh, bool with_triangles, bool with_names) {
  std::map<std::string, long> s;
  s["points " + std::to_string(mesh.points.size())] += static_cast<long>(mesh.points.size());
  s["cells tetra"] = static_cast<long>(mesh.tets.size());
  for (const auto& [tag, n] : count_by_tag(mesh.tet_regions)) s["tag tetra " + std::to_string(tag)] = n;
  if (with_triangles) {
    s["cells triangle"] = static_cast<long>(mesh.boundary.size());
    for (const auto& [tag, n] : count_by_tag(mesh.boundary_tags)) s["tag triangle " + std::to_string(tag)] = n;
  }
  if (with_names) {
    auto underscored = [](std::string n) {
      for (char& c : n) c = c == ' ' ? '_' : c;
      return n;
    };
    for (const auto& [tag, name] : mesh.boundary_names) s["field " + underscored(name) + " " + std::to_string(tag) + " 2"] = 1;
    for (const auto& [tag, name] : mesh.region_names) s["field " + underscored(name) + " " + std::to_string(tag) + " 3"] = 1;
  }
  return s;
}

constexpr const char* kTwoBoxGeo = R"(SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0.5};
Box(2) = {1, 0, 0, 1, 1, 0.5};
Coherence;
Physical Volume("water", 1) = {1};
Physical Volume("sponge", 2) = {2};
Physical Surface("seabed", 11) = {4, 10};
Physical Surface("free surface", 12) = {2, 8};
Mesh.MeshSizeMax = 0.25;
)";

}  // namespace

TEST_CASE("interop: gmsh reads tetfront's msh 2.2 and 4.1 and keeps counts, tags, names", "[io][interop]") {
  require_gmsh();
  const TetMesh mesh = test::make_box_mesh(3, 2, 2);
  test::TempFolder dir("gmsh_reads");
  for (const auto& [format, name] : {std::pair{MeshFormat::Msh22, "in22.msh"}, std::pair{MeshFormat::Msh41, "in41.msh"}}) {
    write_tet_mesh(mesh, dir / name, format);
    // gmsh parses the file (-0: no meshing) and saves it again; we read gmsh's output.
    const auto out = dir / (std::string("gmsh_") + name);
    const Run r = run("gmsh " + (dir / name).string() + " -0 -format msh22 -o " + out.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("Error") == std::string::npos);
    const TetMesh back = read_tet_mesh(out);
    CHECK(back.points.size() == mesh.points.size());
    CHECK(count_by_tag(back.tet_regions) == count_by_tag(mesh.tet_regions));
    CHECK(count_by_tag(back.boundary_tags) == count_by_tag(mesh.boundary_tags));
    CHECK(back.boundary_names == mesh.boundary_names);
    CHECK(back.region_names == mesh.region_names);
    double volume = 0.0;
    for (Index t = 0; t < back.tets.size(); ++t) {
      const auto c = back.corners(t);
      volume += tet_volume(c[0], c[1], c[2], c[3]);
    }
    CHECK(volume == Approx(1.0 * 2.0 / 3.0 * 2.0 / 3.0).epsilon(1e-12));
  }
}

TEST_CASE("interop: gmsh reads tetfront's surface dumps (msh 2.2 and 4.1, nodes on a surface entity)", "[io][interop]") {
  require_gmsh();
  const SurfaceMesh surface = boundary_surface(test::make_box_mesh(3, 2, 2));
  test::TempFolder dir("gmsh_reads_surface");
  for (const auto& [format, name] : {std::pair{MeshFormat::Msh22, "s22.msh"}, std::pair{MeshFormat::Msh41, "s41.msh"}}) {
    write_surface_mesh(surface, dir / name, format);
    const auto out = dir / (std::string("gmsh_") + name);
    const Run r = run("gmsh " + (dir / name).string() + " -0 -format msh22 -o " + out.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("Error") == std::string::npos);
    const SurfaceMesh back = read_surface(out);
    CHECK(back.triangles.size() == surface.triangles.size());
    CHECK(count_by_tag(back.tags) == count_by_tag(surface.tags));
    CHECK(back.tag_names == surface.tag_names);
    CHECK(enclosed_volume(back) == Approx(enclosed_volume(surface)).epsilon(1e-12));
  }
}

TEST_CASE("interop: tetfront reads tet meshes made by gmsh -3 (4.1 and 2.2)", "[io][interop]") {
  require_gmsh();
  test::TempFolder dir("gmsh_writes");
  std::ofstream(dir / "two_boxes.geo") << kTwoBoxGeo;
  for (const std::string format : {"msh41", "msh22"}) {
    const auto out = dir / ("two_boxes_" + format + ".msh");
    const Run r = run("gmsh -3 " + (dir / "two_boxes.geo").string() + " -format " + format + " -o " + out.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    const TetMesh mesh = read_tet_mesh(out);
    INFO(format);
    CHECK(mesh.tets.size() > 100);
    CHECK(mesh.region_names == TagNames{{1, "water"}, {2, "sponge"}});
    CHECK(mesh.boundary_names == TagNames{{11, "seabed"}, {12, "free surface"}});
    const auto regions = count_by_tag(mesh.tet_regions);
    CHECK(regions.size() == 2);
    const auto tags = count_by_tag(mesh.boundary_tags);
    CHECK(tags.size() == 2);
    CHECK(tags.count(11) == 1);
    // gmsh's tets are positively oriented in tetfront's convention, and fill the two boxes.
    double volume = 0.0;
    int negative = 0;
    for (Index t = 0; t < mesh.tets.size(); ++t) {
      const auto c = mesh.corners(t);
      const double v = tet_volume(c[0], c[1], c[2], c[3]);
      negative += v <= 0 ? 1 : 0;
      volume += v;
    }
    CHECK(negative == 0);
    CHECK(volume == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("interop: gmsh's binary msh 4.1 reads the same as its ASCII twin", "[io][interop]") {
  require_gmsh();
  test::TempFolder dir("gmsh_binary");
  std::ofstream(dir / "two_boxes.geo") << kTwoBoxGeo;
  const auto ascii = dir / "ascii.msh";
  const auto binary = dir / "binary.msh";
  Run r = run("gmsh -3 " + (dir / "two_boxes.geo").string() + " -o " + ascii.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  r = run("gmsh " + ascii.string() + " -0 -bin -o " + binary.string());
  REQUIRE(r.status == 0);
  const TetMesh a = read_tet_mesh(ascii);
  const TetMesh b = read_tet_mesh(binary);
  CHECK(a.points == b.points);
  CHECK(a.tets == b.tets);
  CHECK(a.tet_regions == b.tet_regions);
  CHECK(a.boundary == b.boundary);
  CHECK(a.boundary_tags == b.boundary_tags);
  CHECK(a.region_names == b.region_names);
  CHECK(a.boundary_names == b.boundary_names);
  CHECK(b.tets.size() > 100);
  // Truncated or damaged binary: an InputError, never a crash.
  std::ifstream in(binary, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int errors = 0;
  for (std::size_t cut = 0; cut < good.size(); cut += 1 + good.size() / 150) {
    std::string bad = good.substr(0, cut);
    if (cut % 2 == 1 && !bad.empty()) bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x77);
    std::ofstream(dir / "bad.msh", std::ios::binary) << bad;
    try {
      read_tet_mesh(dir / "bad.msh");
    } catch (const InputError&) {
      ++errors;
    }
  }
  CHECK(errors > 100);
}

TEST_CASE("interop: a gmsh mesh without physical groups reads as tag 1 everywhere", "[io][interop]") {
  require_gmsh();
  test::TempFolder dir("gmsh_untagged");
  std::ofstream(dir / "cube.geo") << "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\nMesh.MeshSizeMax = 0.5;\n";
  const auto out = dir / "cube.msh";
  const Run r = run("gmsh -3 " + (dir / "cube.geo").string() + " -o " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const TetMesh mesh = read_tet_mesh(out);
  CHECK_FALSE(mesh.tets.empty());
  CHECK(count_by_tag(mesh.tet_regions).begin()->first == 1);
  CHECK(count_by_tag(mesh.tet_regions).size() == 1);
}

TEST_CASE("interop: meshio reads tetfront's msh 2.2, msh 4.1, vtu, Medit and TetGen files", "[io][interop]") {
  require_meshio();
  const TetMesh mesh = test::make_box_mesh(3, 2, 2);
  test::TempFolder dir("meshio_reads");
  struct Case {
    MeshFormat format;
    const char* file;
    const char* tag_key;
    bool triangles;
    bool names;
    const char* meshio_format;
  };
  const Case cases[] = {{MeshFormat::Msh22, "m22.msh", "gmsh:physical", true, true, ""},
                        {MeshFormat::Msh41, "m41.msh", "gmsh:physical", true, true, ""},
                        {MeshFormat::Vtu, "m.vtu", "tag", true, true, ""},
                        {MeshFormat::Medit, "m.mesh", "medit:ref", true, false, ""},
                        {MeshFormat::TetGen, "m.node", "tetgen:ref", false, false, "tetgen"}};
  for (const Case& c : cases) {
    write_tet_mesh(mesh, dir / c.file, c.format);
    INFO(c.file);
    CHECK(meshio_summary(dir, dir / c.file, c.tag_key, c.meshio_format) == expected_summary(mesh, c.triangles, c.names));
  }
}

TEST_CASE("interop: meshio reads the VTU point dump", "[io][interop]") {
  require_meshio();
  test::TempFolder dir("meshio_points");
  write_points_vtu({{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}}, {0.1, 0.2, 0.3}, "spacing", dir / "p.vtu");
  const auto script = dir / "p.py";
  std::ofstream(script) << "import sys, meshio\nm = meshio.read(sys.argv[1])\n"
                           "print(len(m.points), m.cells[0].type, len(m.cells[0].data), round(float(m.point_data['spacing'][2]), 6))\n";
  const Run r = run("/usr/bin/python3 " + script.string() + " " + (dir / "p.vtu").string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output == "3 vertex 3 0.3\n");
}

TEST_CASE("interop: tetfront reads TetGen's own output, 1-based and 0-based (-z)", "[io][interop]") {
  if (run("command -v tetgen").status != 0) FAIL("tetgen is not installed: run scripts/setup (Debian package tetgen)");
  test::TempFolder dir("tetgen_writes");
  std::ofstream(dir / "c.node") << "8 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n";
  for (const std::string flags : {"-Q", "-Qz"}) {
    const Run r = run("tetgen " + flags + " " + (dir / "c.node").string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    const TetMesh mesh = read_tet_mesh(dir / "c.1.ele");
    INFO(flags);
    CHECK(mesh.points.size() == 8);
    CHECK(mesh.tets.size() >= 5);
    CHECK(mesh.boundary.size() == 12);  // the convex hull: 6 squares
    double volume = 0.0;
    for (Index t = 0; t < mesh.tets.size(); ++t) {
      const auto c = mesh.corners(t);
      CHECK(tet_volume(c[0], c[1], c[2], c[3]) > 0);  // TetGen's tets are positive in our convention
      volume += tet_volume(c[0], c[1], c[2], c[3]);
    }
    CHECK(volume == Approx(1.0).epsilon(1e-12));
  }
}
