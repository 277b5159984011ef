// The seabed remeshed in the meshing space; the algorithm is in seabed_remesh.hpp.
#include "pipeline/seabed_remesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "coastal/build_coastal.hpp"
#include "geom/predicates.hpp"
#include "surface/check.hpp"
#include "pipeline/vertical_scale.hpp"

namespace tetfront::stages {
namespace {

constexpr double kPi = 3.14159265358979323846;

double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(norm(cross(u, v)), dot(u, v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / kPi;
}

// Smallest angle of the facets tagged `tag` (meshing-space coordinates).
double min_angle_of_tag(const SurfaceMesh& surface, Tag tag) {
  double smallest = 180.0;
  for (Index t = 0; t < surface.size(); ++t)
    if (surface.tags[t] == tag) {
      const auto [a, b, c] = surface.corners(t);
      smallest = std::min(smallest, smallest_angle_deg(a, b, c));
    }
  return smallest;
}

// Fraction of the distinct edges of `surface`'s facets (those tagged `only`, or all when it is
// kAnyTag) within [1/1.5, 1.5] x the spacing at their midpoint, meshing space. O(F log F).
constexpr Tag kAnyTag = -1;
double edges_within_1_5(const SurfaceMesh& surface, const SurfaceSpacing& spacing, Tag only = kAnyTag) {
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(3 * surface.size());
  for (Index t = 0; t < surface.size(); ++t) {
    if (only != kAnyTag && surface.tags[t] != only) continue;
    const TriangleIds& f = surface.triangles[t];
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(f[k], f[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::size_t within = 0;
  for (const auto& [a, b] : edges) {
    const Vec3 p = surface.points[a], q = surface.points[b];
    const double ratio = distance(p, q) / spacing(0.5 * (p + q));
    within += ratio >= 1.0 / 1.5 && ratio <= 1.5;
  }
  return edges.empty() ? 1.0 : static_cast<double>(within) / static_cast<double>(edges.size());
}

// Edges between two facets tagged `tag` whose normals differ by more than `angle_deg`: the
// creases the remesher keeps inside the seabed. O(F log F).
std::size_t creases_of_tag(const SurfaceMesh& surface, Tag tag, double angle_deg) {
  struct Side {
    Index a, b, facet;
    bool operator<(const Side& o) const { return std::tie(a, b, facet) < std::tie(o.a, o.b, o.facet); }
  };
  std::vector<Side> sides;
  for (Index t = 0; t < surface.size(); ++t)
    if (surface.tags[t] == tag)
      for (int k = 0; k < 3; ++k) {
        const auto [a, b] = std::minmax(surface.triangles[t][k], surface.triangles[t][(k + 1) % 3]);
        sides.push_back({a, b, t});
      }
  std::sort(sides.begin(), sides.end());
  const auto normal = [&](Index t) {
    const auto [p, q, r] = surface.corners(t);
    return normalized(cross(q - p, r - p));
  };
  const double limit = std::cos(angle_deg * kPi / 180.0);
  std::size_t creases = 0;
  for (std::size_t i = 0; i + 1 < sides.size(); ++i)
    if (sides[i].a == sides[i + 1].a && sides[i].b == sides[i + 1].b)
      creases += dot(normal(sides[i].facet), normal(sides[i + 1].facet)) < limit;
  return creases;
}

// Facets tagged `tag` that are not clockwise in plan (exact orientation of their (x, y)).
std::size_t folds_of_tag(const SurfaceMesh& surface, Tag tag) {
  std::size_t folds = 0;
  for (Index t = 0; t < surface.size(); ++t)
    if (surface.tags[t] == tag) {
      const auto [a, b, c] = surface.corners(t);
      folds += orient2d_projected(a, b, c, 2) != Orientation::Negative;
    }
  return folds;
}

bool is_power_of_two(double s) {
  int exponent = 0;
  return s > 0.0 && std::frexp(s, &exponent) == 0.5;
}

}  // namespace

double seabed_z(const coastal::Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth) {
  return free_surface - coastal::seabed_depth(bathymetry, x, y, free_surface, min_depth);
}

SurfaceMesh remesh_seabed(const SurfaceMesh& surface, std::size_t first_facet, std::size_t facet_count,
                          Tag bottom_tag, const coastal::Bathymetry& bathymetry, const SurfaceSpacing& spacing,
                          const SeabedRemeshOptions& options, StageReport& report, SeabedRemeshFigures* figures) {
  const double scale = options.vertical_scale;
  require_option(is_power_of_two(scale), "surface", "remesh_seabed vertical_scale", scale,
                 "the powers of two (exact_vertical_scale)");
  require_option(first_facet + facet_count <= surface.size(), "surface", "remesh_seabed last seabed facet",
                 static_cast<double>(first_facet + facet_count), "[0, facets of the surface]");
  SeabedRemeshFigures local;
  SeabedRemeshFigures& f = figures ? *figures : local;
  f = SeabedRemeshFigures{};
  f.facets_in = facet_count;

  // The seabed gets a tag no other facet has: the region selects it, and its border with the
  // walls is a tag boundary (kept) even where a wall segment carries the bottom's tag.
  Tag seabed_only = bottom_tag;
  for (Tag t : surface.tags) seabed_only = std::max(seabed_only, t);
  for (const auto& [t, name] : surface.tag_names) seabed_only = std::max(seabed_only, t);
  ++seabed_only;
  SurfaceMesh stretched = stretch_z(surface, scale);
  for (std::size_t t = first_facet; t < first_facet + facet_count; ++t) stretched.tags[t] = seabed_only;
  f.min_angle_deg_before = min_angle_of_tag(stretched, seabed_only);
  f.surface_edges_within_1_5_before = edges_within_1_5(stretched, spacing);
  f.edges_within_1_5_before = edges_within_1_5(stretched, spacing, seabed_only);
  f.creases = creases_of_tag(stretched, seabed_only, options.feature_angle_deg);

  const double fs = options.free_surface, min_depth = options.min_depth;
  const auto onto_bed = [&bathymetry, fs, min_depth, scale](const Vec3& q) {
    return Vec3{q.x, q.y, scale * seabed_z(bathymetry, q.x, q.y, fs, min_depth)};
  };
  RemeshOptions remesh;
  remesh.feature_angle_deg = options.feature_angle_deg;
  remesh.min_angle_target_deg = options.min_angle_target_deg;
  remesh.keep_normal_z_sign = true;  // the bed stays a graph z(x, y): no facet tips past vertical
  remesh.exact.onto_surface = [&onto_bed](Index, const Vec3& q) { return onto_bed(q); };
  remesh.exact.onto_feature = [&onto_bed](Index, Index, const Vec3& q) { return onto_bed(q); };
  RemeshRegion region;
  region.tags = {seabed_only};

  // The exact intersection test checks each attempt (the order stage runs it again on the
  // whole surface); on a crossing a stricter guard is tried, then the lifted plan is kept.
  SurfaceMesh out;
  for (const double guard : {remesh.max_normal_change_deg, options.retry_normal_change_deg}) {
    ++f.attempts;
    remesh.max_normal_change_deg = guard;
    RemeshReport remeshed;
    out = remesh_surface(stretched, spacing, remesh, region, remeshed);
    f.rejected_operations =
        remeshed.rejected_splits + remeshed.rejected_collapses + remeshed.rejected_flips + remeshed.rejected_moves;
    f.folds = folds_of_tag(out, seabed_only);
    f.crossing_pairs = find_intersecting_pairs(out).size();
    if (f.crossing_pairs == 0) break;
  }
  f.remeshed_min_angle_deg = min_angle_of_tag(out, seabed_only);
  // Never worse than the lifted plan: a steep bed can leave the remesher with a sliver of a
  // triangle it cannot flip away (the fjord at z x 8: 19.3 deg lifted, 0.7 deg remeshed).
  f.kept_plan_for_angle = f.crossing_pairs == 0 && f.remeshed_min_angle_deg < f.min_angle_deg_before;
  if (f.crossing_pairs > 0 || f.kept_plan_for_angle) {
    f.kept_plan = true;
    out = std::move(stretched);
  }
  f.min_angle_deg_after = min_angle_of_tag(out, seabed_only);
  f.edges_within_1_5 = edges_within_1_5(out, spacing, seabed_only);
  f.surface_edges_within_1_5 = edges_within_1_5(out, spacing);

  // Back to true coordinates: exact (S is a power of two); the seabed's own nodes take the
  // build's z at their (x, y) afresh, the value the projector put there divided by S.
  std::vector<char> seabed_node(out.points.size(), 0);
  for (Index t = 0; t < out.size(); ++t)
    if (out.tags[t] == seabed_only)
      for (Index v : out.triangles[t]) seabed_node[v] = 1;
  for (Index t = 0; t < out.size(); ++t)
    if (out.tags[t] != seabed_only)
      for (Index v : out.triangles[t]) seabed_node[v] = 0;  // shared with a wall: kept as built
  for (Index v = 0; v < out.points.size(); ++v) {
    Vec3& p = out.points[v];
    p.z = seabed_node[v] ? seabed_z(bathymetry, p.x, p.y, fs, min_depth) : p.z / scale;
  }
  std::size_t count = 0;
  for (Tag& t : out.tags)
    if (t == seabed_only) t = bottom_tag, ++count;
  f.facets_out = count;
  out.tag_names = surface.tag_names;

  report.add("seabed_remesh_facets_in", static_cast<double>(f.facets_in));
  report.add("seabed_remesh_facets_out", static_cast<double>(f.facets_out));
  report.add("seabed_remesh_min_angle_deg_before", f.min_angle_deg_before);
  report.add("seabed_remesh_min_angle_deg", f.min_angle_deg_after);
  report.add("seabed_remesh_edges_within_1.5_before", f.edges_within_1_5_before);
  report.add("seabed_remesh_edges_within_1.5", f.edges_within_1_5);
  report.add("seabed_remesh_creases", static_cast<double>(f.creases));
  report.add("surface edges within 1.5 of spacing before seabed remesh", f.surface_edges_within_1_5_before);
  report.add("surface edges within 1.5 of spacing", f.surface_edges_within_1_5);
  report.add("seabed_remesh_rejected_operations", static_cast<double>(f.rejected_operations));
  report.add("seabed_remesh_attempts", static_cast<double>(f.attempts));
  report.add("seabed_remesh_overhanging_facets", static_cast<double>(f.folds));
  report.add("seabed_remesh_remeshed_min_angle_deg", f.remeshed_min_angle_deg);
  if (f.kept_plan) {
    const std::string why =
        f.kept_plan_for_angle
            ? fmt::format("the seabed remeshed in the meshing space has a minimum angle of {:.1f} deg, below the "
                          "lifted plan's {:.1f} deg: the seabed is kept as the plan lifted onto the bed",
                          f.remeshed_min_angle_deg, f.min_angle_deg_before)
            : fmt::format("the seabed remeshed in the meshing space crosses itself or a wall ({} facet pair(s), "
                          "with the fold guard at {:g} deg too): the seabed is kept as the plan lifted onto the "
                          "bed, min angle {:.1f} deg; a finer spacing over the steep bed (a refinement region) "
                          "may let it remesh",
                          f.crossing_pairs, options.retry_normal_change_deg, f.min_angle_deg_before);
    spdlog::warn("surface: {}", why);
    report.note(why);
    report.add("seabed_remesh_kept_plan", 1.0);
    return surface;
  }
  report.note(fmt::format("seabed remeshed in the meshing space (z x {:g}): {} facets -> {}, min angle {:.1f} -> "
                          "{:.1f} deg, nodes on the bed",
                          scale, f.facets_in, f.facets_out, f.min_angle_deg_before, f.min_angle_deg_after));
  return out;
}

}  // namespace tetfront::stages
