// ESRI ASCII grids (.asc), read by tetfront itself rather than through GDAL: GDAL's driver
// takes a word where a number belongs, or a file cut short, as 0 without a word, and a seabed
// of 0 m would be silently wrong. This reader refuses both, at the file's line and column.
//
// Format: header lines `key value` (case-insensitive): ncols, nrows, xllcorner or xllcenter,
// yllcorner or yllcenter, cellsize (or dx and dy), optional NODATA_value; then nrows x ncols
// numbers, the north row first, separated by any blanks and line breaks.
// Cost: one pass over the file, O(cells) memory.
#pragma once

#include <filesystem>

#include "coastal/bathymetry.hpp"

namespace tetfront::coastal::detail {

// The grid as stored (values as in the file, before the sign convention). Throws InputError
// with line:column for a missing or bad header value, a value that is not a number, and too
// few or too many values.
Bathymetry read_esri_ascii(const std::filesystem::path& file);

}  // namespace tetfront::coastal::detail
