#include "plan/detail/segment_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

#include "geom/cell_lists.hpp"
#include "plan/detail/exact_2d.hpp"

namespace tetfront::plan::detail {
namespace {

struct Segment {
  Vec2 p, q;
  std::uint32_t ring, index, ring_size;
};

// A point both segments share (for the message): the crossing point for a proper crossing,
// else an endpoint of one lying on the other.
Vec2 shared_point(const Segment& s, const Segment& t) {
  auto on = [](const Segment& seg, Vec2 x) {
    return orient(seg.p, seg.q, x) == 0 && within_collinear(seg.p, seg.q, x);
  };
  if (on(t, s.p)) return s.p;
  if (on(t, s.q)) return s.q;
  if (on(s, t.p)) return t.p;
  if (on(s, t.q)) return t.q;
  const Vec2 d = s.q - s.p, e = t.q - t.p;
  const double denominator = cross(d, e);
  const double u = denominator != 0.0 ? cross(t.p - s.p, e) / denominator : 0.0;
  return s.p + u * d;
}

// Exact contact test of two distinct segments, ignoring the common vertex of consecutive
// segments of one ring.
bool in_contact(const Segment& s, const Segment& t) {
  if (s.ring == t.ring) {
    const std::uint32_t n = s.ring_size;
    if ((s.index + 1) % n == t.index) return shared_end_segments_overlap(s.q, s.p, t.q);
    if ((t.index + 1) % n == s.index) return shared_end_segments_overlap(t.q, t.p, s.q);
  }
  return segments_meet(s.p, s.q, t.p, t.q);
}

}  // namespace

std::optional<SegmentContact> find_ring_contact(const std::vector<std::vector<Vec2>>& rings) {
  std::vector<Segment> segments;
  Box3 box;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& ring = rings[r];
    const auto n = static_cast<std::uint32_t>(ring.size());
    for (std::uint32_t i = 0; i < n; ++i) {
      segments.push_back({ring[i], ring[(i + 1) % n], static_cast<std::uint32_t>(r), i, n});
      box.lo.x = std::min(box.lo.x, ring[i].x);
      box.lo.y = std::min(box.lo.y, ring[i].y);
      box.hi.x = std::max(box.hi.x, ring[i].x);
      box.hi.y = std::max(box.hi.y, ring[i].y);
    }
  }
  if (segments.size() < 2) return std::nullopt;
  box.lo.z = box.hi.z = 0.0;
  const double width = box.hi.x - box.lo.x, height = box.hi.y - box.lo.y;
  const double count = static_cast<double>(segments.size());
  double cell = std::sqrt(width * height / count);
  if (!(cell > 0.0)) cell = std::max(width, height) / count;
  const GridLayout grid = fit_grid(box, cell, 2 * segments.size() + 16);
  const CellLists lists(grid.cell_count(), segments.size(), [&](std::size_t id, auto&& emit) {
    grid.for_each_cell_on_segment({segments[id].p.x, segments[id].p.y, 0.0}, {segments[id].q.x, segments[id].q.y, 0.0},
                                  emit);
  });

  // Segment ids are ring-major, so the lowest id pair is the lowest (ring, segment) pair.
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t best_a = kNone, best_b = kNone;
  for (std::size_t c = 0; c < lists.cell_count(); ++c) {
    const auto members = lists.items(c);
    for (std::size_t u = 0; u < members.size(); ++u) {
      for (std::size_t v = u + 1; v < members.size(); ++v) {
        const std::uint32_t a = members[u], b = members[v];  // a < b: the lists are increasing
        if (std::tie(a, b) >= std::tie(best_a, best_b)) continue;
        if (in_contact(segments[a], segments[b])) best_a = a, best_b = b;
      }
    }
  }
  if (best_a == kNone) return std::nullopt;
  const Segment& s = segments[best_a];
  const Segment& t = segments[best_b];
  return SegmentContact{s.ring, s.index, t.ring, t.index, shared_point(s, t)};
}

}  // namespace tetfront::plan::detail
