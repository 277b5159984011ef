// GDAL raster reader. A GDAL geotransform gt maps pixel (col, row) corner coordinates to
// x = gt[0] + col gt[1] + row gt[2],  y = gt[3] + col gt[4] + row gt[5];
// the centre of pixel (col, row) is at (col + 0.5, row + 0.5). Only axis-aligned transforms
// (gt[2] = gt[4] = 0) are a regular grid; gt[5] < 0 is the usual north-up layout (row 0 is the
// north row), which is flipped; gt[1] < 0 (east-to-west columns) is flipped too.
#include "coastal/detail/gdal_raster.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <cpl_string.h>
#include <gdal.h>

#include "coastal/detail/gdal_crs.hpp"
#include "coastal/detail/gdal_session.hpp"
#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

struct DatasetCloser {
  void operator()(void* dataset) const { GDALClose(dataset); }
};
using DatasetHandle = std::unique_ptr<void, DatasetCloser>;

DatasetHandle open_raster(const std::string& name) {
  return DatasetHandle(GDALOpenEx(name.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr, nullptr, nullptr));
}

// A dataset without bands may hold its variables as subdatasets (NetCDF, HDF): open the first.
DatasetHandle first_subdataset(GDALDatasetH dataset) {
  char** list = GDALGetMetadata(dataset, "SUBDATASETS");
  const char* name = CSLFetchNameValue(list, "SUBDATASET_1_NAME");
  if (!name) return nullptr;
  return open_raster(name);
}

}  // namespace

Bathymetry read_gdal_raster(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::exists(file)) {
    throw InputError(location_in(name), "bathymetry file not found", "check the path in the deck");
  }
  GdalSession session;
  DatasetHandle dataset = open_raster(name);
  if (!dataset) {
    throw InputError(location_in(name), session.message_or("GDAL cannot open this file as a raster"),
                     "give a raster GDAL reads (.asc, .tif, .nc) or XYZ soundings (.xyz)");
  }
  if (GDALGetRasterCount(dataset.get()) == 0) {
    DatasetHandle sub = first_subdataset(dataset.get());
    if (sub) dataset = std::move(sub);
  }
  if (GDALGetRasterCount(dataset.get()) == 0) {
    throw InputError(location_in(name), "the raster has no band", "the file must hold one grid of depths or elevations");
  }

  std::array<double, 6> gt{};
  if (GDALGetGeoTransform(dataset.get(), gt.data()) != CE_None) {
    throw InputError(location_in(name), "the raster has no georeferencing (no geotransform)",
                     "add one, e.g. gdal_translate -a_ullr ulx uly lrx lry");
  }
  if (gt[2] != 0.0 || gt[4] != 0.0) {
    throw InputError(location_in(name),
                     fmt::format("the raster's geotransform is rotated or sheared (terms {} and {})", gt[2], gt[4]),
                     "resample it onto a north-up grid, e.g. gdalwarp");
  }
  if (!(gt[1] != 0.0 && gt[5] != 0.0 && std::isfinite(gt[1]) && std::isfinite(gt[5]))) {
    throw InputError(location_in(name), fmt::format("the raster's pixel size is {} x {}", gt[1], gt[5]),
                     "the geotransform must give non-zero pixel sizes");
  }

  GDALRasterBandH band = GDALGetRasterBand(dataset.get(), 1);
  const int cols = GDALGetRasterXSize(dataset.get());
  const int rows = GDALGetRasterYSize(dataset.get());
  std::vector<double> stored(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  // Some drivers (the ASCII grid on a short file) report a read error without failing the call.
  if (GDALRasterIO(band, GF_Read, 0, 0, cols, rows, stored.data(), cols, rows, GDT_Float64, 0, 0) != CE_None ||
      session.failed()) {
    throw InputError(location_in(name), session.message_or("GDAL could not read the raster's values"),
                     "the file may be truncated");
  }
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  int has_scale = 0, has_offset = 0;
  double scale = GDALGetRasterScale(band, &has_scale);
  double offset = GDALGetRasterOffset(band, &has_offset);
  if (!has_scale) scale = 1.0;
  if (!has_offset) offset = 0.0;

  const bool flip_rows = gt[5] < 0.0;  // row 0 is the north row
  const bool flip_cols = gt[1] < 0.0;
  Bathymetry grid;
  grid.source = name;
  grid.nx = static_cast<std::size_t>(cols);
  grid.ny = static_cast<std::size_t>(rows);
  grid.dx = std::fabs(gt[1]);
  grid.dy = std::fabs(gt[5]);
  // The south-west centre: the centre of the pixel in the last (north-up) or first row.
  const double col_of_west = flip_cols ? cols - 1 : 0;
  const double row_of_south = flip_rows ? rows - 1 : 0;
  grid.x0 = gt[0] + (col_of_west + 0.5) * gt[1];
  grid.y0 = gt[3] + (row_of_south + 0.5) * gt[5];
  if (OGRSpatialReferenceH srs = GDALGetSpatialRef(dataset.get())) grid.crs = describe_crs(srs);
  grid.z.resize(stored.size());
  for (std::size_t row = 0; row < grid.ny; ++row) {
    const std::size_t j = flip_rows ? grid.ny - 1 - row : row;
    for (std::size_t col = 0; col < grid.nx; ++col) {
      const std::size_t i = flip_cols ? grid.nx - 1 - col : col;
      const double value = stored[row * grid.nx + col];
      const bool missing = !std::isfinite(value) || (has_nodata && value == nodata);
      grid.z[j * grid.nx + i] = missing ? std::nan("") : value * scale + offset;
    }
  }
  return grid;
}

}  // namespace tetfront::coastal::detail
