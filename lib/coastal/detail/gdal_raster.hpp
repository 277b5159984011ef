// Reading a raster bathymetry through GDAL (any raster format GDAL opens).
#pragma once

#include <filesystem>

#include "coastal/bathymetry.hpp"

namespace tetfront::coastal::detail {

// Band 1 of the raster as stored (no sign change), rows flipped to run from the south, NODATA
// and NaN as NaN, scale and offset applied. A dataset without bands but with subdatasets
// (NetCDF with several variables) gives its first subdataset. O(cells).
// Throws InputError (see read_bathymetry).
Bathymetry read_gdal_raster(const std::filesystem::path& file);

}  // namespace tetfront::coastal::detail
