// STL reader, ASCII and binary (told apart by content: see read_surface.hpp).
// Binary layout: 80-byte header, uint32 facet count n, then n records of 50 bytes (normal and
// three corners as 12 float32, then a uint16 attribute count that is ignored). The stored
// normals are ignored in both forms: the corner order defines the orientation.
// Output: a triangle soup, 3 points per facet, all tags 1. Cost O(file size).
#include <cmath>
#include <cstring>
#include <optional>

#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kFacetBytes = 50;
constexpr std::size_t kSniffBytes = 512;

bool starts_with_solid(std::string_view content) {
  std::size_t i = 0;
  while (i < content.size() && (content[i] == ' ' || content[i] == '\t' || content[i] == '\r' || content[i] == '\n')) ++i;
  return content.substr(i, 5) == "solid";
}

bool head_is_text(std::string_view content) {
  for (char c : content.substr(0, kSniffBytes)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x7f || (u < 0x20 && c != '\n' && c != '\r' && c != '\t')) return false;
  }
  return true;
}

SurfaceMesh read_binary_stl(std::string_view content, const std::string& file) {
  BinaryCursor in(content, file, 80);
  const auto count = in.read<std::uint32_t>("the facet count after the 80-byte header");
  const std::uint64_t needed = kHeaderBytes + kFacetBytes * static_cast<std::uint64_t>(count);
  if (needed != content.size())
    throw InputError(io_detail::byte_location(file, 80),
                     fmt::format("binary STL declares {} facets, which need {} bytes, but the file has {} bytes{}", count,
                                 needed, content.size(), needed > content.size() ? " (truncated?)" : ""));
  SurfaceMesh surface;
  surface.points.reserve(3 * std::size_t{count});
  surface.triangles.reserve(count);
  for (std::uint32_t f = 0; f < count; ++f) {
    in.read<float>("normal x");
    in.read<float>("normal y");
    in.read<float>("normal z");
    const Index first = static_cast<Index>(surface.points.size());
    for (int corner = 0; corner < 3; ++corner) {
      const std::size_t at = in.position();
      Vec3 p;
      p.x = in.read<float>("corner x");
      p.y = in.read<float>("corner y");
      p.z = in.read<float>("corner z");
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(io_detail::byte_location(file, static_cast<std::int64_t>(at), f),
                         fmt::format("facet {} corner {} has a non-finite coordinate", f, corner));
      surface.points.push_back(p);
    }
    in.read<std::uint16_t>("attribute byte count");
    surface.triangles.push_back({first, first + 1, first + 2});
  }
  surface.tags.assign(count, 1);
  return surface;
}

void expect_keyword(TextCursor& in, std::string_view keyword, std::string_view context) {
  const std::string_view t = in.token();
  if (t != keyword)
    in.fail(t.empty() ? fmt::format("unexpected end of file: expected '{}' {}", keyword, context)
                      : fmt::format("expected '{}' {}, got '{}'", keyword, context, t));
}

SurfaceMesh read_ascii_stl(std::string_view content, const std::string& file) {
  TextCursor in(content, file);
  SurfaceMesh surface;
  expect_keyword(in, "solid", "at the start of an ASCII STL");
  in.next_line();  // the solid's name
  std::int64_t facet = 0;
  for (;;) {
    const std::string_view t = in.token();
    if (t.empty()) break;  // tolerate a missing "endsolid"
    if (t == "endsolid") {
      in.next_line();
      // Some exporters write several solids one after another: read them all.
      const std::string_view next = in.token();
      if (next.empty()) break;
      if (next != "solid") in.fail(fmt::format("expected 'solid' or the end of the file, got '{}'", next));
      in.next_line();
      continue;
    }
    if (t != "facet") in.fail(fmt::format("expected 'facet' or 'endsolid', got '{}'", t));
    in.next_line();  // "normal nx ny nz": ignored
    expect_keyword(in, "outer", fmt::format("in facet {}", facet));
    expect_keyword(in, "loop", fmt::format("in facet {}", facet));
    const Index first = static_cast<Index>(surface.points.size());
    for (int corner = 0; corner < 3; ++corner) {
      expect_keyword(in, "vertex", fmt::format("(corner {} of facet {})", corner + 1, facet));
      Vec3 p;
      p.x = in.double_on_line("3 coordinates after 'vertex'");
      p.y = in.double_on_line("3 coordinates after 'vertex'");
      p.z = in.double_on_line("3 coordinates after 'vertex'");
      surface.points.push_back(p);
    }
    const std::string_view end_loop = in.token();
    if (end_loop == "vertex") in.fail(fmt::format("facet {} has more than 3 vertices (STL facets are triangles)", facet), facet);
    if (end_loop != "endloop") in.fail(fmt::format("expected 'endloop' in facet {}, got '{}'", facet, end_loop), facet);
    expect_keyword(in, "endfacet", fmt::format("after facet {}", facet));
    surface.triangles.push_back({first, first + 1, first + 2});
    ++facet;
  }
  surface.tags.assign(surface.triangles.size(), 1);
  return surface;
}

}  // namespace

SurfaceMesh read_stl(std::string_view content, const std::string& file) {
  // The size first: a binary file whose header starts with "solid" (and even says "facet") has
  // exactly 84 + 50 n bytes for the n facets it declares. A text file cannot match by chance
  // below gigabytes: four text bytes read as a count give n >= 0x09090909.
  std::optional<std::uint32_t> count;
  if (content.size() >= kHeaderBytes) {
    std::uint32_t declared = 0;
    std::memcpy(&declared, content.data() + 80, sizeof declared);
    if (std::endian::native == std::endian::big) declared = BinaryCursor::byte_swapped(declared);
    count = declared;
  }
  if (count && kHeaderBytes + kFacetBytes * std::uint64_t{*count} == content.size()) return read_binary_stl(content, file);
  const bool solid = starts_with_solid(content);
  const bool text = head_is_text(content);
  if (solid && text) return read_ascii_stl(content, file);
  // Not text, or not "solid": a binary file of the wrong size (the reader says so).
  if (count && (!solid || !text)) return read_binary_stl(content, file);
  if (solid) return read_ascii_stl(content, file);
  throw InputError(io_detail::byte_location(file, 0),
                   fmt::format("not an STL file: {} bytes, too short for a binary STL and not starting with 'solid'",
                               content.size()));
}

}  // namespace tetfront::io_detail
