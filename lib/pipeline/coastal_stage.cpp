#include "pipeline/coastal_stage.hpp"

#include <spdlog/spdlog.h>

#include "coastal/build_coastal.hpp"
#include "coastal/read_outline.hpp"
#include "coastal/shoreline.hpp"
#include "pipeline/sizing_inputs.hpp"
#include "plan/arrange.hpp"
#include "plan/mesh_plan.hpp"

namespace tetfront::stages {
namespace {

const deck::CoastalOptions& coastal_options(const deck::Deck& deck) {
  return std::get<deck::CoastalOptions>(deck.domain.source);
}

}  // namespace

coastal::Bathymetry read_deck_bathymetry(const deck::Deck& deck) {
  const deck::CoastalOptions& coastal = coastal_options(deck);
  const auto sign = coastal.bathymetry_values == deck::BathymetryValues::Depth ? coastal::BathymetrySign::Depth
                                                                              : coastal::BathymetrySign::Elevation;
  return coastal::read_bathymetry(coastal.bathymetry_file, sign, coastal.soundings_cell_size);
}

SurfaceMesh coastal_surface(const deck::Deck& deck, const coastal::Bathymetry& bathymetry, double vertical_scale,
                            StageReport& report) {
  const deck::CoastalOptions& coastal = coastal_options(deck);
  report.add("bathymetry_cells", static_cast<double>(bathymetry.nx * bathymetry.ny));
  report.add("bathymetry_nodata_cells", static_cast<double>(bathymetry.nodata_count()));
  // The plan's spacing: the deck's rules on the free surface (in the meshing space).
  const double z = coastal.free_surface * vertical_scale;
  const coastal::Box2 grid = bathymetry.box();
  const SizingField sizing =
      spacing_without_surface(deck, Box3{{grid.lo.x, grid.lo.y, z}, {grid.hi.x, grid.hi.y, z}}, &bathymetry,
                              vertical_scale);

  coastal::Outline outline;
  if (coastal.outline_file) {
    outline = coastal::read_outline(*coastal.outline_file, coastal.land_tag);
  } else {
    // Contour vertices within a tenth of the finest spacing of the simplified ring move no node
    // that the plan mesher would place.
    coastal::ShorelineReport shoreline;
    outline = coastal::shoreline_from_bathymetry(bathymetry, coastal.free_surface, coastal.min_island_area,
                                                 0.1 * sizing.minimum(), coastal.land_tag, coastal.open_tag,
                                                 &shoreline);
    report.add("shoreline_rings_traced", static_cast<double>(shoreline.rings_traced));
    report.add("shoreline_islands_dropped", static_cast<double>(shoreline.islands_dropped));
    report.add("shoreline_water_bodies_dropped", static_cast<double>(shoreline.water_bodies_dropped));
    report.add("shoreline_vertices_traced", static_cast<double>(shoreline.vertices_traced));
    report.add("shoreline_vertices_kept", static_cast<double>(shoreline.vertices_kept));
  }
  report.add("outline_rings", static_cast<double>(outline.rings.size()));
  const plan::PlanDomain domain = plan::arrange_rings(std::move(outline.rings), outline.tag_names, outline.source);
  std::size_t islands = 0;
  for (const plan::PlanRegion& region : domain.regions) islands += region.holes.size();
  report.add("water_bodies", static_cast<double>(domain.regions.size()));
  report.add("islands", static_cast<double>(islands));

  const plan::PlanSpacing plan_spacing = [&sizing, z](plan::Vec2 p) { return sizing.spacing_at({p.x, p.y, z}); };
  const plan::PlanMesh plan = plan::mesh_plan(domain, plan_spacing, plan::PlanMeshOptions{}, report);

  coastal::CoastalSurfaceOptions options;
  options.free_surface = coastal.free_surface;
  options.min_depth = coastal.min_depth;
  options.vertical_scale = vertical_scale;
  options.top_tag = coastal.top_tag;
  options.bottom_tag = coastal.bottom_tag;
  const coastal::SpacingAt spacing = [&sizing](const Vec3& p) { return sizing.spacing_at(p); };
  return coastal::build_coastal_surface(plan, bathymetry, spacing, options, report);
}

}  // namespace tetfront::stages
