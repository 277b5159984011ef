#include "plan/plan_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "plan/detail/triangle_2d.hpp"

namespace tetfront::plan {

std::vector<double> loop_interior_angles_deg(const PlanMesh& mesh, const BoundaryLoop& loop) {
  const std::size_t n = loop.nodes.size();
  std::vector<double> angles(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 v = mesh.points[loop.nodes[k]];
    const Vec2 before = mesh.points[loop.nodes[(k + n - 1) % n]] - v;
    const Vec2 after = mesh.points[loop.nodes[(k + 1) % n]] - v;
    // Water on the left of before->v->after: the angle swept counter-clockwise from `after`
    // to `before`.
    double angle = std::atan2(cross(after, before), dot(after, before));
    if (angle <= 0.0) angle += 2.0 * std::numbers::pi;
    angles[k] = angle * 180.0 / std::numbers::pi;
  }
  return angles;
}

PlanMeshQuality measure_plan_mesh(const PlanMesh& mesh, const PlanSpacing& spacing, double sharp_corner_deg) {
  PlanMeshQuality q;
  std::vector<bool> sharp(mesh.points.size(), false);
  for (const BoundaryLoop& loop : mesh.loops) {
    const auto angles = loop_interior_angles_deg(mesh, loop);
    for (std::size_t k = 0; k < angles.size(); ++k)
      if (angles[k] < sharp_corner_deg) {
        sharp[loop.nodes[k]] = true;
        ++q.sharp_corners;
      }
  }
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const double angle = detail::min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]) * 180.0 /
                         std::numbers::pi;
    q.min_angle_deg = std::min(q.min_angle_deg, angle);
    if (sharp[t[0]] || sharp[t[1]] || sharp[t[2]]) ++q.triangles_at_sharp_corners;
    else q.min_angle_away_from_sharp_corners_deg = std::min(q.min_angle_away_from_sharp_corners_deg, angle);
    for (int i = 0; i < 3; ++i) {
      const Index u = t[i], v = t[(i + 1) % 3];
      edges.push_back((static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::size_t within = 0;
  double ratio_sum = 0.0;
  for (std::uint64_t key : edges) {
    const Vec2 a = mesh.points[key >> 32], b = mesh.points[key & 0xffffffffu];
    const double ratio = detail::distance(a, b) / checked_spacing(spacing, 0.5 * (a + b));
    ratio_sum += ratio;
    if (ratio >= 1.0 / 1.5 && ratio <= 1.5) ++within;
  }
  q.edges = edges.size();
  if (!edges.empty()) {
    q.edges_within_1_5 = static_cast<double>(within) / static_cast<double>(edges.size());
    q.mean_edge_ratio = ratio_sum / static_cast<double>(edges.size());
  }
  return q;
}

}  // namespace tetfront::plan
