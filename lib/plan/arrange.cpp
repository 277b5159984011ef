#include "plan/arrange.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

#include "core/error.hpp"
#include "plan/detail/exact_2d.hpp"
#include "plan/detail/segment_contacts.hpp"

namespace tetfront::plan {
namespace {

InputLocation ring_location(const std::string& source, std::size_t ring) {
  InputLocation where = location_in(source);
  where.element_id = static_cast<std::int64_t>(ring);
  return where;
}

// Drops vertex i when it equals vertex i + 1: its zero-length segment goes, the next vertex
// (same place) keeps its own outgoing segment and tag. `original` maps kept -> input index.
Ring drop_repeated_vertices(const Ring& ring, std::vector<std::size_t>& original) {
  Ring out;
  const std::size_t n = ring.points.size();
  original.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (ring.points[i] == ring.points[(i + 1) % n]) continue;
    out.points.push_back(ring.points[i]);
    out.segment_tags.push_back(ring.segment_tags[i]);
    original.push_back(i);
  }
  return out;
}

void check_ring(const Ring& ring, std::size_t index, const std::string& source) {
  if (ring.segment_tags.size() != ring.points.size())
    throw InputError(ring_location(source, index),
                     fmt::format("ring {} has {} points but {} segment tags", index, ring.points.size(),
                                 ring.segment_tags.size()),
                     "give one tag per segment (segment i runs from point i to point i+1)");
  for (std::size_t v = 0; v < ring.points.size(); ++v) {
    if (!std::isfinite(ring.points[v].x) || !std::isfinite(ring.points[v].y))
      throw InputError(ring_location(source, index),
                       fmt::format("ring {} vertex {} has a non-finite coordinate", index, v),
                       "check the coordinate columns of the outline");
    if (ring.segment_tags[v] < 1)
      throw InputError(ring_location(source, index),
                       fmt::format("ring {} segment {} has tag {}", index, v, ring.segment_tags[v]),
                       "boundary tags must be >= 1");
  }
}

bool all_collinear(const std::vector<Vec2>& points) {
  for (std::size_t i = 2; i < points.size(); ++i)
    if (detail::orient(points[0], points[1], points[i]) != 0) return false;
  return true;
}

struct Bounds {
  Vec2 lo, hi;
  bool contains(Vec2 p) const { return lo.x <= p.x && p.x <= hi.x && lo.y <= p.y && p.y <= hi.y; }
};

Bounds bounds_of(const std::vector<Vec2>& points) {
  Bounds b{points[0], points[0]};
  for (Vec2 p : points) {
    b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y)};
    b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y)};
  }
  return b;
}

}  // namespace

Ring reversed_ring(const Ring& ring) {
  const std::size_t n = ring.points.size();
  Ring out;
  out.points.resize(n);
  out.segment_tags.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.points[k] = ring.points[(n - k) % n];
    out.segment_tags[k] = ring.segment_tags[(2 * n - k - 1) % n];
  }
  return out;
}

PlanDomain arrange_rings(std::vector<Ring> rings, std::map<Tag, std::string> tag_names,
                         const std::string& source_name) {
  // 1. Per-ring checks and clean-up.
  std::vector<std::vector<std::size_t>> original(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    check_ring(rings[r], r, source_name);
    rings[r] = drop_repeated_vertices(rings[r], original[r]);
    if (rings[r].points.size() < 3)
      throw InputError(ring_location(source_name, r),
                       fmt::format("ring {} has {} distinct vertices", r, rings[r].points.size()),
                       "a ring needs at least 3 distinct vertices; remove it or fix its points");
    if (all_collinear(rings[r].points))
      throw InputError(ring_location(source_name, r),
                       fmt::format("ring {} has zero area: its vertices are collinear (from ({}, {}))", r,
                                   rings[r].points[0].x, rings[r].points[0].y),
                       "remove the ring or give it a real outline");
  }
  if (rings.empty())
    throw InputError(location_in(source_name), "no rings", "the outline needs at least one closed ring");

  // 2. No two segments may meet.
  std::vector<std::vector<Vec2>> polygons;
  polygons.reserve(rings.size());
  for (const Ring& ring : rings) polygons.push_back(ring.points);
  if (const auto contact = detail::find_ring_contact(polygons)) {
    const std::size_t va = original[contact->ring_a][contact->segment_a];
    const std::size_t vb = original[contact->ring_b][contact->segment_b];
    const bool same = contact->ring_a == contact->ring_b;
    throw InputError(
        ring_location(source_name, contact->ring_a),
        fmt::format("ring {} segment {} (from vertex {}) crosses or touches ring {} segment {} (from vertex {}) "
                    "at ({:.17g}, {:.17g})",
                    contact->ring_a, va, va, contact->ring_b, vb, vb, contact->where.x, contact->where.y),
        same ? "the ring crosses or touches itself; move or remove the vertices near that point"
             : "two rings cross or touch; separate them (an island must lie strictly inside the water)");
  }

  // 3. Nesting by exact parity.
  const std::size_t count = rings.size();
  std::vector<Bounds> bounds(count);
  for (std::size_t r = 0; r < count; ++r) bounds[r] = bounds_of(rings[r].points);
  std::vector<std::size_t> depth(count, 0), parent(count, count);
  std::vector<std::vector<std::size_t>> containers(count);
  for (std::size_t a = 0; a < count; ++a) {
    const Vec2 probe = rings[a].points[0];
    for (std::size_t b = 0; b < count; ++b) {
      if (a == b || !bounds[b].contains(probe)) continue;
      if (detail::point_in_ring(probe, rings[b].points)) containers[a].push_back(b);
    }
    depth[a] = containers[a].size();
  }
  for (std::size_t a = 0; a < count; ++a)
    for (std::size_t b : containers[a])
      if (depth[b] + 1 == depth[a]) parent[a] = b;

  // 4. Orientation, 5. regions in order of the outer ring's lowest vertex.
  auto lowest = [&](std::size_t r) { return rings[r].points[detail::lowest_vertex(rings[r].points)]; };
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return detail::lower_point(lowest(a), lowest(b)); });
  std::vector<std::size_t> region_of(count, count);
  PlanDomain domain;
  for (std::size_t r : order) {
    if (depth[r] % 2 != 0) continue;
    region_of[r] = domain.regions.size();
    PlanRegion region;
    region.outer = detail::ring_orientation(rings[r].points) > 0 ? rings[r] : reversed_ring(rings[r]);
    domain.regions.push_back(std::move(region));
  }
  for (std::size_t r : order) {
    if (depth[r] % 2 == 0) continue;
    Ring hole = detail::ring_orientation(rings[r].points) < 0 ? rings[r] : reversed_ring(rings[r]);
    domain.regions[region_of[parent[r]]].holes.push_back(std::move(hole));
  }
  for (const Ring& ring : rings)
    for (Tag tag : ring.segment_tags)
      if (!tag_names.contains(tag)) tag_names.emplace(tag, fmt::format("boundary_{}", tag));
  domain.tag_names = std::move(tag_names);
  return domain;
}

}  // namespace tetfront::plan
