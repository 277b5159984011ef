// read_outline: the format follows the file's extension (CSV vertex lists are read here, every
// other file goes to OGR).
#include "coastal/read_outline.hpp"

#include <algorithm>
#include <cctype>

#include "coastal/detail/gdal_loader.hpp"
#include "coastal/detail/outline_readers.hpp"
#include "core/error.hpp"

namespace tetfront::coastal {

Outline read_outline(const std::filesystem::path& file, std::string_view default_tag) {
  if (!std::filesystem::exists(file)) {
    throw InputError(location_in(file.string()), "outline file not found", "check the path in the deck");
  }
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool csv = ext == ".csv" || ext == ".txt";
  Outline outline = csv ? detail::read_csv_outline(file, default_tag) : detail::read_outline_with_gdal(file, default_tag);
  if (csv) outline.crs = sidecar_crs(file);
  if (outline.rings.empty()) {
    throw InputError(location_in(file.string()), "the outline file holds no ring",
                     "give closed rings: CSV vertex lines, or Polygon features");
  }
  return outline;
}

}  // namespace tetfront::coastal
