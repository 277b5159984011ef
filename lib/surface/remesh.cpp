#include "surface/remesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "surface/detail/bezier_patches.hpp"
#include "surface/detail/remesh_features.hpp"
#include "surface/detail/remesh_locator.hpp"
#include "surface/detail/remesh_mesh.hpp"
#include "surface/detail/remesh_passes.hpp"

namespace tetfront {

namespace {

using detail::NodeKind;
using detail::RemeshMesh;

constexpr double kPi = 3.14159265358979323846;

void check_options(const RemeshOptions& o) {
  const auto bad = [](const std::string& what) { throw InputError({}, "remesh: " + what); };
  if (!(o.feature_angle_deg > 0.0 && o.feature_angle_deg < 180.0))
    bad(fmt::format("feature_angle_deg {} is outside (0, 180)", o.feature_angle_deg));
  if (o.iterations < 1 || o.iterations > 100) bad(fmt::format("iterations {} is outside [1, 100]", o.iterations));
  if (o.final_rounds < 0 || o.final_rounds > 100)
    bad(fmt::format("final_rounds {} is outside [0, 100]", o.final_rounds));
  if (!(o.min_angle_target_deg >= 0.0 && o.min_angle_target_deg <= 35.0))
    bad(fmt::format("min_angle_target_deg {} is outside [0, 35]", o.min_angle_target_deg));
  if (!(o.max_normal_change_deg > 0.0 && o.max_normal_change_deg <= 90.0))
    bad(fmt::format("max_normal_change_deg {} is outside (0, 90]", o.max_normal_change_deg));
}

bool inside(const Box3& box, const Vec3& p) {
  return p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y && p.z >= box.lo.z &&
         p.z <= box.hi.z;
}

// The input as the remesher's mesh: same ids; facets outside the region frozen, their vertices
// Fixed.
RemeshMesh initial_mesh(const SurfaceMesh& s, const detail::SurfaceFeatures& f, const std::optional<RemeshRegion>& region) {
  RemeshMesh m;
  const std::size_t nt = s.triangles.size();
  m.position = s.points;
  m.kind = f.vertex_kind;
  m.vertex_chain = f.vertex_chain;
  m.vertex_halfedge.assign(s.points.size(), kNoIndex);
  m.origin.resize(3 * nt);
  m.opposite = f.opposite;
  m.chain.resize(3 * nt);
  for (Index h = 0; h < 3 * nt; ++h) {
    m.origin[h] = s.triangles[h / 3][h % 3];
    m.chain[h] = f.edge_chain[f.edge_of_halfedge[h]];
    if (m.vertex_halfedge[m.origin[h]] == kNoIndex) m.vertex_halfedge[m.origin[h]] = h;
  }
  m.face_region = f.facet_region;
  m.face_tag = s.tags.empty() ? std::vector<Tag>(nt, Tag{1}) : s.tags;
  m.face_alive.assign(nt, 1);
  m.face_frozen.assign(nt, 0);
  if (region) {
    for (Index t = 0; t < nt; ++t) {
      const auto [a, b, c] = s.corners(t);
      const bool in_box = region->box.empty() || inside(region->box, (a + b + c) / 3.0);
      const bool tag_chosen = region->tags.empty() ||
                              std::find(region->tags.begin(), region->tags.end(), m.face_tag[t]) != region->tags.end();
      if (in_box && tag_chosen) continue;
      m.face_frozen[t] = 1;
      for (const Index v : s.triangles[t]) m.kind[v] = NodeKind::Fixed;
    }
  }
  return m;
}

SurfaceMesh compact(const RemeshMesh& m, const TagNames& names) {
  SurfaceMesh out;
  std::vector<Index> new_id(m.vertex_slots(), kNoIndex);
  for (Index v = 0; v < m.vertex_slots(); ++v) {
    if (m.vertex_halfedge[v] == kNoIndex) continue;
    new_id[v] = static_cast<Index>(out.points.size());
    out.points.push_back(m.position[v]);
  }
  for (Index f = 0; f < m.face_slots(); ++f) {
    if (!m.face_alive[f]) continue;
    out.triangles.push_back({new_id[m.origin[3 * f]], new_id[m.origin[3 * f + 1]], new_id[m.origin[3 * f + 2]]});
    out.tags.push_back(m.face_tag[f]);
  }
  out.tag_names = names;
  return out;
}

double angle_deg(const Vec3& apex, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - apex, v = q - apex;
  return std::atan2(norm(cross(u, v)), dot(u, v)) * 180.0 / kPi;
}

// Figures of the final mesh (before compaction, so vertex kinds are known).
void measure(const RemeshMesh& m, detail::RemeshContext& ctx, RemeshReport& r) {
  r.min_angle_deg = 180.0;
  r.min_angle_deg_off_features = 180.0;
  std::size_t edges = 0, within = 0;
  for (Index f = 0; f < m.face_slots(); ++f) {
    if (!m.face_alive[f]) continue;
    const Index a = m.origin[3 * f], b = m.origin[3 * f + 1], c = m.origin[3 * f + 2];
    const Vec3 pa = m.position[a], pb = m.position[b], pc = m.position[c];
    const double smallest = std::min({angle_deg(pa, pb, pc), angle_deg(pb, pc, pa), angle_deg(pc, pa, pb)});
    r.min_angle_deg = std::min(r.min_angle_deg, smallest);
    const bool off_features = std::all_of(&m.origin[3 * f], &m.origin[3 * f] + 3,
                                          [&](Index v) { return m.kind[v] == NodeKind::Smooth; });
    if (off_features) r.min_angle_deg_off_features = std::min(r.min_angle_deg_off_features, smallest);
    if (smallest < 25.0) ++r.facets_below_25_deg;
    for (Index h = 3 * f; h < 3 * f + 3; ++h) {
      if (m.opposite[h] < h) continue;
      ++edges;
      const double l = distance(m.position[m.origin[h]], m.position[m.target(h)]);
      const double s = ctx.target_length(m.origin[h], m.target(h));
      if (l >= s / 1.5 && l <= 1.5 * s) ++within;
    }
    const detail::RemeshLocator::FacetHit hit = ctx.locator.nearest_facet((pa + pb + pc) / 3.0, kNoIndex);
    r.max_distance_to_input = std::max(r.max_distance_to_input, hit.distance);
  }
  for (Index v = 0; v < m.vertex_slots(); ++v)
    if (m.vertex_halfedge[v] != kNoIndex)
      r.max_distance_to_input =
          std::max(r.max_distance_to_input, ctx.locator.nearest_facet(m.position[v], kNoIndex).distance);
  r.edges_within_1_5 = edges ? static_cast<double>(within) / static_cast<double>(edges) : 0.0;
}

}  // namespace

SurfaceMesh remesh_surface(const SurfaceMesh& surface, const SurfaceSpacing& spacing, const RemeshOptions& options,
                           const std::optional<RemeshRegion>& region, RemeshReport& report) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  if (!spacing) throw InputError({}, "remesh: no spacing function given");
  report = RemeshReport{};
  report.facets_in = surface.triangles.size();
  const detail::SurfaceFeatures features = detail::analyse_features(surface, options.feature_angle_deg);
  report.feature_edges = features.feature_edge_count;
  report.feature_corners = features.corner_count;
  report.smooth_regions = features.region_count;
  const detail::BezierSurface bezier(surface, features, !options.smooth_geometry);
  detail::RemeshLocator locator(surface, features);
  RemeshMesh mesh = initial_mesh(surface, features, region);
  detail::RemeshContext ctx{mesh,   locator,  bezier, spacing, std::cos(options.max_normal_change_deg * kPi / 180.0),
                            report, features, options.exact,  options.keep_normal_z_sign};

  for (int it = 0; it < options.iterations; ++it) {
    detail::split_long_edges(ctx);
    detail::collapse_short_edges(ctx);
    detail::flip_for_valence(ctx);
    detail::smooth_tangentially(ctx);
  }
  for (int round = 0; round < options.final_rounds; ++round) {
    detail::flip_for_angles(ctx, 10);
    detail::smooth_tangentially(ctx);
  }
  detail::flip_for_angles(ctx, 10);
  for (int round = 0; round < 3 && options.min_angle_target_deg > 0.0; ++round) {
    // No smoothing after it: the area-weighted centroid would undo the corner moves.
    if (detail::improve_small_angles(ctx, options.min_angle_target_deg) == 0) break;
    detail::flip_for_angles(ctx, 10);
  }

  measure(mesh, ctx, report);
  SurfaceMesh out = compact(mesh, surface.tag_names);
  report.facets_out = out.triangles.size();
  report.points_out = out.points.size();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tetfront
