// Bathymetry: a regular grid of seabed elevations read from a raster file (through GDAL) or
// gridded from scattered XYZ soundings, and its bilinear interpolation.
//
// Conventions (every reader converts to them):
//   - z is an ELEVATION, positive up, in the file's vertical units. Files that store depths
//     (positive down) are read with BathymetrySign::Depth and negated.
//   - Cell (i, j) has its centre at (x0 + i dx, y0 + j dy): i runs east, j runs NORTH, so cell
//     (0, 0) is the south-west (lower-left) cell. GDAL rasters are usually stored north-up
//     (row 0 = north); the reader flips them.
//   - z[j * nx + i] is cell (i, j); NaN marks no data (land, or not surveyed).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coastal/crs.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::coastal {

// How the values in a bathymetry file are signed.
enum class BathymetrySign {
  Depth,      // positive down (a sounding of 12 m is 12): negated on reading
  Elevation,  // positive up (a seabed 12 m below datum is -12): kept as is
};

// An axis-aligned box in plan view.
struct Box2 {
  plan::Vec2 lo, hi;
};

struct Bathymetry {
  double x0 = 0.0, y0 = 0.0;  // centre of cell (0, 0), the south-west cell
  double dx = 1.0, dy = 1.0;  // cell sides, > 0
  std::size_t nx = 0, ny = 0;
  std::vector<double> z;      // nx * ny elevations, z[j * nx + i]; NaN = no data
  std::string source;         // the file it came from, for messages
  std::optional<Crs> crs;     // the file's CRS (GDAL's georeferencing, or a sidecar .prj); none given: nullopt

  plan::Vec2 centre(std::size_t i, std::size_t j) const {
    return {x0 + static_cast<double>(i) * dx, y0 + static_cast<double>(j) * dy};
  }
  double at(std::size_t i, std::size_t j) const { return z[j * nx + i]; }

  // Bilinear interpolation between the four cell centres around (x, y). Where some of the four
  // are no data, the bilinear weights of the valid ones are renormalised (a weighted mean of the
  // valid ones). NaN outside box(), where all four are no data, or where the valid ones all have
  // weight zero (exactly on a no-data centre). O(1).
  double elevation_at(double x, double y) const;

  // The bed over the data extended across its edge, where a shoreline contour or an open
  // boundary runs up to a cell outside the last valid centres: elevation_at on the grid whose
  // no-data cells within `reach_cells` rings (Chebyshev) of the data take, ring by ring, the
  // mean of their 8 neighbours that have data or a value from an earlier ring; a point outside
  // the centres' hull takes the value at the nearest point of the hull. So it is continuous
  // wherever the four corners around a point have values: the nearest valid cell's value it
  // replaced jumped by the two cells' depth difference halfway between them, a vertical cliff
  // once z is stretched (on the Cyclades at z x 64: seabed triangles standing vertical at the
  // shore and around the dropped islets). NaN where no corner is within reach of the data.
  // O(8^reach_cells) at the data's edge, O(1) inside it.
  double elevation_near(double x, double y, int reach_cells) const;

  // The hull of the cell centres: the box where elevation_at can answer.
  Box2 box() const;
  std::size_t nodata_count() const;
  std::size_t valid_count() const { return z.size() - nodata_count(); }
  // Lowest and highest valid elevation; NaN when every cell is no data.
  double min_elevation() const;
  double max_elevation() const;
};

// The seabed's slope (rise over run, true coordinates) that a `fraction` of the water cells
// (elevation below `free_surface`) do not exceed, e.g. 0.95: the gradient of the bed as the
// coastal surface builds it, min(z, free_surface - min_depth), by central differences between a
// cell's neighbours with data (one-sided at the data's edge). 0 when no water cell has a
// neighbour with data. What a vertical scale multiplies: a bed sloping 0.1 is 12.8 steep at
// z x 128. O(cells).
double bed_slope_quantile(const Bathymetry& grid, double free_surface, double min_depth, double fraction);

// Reads a bathymetry file.
//   - .xyz, .txt, .csv: scattered soundings "x y z" or "x,y,z", one per line, '#' starts a
//     comment, an optional header line of words ("x,y,z"). Gridded onto cells of side
//     xyz_cell_size (default: sqrt(bounding-box area / soundings)) by inverse-distance weighting
//     of the 8 nearest soundings within 3 cells; cells with no sounding within 3 cells are no
//     data. See detail/xyz_soundings.hpp.
//   - .asc: ESRI ASCII grid, by tetfront's own strict reader (detail/esri_ascii.hpp: GDAL's
//     driver reads a bad or missing value as 0 without a word).
//   - anything else: opened by GDAL as a raster (GeoTIFF, NetCDF, ...).
//     Band 1 is read, its NODATA value and scale/offset honoured; a NetCDF file with several
//     variables gives its first one. Rotated or sheared geotransforms are rejected.
// The CRS: a GDAL raster's own; for .asc, .xyz, .txt and .csv a sidecar .prj (sidecar_crs).
// The grid comes as the file holds it; coastal/georeference.hpp projects it.
// Throws InputError: file missing or not readable, GDAL's own message, no band, no
// georeferencing, rotated grid, every cell no data, XYZ syntax (line:column), non-finite
// values, fewer than 3 soundings, too many cells.
Bathymetry read_bathymetry(const std::filesystem::path& file, BathymetrySign sign,
                           std::optional<double> xyz_cell_size = std::nullopt);

}  // namespace tetfront::coastal
