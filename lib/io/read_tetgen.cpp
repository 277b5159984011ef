// TetGen .node / .ele / .face reader.
//   .node  "<#points> <dim=3> <#attributes> <#markers 0|1>", then "i x y z [attributes] [marker]"
//   .ele   "<#tets> <4|10 nodes> <#attributes>", then "i n0 n1 n2 n3 [more nodes] [attributes]";
//          the first attribute is the region tag (0 if none)
//   .face  "<#faces> <#markers 0|1>", then "i a b c [marker] [adjacent tets]"; optional file
// The index base (0 or 1, TetGen's -z switch) is the first point number of .node and applies
// to all three files. '#' starts a comment; names come from "# tetfront region|boundary <tag>
// <name>" comments (written by tetfront). Cost O(file size).
#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

Index point_index(TextCursor& in, std::int64_t base, std::size_t point_count, std::string_view kind, std::int64_t element,
                  std::string_view what) {
  const auto i = in.int_on_line<std::int64_t>(what);
  if (i < base || i - base >= static_cast<std::int64_t>(point_count))
    in.fail(fmt::format("{} {} refers to point {} but the .node file has {} points numbered from {}", kind, element, i,
                        point_count, base),
            element);
  return static_cast<Index>(i - base);
}

}  // namespace

TetMesh read_tetgen(const std::filesystem::path& base) {
  TetMesh mesh;
  std::filesystem::path node_path = base;
  node_path += ".node";
  const std::string node_content = read_whole_file(node_path);
  TextCursor node(node_content, node_path.string(), '#');
  const auto point_count = node.next_int<std::uint32_t>("the number of points");
  const auto dimension = node.int_on_line<int>("the dimension after the number of points");
  if (dimension != 3) node.fail(fmt::format("dimension {}: only 3D .node files are read", dimension));
  const auto attributes = node.line_has_token() ? node.int_on_line<int>("the number of attributes") : 0;
  if (node.line_has_token()) node.int_on_line<int>("the number of boundary markers");
  (void)attributes;  // the rest of each point line is skipped
  node.next_line();
  node.check_count(point_count, 8, "points");
  mesh.points.resize(point_count);
  std::int64_t index_base = 1;
  for (std::uint32_t p = 0; p < point_count; ++p) {
    const auto number = node.next_int<std::int64_t>("a point number");
    if (p == 0) {
      if (number != 0 && number != 1) node.fail(fmt::format("the first point is numbered {}; expected 0 or 1", number));
      index_base = number;
    } else if (number != index_base + p) {
      node.fail(fmt::format("point number {} out of sequence: expected {}", number, index_base + p));
    }
    Vec3& x = mesh.points[p];
    x.x = node.double_on_line("3 coordinates after the point number");
    x.y = node.double_on_line("3 coordinates after the point number");
    x.z = node.double_on_line("3 coordinates after the point number");
    node.next_line();
  }

  std::filesystem::path ele_path = base;
  ele_path += ".ele";
  const std::string ele_content = read_whole_file(ele_path);
  TextCursor ele(ele_content, ele_path.string(), '#');
  const auto tet_count = ele.next_int<std::uint32_t>("the number of tetrahedra");
  const auto nodes_per_tet = ele.int_on_line<int>("the number of nodes per tetrahedron");
  if (nodes_per_tet != 4 && nodes_per_tet != 10) ele.fail(fmt::format("{} nodes per tetrahedron: expected 4 or 10", nodes_per_tet));
  const auto tet_attributes = ele.line_has_token() ? ele.int_on_line<int>("the number of attributes") : 0;
  ele.next_line();
  ele.check_count(tet_count, 10, "tetrahedra");
  mesh.tets.resize(tet_count);
  mesh.tet_regions.assign(tet_count, 0);
  for (std::uint32_t t = 0; t < tet_count; ++t) {
    ele.next_int<std::int64_t>("a tetrahedron number");
    for (int k = 0; k < 4; ++k)
      mesh.tets[t][static_cast<std::size_t>(k)] = point_index(ele, index_base, point_count, "tetrahedron", t + index_base,
                                                              "4 point numbers after the tetrahedron number");
    for (int k = 4; k < nodes_per_tet; ++k) ele.int_on_line<std::int64_t>("the higher-order nodes");
    if (tet_attributes > 0) {
      const double region = ele.double_on_line("the region attribute");
      if (region != static_cast<double>(static_cast<Tag>(region))) ele.fail(fmt::format("region attribute {} is not an integer", region), t);
      mesh.tet_regions[t] = static_cast<Tag>(region);
    }
    ele.next_line();
  }
  scan_name_comments(ele_content, "region", mesh.region_names);

  std::filesystem::path face_path = base;
  face_path += ".face";
  std::error_code error;
  if (!std::filesystem::exists(face_path, error)) return mesh;
  const std::string face_content = read_whole_file(face_path);
  TextCursor face(face_content, face_path.string(), '#');
  const auto face_count = face.next_int<std::uint32_t>("the number of faces");
  const auto markers = face.line_has_token() ? face.int_on_line<int>("the number of boundary markers") : 0;
  face.next_line();
  face.check_count(face_count, 8, "faces");
  mesh.boundary.resize(face_count);
  mesh.boundary_tags.assign(face_count, 0);
  for (std::uint32_t f = 0; f < face_count; ++f) {
    face.next_int<std::int64_t>("a face number");
    for (int k = 0; k < 3; ++k)
      mesh.boundary[f][static_cast<std::size_t>(k)] =
          point_index(face, index_base, point_count, "face", f + index_base, "3 point numbers after the face number");
    // TetGen's faces point into the mesh; tetfront's boundary points out.
    std::swap(mesh.boundary[f][1], mesh.boundary[f][2]);
    if (markers > 0) mesh.boundary_tags[f] = face.int_on_line<Tag>("the boundary marker");
    face.next_line();
  }
  scan_name_comments(face_content, "boundary", mesh.boundary_names);
  return mesh;
}

}  // namespace tetfront::io_detail
