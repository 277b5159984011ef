// PLY reader (ascii, binary_little_endian, binary_big_endian).
// The header lists elements with their properties; the body holds the elements in that order.
// We keep the "vertex" element's x, y, z and the "face" element's vertex_indices (or
// vertex_index) list; every other property and element is read past by its declared type.
// Polygons are fan-triangulated from their first corner. Cost O(file size).
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  bool is_list = false;
  Scalar count_type = Scalar::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { Ascii, LittleEndian, BigEndian };

Scalar parse_scalar(TextCursor& in, std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::Int8;
  if (name == "uchar" || name == "uint8") return Scalar::UInt8;
  if (name == "short" || name == "int16") return Scalar::Int16;
  if (name == "ushort" || name == "uint16") return Scalar::UInt16;
  if (name == "int" || name == "int32") return Scalar::Int32;
  if (name == "uint" || name == "uint32") return Scalar::UInt32;
  if (name == "float" || name == "float32") return Scalar::Float32;
  if (name == "double" || name == "float64") return Scalar::Float64;
  in.fail(fmt::format("unknown PLY property type '{}'", name));
}

bool is_integer(Scalar s) { return s != Scalar::Float32 && s != Scalar::Float64; }

// One scalar of the body as a double (integers up to 2^32 are exact in a double).
double read_binary_scalar(BinaryCursor& in, Scalar type, bool big, std::string_view what) {
  switch (type) {
    case Scalar::Int8: return in.read<std::int8_t>(what);
    case Scalar::UInt8: return in.read<std::uint8_t>(what);
    case Scalar::Int16: return in.read_swapped<std::int16_t>(what, big);
    case Scalar::UInt16: return in.read_swapped<std::uint16_t>(what, big);
    case Scalar::Int32: return in.read_swapped<std::int32_t>(what, big);
    case Scalar::UInt32: return in.read_swapped<std::uint32_t>(what, big);
    case Scalar::Float32: return in.read_swapped<float>(what, big);
    case Scalar::Float64: return in.read_swapped<double>(what, big);
  }
  return 0.0;
}

// Reads one scalar from either encoding. For ascii, `first` says whether it starts a record
// (and so may follow a line end).
struct BodyReader {
  Encoding encoding;
  TextCursor* text;
  BinaryCursor* binary;

  double scalar(Scalar type, std::string_view what, bool first) {
    if (encoding != Encoding::Ascii) {
      const double v = read_binary_scalar(*binary, type, encoding == Encoding::BigEndian, what);
      if (!std::isfinite(v)) binary->fail(fmt::format("{} is not a finite number", what));
      return v;
    }
    if (is_integer(type)) return static_cast<double>(first ? text->next_int<std::int64_t>(what) : text->int_on_line<std::int64_t>(what));
    return first ? text->next_double(what) : text->double_on_line(what);
  }
  [[noreturn]] void fail(std::string message, std::int64_t element) {
    if (encoding == Encoding::Ascii) text->fail(std::move(message), element);
    binary->fail(std::move(message), element);
  }
};

}  // namespace

SurfaceMesh read_ply(std::string_view content, const std::string& file) {
  TextCursor in(content, file);
  if (in.rest_of_line() != "ply") in.fail("expected 'ply' on the first line");
  Encoding encoding = Encoding::Ascii;
  bool have_format = false;
  std::vector<Element> elements;
  for (;;) {
    if (in.at_end()) in.fail("file truncated: expected 'end_header'");
    const std::string_view keyword = in.token();
    if (keyword == "end_header") {
      in.next_line();
      break;
    }
    if (keyword == "format") {
      const std::string_view name = in.token_on_line("the format name");
      if (name == "ascii") encoding = Encoding::Ascii;
      else if (name == "binary_little_endian") encoding = Encoding::LittleEndian;
      else if (name == "binary_big_endian") encoding = Encoding::BigEndian;
      else in.fail(fmt::format("unknown PLY format '{}'", name));
      have_format = true;
    } else if (keyword == "element") {
      Element e;
      e.name = std::string(in.token_on_line("the element name"));
      e.count = in.int_on_line<std::uint64_t>("the element count");
      elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (elements.empty()) in.fail("'property' before any 'element'");
      Property p;
      const std::string_view type = in.token_on_line("the property type");
      if (type == "list") {
        p.is_list = true;
        p.count_type = parse_scalar(in, in.token_on_line("the list count type"));
        if (!is_integer(p.count_type)) in.fail("a list count type must be an integer type");
        p.type = parse_scalar(in, in.token_on_line("the list item type"));
      } else {
        p.type = parse_scalar(in, type);
      }
      p.name = std::string(in.token_on_line("the property name"));
      elements.back().properties.push_back(std::move(p));
    } else if (keyword != "comment" && keyword != "obj_info") {
      in.fail(fmt::format("unknown PLY header keyword '{}'", keyword));
    }
    in.next_line();
  }
  if (!have_format) in.fail("the PLY header has no 'format' line");

  BinaryCursor binary(content, file, in.position());
  BodyReader body{encoding, &in, &binary};
  SurfaceMesh surface;
  bool have_vertices = false;
  std::vector<Index> polygon;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int coordinate_of[3] = {-1, -1, -1};
    int face_list = -1;
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const Property& p = e.properties[static_cast<std::size_t>(k)];
      if (is_vertex && !p.is_list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') coordinate_of[p.name[0] - 'x'] = k;
      if (is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) face_list = k;
    }
    if (is_vertex) {
      if (coordinate_of[0] < 0 || coordinate_of[1] < 0 || coordinate_of[2] < 0)
        in.fail("the PLY 'vertex' element lacks an x, y or z property");
      if (e.count > kNoIndex) in.fail("too many vertices");
      // Smallest record: 1 byte per binary scalar (list counts included), 2 per ascii field.
      std::size_t min_record = 0;
      for (const Property& p : e.properties) min_record += encoding == Encoding::Ascii ? 2 : (p.type == Scalar::Float64 ? 8 : 1);
      in.check_count(e.count, min_record, "vertices");
      surface.points.resize(e.count);
      have_vertices = true;
    }
    if (is_face && face_list < 0) in.fail("the PLY 'face' element has no 'vertex_indices' list");
    // Field descriptions for messages, made once per element (not per record).
    std::vector<std::string> scalar_what, count_what, item_what;
    for (const Property& p : e.properties) {
      scalar_what.push_back(fmt::format("property '{}' of a {}", p.name, e.name));
      count_what.push_back(fmt::format("the count of list '{}' of a {}", p.name, e.name));
      item_what.push_back(fmt::format("an item of list '{}' of a {}", p.name, e.name));
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
      const auto record = static_cast<std::int64_t>(r);
      bool first = true;
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const Property& p = e.properties[static_cast<std::size_t>(k)];
        if (!p.is_list) {
          const double v = body.scalar(p.type, scalar_what[static_cast<std::size_t>(k)], first);
          first = false;
          for (int axis = 0; axis < 3; ++axis)
            if (coordinate_of[axis] == k) surface.points[r][axis] = v;
          continue;
        }
        const double n = body.scalar(p.count_type, count_what[static_cast<std::size_t>(k)], first);
        first = false;
        if (n < 0 || n > 1e6) body.fail(fmt::format("{} {} has a list of {} items", e.name, r, n), record);
        polygon.clear();
        for (int i = 0; i < static_cast<int>(n); ++i) {
          const double v = body.scalar(p.type, item_what[static_cast<std::size_t>(k)], false);
          if (k != face_list) continue;
          if (!have_vertices) body.fail("faces come before the vertices", record);
          if (v < 0 || v >= static_cast<double>(surface.points.size()) || v != std::floor(v))
            body.fail(fmt::format("face {} refers to vertex {} but the file has {} vertices", r, v, surface.points.size()), record);
          polygon.push_back(static_cast<Index>(v));
        }
        if (k != face_list) continue;
        if (polygon.size() < 3) body.fail(fmt::format("face {} has {} corners; a face needs at least 3", r, polygon.size()), record);
        for (std::size_t c = 1; c + 1 < polygon.size(); ++c) surface.triangles.push_back({polygon[0], polygon[c], polygon[c + 1]});
      }
      if (encoding == Encoding::Ascii) in.next_line();
    }
  }
  surface.tags.assign(surface.triangles.size(), 1);
  return surface;
}

}  // namespace tetfront::io_detail
