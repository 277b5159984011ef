// The readers as fuzz_readers.hpp lists them. Readers that take a path (TetGen, the coastal
// inputs) get the bytes in a temporary file of this process, with their extension; TetGen's
// input is split at the first line "%%%%" into its .node and .ele parts.
#include "fuzz_readers.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "coastal/detail/esri_ascii.hpp"
#include "coastal/detail/xyz_soundings.hpp"
#include "coastal/read_outline.hpp"
#include "core/error.hpp"
#include "deck/deck.hpp"
#include "io/detail/readers.hpp"

namespace tetfront::fuzz {
namespace {

namespace fs = std::filesystem;

fs::path scratch(std::string_view extension) {
  const fs::path folder = fs::temp_directory_path() / ("tetfront-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder / ("input" + std::string(extension));
}

fs::path write_scratch(std::string_view extension, std::string_view bytes) {
  const fs::path file = scratch(extension);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

void read_tetgen_parts(std::string_view bytes) {
  const std::string_view mark = "\n%%%%\n";
  const std::size_t split = bytes.find(mark);
  const std::string_view node = bytes.substr(0, split);
  const std::string_view ele = split == std::string_view::npos ? std::string_view() : bytes.substr(split + mark.size());
  const fs::path base = write_scratch(".node", node).replace_extension();
  write_scratch(".ele", ele);
  fs::remove(fs::path(base).replace_extension(".face"));
  io_detail::read_tetgen(base);
}

}  // namespace

const std::vector<std::string_view>& reader_names() {
  static const std::vector<std::string_view> names{"deck", "stl", "obj", "off", "ply", "medit", "msh",
                                                   "vtu", "tetgen", "esri", "xyz", "csv", "geojson"};
  return names;
}

bool read_one(std::string_view reader, const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string label = "fuzz-input";
  try {
    if (reader == "deck") {
      deck::parse_deck(bytes, scratch(".yaml"));
    } else if (reader == "stl") {
      io_detail::read_stl(bytes, label);
    } else if (reader == "obj") {
      io_detail::read_obj(bytes, label);
    } else if (reader == "off") {
      io_detail::read_off(bytes, label);
    } else if (reader == "ply") {
      io_detail::read_ply(bytes, label);
    } else if (reader == "medit") {
      io_detail::read_medit(bytes, label);
    } else if (reader == "msh") {
      io_detail::read_msh(bytes, label);
    } else if (reader == "vtu") {
      io_detail::read_vtu(bytes, label);
    } else if (reader == "tetgen") {
      read_tetgen_parts(bytes);
    } else if (reader == "esri") {
      coastal::detail::read_esri_ascii(write_scratch(".asc", bytes));
    } else if (reader == "xyz") {
      coastal::detail::read_soundings(write_scratch(".xyz", bytes));
    } else if (reader == "csv") {
      coastal::read_outline(write_scratch(".csv", bytes));
    } else if (reader == "geojson") {
      coastal::read_outline(write_scratch(".geojson", bytes));  // through GDAL
    } else {
      throw std::invalid_argument("unknown reader '" + std::string(reader) + "'");
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace tetfront::fuzz
