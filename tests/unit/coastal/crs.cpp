// CRSs of coastal inputs (coastal/crs.hpp) and putting a deck's inputs into one projected CRS
// (coastal/georeference.hpp): known projected points, the files' CRSs, the grid's resampling,
// and every error a deck can meet.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include <fmt/format.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include "coastal/bathymetry.hpp"
#include "coastal/crs.hpp"
#include "coastal/georeference.hpp"
#include "coastal/read_outline.hpp"
#include "coastal_test_support.hpp"
#include "core/error.hpp"

using namespace tetfront;
using namespace tetfront::coastal;
using Catch::Matchers::Contains;

namespace {

Crs crs_of(const std::string& text) {
  std::string error;
  std::optional<Crs> crs = crs_from_text(text, error);
  INFO(error);
  REQUIRE(crs);
  return *crs;
}

plan::Vec2 project(const std::string& from, const std::string& to, plan::Vec2 p) {
  std::vector<plan::Vec2> points{p};
  std::string error;
  INFO(error);
  REQUIRE_FALSE(transform_points(crs_of(from), crs_of(to), points, error));
  return points[0];
}

// Writes a Float32 GeoTIFF in `crs` (WKT or EPSG:n), cell centres at (x0 + i dx, y_top - j dy),
// row 0 north, value(x, y) = f(x, y); nodata -9999 where f is NaN.
template <class F>
void write_geotiff(const std::filesystem::path& file, const char* crs, double x_left, double y_top, double dx, double dy,
                   int cols, int rows, F f) {
  GDALAllRegister();
  GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), file.string().c_str(), cols, rows, 1, GDT_Float32, nullptr);
  REQUIRE(ds != nullptr);
  std::array<double, 6> gt{x_left, dx, 0.0, y_top, 0.0, -dy};
  GDALSetGeoTransform(ds, gt.data());
  OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
  REQUIRE(OSRSetFromUserInput(srs, crs) == OGRERR_NONE);
  GDALSetSpatialRef(ds, srs);
  OSRRelease(srs);
  std::vector<float> values(static_cast<std::size_t>(cols * rows));
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      const double v = f(x_left + (col + 0.5) * dx, y_top - (row + 0.5) * dy);
      values[static_cast<std::size_t>(row * cols + col)] = std::isnan(v) ? -9999.0f : static_cast<float>(v);
    }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  GDALSetRasterNoDataValue(band, -9999.0);
  REQUIRE(GDALRasterIO(band, GF_Write, 0, 0, cols, rows, values.data(), cols, rows, GDT_Float32, 0, 0) == CE_None);
  GDALClose(ds);
}

// A GeoJSON polygon (one ring), with a "crs" member naming `crs` unless it is empty.
std::filesystem::path write_geojson(const std::filesystem::path& file, const std::string& crs,
                                    const std::vector<plan::Vec2>& ring) {
  std::string coordinates;
  for (std::size_t k = 0; k <= ring.size(); ++k)
    coordinates += fmt::format("{}[{:.12g}, {:.12g}]", k ? ", " : "", ring[k % ring.size()].x, ring[k % ring.size()].y);
  const std::string member =
      crs.empty() ? "" : fmt::format("\"crs\": {{\"type\": \"name\", \"properties\": {{\"name\": \"{}\"}}}},\n", crs);
  return test::write_text(file, fmt::format("{{\"type\": \"FeatureCollection\",\n{}\"features\": [{{\"type\": \"Feature\", "
                                            "\"properties\": {{}}, \"geometry\": {{\"type\": \"Polygon\", "
                                            "\"coordinates\": [[{}]]}}}}]}}\n",
                                            member, coordinates));
}

// A request as a deck in metres makes it.
CrsRequest request(std::optional<std::string> target) {
  CrsRequest r;
  r.target = std::move(target);
  r.target_where = InputLocation{"deck.yaml", 9, 10, std::nullopt, std::nullopt};
  r.deck_where = InputLocation{"deck.yaml", 4, 3, std::nullopt, std::nullopt};
  return r;
}

// A 2 x 2 km grid of 100 m cells with no CRS and a depth of 10.
Bathymetry flat_grid(double x0, double y0) {
  Bathymetry grid;
  grid.x0 = x0, grid.y0 = y0, grid.dx = grid.dy = 100.0, grid.nx = grid.ny = 21;
  grid.z.assign(grid.nx * grid.ny, -10.0);
  grid.source = "/data/grid.asc";
  return grid;
}

Outline square_outline(plan::Vec2 lo, double side, std::optional<Crs> crs) {
  Outline outline;
  plan::Ring ring;
  ring.points = {lo, {lo.x + side, lo.y}, {lo.x + side, lo.y + side}, {lo.x, lo.y + side}};
  ring.segment_tags.assign(4, 1);
  outline.rings.push_back(ring);
  outline.tag_names = {{1, "land"}};
  outline.source = "/data/outline.geojson";
  outline.crs = std::move(crs);
  return outline;
}

template <class Body>
std::string input_error(Body body) {
  try {
    body();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError");
  return {};
}

}  // namespace

TEST_CASE("transform_points: longitude/latitude to UTM as PROJ's published values", "[coastal][crs]") {
  // Snyder, Map Projections - A Working Manual (USGS 1987), p. 61: Clarke 1866, 40.5 N 73.5 W
  // in zone 18 gives x = 127,106.5 m (before the false easting), y = 4,484,124.4 m.
  const plan::Vec2 snyder = project("EPSG:4267", "EPSG:26718", {-73.5, 40.5});
  CHECK(snyder.x == Approx(627106.5).margin(0.05));
  CHECK(snyder.y == Approx(4484124.4).margin(0.05));
  // On a zone's central meridian: the false easting, and 0.9996 x the meridian arc (WGS 84:
  // 6,654,072.82 m to 60 N); the southern hemisphere mirrors it about the false northing.
  const plan::Vec2 equator = project("EPSG:4326", "EPSG:32618", {-75.0, 0.0});
  CHECK(equator.x == Approx(500000.0).margin(1e-6));
  CHECK(equator.y == Approx(0.0).margin(1e-6));
  const plan::Vec2 north = project("EPSG:4326", "EPSG:32632", {9.0, 60.0});
  CHECK(north.x == Approx(500000.0).margin(1e-6));
  CHECK(north.y == Approx(0.9996 * 6654072.82).margin(0.01));
  const plan::Vec2 south = project("EPSG:4326", "EPSG:32732", {9.0, -60.0});
  CHECK(south.y == Approx(10000000.0 - north.y).margin(1e-6));
}

TEST_CASE("utm_crs: the plain 6-degree zone of a longitude, north or south", "[coastal][crs]") {
  CHECK(utm_crs(-76.3, 38.2).id == "EPSG:32618");  // Chesapeake Bay
  CHECK(utm_crs(10.6, 59.7).id == "EPSG:32632");   // Oslofjord
  CHECK(utm_crs(15.3, 44.0).id == "EPSG:32633");   // Zadar
  CHECK(utm_crs(-70.0, -33.0).id == "EPSG:32719");
  CHECK(utm_crs(-180.0, 10.0).id == "EPSG:32601");
  CHECK(utm_crs(180.0, 10.0).id == "EPSG:32660");
  const Crs utm = utm_crs(15.3, 44.0);
  CHECK_FALSE(utm.geographic);
  CHECK(utm.metres_per_unit == 1.0);
  CHECK_THAT(utm.label(), Contains("UTM zone 33N"));
}

TEST_CASE("read_bathymetry and read_outline: the files' CRSs", "[coastal][crs]") {
  const auto dir = test::scratch_dir("crs_files");
  SECTION("a GeoTIFF's own") {
    write_geotiff(dir / "g.tif", "EPSG:4326", 15.0, 44.0, 0.01, 0.01, 4, 3, [](double, double) { return 5.0; });
    const Bathymetry grid = read_bathymetry(dir / "g.tif", BathymetrySign::Depth);
    REQUIRE(grid.crs);
    CHECK(grid.crs->id == "EPSG:4326");
    CHECK(grid.crs->geographic);
  }
  SECTION("an .asc's .prj in ESRI's WKT, identified as EPSG:4326") {
    test::write_text(dir / "g.asc", "ncols 2\nnrows 2\nxllcorner 10\nyllcorner 59\ncellsize 0.01\n1 2\n3 4\n");
    CHECK_FALSE(read_bathymetry(dir / "g.asc", BathymetrySign::Depth).crs);
    test::write_text(dir / "g.prj", "GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\",6378137.0,"
                                    "298.257223563]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]]\n");
    const Bathymetry grid = read_bathymetry(dir / "g.asc", BathymetrySign::Depth);
    REQUIRE(grid.crs);
    CHECK(grid.crs->geographic);
    CHECK(grid.crs->id == "EPSG:4326");
  }
  SECTION("a .prj that holds no CRS is an error naming it") {
    test::write_text(dir / "bad.asc", "ncols 2\nnrows 2\nxllcorner 10\nyllcorner 59\ncellsize 0.01\n1 2\n3 4\n");
    test::write_text(dir / "bad.prj", "not a CRS\n");
    CHECK_THAT(input_error([&] { read_bathymetry(dir / "bad.asc", BathymetrySign::Depth); }),
               Contains("bad.prj") && Contains("no CRS"));
  }
  SECTION("GeoJSON: the crs member's, none without it (not RFC 7946's WGS 84)") {
    const std::vector<plan::Vec2> ring{{0, 0}, {100, 0}, {100, 100}};
    CHECK_FALSE(read_outline(write_geojson(dir / "plain.geojson", "", ring)).crs);
    const Outline named = read_outline(write_geojson(dir / "named.geojson", "urn:ogc:def:crs:EPSG::32633", ring));
    REQUIRE(named.crs);
    CHECK(named.crs->id == "EPSG:32633");
  }
}

TEST_CASE("georeference: a lon/lat GeoTIFF resampled into UTM keeps its values and reaches its edges",
          "[coastal][crs]") {
  const auto dir = test::scratch_dir("crs_resample");
  // 40 x 30 cells of 0.01 deg around 15.2 E 44.15 N; z = 1000 (lat - 44) + 10 (lon - 15):
  // bilinear is exact for it, so every projected cell must hold it at its own lon/lat.
  const auto f = [](double lon, double lat) { return 1000.0 * (lat - 44.0) + 10.0 * (lon - 15.0); };
  write_geotiff(dir / "g.tif", "EPSG:4326", 15.0, 44.3, 0.01, 0.01, 40, 30, f);
  Bathymetry grid = read_bathymetry(dir / "g.tif", BathymetrySign::Elevation);
  const Georeferenced placed = georeference(grid, nullptr, request("utm"));
  REQUIRE(placed.crs);
  CHECK(placed.crs->id == "EPSG:32633");
  REQUIRE(grid.crs);
  CHECK(grid.crs->id == "EPSG:32633");
  // The native resolution: 0.01 deg is 1112 m north-south, 0.01 cos(44.15 deg) 111.3 km = 799 m east-west.
  CHECK(grid.dy == Approx(1111.6).margin(2.0));
  CHECK(grid.dx == Approx(798.6).margin(2.0));
  // The box inside the footprint loses under two cells a side to the grid's rotation.
  CHECK(grid.nx >= 37);
  CHECK(grid.nx <= 40);
  CHECK(grid.ny >= 27);
  CHECK(grid.ny <= 30);
  CHECK(grid.nodata_count() == 0);  // no cell of the box falls outside the data
  std::vector<plan::Vec2> centres;
  for (std::size_t j = 0; j < grid.ny; j += 3)
    for (std::size_t i = 0; i < grid.nx; i += 3) centres.push_back(grid.centre(i, j));
  std::vector<plan::Vec2> lon_lat = centres;
  std::string error;
  REQUIRE_FALSE(transform_points(*grid.crs, crs_of("EPSG:4326"), lon_lat, error));
  std::size_t k = 0;
  for (std::size_t j = 0; j < grid.ny; j += 3)
    for (std::size_t i = 0; i < grid.nx; i += 3, ++k) {
      INFO("cell " << i << ", " << j);
      CHECK(grid.at(i, j) == Approx(f(lon_lat[k].x, lon_lat[k].y)).margin(1e-3));
    }
  // Deterministic: a second run gives the same grid bit for bit.
  Bathymetry again = read_bathymetry(dir / "g.tif", BathymetrySign::Elevation);
  georeference(again, nullptr, request("utm"));
  CHECK(again.x0 == grid.x0);
  CHECK(again.y0 == grid.y0);
  CHECK(again.z == grid.z);
}

TEST_CASE("georeference: a lon/lat outline is transformed vertex by vertex", "[coastal][crs]") {
  Bathymetry grid = flat_grid(499000.0, 6614000.0);  // in EPSG:32632 near 9 E 59.66 N, without a CRS
  Outline outline = square_outline({8.99, 59.665}, 0.01, crs_of("EPSG:4326"));
  const Georeferenced placed = georeference(grid, &outline, request("EPSG:32632"));
  REQUIRE(placed.crs);
  CHECK(placed.crs->id == "EPSG:32632");
  REQUIRE(outline.crs);
  CHECK(outline.crs->id == "EPSG:32632");
  const plan::Vec2 expected = project("EPSG:4326", "EPSG:32632", {8.99, 59.665});
  CHECK(outline.rings[0].points[0].x == expected.x);
  CHECK(outline.rings[0].points[0].y == expected.y);
  CHECK(grid.x0 == 499000.0);  // the grid had no CRS: taken as in EPSG:32632
  CHECK_THAT(placed.log.back(), Contains("4 vertices transformed from EPSG:4326"));
}

TEST_CASE("georeference: without domain.coastal.crs the files are taken as they are", "[coastal][crs]") {
  SECTION("no CRS anywhere: unchanged, unreferenced") {
    Bathymetry grid = flat_grid(0.0, 0.0);
    Outline outline = square_outline({100.0, 100.0}, 1000.0, std::nullopt);
    const Georeferenced placed = georeference(grid, &outline, request(std::nullopt));
    CHECK_FALSE(placed.crs);
    CHECK(grid.x0 == 0.0);
    CHECK(outline.rings[0].points[0].x == 100.0);
  }
  SECTION("a projected grid: its CRS is the mesh's") {
    Bathymetry grid = flat_grid(0.0, 0.0);
    grid.crs = crs_of("EPSG:32633");
    const Georeferenced placed = georeference(grid, nullptr, request(std::nullopt));
    REQUIRE(placed.crs);
    CHECK(placed.crs->id == "EPSG:32633");
  }
}

TEST_CASE("georeference: errors name the inputs, their CRSs and what to do", "[coastal][crs]") {
  SECTION("a lon/lat grid without domain.coastal.crs") {
    Bathymetry grid = flat_grid(15.0, 44.0);
    grid.crs = crs_of("EPSG:4326");
    const std::string message = input_error([&] { georeference(grid, nullptr, request(std::nullopt)); });
    CHECK_THAT(message, Contains("deck.yaml:4:3") && Contains("grid.asc") && Contains("longitude/latitude") &&
                            Contains("EPSG:4326") && Contains("domain.coastal.crs"));
  }
  SECTION("a lon/lat outline without domain.coastal.crs, beside an unreferenced grid") {
    Bathymetry grid = flat_grid(0.0, 0.0);
    Outline outline = square_outline({15.0, 44.0}, 0.01, crs_of("EPSG:4326"));
    CHECK_THAT(input_error([&] { georeference(grid, &outline, request(std::nullopt)); }),
               Contains("outline.geojson") && Contains("longitude/latitude"));
  }
  SECTION("grid and outline in two CRSs without domain.coastal.crs: both named") {
    Bathymetry grid = flat_grid(0.0, 0.0);
    grid.crs = crs_of("EPSG:32633");
    Outline outline = square_outline({100.0, 100.0}, 1000.0, crs_of("EPSG:25833"));
    CHECK_THAT(input_error([&] { georeference(grid, &outline, request(std::nullopt)); }),
               Contains("grid.asc") && Contains("EPSG:32633") && Contains("outline.geojson") && Contains("EPSG:25833") &&
                   Contains("domain.coastal.crs"));
  }
  SECTION("the same two CRSs with domain.coastal.crs: both projected, no error") {
    Bathymetry grid = flat_grid(500000.0, 4800000.0);
    grid.crs = crs_of("EPSG:32633");
    Outline outline = square_outline({500100.0, 4800100.0}, 1000.0, crs_of("EPSG:25833"));
    CHECK_NOTHROW(georeference(grid, &outline, request("EPSG:32633")));
  }
  SECTION("a projected grid in feet in a deck in metres") {
    Bathymetry grid = flat_grid(1000000.0, 200000.0);
    grid.crs = crs_of("EPSG:2263");
    CHECK_THAT(input_error([&] { georeference(grid, nullptr, request(std::nullopt)); }),
               Contains("EPSG:2263") && Contains("units are m"));
  }
  SECTION("domain.coastal.crs unknown, geographic, or not in the deck's units: at the key") {
    Bathymetry grid = flat_grid(0.0, 0.0);
    CHECK_THAT(input_error([&] { georeference(grid, nullptr, request("EPSG:999999")); }),
               Contains("deck.yaml:9:10") && Contains("EPSG:999999"));
    CHECK_THAT(input_error([&] { georeference(grid, nullptr, request("EPSG:4326")); }),
               Contains("deck.yaml:9:10") && Contains("geographic"));
    CHECK_THAT(input_error([&] { georeference(grid, nullptr, request("EPSG:2263")); }),
               Contains("deck.yaml:9:10") && Contains("units are m"));
  }
  SECTION("crs: utm with no georeferenced input") {
    Bathymetry grid = flat_grid(0.0, 0.0);
    CHECK_THAT(input_error([&] { georeference(grid, nullptr, request("utm")); }),
               Contains("deck.yaml:9:10") && Contains("utm") && Contains("neither"));
  }
  SECTION("an outline that does not overlap the grid: both files and CRSs named") {
    Bathymetry grid = flat_grid(500000.0, 4800000.0);  // metres, unreferenced
    Outline outline = square_outline({15.0, 44.0}, 0.01, std::nullopt);  // degrees, unreferenced
    CHECK_THAT(input_error([&] { georeference(grid, &outline, request("EPSG:32633")); }),
               Contains("outline.geojson") && Contains("grid.asc") && Contains("does not overlap") &&
                   Contains("no CRS"));
  }
}
