// read_bathymetry on rasters (ESRI ASCII grid, GeoTIFF, NetCDF) and Bathymetry::elevation_at.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include <cpl_string.h>
#include <gdal.h>

#include "coastal/bathymetry.hpp"
#include "coastal_test_support.hpp"
#include "core/error.hpp"

using namespace tetfront;
using namespace tetfront::coastal;
using Catch::Matchers::Contains;

namespace {

// 3 columns x 2 rows, lower-left corner (100, 200), cells of 10; file row 0 is the NORTH row.
const char* kSmallGrid =
    "ncols 3\n"
    "nrows 2\n"
    "xllcorner 100\n"
    "yllcorner 200\n"
    "cellsize 10\n"
    "NODATA_value -9999\n"
    "1 2 3\n"
    "4 -9999 6\n";

// Writes a Float32 raster through GDAL's C API: value(col, row) = col + 10 row, where row 0 is
// the first stored row; pixel (1, 1) is nodata (-1).
void write_raster(const char* driver_name, const std::filesystem::path& file, int cols, int rows,
                  const std::array<double, 6>& gt) {
  GDALAllRegister();
  GDALDriverH mem = GDALGetDriverByName("MEM");
  GDALDatasetH source = GDALCreate(mem, "", cols, rows, 1, GDT_Float32, nullptr);
  std::array<double, 6> transform = gt;
  GDALSetGeoTransform(source, transform.data());
  std::vector<float> values(static_cast<std::size_t>(cols * rows));
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) values[static_cast<std::size_t>(row * cols + col)] = static_cast<float>(col + 10 * row);
  values[static_cast<std::size_t>(1 * cols + 1)] = -1.0f;
  GDALRasterBandH band = GDALGetRasterBand(source, 1);
  GDALSetRasterNoDataValue(band, -1.0);
  REQUIRE(GDALRasterIO(band, GF_Write, 0, 0, cols, rows, values.data(), cols, rows, GDT_Float32, 0, 0) == CE_None);
  GDALDatasetH copy = GDALCreateCopy(GDALGetDriverByName(driver_name), file.string().c_str(), source, FALSE, nullptr, nullptr, nullptr);
  REQUIRE(copy != nullptr);
  GDALClose(copy);
  GDALClose(source);
}

}  // namespace

TEST_CASE("read_bathymetry: ESRI ASCII grid, north row first, NODATA as NaN", "[coastal]") {
  const auto dir = test::scratch_dir("asc");
  const auto file = test::write_text(dir / "small.asc", kSmallGrid);
  const Bathymetry grid = read_bathymetry(file, BathymetrySign::Elevation);
  REQUIRE(grid.nx == 3);
  REQUIRE(grid.ny == 2);
  CHECK(grid.dx == 10.0);
  CHECK(grid.dy == 10.0);
  CHECK(grid.x0 == 105.0);  // centre of the lower-left cell
  CHECK(grid.y0 == 205.0);
  // The south row (j = 0) is the file's LAST row.
  CHECK(grid.at(0, 0) == 4.0);
  CHECK(std::isnan(grid.at(1, 0)));
  CHECK(grid.at(2, 0) == 6.0);
  CHECK(grid.at(0, 1) == 1.0);
  CHECK(grid.at(2, 1) == 3.0);
  CHECK(grid.nodata_count() == 1);
  CHECK(grid.valid_count() == 5);
  CHECK(grid.min_elevation() == 1.0);
  CHECK(grid.max_elevation() == 6.0);
  const Box2 box = grid.box();
  CHECK(box.lo == plan::Vec2{105.0, 205.0});
  CHECK(box.hi == plan::Vec2{125.0, 215.0});
  CHECK(grid.source == file.string());
}

TEST_CASE("read_bathymetry: Depth negates, Elevation keeps", "[coastal]") {
  const auto dir = test::scratch_dir("sign");
  const auto file = test::write_text(dir / "small.asc", kSmallGrid);
  const Bathymetry depth = read_bathymetry(file, BathymetrySign::Depth);
  const Bathymetry elevation = read_bathymetry(file, BathymetrySign::Elevation);
  for (std::size_t k = 0; k < depth.z.size(); ++k) {
    if (std::isnan(elevation.z[k])) {
      CHECK(std::isnan(depth.z[k]));
    } else {
      CHECK(depth.z[k] == -elevation.z[k]);
    }
  }
  CHECK(depth.max_elevation() == -1.0);
}

TEST_CASE("Bathymetry::elevation_at: bilinear, NODATA renormalised, NaN outside", "[coastal]") {
  const auto dir = test::scratch_dir("bilinear");
  const Bathymetry grid = read_bathymetry(test::write_text(dir / "small.asc", kSmallGrid), BathymetrySign::Elevation);
  CHECK(grid.elevation_at(105.0, 205.0) == 4.0);                   // a cell centre
  CHECK(grid.elevation_at(105.0, 210.0) == Approx(2.5));          // between 4 (south) and 1 (north)
  CHECK(grid.elevation_at(110.0, 205.0) == Approx(4.0));          // between 4 and NODATA: the valid one
  CHECK(grid.elevation_at(110.0, 210.0) == Approx((4.0 + 1.0 + 2.0) / 3.0));  // three valid of four, equal weights
  CHECK(grid.elevation_at(125.0, 215.0) == 3.0);                   // the north-east corner centre
  CHECK(std::isnan(grid.elevation_at(115.0, 205.0)));             // exactly on the NODATA centre
  CHECK(std::isnan(grid.elevation_at(104.9, 205.0)));             // west of the centres' hull
  CHECK(std::isnan(grid.elevation_at(110.0, 215.1)));             // north of it
}

TEST_CASE("read_bathymetry: GeoTIFF written through GDAL, north-up and south-up", "[coastal]") {
  const auto dir = test::scratch_dir("tif");
  SECTION("north-up (negative pixel height): rows flipped") {
    write_raster("GTiff", dir / "north_up.tif", 4, 3, {1000.0, 2.0, 0.0, 500.0, 0.0, -2.0});
    const Bathymetry grid = read_bathymetry(dir / "north_up.tif", BathymetrySign::Elevation);
    REQUIRE(grid.nx == 4);
    REQUIRE(grid.ny == 3);
    CHECK(grid.dx == 2.0);
    CHECK(grid.dy == 2.0);
    CHECK(grid.x0 == 1001.0);
    CHECK(grid.y0 == 495.0);  // 500 - 3 rows * 2 + half a pixel
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t row = 2 - j;
        if (i == 1 && row == 1) {
          CHECK(std::isnan(grid.at(i, j)));
        } else {
          CHECK(grid.at(i, j) == static_cast<double>(i + 10 * row));
        }
      }
  }
  SECTION("south-up (positive pixel height): rows as stored") {
    write_raster("GTiff", dir / "south_up.tif", 4, 3, {1000.0, 2.0, 0.0, 500.0, 0.0, 2.0});
    const Bathymetry grid = read_bathymetry(dir / "south_up.tif", BathymetrySign::Depth);
    CHECK(grid.y0 == 501.0);
    CHECK(grid.at(3, 2) == -23.0);
    CHECK(grid.at(0, 0) == -0.0);
    CHECK(std::isnan(grid.at(1, 1)));
  }
}

TEST_CASE("read_bathymetry: NetCDF through GDAL's netCDF driver", "[coastal]") {
  GDALAllRegister();
  if (GDALGetDriverByName("netCDF") == nullptr) {
    WARN("GDAL has no netCDF driver: NetCDF reading not checked");
    return;
  }
  const auto dir = test::scratch_dir("netcdf");
  write_raster("netCDF", dir / "grid.nc", 5, 4, {0.0, 1.0, 0.0, 4.0, 0.0, -1.0});
  const Bathymetry grid = read_bathymetry(dir / "grid.nc", BathymetrySign::Elevation);
  REQUIRE(grid.nx == 5);
  REQUIRE(grid.ny == 4);
  CHECK(grid.x0 == Approx(0.5));
  CHECK(grid.y0 == Approx(0.5));
  // Stored row 0 is the north row: it is j = 3 after reading, whatever the file's own row order.
  CHECK(grid.at(4, 3) == 4.0);
  CHECK(grid.at(4, 0) == 34.0);
  CHECK(std::isnan(grid.at(1, 2)));
}

TEST_CASE("read_bathymetry: errors name the file and say what to do", "[coastal]") {
  const auto dir = test::scratch_dir("raster_errors");
  SECTION("missing file") {
    CHECK_THROWS_WITH(read_bathymetry(dir / "absent.tif", BathymetrySign::Depth), Contains("absent.tif") && Contains("not found"));
  }
  SECTION("a file GDAL cannot open") {
    const auto file = test::write_text(dir / "garbage.tif", "this is not a grid\n");
    try {
      read_bathymetry(file, BathymetrySign::Depth);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.where().file == file.string());
      CHECK_THAT(e.message(), Contains("not recognized"));  // GDAL's own words
      CHECK_FALSE(e.hint().empty());
    }
  }
  SECTION("an ESRI ASCII grid with a word for a number, cut short, or too long: line and column") {
    auto error_of = [&](const char* text) {
      try {
        read_bathymetry(test::write_text(dir / "bad.asc", text), BathymetrySign::Depth);
      } catch (const InputError& e) {
        CHECK(e.where().file == (dir / "bad.asc").string());
        CHECK_FALSE(e.hint().empty());
        return e;
      }
      FAIL("no error");
      throw;
    };
    const std::string header = "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
    const InputError word = error_of((header + "1 2 3\n4 deep 6\n").c_str());
    CHECK(word.where().line == 7);
    CHECK(word.where().column == 3);
    CHECK_THAT(word.message(), Contains("'deep' is not a number"));
    const InputError short_file = error_of((header + "1 2 3\n4 5\n").c_str());
    CHECK_THAT(short_file.message(), Contains("ends after 5 of its 6 values"));
    const InputError long_file = error_of((header + "1 2 3\n4 5 6 7\n").c_str());
    CHECK(long_file.where().line == 7);
    CHECK(long_file.where().column == 7);
    const InputError no_cellsize = error_of("ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\n1 2 3\n4 5 6\n");
    CHECK_THAT(no_cellsize.message(), Contains("no cellsize"));
    const InputError header_only = error_of(header.c_str());
    CHECK_THAT(header_only.message(), Contains("ends after its header"));
  }
  SECTION("rotated geotransform") {
    write_raster("GTiff", dir / "rotated.tif", 3, 3, {0.0, 1.0, 0.2, 10.0, 0.1, -1.0});
    CHECK_THROWS_WITH(read_bathymetry(dir / "rotated.tif", BathymetrySign::Depth), Contains("rotated") && Contains("gdalwarp"));
  }
  SECTION("every cell no data") {
    const auto file = test::write_text(dir / "empty.asc",
                                       "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nNODATA_value -9999\n"
                                       "-9999 -9999\n-9999 -9999\n");
    CHECK_THROWS_WITH(read_bathymetry(file, BathymetrySign::Depth), Contains("no data"));
  }
}

TEST_CASE("bed_slope_quantile: the bed's slope over the water, as the surface builds it", "[coastal]") {
  // A bed falling 0.1 per metre eastward from a shore at x = 50 (land above 0), cells of 10 m,
  // a no-data column at the west edge.
  Bathymetry grid;
  grid.nx = 20, grid.ny = 6, grid.dx = grid.dy = 10.0;
  grid.z.resize(grid.nx * grid.ny);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i)
      grid.z[j * grid.nx + i] = i == 0 ? std::nan("") : 5.0 - 0.1 * static_cast<double>(i) * 10.0;
  // Deep water slopes 0.1 everywhere; the shallow cells next to the shore are clipped to
  // min_depth (flat), which only lowers the slope there.
  CHECK(bed_slope_quantile(grid, 0.0, 1.0, 0.95) == Approx(0.1));
  CHECK(bed_slope_quantile(grid, 0.0, 1.0, 0.0) < 0.1);
  // Deeper than every cell's water: no water cell, slope 0.
  CHECK(bed_slope_quantile(grid, -1000.0, 1.0, 0.95) == 0.0);
}
