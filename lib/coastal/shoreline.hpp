// The outline of the water derived from a bathymetry grid: the contour at the free surface.
#pragma once

#include <string_view>

#include "coastal/bathymetry.hpp"
#include "coastal/read_outline.hpp"

namespace tetfront::coastal {

// What shoreline_from_bathymetry found, for the stage log.
struct ShorelineReport {
  std::size_t water_cells = 0;
  std::size_t rings_traced = 0;        // closed contours before the area filter
  std::size_t water_bodies_dropped = 0;  // counter-clockwise rings under min_island_area
  std::size_t islands_dropped = 0;       // clockwise rings under min_island_area
  std::size_t vertices_traced = 0;     // vertices of the kept rings before simplification
  std::size_t vertices_kept = 0;       // after simplification
  std::size_t vertices_restored = 0;   // put back by the simplifier to keep the rings simple
  // Corners between the shore and the grid border (open_tag): how many, how many sharper than
  // 30 deg were cut (detail/border_corners.hpp), how many of those could not be, and the
  // sharpest before and after (180 when there is none).
  std::size_t border_corners = 0;
  std::size_t border_corners_cut = 0;
  std::size_t border_corners_left_sharp = 0;
  double sharpest_border_corner_before_deg = 180.0;
  double sharpest_border_corner_deg = 180.0;
};

// The water's outline at elevation `free_surface` (same units and sign as the grid: elevations).
//   - Water = valid cells with elevation < free_surface; no-data cells are land.
//   - Rings by marching squares on the cell-centre lattice (linear interpolation along lattice
//     edges, saddles decided by the square's mean; see detail/marching_squares.hpp). Where water
//     reaches the grid border the ring runs along the line of the outermost cell centres; those
//     segments get `open_tag`, the shoreline segments `land_tag`.
//   - Water on the left of every ring: outer rings of water bodies counter-clockwise, islands
//     clockwise (already as plan::arrange_rings wants them; it still nests them).
//   - Rings enclosing less than min_island_area (islands, and water bodies such as ponds) are
//     dropped; a dropped ring's contents are smaller still, so nesting stays consistent.
//   - Each ring is simplified by Douglas-Peucker at simplify_tolerance (plan units, 0 = none),
//     keeping the vertices where the tag changes and never creating a crossing or changing the
//     nesting (detail/simplify_rings.hpp).
//   - A corner sharper than 30 deg between the shore and the border (an artefact of where the
//     grid ends) is cut off where the wedge of water is one grid cell wide: two corners of
//     90 + theta / 2 deg instead (detail/border_corners.hpp).
// Channels one cell wide stay connected along grid rows and columns (the contour passes
// between cell centres); diagonal links follow the saddle rule.
// Deterministic; O(cells) for the contour plus O(n log n) in the contour's n vertices.
// Throws InputError (naming grid.source): no water cell at all, or no ring left after the
// area filter.
Outline shoreline_from_bathymetry(const Bathymetry& grid, double free_surface, double min_island_area,
                                  double simplify_tolerance, std::string_view land_tag = "land",
                                  std::string_view open_tag = "open", ShorelineReport* report = nullptr);

}  // namespace tetfront::coastal
