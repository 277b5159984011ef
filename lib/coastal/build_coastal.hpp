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
//            target size, unless one of its strips would be under 25 deg: then it may take
//            the count rounded the other way, or a node at a shorter neighbour's foot (the
//            layers above and below it at the spacing, rounded either way), whichever makes its
//            worse strip best (columns chosen shortest first; figure "wall_columns_relayered";
//            strips still under 25 deg are named in the report's notes, figure
//            "wall_strips_under_25_deg"); two neighbouring columns are zipped together by the
//            ladder of triangles (each one an edge of a column and a node of the other)
//            whose smallest angle in the stretched space is the largest (dynamic programming
//            over the two columns' layers; ties: the left column advances). Each wall
//            triangle takes its segment's tag.
//
// Wall slope limit: along every boundary loop the seabed at the boundary nodes is raised where
// it falls faster than max_wall_slope in the meshing space (figures "wall_nodes_raised_by_slope_
// limit", "wall_largest_raise"), and the bed around each raised foot is lifted with it, falling
// at bed_raise_slope in the meshing space (seabed.hpp): every seabed node, at the shore or not,
// lies on the one bed that the seabed remesh and the refine stage use too.
//
// Top and bottom share the plan's boundary nodes with the walls and the walls share their
// columns with each other, so the surface is closed and manifold by construction, with no
// welding. Cost O(plan triangles + sum over wall strips of
// layers_a x layers_b x (the ~10 layerings tried per column where a strip is under 25 deg)^2). The seabed is sampled at the plan nodes
// only: features of the bathymetry finer than the spacing are smoothed away.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "coastal/bathymetry.hpp"
#include "coastal/seabed.hpp"
#include "core/stage_report.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"
#include "plan/mesh_plan.hpp"

namespace tetfront::coastal {

// The bed's options (seabed.hpp: the water's level and least depth, the vertical scale, the
// wall slope limit) and the tags of the free surface and the seabed.
struct CoastalSurfaceOptions : BedOptions {
  std::string top_tag = "free_surface";
  std::string bottom_tag = "seabed";
};

// Target spacing at a point in the stretched space (x, y, z x vertical_scale).
using SpacingAt = std::function<double(const Vec3&)>;

// Tag ids of the top and bottom facets (SurfaceTags in build_coastal.cpp).
inline constexpr Tag kTopTag = 1, kBottomTag = 2;

// The surface in true coordinates. Tags: 1 = top, 2 = bottom, then the plan's segment tags in
// increasing order of their plan ids (a segment tag named like top or bottom joins it).
// Facet order (a contract: the seabed remeshing finds the seabed by it): the plan's triangles at
// the top (plan.triangles.size() facets, in plan order), then the same at the bottom (as many,
// same order), then the walls; points: the top nodes (plan order), the bottom nodes, the walls'
// layer nodes.
// Figures: seabed nodes without data (they take free_surface - min_depth), nodes raised to
// min_depth, wall layers min/max, wall triangles, and the walls' shape in the stretched space
// (where the volume is meshed): "wall min angle deg", "wall edges within 1.5 of spacing" (the
// fraction of their distinct edges within [1/1.5, 1.5] x the spacing at the edge's midpoint).
// Every seabed node lies on `seabed` (raise_bed_under_walls of this plan and options).
// strips_under_goal (optional): set to the plan edges of the wall strips still under 25 deg.
SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Seabed& seabed, const SpacingAt& spacing,
                                  const CoastalSurfaceOptions& options, StageReport& report,
                                  std::vector<plan::EdgeToRefine>* strips_under_goal = nullptr);

// The same on the bathymetry's bed raised under the walls by `options`' slope limit.
SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Bathymetry& bathymetry,
                                  const SpacingAt& spacing, const CoastalSurfaceOptions& options,
                                  StageReport& report);


}  // namespace tetfront::coastal
