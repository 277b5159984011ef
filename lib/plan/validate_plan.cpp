#include "plan/validate_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <tuple>

#include "plan/detail/exact_2d.hpp"
#include "plan/detail/triangle_2d.hpp"

namespace tetfront::plan {
namespace {

constexpr std::size_t kKeepPerKind = 5;

class Defects {
 public:
  template <class... Args>
  void add(const char* kind, fmt::format_string<Args...> format, Args&&... args) {
    auto it = std::find_if(counts_.begin(), counts_.end(), [&](const auto& c) { return c.first == kind; });
    if (it == counts_.end()) it = counts_.insert(counts_.end(), {kind, 0});
    if (++it->second <= kKeepPerKind) lines_.push_back(fmt::format(format, std::forward<Args>(args)...));
  }
  std::vector<std::string> take() {
    for (const auto& [kind, count] : counts_)
      if (count > kKeepPerKind) lines_.push_back(fmt::format("... {} {} defects in all", count, kind));
    return std::move(lines_);
  }

 private:
  std::vector<std::pair<std::string, std::size_t>> counts_;
  std::vector<std::string> lines_;
};

std::uint64_t directed(Index a, Index b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

// Checks that the loop's nodes run along the ring (each within tol of the ring polyline, in
// ring order) with the ring's tags, and that the ring's tag-change vertices are nodes.
void check_loop_on_ring(const PlanMesh& mesh, const BoundaryLoop& loop, const Ring& ring, std::size_t id,
                        double tol, Defects& defects) {
  const std::size_t n = ring.points.size(), m = loop.nodes.size();
  if (loop.segment_tags.size() != m) {
    defects.add("loop", "loop {}: {} nodes but {} segment tags", id, m, loop.segment_tags.size());
    return;
  }
  auto on_segment = [&](Vec2 x, std::size_t s) {
    return detail::distance_to_segment(x, ring.points[s], ring.points[(s + 1) % n]) <= tol;
  };
  std::size_t s = 0;
  while (s < n && !on_segment(mesh.points[loop.nodes[0]], s)) ++s;
  if (s == n) {
    defects.add("loop", "loop {}: node {} is not on its ring", id, loop.nodes[0]);
    return;
  }
  std::size_t steps = 0;  // segments walked: at most one full turn plus one
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 x = mesh.points[loop.nodes[k]];
    while (!on_segment(x, s) && steps <= n + 1) s = (s + 1) % n, ++steps;
    if (steps > n + 1) {
      defects.add("loop", "loop {}: node {} (position {}) is not on its ring, in ring order", id, loop.nodes[k], k);
      return;
    }
    if (x == ring.points[(s + 1) % n]) s = (s + 1) % n, ++steps;
    if (ring.segment_tags[s] != loop.segment_tags[k])
      defects.add("tag", "loop {}: segment {} has tag {}, its ring segment {} has tag {}", id, k,
                  loop.segment_tags[k], s, ring.segment_tags[s]);
  }
  std::vector<std::pair<double, double>> nodes;
  for (Index v : loop.nodes) nodes.emplace_back(mesh.points[v].x, mesh.points[v].y);
  std::sort(nodes.begin(), nodes.end());
  for (std::size_t i = 0; i < n; ++i) {
    if (ring.segment_tags[(i + n - 1) % n] == ring.segment_tags[i]) continue;
    if (!std::binary_search(nodes.begin(), nodes.end(), std::make_pair(ring.points[i].x, ring.points[i].y)))
      defects.add("corner", "loop {}: the tag change at ring vertex {} ({}, {}) is not a node", id, i,
                  ring.points[i].x, ring.points[i].y);
  }
}

}  // namespace

std::vector<std::string> validate_plan_mesh(const PlanDomain& domain, const PlanMesh& mesh) {
  Defects defects;
  const std::size_t np = mesh.points.size();
  // 1. Ids, regions, use.
  if (mesh.triangle_region.size() != mesh.triangles.size())
    defects.add("region", "{} triangles but {} region entries", mesh.triangles.size(), mesh.triangle_region.size());
  std::vector<bool> used(np, false);
  bool ids_ok = true;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (Index v : mesh.triangles[t]) {
      if (v >= np) {
        defects.add("id", "triangle {} has point id {} of {}", t, v, np);
        ids_ok = false;
      } else {
        used[v] = true;
      }
    }
  for (const BoundaryLoop& loop : mesh.loops)
    for (Index v : loop.nodes)
      if (v >= np) {
        defects.add("id", "a loop has point id {} of {}", v, np);
        ids_ok = false;
      }
  if (!ids_ok) return defects.take();
  for (std::size_t v = 0; v < np; ++v)
    if (!used[v]) defects.add("unused", "point {} is used by no triangle", v);

  // 2. Orientation.
  double triangle_area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& [a, b, c] = mesh.triangles[t];
    const int o = detail::orient(mesh.points[a], mesh.points[b], mesh.points[c]);
    if (o <= 0) defects.add("orientation", "triangle {} ({}, {}, {}) is {}", t, a, b, c, o == 0 ? "flat" : "inverted");
    triangle_area += 0.5 * cross(mesh.points[b] - mesh.points[a], mesh.points[c] - mesh.points[a]);
  }

  // 3. Edge use.
  std::vector<std::uint64_t> loop_edges;
  double loop_area = 0.0;
  for (const BoundaryLoop& loop : mesh.loops)
    for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
      const Index a = loop.nodes[k], b = loop.nodes[(k + 1) % loop.nodes.size()];
      loop_edges.push_back(directed(a, b));
      loop_area += 0.5 * cross(mesh.points[a], mesh.points[b]);
    }
  std::sort(loop_edges.begin(), loop_edges.end());
  for (std::size_t k = 0; k + 1 < loop_edges.size(); ++k)
    if (loop_edges[k] == loop_edges[k + 1]) defects.add("loop", "loop edge {} -> {} repeated", loop_edges[k] >> 32, loop_edges[k] & 0xffffffffu);
  std::vector<std::tuple<Index, Index, Index, Index>> sides;  // (min, max, from, to)
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const Index u = t[i], v = t[(i + 1) % 3];
      sides.emplace_back(std::min(u, v), std::max(u, v), u, v);
    }
  std::sort(sides.begin(), sides.end());
  std::size_t one_sided_loop_edges = 0;
  for (std::size_t k = 0; k < sides.size();) {
    std::size_t e = k;
    while (e < sides.size() && std::get<0>(sides[e]) == std::get<0>(sides[k]) && std::get<1>(sides[e]) == std::get<1>(sides[k])) ++e;
    const auto [lo, hi, from, to] = sides[k];
    const bool is_loop = std::binary_search(loop_edges.begin(), loop_edges.end(), directed(from, to));
    if (e - k == 1) {
      if (!is_loop) defects.add("hole", "edge {}-{} has one triangle but is no loop edge (a hole or gap)", lo, hi);
      else ++one_sided_loop_edges;
    } else if (e - k == 2) {
      if (std::get<2>(sides[k]) == std::get<2>(sides[k + 1]))
        defects.add("overlap", "edge {}-{}: both triangles on the same side", lo, hi);
      if (std::binary_search(loop_edges.begin(), loop_edges.end(), directed(lo, hi)) ||
          std::binary_search(loop_edges.begin(), loop_edges.end(), directed(hi, lo)))
        defects.add("loop", "loop edge {}-{} has triangles on both sides", lo, hi);
    } else {
      defects.add("manifold", "edge {}-{} is used by {} triangles", lo, hi, e - k);
    }
    k = e;
  }
  if (one_sided_loop_edges != loop_edges.size())
    defects.add("loop", "{} of {} loop edges have exactly one triangle on their left", one_sided_loop_edges,
                loop_edges.size());

  // 4. Loops against the domain's rings.
  Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
  std::size_t ring_count = 0;
  for (const PlanRegion& region : domain.regions) {
    ring_count += 1 + region.holes.size();
    for (Vec2 p : region.outer.points) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double tol = 1e-9 * std::max(detail::distance(lo, hi), 1e-300);
  if (mesh.loops.size() != ring_count) {
    defects.add("loop", "{} loops for {} rings", mesh.loops.size(), ring_count);
  } else {
    std::size_t id = 0;
    for (std::size_t r = 0; r < domain.regions.size(); ++r)
      for (std::size_t k = 0; k <= domain.regions[r].holes.size(); ++k, ++id) {
        const BoundaryLoop& loop = mesh.loops[id];
        if (loop.region != r || loop.ring != k || loop.outer != (k == 0))
          defects.add("loop", "loop {} is (region {}, ring {}, outer {}), expected (region {}, ring {})", id,
                      loop.region, loop.ring, loop.outer, r, k);
        const Ring& ring = k == 0 ? domain.regions[r].outer : domain.regions[r].holes[k - 1];
        check_loop_on_ring(mesh, loop, ring, id, tol, defects);
      }
  }
  for (std::size_t t = 0; t < mesh.triangles.size() && t < mesh.triangle_region.size(); ++t)
    if (mesh.triangle_region[t] >= domain.regions.size())
      defects.add("region", "triangle {} has region {} of {}", t, mesh.triangle_region[t], domain.regions.size());

  // 5. Area.
  if (std::fabs(triangle_area - loop_area) > 1e-9 * std::fabs(loop_area))
    defects.add("area", "triangles cover {:.17g}, the loops enclose {:.17g}", triangle_area, loop_area);
  return defects.take();
}

}  // namespace tetfront::plan
