// Medit ASCII .mesh reader (the INRIA "libMesh" format, as written by Mmg, Gmsh, tetfront).
// Keywords and counts may sit on their own lines or share them; records are whitespace
// separated. We keep Vertices (x y z ref; the ref is ignored), Triangles (i j k ref) and
// Tetrahedra (i j k l ref), with 1-based indices; the refs are the tags. The other standard
// keywords (Edges, Corners, Ridges, Normals, Quadrilaterals, Hexahedra, ...) are skipped by
// their known record size. Names come from "# tetfront boundary|region <tag> <name>" comment
// lines (tetfront's writer puts them there; Medit has no names). Binary .meshb is not read.
// Cost O(file size).
#include <algorithm>
#include <array>
#include <cstring>

#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

struct SkippedKeyword {
  const char* name;
  int tokens_per_record;
};

// Record sizes (in tokens) of the keywords we read past, for a 3D mesh.
constexpr std::array<SkippedKeyword, 22> kSkipped{{{"Edges", 3},
                                                   {"Quadrilaterals", 5},
                                                   {"Prisms", 7},
                                                   {"Pyramids", 6},
                                                   {"Hexahedra", 9},
                                                   {"Hexaedra", 9},
                                                   {"Corners", 1},
                                                   {"Ridges", 1},
                                                   {"RequiredVertices", 1},
                                                   {"RequiredEdges", 1},
                                                   {"RequiredTriangles", 1},
                                                   {"RequiredQuadrilaterals", 1},
                                                   {"RequiredTetrahedra", 1},
                                                   {"Normals", 3},
                                                   {"Tangents", 3},
                                                   {"NormalAtVertices", 2},
                                                   {"NormalAtTriangleVertices", 3},
                                                   {"NormalAtQuadrilateralVertices", 3},
                                                   {"TangentAtVertices", 2},
                                                   {"TangentAtEdges", 3},
                                                   {"SubDomainFromMesh", 4},
                                                   {"VertexOnGeometricVertex", 2}}};

template <std::size_t N>
void read_cells(TextCursor& in, std::string_view keyword, std::string_view singular, std::size_t point_count, std::vector<std::array<Index, N>>& cells,
                std::vector<Tag>& refs) {
  const auto count = in.next_int<std::uint32_t>(fmt::format("the number of {}", keyword));
  const std::string what = fmt::format("{} point indices and a reference per {} record", N, keyword);
  in.check_count(count, 2 * (N + 1), fmt::format("{} records", keyword));
  cells.reserve(cells.size() + count);
  refs.reserve(refs.size() + count);
  for (std::uint32_t e = 0; e < count; ++e) {
    std::array<Index, N> cell;
    for (std::size_t k = 0; k < N; ++k) {
      const auto i = k == 0 ? in.next_int<std::int64_t>(what) : in.int_on_line<std::int64_t>(what);
      if (i < 1 || static_cast<std::uint64_t>(i) > point_count)
        in.fail(fmt::format("{} {} refers to point {} but the file has {} points (1-based)", singular, e + 1, i, point_count),
                e + 1);
      cell[k] = static_cast<Index>(i - 1);
    }
    cells.push_back(cell);
    refs.push_back(in.int_on_line<Tag>(what));
  }
}

}  // namespace

TetMesh read_medit(std::string_view content, const std::string& file) {
  TextCursor in(content, file, '#');
  TetMesh mesh;
  bool have_vertices = false;
  for (;;) {
    const std::string_view keyword = in.token();
    if (keyword.empty() || keyword == "End") break;
    if (keyword == "MeshVersionFormatted") {
      const auto version = in.next_int<int>("the version after MeshVersionFormatted");
      if (version < 1 || version > 4) in.fail(fmt::format("unknown Medit version {}", version));
    } else if (keyword == "Dimension") {
      const auto dimension = in.next_int<int>("the dimension after Dimension");
      if (dimension != 3) in.fail(fmt::format("Dimension {}: only 3D meshes are read", dimension));
    } else if (keyword == "Vertices") {
      if (have_vertices) in.fail("a second Vertices section");
      const auto count = in.next_int<std::uint32_t>("the number of Vertices");
      in.check_count(count, 8, "vertices");
      mesh.points.resize(count);
      for (std::uint32_t v = 0; v < count; ++v) {
        Vec3& p = mesh.points[v];
        p.x = in.next_double("3 coordinates and a reference per vertex");
        p.y = in.double_on_line("3 coordinates and a reference per vertex");
        p.z = in.double_on_line("3 coordinates and a reference per vertex");
        in.int_on_line<std::int64_t>("3 coordinates and a reference per vertex");
      }
      have_vertices = true;
    } else if (keyword == "Triangles") {
      read_cells<3>(in, keyword, "triangle", mesh.points.size(), mesh.boundary, mesh.boundary_tags);
    } else if (keyword == "Tetrahedra") {
      read_cells<4>(in, keyword, "tetrahedron", mesh.points.size(), mesh.tets, mesh.tet_regions);
    } else {
      const auto* skipped = std::find_if(kSkipped.begin(), kSkipped.end(),
                                         [&](const SkippedKeyword& s) { return keyword == s.name; });
      if (skipped == kSkipped.end()) in.fail(fmt::format("unknown Medit keyword '{}'", keyword));
      const auto count = in.next_int<std::uint64_t>(fmt::format("the number of {}", keyword));
      for (std::uint64_t r = 0; r < count * static_cast<std::uint64_t>(skipped->tokens_per_record); ++r)
        if (in.token().empty()) in.fail(fmt::format("file truncated inside {}", keyword));
    }
  }
  if (!have_vertices && (!mesh.boundary.empty() || !mesh.tets.empty())) in.fail("no Vertices section");
  scan_name_comments(content, "boundary", mesh.boundary_names);
  scan_name_comments(content, "region", mesh.region_names);
  return mesh;
}

void scan_name_comments(std::string_view content, std::string_view kind, TagNames& names) {
  const std::string prefix = fmt::format("# tetfront {} ", kind);
  std::size_t at = 0;
  while ((at = content.find(prefix, at)) != std::string_view::npos) {
    const bool line_start = at == 0 || content[at - 1] == '\n';
    at += prefix.size();
    if (!line_start) continue;
    const std::size_t end = std::min(content.find('\n', at), content.size());
    std::string_view rest = content.substr(at, end - at);
    if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
    Tag tag = 0;
    const auto [name_start, error] = std::from_chars(rest.data(), rest.data() + rest.size(), tag);
    if (error != std::errc() || name_start == rest.data() + rest.size() || *name_start != ' ') continue;
    names[tag] = std::string(name_start + 1, rest.data() + rest.size());
  }
}

}  // namespace tetfront::io_detail
