// OFF reader (Geomview): header "OFF" (or COFF, NOFF, CNOFF...), then "#vertices #faces
// #edges", the vertex lines "x y z [colour...]" and the face lines "n i0 .. i(n-1) [colour]"
// with 0-based indices. Polygons are fan-triangulated from their first corner. The 4D and
// "nOFF" variants are not supported. Cost O(file size).
#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

SurfaceMesh read_off(std::string_view content, const std::string& file) {
  TextCursor in(content, file, '#');
  const std::string_view header = in.token();
  if (header.size() < 3 || header.substr(header.size() - 3) != "OFF" || header.find('4') != std::string_view::npos ||
      header.find('n') != std::string_view::npos)
    in.fail(fmt::format("expected the 'OFF' header, got '{}'", header));
  const auto vertex_count = in.next_int<std::uint32_t>("the vertex count");
  const auto face_count = in.next_int<std::uint32_t>("the face count after the vertex count");
  in.next_int<std::int64_t>("the edge count after the face count");
  in.next_line();
  SurfaceMesh surface;
  in.check_count(vertex_count, 6, "vertices");
  surface.points.resize(vertex_count);
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    Vec3& p = surface.points[v];
    if (in.at_end()) in.fail(fmt::format("file truncated: expected {} vertices, found {}", vertex_count, v));
    p.x = in.next_double("3 vertex coordinates");
    p.y = in.double_on_line("3 vertex coordinates");
    p.z = in.double_on_line("3 vertex coordinates");
    in.next_line();
  }
  std::vector<Index> polygon;
  for (std::uint32_t f = 0; f < face_count; ++f) {
    if (in.at_end()) in.fail(fmt::format("file truncated: expected {} faces, found {}", face_count, f));
    const auto n = in.next_int<std::uint32_t>("the corner count of a face");
    if (n < 3) in.fail(fmt::format("face {} has {} corners; a face needs at least 3", f, n), f);
    polygon.clear();
    for (std::uint32_t k = 0; k < n; ++k) {
      const auto i = in.int_on_line<std::int64_t>(fmt::format("{} vertex indices after the corner count", n));
      if (i < 0 || i >= vertex_count)
        in.fail(fmt::format("face {} refers to vertex {} but the file has {} vertices", f, i, vertex_count), f);
      polygon.push_back(static_cast<Index>(i));
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) surface.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
    in.next_line();
  }
  surface.tags.assign(surface.triangles.size(), 1);
  return surface;
}

}  // namespace tetfront::io_detail
