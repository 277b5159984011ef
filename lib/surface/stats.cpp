#include "surface/stats.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "mesh/adjacency.hpp"

namespace tetfront {

namespace {

double angle_deg(const Vec3& apex, const Vec3& p, const Vec3& q) {
  const Vec3 a = p - apex, b = q - apex;
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180.0 / 3.14159265358979323846;
}

}  // namespace

SurfaceStats surface_stats(const SurfaceMesh& m, double target_spacing) {
  SurfaceStats s;
  s.points = m.points.size();
  s.facets = m.triangles.size();
  for (Index t = 0; t < m.triangles.size(); ++t) ++s.facets_per_tag[m.tags.empty() ? Tag{1} : m.tags[t]];
  std::vector<EdgeKey> edges;
  edges.reserve(3 * s.facets);
  double angle_sum = 0.0;
  s.min_angle_deg = s.facets ? 180.0 : 0.0;
  for (Index t = 0; t < m.triangles.size(); ++t) {
    const TriangleIds& f = m.triangles[t];
    const auto [a, b, c] = m.corners(t);
    const double smallest = std::min({angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
    s.min_angle_deg = std::min(s.min_angle_deg, smallest);
    angle_sum += smallest;
    for (int i = 0; i < 3; ++i) edges.push_back(edge_key(f[i], f[(i + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  s.edges = edges.size();
  if (s.facets) s.mean_min_angle_deg = angle_sum / static_cast<double>(s.facets);
  if (edges.empty()) return s;
  s.edge_min = HUGE_VAL;
  double sum = 0.0;
  std::size_t within = 0;
  for (const EdgeKey& e : edges) {
    const double l = distance(m.points[e[0]], m.points[e[1]]);
    s.edge_min = std::min(s.edge_min, l);
    s.edge_max = std::max(s.edge_max, l);
    sum += l;
    if (target_spacing > 0.0 && l >= target_spacing / 1.5 && l <= 1.5 * target_spacing) ++within;
  }
  s.edge_mean = sum / static_cast<double>(edges.size());
  if (target_spacing > 0.0) s.edges_within_factor_1_5 = static_cast<double>(within) / static_cast<double>(edges.size());
  return s;
}

void report_surface(const OrderedSurface& ordered, double target_spacing, StageReport& report) {
  const SurfaceStats s = surface_stats(ordered.mesh, target_spacing);
  report.add("points", static_cast<double>(s.points));
  report.add("facets", static_cast<double>(s.facets));
  for (const auto& [tag, count] : s.facets_per_tag)
    report.add(fmt::format("facets_tag_{}", tag), static_cast<double>(count));
  report.add("edge_min", s.edge_min);
  report.add("edge_mean", s.edge_mean);
  report.add("edge_max", s.edge_max);
  if (target_spacing > 0.0) {
    report.add("edge_target", target_spacing);
    report.add("edges_within_1.5_target", s.edges_within_factor_1_5);
  }
  report.add("min_angle_deg", s.min_angle_deg);
  report.add("mean_min_angle_deg", s.mean_min_angle_deg);
  std::size_t outer = 0, inner = 0;
  int genus = 0;
  for (Index i = 0; i < ordered.shells.size(); ++i) {
    const ShellInfo& sh = ordered.shells[i];
    (sh.kind == ShellKind::Outer ? outer : inner) += 1;
    genus += sh.genus;
    report.note(fmt::format("shell {}: {}, depth {}, genus {}, {} facets, volume {:.6g}", i, to_string(sh.kind),
                            sh.nesting_depth, sh.genus, sh.facet_count, sh.signed_volume));
  }
  report.add("shells", static_cast<double>(ordered.shells.size()));
  report.add("shells_outer", static_cast<double>(outer));
  report.add("shells_inner", static_cast<double>(inner));
  report.add("genus_total", static_cast<double>(genus));
  report.add("facets_flipped", static_cast<double>(ordered.facets_flipped));
  report.add("enclosed_volume", enclosed_volume(ordered));
}

}  // namespace tetfront
