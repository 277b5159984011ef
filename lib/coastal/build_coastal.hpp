// The closed surface of a coastal sea from its plan triangulation: the paper's subregions
// (free surface, seabed, walls), "carefully matched" because they share their nodes.
//
//   top      the plan triangles at z = free_surface, normals up (out of the water);
//   bottom   the same triangles at the seabed, normals down: z = min(seabed(x, y),
//            free_surface - min_depth), so the water is at least min_depth deep everywhere and
//            the shoreline is a wall of at least that height, never a zero-thickness edge;
//   walls    one vertical strip per boundary segment of the plan, between the top and bottom
//            nodes of its two end columns. A column at boundary node v has
//            max(1, round(height_v x vertical_scale / spacing_v)) layers of equal height
//            (spacing_v is the target spacing at the column's mid-height, in the stretched
//            space in which the volume will be meshed), so the walls' triangles are near the
//            target size; two columns of different layer counts are zipped together, the
//            column that is behind in relative height advancing first (ties: the shorter
//            diagonal, then the left column). Each wall triangle takes its segment's tag.
//
// Top and bottom share the plan's boundary nodes with the walls and the walls share their
// columns with each other, so the surface is closed and manifold by construction, with no
// welding. Cost O(plan triangles + wall triangles). The seabed is sampled at the plan nodes
// only: features of the bathymetry finer than the spacing are smoothed away.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "coastal/bathymetry.hpp"
#include "core/stage_report.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"
#include "plan/mesh_plan.hpp"

namespace tetfront::coastal {

struct CoastalSurfaceOptions {
  double free_surface = 0.0;   // z of the still water level
  double min_depth = 1.0;      // > 0
  double vertical_scale = 1.0; // > 0; the wall layers are sized for the volume meshed with z x this
  std::string top_tag = "free_surface";
  std::string bottom_tag = "seabed";
};

// Target spacing at a point in the stretched space (x, y, z x vertical_scale).
using SpacingAt = std::function<double(const Vec3&)>;

// The surface in true coordinates. Tags: 1 = top, 2 = bottom, then the plan's segment tags in
// increasing order of their plan ids (a segment tag named like top or bottom joins it).
// Figures: seabed nodes without data (they take free_surface - min_depth), nodes raised to
// min_depth, wall layers min/max, wall triangles.
SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Bathymetry& bathymetry,
                                  const SpacingAt& spacing, const CoastalSurfaceOptions& options,
                                  StageReport& report);

// Still-water depth at (x, y) as the seabed uses it: free_surface - min(seabed, free_surface -
// min_depth), so >= min_depth; min_depth where the bathymetry has no data.
double water_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth);

}  // namespace tetfront::coastal
