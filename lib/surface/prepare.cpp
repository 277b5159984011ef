#include "surface/prepare.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "surface/stats.hpp"

namespace tetfront {

PreparedSurface prepare_surface(const SurfaceMesh& soup, const SurfaceOptions& options, StageReport& report) {
  if (!(options.weld_tolerance_rel >= 0.0 && options.weld_tolerance_rel <= 1e-3))
    throw InputError({}, fmt::format("weld_tolerance_rel {} is outside [0, 1e-3]", options.weld_tolerance_rel));
  if (options.repair.max_hole_edges > 1000)
    throw InputError({}, fmt::format("repair.max_hole_edges {} is outside [0, 1000]", options.repair.max_hole_edges));
  PreparedSurface out;
  const SurfaceMesh welded =
      weld_surface(soup, weld_tolerance_from_relative(soup, options.weld_tolerance_rel), out.weld);
  if (welded.triangles.empty())
    throw InputError({}, fmt::format("no facet is left after welding: all {} facets are degenerate (corners that coincide "
                                     "within the weld tolerance)", soup.triangles.size()),
                     "the surface must hold the triangles of a closed boundary");
  report.add("weld_points_merged", static_cast<double>(out.weld.points_merged));
  report.add("weld_duplicate_facets_removed", static_cast<double>(out.weld.duplicate_facets_removed));
  report.add("weld_wall_facets_removed", static_cast<double>(out.weld.wall_facets_removed));
  report.add("weld_degenerate_facets_removed", static_cast<double>(out.weld.degenerate_facets_removed));
  const SurfaceMesh repaired = repair_surface(welded, options.repair, out.repair);
  for (const std::string& change : out.repair.changes) report.note("repair: " + change);
  report.add("repair_zero_area_facets_removed", static_cast<double>(out.repair.zero_area_facets_removed));
  report.add("repair_holes_closed", static_cast<double>(out.repair.holes_closed));
  check_surface(repaired, options.check);
  out.ordered = order_surface(repaired);
  report_surface(out.ordered, options.target_spacing, report);
  return out;
}

}  // namespace tetfront
