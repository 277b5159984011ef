// shoreline_from_bathymetry: contour, area filter, simplification (contract in the header).
#include "coastal/shoreline.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "coastal/detail/border_corners.hpp"
#include "coastal/detail/marching_squares.hpp"
#include "coastal/detail/simplify_rings.hpp"
#include "coastal/detail/tag_table.hpp"
#include "core/error.hpp"

namespace tetfront::coastal {
namespace {

double signed_area(const plan::Ring& ring) {
  double twice = 0.0;
  const std::size_t n = ring.points.size();
  for (std::size_t k = 0; k < n; ++k) twice += plan::cross(ring.points[k], ring.points[(k + 1) % n]);
  return 0.5 * twice;
}

}  // namespace

Outline shoreline_from_bathymetry(const Bathymetry& grid, double free_surface, double min_island_area,
                                  double simplify_tolerance, std::string_view land_tag, std::string_view open_tag,
                                  ShorelineReport* report) {
  ShorelineReport local;
  ShorelineReport& r = report ? *report : local;
  r = {};
  for (double z : grid.z) r.water_cells += !std::isnan(z) && z < free_surface;
  if (r.water_cells == 0) {
    throw InputError(location_in(grid.source),
                     fmt::format("no cell of the bathymetry lies below the free surface {} (elevations {} to {})", free_surface,
                                 grid.min_elevation(), grid.max_elevation()),
                     "check the free surface level and whether the file holds depths or elevations");
  }
  detail::TagTable tags;
  const Tag land = tags.id_of(land_tag);
  const Tag open = tags.id_of(open_tag);
  std::vector<plan::Ring> traced = detail::contour_water(grid, free_surface, land, open);
  r.rings_traced = traced.size();

  Outline outline;
  outline.source = grid.source;
  for (plan::Ring& ring : traced) {
    const double area = signed_area(ring);
    if (std::fabs(area) < min_island_area) {
      ++(area > 0.0 ? r.water_bodies_dropped : r.islands_dropped);
      continue;
    }
    r.vertices_traced += ring.points.size();
    outline.rings.push_back(std::move(ring));
  }
  if (outline.rings.empty()) {
    throw InputError(location_in(grid.source),
                     fmt::format("every water body encloses less than min_island_area {}", min_island_area),
                     "lower min_island_area");
  }
  const detail::SimplifyReport simplified = detail::simplify_rings(outline.rings, simplify_tolerance);
  r.vertices_kept = simplified.vertices_after;
  r.vertices_restored = simplified.restored;
  const detail::BorderCornerReport corners =
      detail::cut_sharp_border_corners(outline.rings, open, std::max(grid.dx, grid.dy));
  r.border_corners = corners.corners;
  r.border_corners_cut = corners.cut;
  r.border_corners_left_sharp = corners.left_sharp;
  r.sharpest_border_corner_before_deg = corners.sharpest_before_deg;
  r.sharpest_border_corner_deg = corners.sharpest_after_deg;

  // Name only the tags some segment uses (a basin that never reaches the border has no open sea).
  for (const auto& [id, name] : tags.names()) {
    bool used = false;
    for (const plan::Ring& ring : outline.rings)
      for (Tag t : ring.segment_tags) used = used || t == id;
    if (used) outline.tag_names.emplace(id, name);
  }
  return outline;
}

}  // namespace tetfront::coastal
