// Quality figures of a plan mesh: smallest angle, smallest angle away from sharp boundary
// corners, and how well edge lengths follow the spacing. Cost O(n log n) (edges deduplicated
// by sorting).
#pragma once

#include <cstddef>

#include "plan/discretize.hpp"
#include "plan/mesh_plan.hpp"

namespace tetfront::plan {

struct PlanMeshQuality {
  double min_angle_deg = 180.0;
  // Smallest angle over the triangles that do not touch a boundary node whose interior
  // (water-side) angle is below sharp_corner_deg: at such a corner no mesher reaches 25 deg.
  double min_angle_away_from_sharp_corners_deg = 180.0;
  std::size_t sharp_corners = 0;               // boundary nodes with an angle below the limit
  std::size_t triangles_at_sharp_corners = 0;
  std::size_t edges = 0;
  // Fraction of edges whose length / spacing(midpoint) lies in [1/1.5, 1.5].
  double edges_within_1_5 = 1.0;
  double mean_edge_ratio = 1.0;  // mean of length / spacing(midpoint)
};

PlanMeshQuality measure_plan_mesh(const PlanMesh& mesh, const PlanSpacing& spacing, double sharp_corner_deg = 50.0);

// The water-side angle of the loop at each of its nodes, in degrees (in (0, 360)).
std::vector<double> loop_interior_angles_deg(const PlanMesh& mesh, const BoundaryLoop& loop);

}  // namespace tetfront::plan
