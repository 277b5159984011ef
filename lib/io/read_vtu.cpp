// VTK XML UnstructuredGrid (.vtu) reader, for the files tetfront writes and the common variants:
// DataArrays in "ascii" or "appended" format with raw encoding (header_type UInt32 or UInt64,
// little endian); inline base64 ("binary") and compressed files are refused with a hint.
// Kept: Points, the cells of type 10 (tetra) and 5 (triangle); their tag comes from the CellData
// array "tag" (else "gmsh:physical", else "medit:ref", else 0). Names come from FieldData
// arrays of 2 integers (tag, dim): dim 2 names a boundary tag, dim 3 a region.
// The XML is scanned, not parsed in general: tags and attributes as VTK writes them.
// Cost O(file size).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <optional>

#include <fmt/format.h>

#include "io/detail/readers.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront::io_detail {

namespace {

constexpr int kVtkTriangle = 5;
constexpr int kVtkTetra = 10;

std::string xml_unescape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '&') {
      out += text[i];
      continue;
    }
    const std::size_t semicolon = text.find(';', i);
    const std::string_view entity = text.substr(i, semicolon == std::string_view::npos ? 1 : semicolon - i + 1);
    if (entity == "&amp;") out += '&';
    else if (entity == "&lt;") out += '<';
    else if (entity == "&gt;") out += '>';
    else if (entity == "&quot;") out += '"';
    else if (entity == "&apos;") out += '\'';
    else { out += '&'; continue; }
    i += entity.size() - 1;
  }
  return out;
}

// Value of attribute `key` in the attribute text of a tag.
std::optional<std::string_view> attribute(std::string_view attrs, std::string_view key) {
  std::size_t i = 0;
  while (i < attrs.size()) {
    while (i < attrs.size() && std::isspace(static_cast<unsigned char>(attrs[i]))) ++i;
    const std::size_t name_start = i;
    while (i < attrs.size() && attrs[i] != '=' && !std::isspace(static_cast<unsigned char>(attrs[i]))) ++i;
    const std::string_view name = attrs.substr(name_start, i - name_start);
    while (i < attrs.size() && attrs[i] != '"' && attrs[i] != '\'') ++i;
    if (i >= attrs.size()) return std::nullopt;
    const char quote = attrs[i++];
    const std::size_t value_start = i;
    while (i < attrs.size() && attrs[i] != quote) ++i;
    const std::string_view value = attrs.substr(value_start, i - value_start);
    ++i;
    if (name == key) return value;
  }
  return std::nullopt;
}

struct ArrayRecord {
  std::string section;  // Points, Cells, CellData, PointData, FieldData
  std::string name;
  std::string type;
  std::string format;
  std::size_t offset = 0;    // appended: offset into the appended block
  std::size_t content = 0;   // ascii: position of the text inside the tag
  std::size_t content_end = 0;
  std::size_t tag_position = 0;
  int components = 1;
};

struct VtuReader {
  VtuReader(std::string_view content, std::string name) : text(content), file(std::move(name)) {}
  std::string_view text;
  std::string file;
  std::vector<ArrayRecord> arrays;
  std::size_t appended_base = std::string_view::npos;
  bool header64 = false;
  std::size_t point_count = 0;
  std::size_t cell_count = 0;

  [[noreturn]] void fail_at(std::size_t position, std::string message) const {
    TextCursor at(text, file);
    at.skip_bytes(position);
    at.token();
    at.fail(std::move(message));
  }

  std::size_t size_attribute(std::string_view attrs, std::string_view key, std::size_t position) const {
    const auto value = attribute(attrs, key);
    if (!value) fail_at(position, fmt::format("expected attribute {}", key));
    std::size_t n = 0;
    const auto [end, error] = std::from_chars(value->data(), value->data() + value->size(), n);
    if (error != std::errc() || end != value->data() + value->size())
      fail_at(position, fmt::format("attribute {}=\"{}\" is not a count", key, *value));
    return n;
  }

  void scan() {
    std::string section;
    bool have_file = false, have_piece = false;
    std::size_t i = 0;
    for (;;) {
      i = text.find('<', i);
      if (i == std::string_view::npos) break;
      if (text.substr(i, 4) == "<!--") {
        i = text.find("-->", i);
        if (i == std::string_view::npos) fail_at(text.size(), "unterminated XML comment");
        continue;
      }
      const std::size_t close = text.find('>', i);
      if (close == std::string_view::npos) fail_at(i, "unterminated XML tag");
      std::string_view tag = text.substr(i + 1, close - i - 1);
      const std::size_t position = i;
      i = close + 1;
      if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
      const bool closing = tag[0] == '/';
      if (closing) tag.remove_prefix(1);
      const bool self_closing = !tag.empty() && tag.back() == '/';
      if (self_closing) tag.remove_suffix(1);
      const std::size_t name_end = std::min(tag.find_first_of(" \t\r\n"), tag.size());
      const std::string_view name = tag.substr(0, name_end);
      const std::string_view attrs = tag.substr(name_end);
      if (closing) {
        if (name == section) section.clear();
        continue;
      }
      if (name == "VTKFile") {
        have_file = true;
        if (attribute(attrs, "type") != "UnstructuredGrid") fail_at(position, "not an UnstructuredGrid VTK file");
        if (attribute(attrs, "compressor")) fail_at(position, "compressed .vtu is not supported (write it uncompressed)");
        if (const auto order = attribute(attrs, "byte_order"); order && *order != "LittleEndian")
          fail_at(position, "big-endian .vtu is not supported");
        if (const auto header = attribute(attrs, "header_type")) {
          if (*header == "UInt64") header64 = true;
          else if (*header != "UInt32") fail_at(position, fmt::format("unknown header_type {}", *header));
        }
      } else if (name == "Piece") {
        if (have_piece) fail_at(position, "more than one Piece: multi-piece .vtu is not supported");
        have_piece = true;
        point_count = size_attribute(attrs, "NumberOfPoints", position);
        cell_count = size_attribute(attrs, "NumberOfCells", position);
      } else if (name == "Points" || name == "Cells" || name == "CellData" || name == "PointData" || name == "FieldData") {
        if (!self_closing) section = std::string(name);
      } else if (name == "DataArray") {
        ArrayRecord a;
        a.section = section;
        a.name = xml_unescape(attribute(attrs, "Name").value_or(""));
        a.type = std::string(attribute(attrs, "type").value_or(""));
        a.format = std::string(attribute(attrs, "format").value_or("ascii"));
        a.tag_position = position;
        if (attribute(attrs, "NumberOfComponents")) a.components = static_cast<int>(size_attribute(attrs, "NumberOfComponents", position));
        if (a.format == "appended") a.offset = size_attribute(attrs, "offset", position);
        else if (a.format != "ascii")
          fail_at(position, fmt::format("DataArray '{}' has format \"{}\": only ascii and appended raw data are read", a.name, a.format));
        if (!self_closing) {
          const std::size_t end = text.find("</DataArray>", i);
          if (end == std::string_view::npos) fail_at(position, "DataArray without </DataArray>");
          a.content = i;
          a.content_end = end;
          i = end;
        }
        arrays.push_back(std::move(a));
      } else if (name == "AppendedData") {
        if (attribute(attrs, "encoding") != "raw")
          fail_at(position, "AppendedData encoding is not \"raw\": base64 appended data is not supported");
        const std::size_t underscore = text.find('_', i);
        if (underscore == std::string_view::npos) fail_at(position, "AppendedData without the '_' marker");
        appended_base = underscore + 1;
        break;  // the raw bytes that follow are not XML
      }
    }
    if (!have_file) fail_at(0, "not a VTK XML file (no <VTKFile> tag)");
    if (!have_piece) fail_at(0, "no <Piece> in the UnstructuredGrid");
  }

  const ArrayRecord* find(std::string_view section, std::string_view name) const {
    for (const ArrayRecord& a : arrays)
      if (a.section == section && a.name == name) return &a;
    return nullptr;
  }

  // The values of an array converted to T, `expected` of them (or any number if 0 and ascii).
  template <class T>
  std::vector<T> values(const ArrayRecord& a, std::size_t expected) const {
    std::vector<T> out;
    if (a.format == "ascii") {
      if (expected > (a.content_end - a.content + 1) / 2)
        fail_at(a.tag_position, fmt::format("DataArray '{}' is too short for {} values", a.name, expected));
      out.reserve(expected);
      TextCursor in(text.substr(0, a.content_end), file);
      in.skip_bytes(a.content);
      const bool integral = a.type.find("Int") != std::string::npos;
      const std::string what = fmt::format("{} of DataArray '{}'", integral ? "an integer" : "a number", a.name);
      while (out.size() < expected || (expected == 0 && !in.at_end())) {
        if (in.at_end()) in.fail(fmt::format("DataArray '{}' has {} values, expected {}", a.name, out.size(), expected));
        if (integral) out.push_back(static_cast<T>(in.next_int<std::int64_t>(what)));
        else out.push_back(static_cast<T>(in.next_double(what)));
      }
      return out;
    }
    if (appended_base == std::string_view::npos) fail_at(a.tag_position, "appended DataArray but no <AppendedData>");
    BinaryCursor in(text, file, std::min(text.size(), appended_base + a.offset));
    if (appended_base + a.offset > text.size()) in.fail(fmt::format("DataArray '{}' offset is past the end of the file", a.name));
    const std::uint64_t bytes = header64 ? in.read<std::uint64_t>("the block size") : in.read<std::uint32_t>("the block size");
    const std::size_t width = a.type.ends_with("64") ? 8 : a.type.ends_with("32") ? 4 : a.type.ends_with("16") ? 2 : 1;
    if (bytes % width != 0 || (expected != 0 && bytes != expected * width))
      in.fail(fmt::format("DataArray '{}' holds {} bytes, expected {} values of {} bytes", a.name, bytes, expected, width));
    in.require(bytes, fmt::format("the data of DataArray '{}'", a.name));
    out.reserve(bytes / width);
    const std::size_t n = bytes / width;
    const char* data = text.data() + in.position();
    // One type dispatch per array, then a plain copy loop.
    auto convert = [&](auto sample) {
      using Stored = decltype(sample);
      for (std::size_t k = 0; k < n; ++k) {
        Stored value;
        std::memcpy(&value, data + k * sizeof(Stored), sizeof(Stored));
        if constexpr (std::is_floating_point_v<Stored>) {
          if (!std::isfinite(value))
            BinaryCursor(text, file, in.position() + k * sizeof(Stored)).fail(fmt::format("DataArray '{}' holds a non-finite value", a.name));
        }
        out.push_back(static_cast<T>(value));
      }
    };
    if (a.type == "Float64") convert(double{});
    else if (a.type == "Float32") convert(float{});
    else if (a.type == "Int64") convert(std::int64_t{});
    else if (a.type == "UInt64") convert(std::uint64_t{});
    else if (a.type == "Int32") convert(std::int32_t{});
    else if (a.type == "UInt32") convert(std::uint32_t{});
    else if (a.type == "Int16") convert(std::int16_t{});
    else if (a.type == "UInt16") convert(std::uint16_t{});
    else if (a.type == "Int8") convert(std::int8_t{});
    else if (a.type == "UInt8") convert(std::uint8_t{});
    else fail_at(a.tag_position, fmt::format("DataArray '{}' has unknown type '{}'", a.name, a.type));
    return out;
  }

  const ArrayRecord& required(std::string_view section, std::string_view name) const {
    const ArrayRecord* a = find(section, name);
    if (a == nullptr) fail_at(0, fmt::format("no DataArray '{}' in <{}>", name, section));
    return *a;
  }

  TetMesh read() {
    scan();
    TetMesh mesh;
    const ArrayRecord* points = nullptr;
    for (const ArrayRecord& a : arrays)
      if (a.section == "Points") points = &a;
    if (points == nullptr) fail_at(0, "no <Points> DataArray");
    if (points->components != 3) fail_at(points->tag_position, "Points must have 3 components");
    const std::vector<double> xyz = values<double>(*points, 3 * point_count);
    mesh.points.resize(point_count);
    for (std::size_t p = 0; p < point_count; ++p) mesh.points[p] = {xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]};

    const ArrayRecord& offsets_array = required("Cells", "offsets");
    const std::vector<std::int64_t> offsets = values<std::int64_t>(offsets_array, cell_count);
    const std::vector<std::int64_t> types = values<std::int64_t>(required("Cells", "types"), cell_count);
    const std::int64_t total = cell_count == 0 ? 0 : offsets.back();
    if (total < 0) fail_at(offsets_array.tag_position, "negative cell offset");
    const std::vector<std::int64_t> connectivity =
        values<std::int64_t>(required("Cells", "connectivity"), static_cast<std::size_t>(total));
    const ArrayRecord* tag_array = find("CellData", "tag");
    if (tag_array == nullptr) tag_array = find("CellData", "gmsh:physical");
    if (tag_array == nullptr) tag_array = find("CellData", "medit:ref");
    const std::vector<std::int64_t> tags = tag_array ? values<std::int64_t>(*tag_array, cell_count) : std::vector<std::int64_t>(cell_count, 0);

    std::int64_t start = 0;
    for (std::size_t c = 0; c < cell_count; ++c) {
      const std::int64_t end = offsets[c];
      if (end < start || end > total) fail_at(offsets_array.tag_position, fmt::format("cell {} has offset {} after {}", c, end, start));
      const std::int64_t size = end - start;
      const bool tet = types[c] == kVtkTetra && size == 4;
      const bool triangle = types[c] == kVtkTriangle && size == 3;
      if (tet || triangle) {
        std::array<Index, 4> ids{};
        for (std::int64_t k = 0; k < size; ++k) {
          const std::int64_t id = connectivity[static_cast<std::size_t>(start + k)];
          if (id < 0 || static_cast<std::size_t>(id) >= point_count)
            throw InputError(io_detail::element_location(file, static_cast<std::int64_t>(c)),
                             fmt::format("cell {} refers to point {} but the file has {} points", c, id, point_count));
          ids[static_cast<std::size_t>(k)] = static_cast<Index>(id);
        }
        if (tet) {
          mesh.tets.push_back(ids);
          mesh.tet_regions.push_back(static_cast<Tag>(tags[c]));
        } else {
          mesh.boundary.push_back({ids[0], ids[1], ids[2]});
          mesh.boundary_tags.push_back(static_cast<Tag>(tags[c]));
        }
      }
      start = end;
    }
    for (const ArrayRecord& a : arrays) {
      if (a.section != "FieldData" || a.components != 2 || a.type.find("Int") == std::string::npos) continue;
      const std::vector<std::int64_t> pair = values<std::int64_t>(a, 2);
      if (pair[1] == 2) mesh.boundary_names[static_cast<Tag>(pair[0])] = a.name;
      if (pair[1] == 3) mesh.region_names[static_cast<Tag>(pair[0])] = a.name;
    }
    return mesh;
  }
};

}  // namespace

TetMesh read_vtu(std::string_view content, const std::string& file) {
  VtuReader reader(content, file);
  return reader.read();
}

}  // namespace tetfront::io_detail
