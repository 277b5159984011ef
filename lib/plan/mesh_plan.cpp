#include "plan/mesh_plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <set>
#include <utility>

#include "core/error.hpp"
#include "plan/detail/advancing_front_2d.hpp"
#include "plan/detail/improve_2d.hpp"
#include "plan/detail/segment_contacts.hpp"
#include "plan/detail/triangle_2d.hpp"
#include "plan/plan_quality.hpp"

namespace tetfront::plan {
namespace {

constexpr double kSharpCornerDeg = 50.0;  // measure_plan_mesh's default
// More such boundary edges than this and the second plan is not tried: the thin triangles are
// not at a few places but everywhere, and a local refinement is not the answer.
constexpr std::size_t kMaxThinEdges = 256;
// Plans made at most, the first included (see mesh_plan).
constexpr int kPlanAttempts = 3;

struct RingRef {
  const Ring* ring;
  std::size_t region, index;  // index 0 = outer, k = hole k - 1
};

std::vector<RingRef> rings_of(const PlanDomain& domain) {
  std::vector<RingRef> rings;
  for (std::size_t r = 0; r < domain.regions.size(); ++r) {
    rings.push_back({&domain.regions[r].outer, r, 0});
    for (std::size_t h = 0; h < domain.regions[r].holes.size(); ++h)
      rings.push_back({&domain.regions[r].holes[h], r, h + 1});
  }
  return rings;
}

// Marks as forced corners the input vertices of the chain holding discrete segment k: from the
// corner node at or before k to the corner node after it.
void force_chain(const DiscreteRing& discrete, std::size_t k, std::size_t input_size, std::vector<bool>& forced) {
  const std::size_t n = discrete.points.size();
  std::size_t first = k;
  while (discrete.input_vertex[first] == kNotAnInputVertex) first = (first + n - 1) % n;
  std::size_t last = (k + 1) % n;
  while (discrete.input_vertex[last] == kNotAnInputVertex) last = (last + 1) % n;
  forced.resize(input_size, false);
  // From the first corner to the last, inclusive; a ring with one corner is one chain that
  // ends where it starts, so always take at least one step.
  std::size_t v = discrete.input_vertex[first];
  do {
    forced[v] = true;
    v = (v + 1) % input_size;
  } while (v != discrete.input_vertex[last]);
  forced[v] = true;
}

// Step 1: discretize, then re-discretize the chains whose chords meet another piece of
// boundary with their input vertices kept, until no two discrete segments meet.
std::vector<DiscreteRing> discretize_all(const std::vector<RingRef>& rings, const PlanSpacing& spacing,
                                         const DiscretizeOptions& options, std::size_t& repairs) {
  std::vector<std::vector<bool>> forced(rings.size());
  std::vector<DiscreteRing> discrete;
  for (const RingRef& ref : rings) discrete.push_back(discretize_ring(*ref.ring, spacing, options));
  for (;;) {
    std::vector<std::vector<Vec2>> polygons;
    for (const DiscreteRing& d : discrete) polygons.push_back(d.points);
    const auto contact = detail::find_ring_contact(polygons);
    if (!contact) return discrete;
    ++repairs;
    const std::size_t ra = contact->ring_a, rb = contact->ring_b;
    const std::size_t before_a = std::count(forced[ra].begin(), forced[ra].end(), true);
    const std::size_t before_b = std::count(forced[rb].begin(), forced[rb].end(), true);
    force_chain(discrete[ra], contact->segment_a, rings[ra].ring->points.size(), forced[ra]);
    force_chain(discrete[rb], contact->segment_b, rings[rb].ring->points.size(), forced[rb]);
    const std::size_t after_a = std::count(forced[ra].begin(), forced[ra].end(), true);
    const std::size_t after_b = std::count(forced[rb].begin(), forced[rb].end(), true);
    if (after_a == before_a && after_b == before_b)
      throw MeshingError(fmt::format(
          "plan: the boundary of region {} cannot be discretized without touching itself or another ring "
          "near ({}, {}), even along the input polyline; the rings are closer than rounding there",
          rings[ra].region, contact->where.x, contact->where.y));
    discrete[ra] = discretize_ring(*rings[ra].ring, spacing, options, forced[ra]);
    if (rb != ra) discrete[rb] = discretize_ring(*rings[rb].ring, spacing, options, forced[rb]);
  }
}

// One plan: the rings discretized at `spacing`, each region filled by the front and improved.
struct PlanAttempt {
  PlanMesh mesh;
  std::size_t repairs = 0, boundary_nodes = 0, fallbacks = 0, deferred = 0, swaps = 0, moves = 0;
  double front_seconds = 0.0, improve_seconds = 0.0;
};

PlanAttempt mesh_once(const PlanDomain& domain, const std::vector<RingRef>& rings, const PlanSpacing& spacing,
                      const PlanMeshOptions& options, StageReport& report) {
  PlanAttempt out;
  DiscretizeOptions discretize_options;
  discretize_options.corner_angle_deg = options.corner_angle_deg;
  const std::vector<DiscreteRing> discrete = discretize_all(rings, spacing, discretize_options, out.repairs);

  detail::Front2dOptions front_options;
  front_options.min_distance_ratio = options.min_distance_ratio;
  front_options.max_distance_ratio = options.max_distance_ratio;
  front_options.node_exclusion = options.node_exclusion;
  front_options.edge_exclusion = options.edge_exclusion;
  front_options.max_attempts = options.max_attempts;
  detail::ImproveOptions improve_options;
  improve_options.rounds = options.smoothing_passes;
  improve_options.smoothing_passes = options.smoothing_passes > 0 ? 1 : 0;

  PlanMesh& mesh = out.mesh;
  mesh.tag_names = domain.tag_names;
  std::size_t next_ring = 0;
  for (std::size_t region = 0; region < domain.regions.size(); ++region) {
    // The region's boundary nodes, loop by loop, in local ids.
    std::vector<Vec2> points;
    std::vector<std::vector<Index>> loops;
    std::vector<std::size_t> loop_rings;
    for (; next_ring < rings.size() && rings[next_ring].region == region; ++next_ring) {
      const DiscreteRing& d = discrete[next_ring];
      std::vector<Index> loop;
      for (const Vec2& p : d.points) {
        loop.push_back(static_cast<Index>(points.size()));
        points.push_back(p);
      }
      loops.push_back(std::move(loop));
      loop_rings.push_back(next_ring);
    }
    const std::size_t fixed = points.size();
    const auto front_start = std::chrono::steady_clock::now();
    detail::FrontResult front = detail::advance_front(std::move(points), loops, spacing, front_options);
    const auto improve_start = std::chrono::steady_clock::now();
    const detail::ImproveResult improved =
        detail::improve_triangulation(front.points, front.triangles, fixed, improve_options);
    out.front_seconds += std::chrono::duration<double>(improve_start - front_start).count();
    out.improve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - improve_start).count();

    const auto offset = static_cast<Index>(mesh.points.size());
    mesh.points.insert(mesh.points.end(), front.points.begin(), front.points.end());
    for (const auto& t : front.triangles) {
      mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
      mesh.triangle_region.push_back(region);
    }
    for (std::size_t l = 0; l < loops.size(); ++l) {
      BoundaryLoop loop;
      for (Index v : loops[l]) loop.nodes.push_back(v + offset);
      loop.segment_tags = discrete[loop_rings[l]].segment_tags;
      loop.outer = rings[loop_rings[l]].index == 0;
      loop.region = region;
      loop.ring = rings[loop_rings[l]].index;
      mesh.loops.push_back(std::move(loop));
    }
    out.boundary_nodes += fixed;
    out.fallbacks += front.fallback_triangles;
    out.deferred += front.deferred_edges;
    out.swaps += improved.swaps;
    out.moves += improved.moves;
    report.report_progress(static_cast<double>(region + 1) / static_cast<double>(domain.regions.size()));
  }

  return out;
}

// Per point: the water-side angle of the outline there (360 away from the boundary).
std::vector<double> corner_angles_deg(const PlanMesh& mesh) {
  std::vector<double> corner_angle(mesh.points.size(), 360.0);
  for (const BoundaryLoop& loop : mesh.loops) {
    const auto angles = loop_interior_angles_deg(mesh, loop);
    for (std::size_t k = 0; k < angles.size(); ++k) corner_angle[loop.nodes[k]] = angles[k];
  }
  return corner_angle;
}

// The boundary edges of the triangles under 25 deg away from the outline's sharp corners. The
// plan front builds its first triangles on the boundary edges, and where the spacing falls
// fast inward (the depth limit near a shore) an interior node lands too close to one end of a
// boundary edge; the edge's two ends are fixed, so no swap or smoothing opens the triangle.
// Per edge: its midpoint and length.
std::vector<EdgeToRefine> boundary_edges_of_thin_triangles(const PlanMesh& mesh) {
  const std::vector<double> corner_angle = corner_angles_deg(mesh);
  std::set<std::pair<Index, Index>> boundary;
  for (const BoundaryLoop& loop : mesh.loops)
    for (std::size_t k = 0; k < loop.nodes.size(); ++k)
      boundary.insert(std::minmax(loop.nodes[k], loop.nodes[(k + 1) % loop.nodes.size()]));
  std::vector<EdgeToRefine> edges;
  for (const auto& t : mesh.triangles) {
    const double angle =
        detail::min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]) * 180.0 / std::numbers::pi;
    if (angle >= 25.0 || std::any_of(t.begin(), t.end(), [&](Index v) { return corner_angle[v] < kSharpCornerDeg; }))
      continue;
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      if (boundary.count(std::minmax(a, b)) == 0) continue;
      const Vec2 d = mesh.points[b] - mesh.points[a];
      edges.push_back({0.5 * (mesh.points[a] + mesh.points[b]), std::sqrt(dot(d, d))});
    }
  }
  return edges;
}

}  // namespace

PlanSpacing finer_near_edges(PlanSpacing spacing, std::vector<EdgeToRefine> edges) {
  return [spacing = std::move(spacing), edges = std::move(edges)](Vec2 x) {
    double factor = 1.0;
    for (const EdgeToRefine& e : edges) {
      const Vec2 d = x - e.mid;
      const double reach = std::sqrt(dot(d, d)) / (1.5 * e.length);
      if (reach < 1.0) factor = std::min(factor, 0.7 + 0.3 * reach);
    }
    return factor * spacing(x);
  };
}

PlanMesh mesh_plan(const PlanDomain& domain, const PlanSpacing& spacing, const PlanMeshOptions& options,
                   StageReport& report) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<RingRef> rings = rings_of(domain);
  PlanAttempt attempt = mesh_once(domain, rings, spacing, options, report);
  PlanMeshQuality quality = measure_plan_mesh(attempt.mesh, spacing);
  // Another plan where a boundary edge carries a thin triangle: the spacing 30 % finer within
  // 1.5 edge lengths of each such edge (tapering to none), so that its chain and the nodes
  // inside it are placed afresh there; kept only when its smallest angle away from sharp
  // corners is better. A plan made so may put a thin triangle on another boundary edge: up to
  // kPlanAttempts plans, each refined near the edges of all the plans before it.
  std::vector<EdgeToRefine> thin_edges = boundary_edges_of_thin_triangles(attempt.mesh);
  std::size_t refined_edges = 0;
  for (int made = 1; made < kPlanAttempts && !thin_edges.empty() && thin_edges.size() <= kMaxThinEdges; ++made) {
    StageReport scratch;
    PlanAttempt next = mesh_once(domain, rings, finer_near_edges(spacing, thin_edges), options, scratch);
    const PlanMeshQuality next_quality = measure_plan_mesh(next.mesh, spacing);
    const std::vector<EdgeToRefine> more = boundary_edges_of_thin_triangles(next.mesh);
    if (next_quality.min_angle_away_from_sharp_corners_deg > quality.min_angle_away_from_sharp_corners_deg) {
      attempt = std::move(next);
      quality = next_quality;
      refined_edges = thin_edges.size();
    }
    thin_edges.insert(thin_edges.end(), more.begin(), more.end());
  }
  PlanMesh& mesh = attempt.mesh;
  report.add("plan nodes", static_cast<double>(mesh.points.size()));
  report.add("plan triangles", static_cast<double>(mesh.triangles.size()));
  report.add("boundary nodes", static_cast<double>(attempt.boundary_nodes));
  report.add("loops", static_cast<double>(mesh.loops.size()));
  report.add("min angle deg", quality.min_angle_deg);
  report.add("min angle away from sharp corners deg", quality.min_angle_away_from_sharp_corners_deg);
  report.add("triangles at sharp corners", static_cast<double>(quality.triangles_at_sharp_corners));
  report.add("edges within 1.5 of spacing", quality.edges_within_1_5);
  report.add("fallback triangles", static_cast<double>(attempt.fallbacks));
  report.add("deferred edges", static_cast<double>(attempt.deferred));
  report.add("boundary chains re-discretized", static_cast<double>(attempt.repairs));
  report.add("plan_boundary_edges_of_thin_triangles_refined", static_cast<double>(refined_edges));
  report.add("swaps", static_cast<double>(attempt.swaps));
  report.add("smoothing moves", static_cast<double>(attempt.moves));
  if (attempt.fallbacks > 0)
    report.note(fmt::format("plan: {} triangles closed by the fallback (front stalled)", attempt.fallbacks));
  if (attempt.repairs > 0)
    report.note(fmt::format("plan: {} boundary chains kept their input vertices so as not to cut a narrow passage",
                            attempt.repairs));
  // Corners the outline forces (a water-side angle under 50 deg, plan_quality.hpp) where a
  // triangle stays under 25 deg: named with their position and angles.
  {
    std::size_t forced = 0;
    double forced_min = 180.0;
    const std::vector<double> corner_angle = corner_angles_deg(mesh);
    std::vector<double> worst(mesh.points.size(), 180.0);
    for (const auto& t : mesh.triangles) {
      const double angle =
          detail::min_angle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]) * 180.0 / std::numbers::pi;
      for (Index v : t)
        if (corner_angle[v] < kSharpCornerDeg) worst[v] = std::min(worst[v], angle);
    }
    for (Index v = 0; v < mesh.points.size(); ++v)
      if (worst[v] < 25.0) {
        forced_min = std::min(forced_min, worst[v]);
        if (forced++ < 20)
          report.note(fmt::format("plan: a corner of the outline at ({:.0f}, {:.0f}) has a water-side angle of {:.1f} "
                                  "deg: its triangles keep {:.1f} deg (forced by the outline)",
                                  mesh.points[v].x, mesh.points[v].y, corner_angle[v], worst[v]));
      }
    if (forced > 20) report.note(fmt::format("plan: ... and {} more forced corners under 25 deg", forced - 20));
    report.add("plan_forced_corners", static_cast<double>(forced));
    if (forced > 0) report.add("plan_forced_corner_min_angle_deg", forced_min);
  }
  report.add("front seconds", attempt.front_seconds);
  report.add("improve seconds", attempt.improve_seconds);
  report.add("seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return mesh;
}

}  // namespace tetfront::plan
