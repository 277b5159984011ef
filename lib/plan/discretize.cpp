#include "plan/discretize.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/error.hpp"
#include "plan/detail/exact_2d.hpp"

namespace tetfront::plan {
namespace {

// One sub-step end along a chain: on input segment `segment` at parameter t, with the metric
// length from the chain's start.
struct MetricSample {
  std::size_t segment;  // input segment index (from vertex `segment`)
  double t;
  double metric;
};

struct Chain {
  std::size_t first;  // corner vertex that starts the chain
  std::size_t length; // number of input segments in it
  std::vector<MetricSample> samples;
  std::size_t edges = 1;
  double metric() const { return samples.back().metric; }
};

double length(Vec2 a) { return std::sqrt(dot(a, a)); }

Chain measure_chain(const Ring& ring, std::size_t first, std::size_t segments, const PlanSpacing& spacing) {
  const std::size_t n = ring.points.size();
  Chain chain{first, segments, {}, 1};
  double metric = 0.0;
  for (std::size_t k = 0; k < segments; ++k) {
    const std::size_t s = (first + k) % n;
    const Vec2 p = ring.points[s], q = ring.points[(s + 1) % n];
    const double len = length(q - p);
    const double sp = checked_spacing(spacing, p), sq = checked_spacing(spacing, q);
    const double sm = checked_spacing(spacing, 0.5 * (p + q));
    const double steps = std::clamp(std::ceil(len / (0.25 * std::min({sp, sq, sm}))), 1.0, 1e5);
    const auto m = static_cast<std::size_t>(steps);
    if (k == 0) chain.samples.push_back({s, 0.0, 0.0});
    double previous = 1.0 / sp;
    for (std::size_t j = 1; j <= m; ++j) {
      const double t = static_cast<double>(j) / steps;
      const double inverse = j == m ? 1.0 / sq : 1.0 / checked_spacing(spacing, p + t * (q - p));
      metric += 0.5 * (previous + inverse) * len / steps;
      previous = inverse;
      chain.samples.push_back({s, t, metric});
    }
  }
  chain.edges = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(metric)));
  return chain;
}

// The point at metric position `target` (0 < target < chain metric) along the chain.
Vec2 point_at(const Ring& ring, const Chain& chain, double target, std::size_t& cursor) {
  const std::size_t n = ring.points.size();
  while (cursor + 1 < chain.samples.size() && chain.samples[cursor + 1].metric < target) ++cursor;
  const MetricSample& a = chain.samples[cursor];
  const MetricSample& b = chain.samples[std::min(cursor + 1, chain.samples.size() - 1)];
  const std::size_t s = b.segment;
  const double t0 = a.segment == s ? a.t : 0.0;
  const double span = b.metric - a.metric;
  const double f = span > 0.0 ? std::clamp((target - a.metric) / span, 0.0, 1.0) : 0.0;
  const double t = t0 + f * (b.t - t0);
  const Vec2 p = ring.points[s], q = ring.points[(s + 1) % n];
  return p + t * (q - p);
}

// The segments before and after vertex i carry different tags: a corner that always stays.
bool tag_changes_at(const Ring& ring, std::size_t i) {
  const std::size_t n = ring.points.size();
  return ring.segment_tags[(i + n - 1) % n] != ring.segment_tags[i];
}

// The turning angle at vertex i (angle between the incoming and outgoing directions), radians.
double turning_angle(const Ring& ring, std::size_t i) {
  const std::size_t n = ring.points.size();
  const Vec2 in = ring.points[i] - ring.points[(i + n - 1) % n];
  const Vec2 out = ring.points[(i + 1) % n] - ring.points[i];
  return std::atan2(std::fabs(cross(in, out)), dot(in, out));
}

// Drops the angle corners that lie closer than `gap_fraction` x the local spacing (along the
// ring) to a kept corner, the least sharp first: a shoreline traced from a raster turns at every
// cell, and two corners a few metres apart made a chain of one edge that short, whose wall strip
// (12 m high against 4 m) and plan triangles kept angles near 19 deg (the reservoir deck). The
// chain through a dropped corner follows the input polyline (its nodes lie on it), within
// gap_fraction x the spacing of the corner. Tag-change and forced corners (`fixed`) stay.
void merge_close_corners(const Ring& ring, const PlanSpacing& spacing, double gap_fraction,
                         const std::vector<bool>& fixed, std::vector<bool>& corner) {
  const std::size_t n = ring.points.size();
  std::vector<double> arc(n + 1, 0.0);  // arc length from vertex 0 to vertex i
  for (std::size_t i = 0; i < n; ++i) arc[i + 1] = arc[i] + length(ring.points[(i + 1) % n] - ring.points[i]);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (corner[i]) kept.push_back(i);
  if (kept.size() < 2 || !(gap_fraction > 0.0)) return;
  // A circular list of the corners in ring order.
  const std::size_t m = kept.size();
  std::vector<std::size_t> prev(m), next(m);
  for (std::size_t k = 0; k < m; ++k) prev[k] = (k + m - 1) % m, next[k] = (k + 1) % m;
  const auto gap = [&](std::size_t a, std::size_t b) {  // along the ring from corner a to corner b
    const double d = arc[kept[b]] - arc[kept[a]];
    return d > 0.0 ? d : d + arc[n];
  };
  std::vector<std::pair<double, std::size_t>> order;  // droppable corners, least sharp first
  for (std::size_t k = 0; k < m; ++k)
    if (!fixed[kept[k]]) order.emplace_back(turning_angle(ring, kept[k]), k);
  std::sort(order.begin(), order.end());
  std::size_t alive = m;
  for (const auto& [angle, k] : order) {
    if (alive < 2) break;
    const double reach = gap_fraction * checked_spacing(spacing, ring.points[kept[k]]);
    if (gap(prev[k], k) >= reach && gap(k, next[k]) >= reach) continue;
    corner[kept[k]] = false;
    next[prev[k]] = next[k];
    prev[next[k]] = prev[k];
    --alive;
  }
}

}  // namespace

double checked_spacing(const PlanSpacing& spacing, Vec2 x) {
  const double value = spacing(x);
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(location_in("spacing"), fmt::format("spacing {} at ({}, {})", value, x.x, x.y),
                     "the plan spacing must be a positive finite length everywhere in the domain");
  return value;
}

std::vector<bool> corner_vertices(const Ring& ring, double corner_angle_deg) {
  const std::size_t n = ring.points.size();
  const double threshold = corner_angle_deg * std::numbers::pi / 180.0;
  std::vector<bool> corner(n, false);
  for (std::size_t i = 0; i < n; ++i) corner[i] = tag_changes_at(ring, i) || turning_angle(ring, i) > threshold;
  return corner;
}

DiscreteRing discretize_ring(const Ring& ring, const PlanSpacing& spacing, const DiscretizeOptions& options,
                             const std::vector<bool>& forced) {
  const std::size_t n = ring.points.size();
  std::vector<bool> corner = corner_vertices(ring, options.corner_angle_deg);
  // Tag changes and forced vertices stay corners; angle corners too close together merge.
  std::vector<bool> fixed(n, false);
  for (std::size_t i = 0; i < n; ++i) fixed[i] = tag_changes_at(ring, i);
  for (std::size_t i = 0; i < forced.size() && i < n; ++i)
    if (forced[i]) corner[i] = fixed[i] = true;
  merge_close_corners(ring, spacing, options.min_corner_gap, fixed, corner);
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < n; ++i)
    if (corner[i]) corners.push_back(i);
  if (corners.empty()) corners.push_back(detail::lowest_vertex(ring.points));

  std::vector<Chain> chains;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t first = corners[c];
    const std::size_t next = corners[(c + 1) % corners.size()];
    const std::size_t segments = next > first ? next - first : next + n - first;
    chains.push_back(measure_chain(ring, first, segments, spacing));
  }
  // Too few edges (a tiny island): refine the chain whose edges are longest in the metric.
  std::size_t total = 0;
  for (const Chain& chain : chains) total += chain.edges;
  while (total < options.min_edges) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < chains.size(); ++c)
      if (chains[c].metric() / static_cast<double>(chains[c].edges) >
          chains[best].metric() / static_cast<double>(chains[best].edges))
        best = c;
    ++chains[best].edges;
    ++total;
  }

  DiscreteRing out;
  for (const Chain& chain : chains) {
    const Tag tag = ring.segment_tags[chain.first];  // one tag per chain: tag changes are corners
    out.points.push_back(ring.points[chain.first]);
    out.segment_tags.push_back(tag);
    out.input_vertex.push_back(chain.first);
    std::size_t cursor = 0;
    for (std::size_t k = 1; k < chain.edges; ++k) {
      const double target = chain.metric() * static_cast<double>(k) / static_cast<double>(chain.edges);
      out.points.push_back(point_at(ring, chain, target, cursor));
      out.segment_tags.push_back(tag);
      out.input_vertex.push_back(kNotAnInputVertex);
    }
  }
  return out;
}

}  // namespace tetfront::plan
