// Resampling a bathymetry grid into another CRS. A grid regular in longitude/latitude is not
// regular once projected (its cells become slightly rotated, curved quadrilaterals), and every
// user of Bathymetry wants a regular grid, so the projected grid is a new regular one:
//   - its cells are as long as the source's centre cell measures in the target CRS along each
//     axis (the native resolution: about as many cells as the source);
//   - it covers the largest axis-aligned box inside the projection of the source's hull of cell
//     centres (found from the projected border cell centres), so that no cell at its border
//     falls outside the data: where the water reaches the grid's edge it still does, and the
//     shoreline tracer still tags it open sea;
//   - each cell's centre is transformed back into the source CRS and takes the source's
//     bilinear value there (Bathymetry::elevation_at: no-data corners dropped and the weights
//     renormalised, as everywhere else in tetfront).
// Deterministic (PROJ's arithmetic, no threads). Cost: O(cells) transformations.
#pragma once

#include "coastal/bathymetry.hpp"

namespace tetfront::coastal::detail {

// `grid` (grid.crs set) resampled in `to`. Throws InputError naming grid.source when PROJ
// cannot transform between the two CRSs or a point of the grid, or the projected box holds
// less than 2 x 2 cells.
Bathymetry project_grid(const Bathymetry& grid, const Crs& to);

}  // namespace tetfront::coastal::detail
