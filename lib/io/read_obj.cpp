// Wavefront OBJ reader: "v" and "f" statements only (see read_surface.hpp for the forms).
// A face corner "i/t/n" uses i only; i > 0 counts from the first vertex (1-based), i < 0 from
// the last vertex read so far (-1 = the latest). Polygons are fan-triangulated from corner 0,
// which is right for the convex polygons exporters write. Line continuations ('\') are not
// supported. Cost O(file size).
#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

// The vertex index of a face corner token "i", "i/t", "i//n" or "i/t/n", as a 0-based index.
Index corner_index(TextCursor& in, std::string_view token, std::size_t vertex_count, std::int64_t face) {
  const std::string_view index_text = token.substr(0, token.find('/'));
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(index_text.data(), index_text.data() + index_text.size(), value);
  if (error != std::errc() || end != index_text.data() + index_text.size() || value == 0)
    in.fail(fmt::format("expected a vertex index (1-based, or negative) in face corner '{}'", token), face);
  const std::int64_t count = static_cast<std::int64_t>(vertex_count);
  const std::int64_t index = value > 0 ? value - 1 : count + value;
  if (index < 0 || index >= count)
    in.fail(fmt::format("face {} refers to vertex {} but only {} vertices are defined before it", face, value, count),
            face);
  return static_cast<Index>(index);
}

}  // namespace

SurfaceMesh read_obj(std::string_view content, const std::string& file) {
  TextCursor in(content, file, '#');
  SurfaceMesh surface;
  std::vector<Index> polygon;
  std::int64_t face = 0;
  while (!in.at_end()) {
    const std::string_view keyword = in.token();
    if (keyword == "v") {
      Vec3 p;
      p.x = in.double_on_line("3 coordinates after 'v'");
      p.y = in.double_on_line("3 coordinates after 'v'");
      p.z = in.double_on_line("3 coordinates after 'v'");
      surface.points.push_back(p);
    } else if (keyword == "f") {
      polygon.clear();
      while (in.line_has_token())
        polygon.push_back(corner_index(in, in.token_on_line("a face corner"), surface.points.size(), face));
      if (polygon.size() < 3)
        in.fail(fmt::format("face {} has {} corners; a face needs at least 3", face, polygon.size()), face);
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) surface.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
      ++face;
    }
    in.next_line();
  }
  surface.tags.assign(surface.triangles.size(), 1);
  return surface;
}

}  // namespace tetfront::io_detail
