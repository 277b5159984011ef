#include "coastal/detail/esri_ascii.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>

#include <fmt/format.h>

#include "coastal/detail/text_fields.hpp"
#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

constexpr std::size_t kMaxCells = 200'000'000;  // 1.6 GB of doubles: a grid this big is a mistake

}  // namespace

Bathymetry read_esri_ascii(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(location_in(name), "cannot open the grid file", "check the path in the deck");

  std::map<std::string, double> header;
  std::string line;
  std::int64_t line_number = 0;
  std::vector<TextField> fields;
  bool values_follow = false;
  // Header: lines whose first field is a word.
  while (std::getline(in, line)) {
    ++line_number;
    fields = split_fields(line);
    if (fields.empty()) continue;
    if (looks_numeric(fields[0].text)) {  // the first row of values
      values_follow = true;
      break;
    }
    if (fields.size() != 2)
      throw error_at(name, line_number, fields[0].column, fmt::format("header line '{}' must be a key and a value", line),
               "an ESRI ASCII grid starts with lines such as `ncols 200`");
    double value = 0.0;
    if (!parse_finite(fields[1].text, value))
      throw error_at(name, line_number, fields[1].column, fmt::format("'{}' is not a number", fields[1].text),
               "header values are numbers");
    header[lower(fields[0].text)] = value;
    fields.clear();
  }
  auto need = [&](std::initializer_list<const char*> keys) -> std::pair<std::string, double> {
    for (const char* key : keys)
      if (auto found = header.find(key); found != header.end()) return *found;
    throw error_at(name, line_number, 1, fmt::format("the header has no {}", *keys.begin()),
             "an ESRI ASCII grid needs ncols, nrows, xllcorner, yllcorner and cellsize");
  };
  const double ncols = need({"ncols"}).second, nrows = need({"nrows"}).second;
  if (!(ncols >= 2 && nrows >= 2 && ncols == std::floor(ncols) && nrows == std::floor(nrows)))
    throw error_at(name, 1, 1, fmt::format("ncols {} and nrows {} must be whole numbers >= 2", ncols, nrows),
             "a grid needs at least 2 x 2 cells to interpolate");
  // Each below the cell limit before the conversion (a double beyond size_t is undefined).
  if (ncols > static_cast<double>(kMaxCells) || nrows > static_cast<double>(kMaxCells))
    throw error_at(name, 1, 1, fmt::format("{} x {} cells is more than {}", ncols, nrows, kMaxCells),
             "coarsen the grid; the mesh cannot use detail finer than its spacing");
  Bathymetry grid;
  grid.source = name;
  grid.nx = static_cast<std::size_t>(ncols);
  grid.ny = static_cast<std::size_t>(nrows);
  if (grid.nx * grid.ny > kMaxCells)
    throw error_at(name, 1, 1, fmt::format("{} x {} cells is more than {}", grid.nx, grid.ny, kMaxCells),
             "coarsen the grid; the mesh cannot use detail finer than its spacing");
  if (header.count("cellsize")) {
    grid.dx = grid.dy = header["cellsize"];
  } else if (!header.count("dx")) {
    need({"cellsize"});  // throws: neither form of the cell size
  } else {
    grid.dx = need({"dx"}).second;
    grid.dy = need({"dy"}).second;
  }
  if (!(grid.dx > 0.0 && grid.dy > 0.0))
    throw error_at(name, 1, 1, "the cell size must be > 0", "check cellsize (or dx, dy) in the header");
  const auto [x_key, x] = need({"xllcorner", "xllcenter"});
  const auto [y_key, y] = need({"yllcorner", "yllcenter"});
  grid.x0 = x_key == "xllcorner" ? x + 0.5 * grid.dx : x;
  grid.y0 = y_key == "yllcorner" ? y + 0.5 * grid.dy : y;
  const bool has_nodata = header.count("nodata_value") != 0;
  const double nodata = has_nodata ? header["nodata_value"] : 0.0;

  // Values, north row first: value k is cell (k % nx, ny - 1 - k / nx).
  grid.z.assign(grid.nx * grid.ny, std::numeric_limits<double>::quiet_NaN());
  const std::size_t total = grid.z.size();
  std::size_t k = 0;
  std::int64_t last_line = line_number;
  if (!values_follow)
    throw error_at(name, line_number, 1, fmt::format("the file ends after its header, before its {} values", total),
             "the file may be cut short");
  do {
    if (fields.empty()) fields = split_fields(line);
    for (const TextField& field : fields) {
      double value = 0.0;
      if (!parse_finite(field.text, value))
        throw error_at(name, line_number, field.column, fmt::format("'{}' is not a number", field.text),
                 "every cell needs a number; mark missing cells with the NODATA_value");
      if (k == total)
        throw error_at(name, line_number, field.column, fmt::format("more than ncols x nrows = {} values", total),
                 "check ncols and nrows in the header");
      const std::size_t row = k / grid.nx, column = k % grid.nx;
      grid.z[(grid.ny - 1 - row) * grid.nx + column] =
          has_nodata && value == nodata ? std::numeric_limits<double>::quiet_NaN() : value;
      ++k;
    }
    fields.clear();
    last_line = line_number;
    ++line_number;
  } while (std::getline(in, line));
  if (k < total)
    throw error_at(name, last_line, 1, fmt::format("the file ends after {} of its {} values (row {} of {})", k, total,
                                             k / grid.nx + 1, grid.ny),
             "the file may be cut short; check ncols and nrows");
  return grid;
}

}  // namespace tetfront::coastal::detail
