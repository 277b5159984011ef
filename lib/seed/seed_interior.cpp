#include "seed/seed_interior.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "seed/column_inside.hpp"
#include "seed/facet_grid.hpp"
#include "seed/point_grid.hpp"

namespace tetfront {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void check_options(const SeedOptions& o) {
  require_option(o.interval >= 0.0 && std::isfinite(o.interval), "seed", "interval", o.interval, "[0, inf)");
  require_option(o.jitter_fraction >= 0.0 && o.jitter_fraction <= 0.4, "seed", "jitter_fraction", o.jitter_fraction,
                 "[0, 0.4]");
  require_option(o.exclusion_fraction > 0.0 && o.exclusion_fraction <= 2.0, "seed", "exclusion_fraction",
                 o.exclusion_fraction, "(0, 2]");
  require_option(o.boundary_clearance >= 0.0 && o.boundary_clearance <= 2.0, "seed", "boundary_clearance",
                 o.boundary_clearance, "[0, 2]");
  require_option(o.max_interrogation_points >= 1.0, "seed", "max_interrogation_points", o.max_interrogation_points,
                 "[1, inf)");
}

// The interrogation lattice: n[a] points per axis at origin[a] + i delta, centred in the box.
struct InterrogationGrid {
  Vec3 origin;
  double delta = 0.0;
  std::size_t n[3] = {0, 0, 0};
  double coordinate(int axis, std::size_t i) const { return origin[axis] + static_cast<double>(i) * delta; }
  double total() const { return static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]); }
};

InterrogationGrid make_grid(const Box3& box, double delta) {
  InterrogationGrid g;
  g.delta = delta;
  for (int a = 0; a < 3; ++a) {
    const double extent = box.hi[a] - box.lo[a];
    g.n[a] = static_cast<std::size_t>(std::floor(extent / delta)) + 1;
    g.origin[a] = box.lo[a] + 0.5 * (extent - static_cast<double>(g.n[a] - 1) * delta);
  }
  return g;
}

// Inside runs [begin, end) of z indices for every column, CSR by column j * nx + i.
struct ColumnRuns {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> runs;  // flattened begin, end pairs
};

ColumnRuns classify_columns(const ColumnInsideTest& inside, const InterrogationGrid& g, std::size_t& inside_count) {
  ColumnRuns result;
  const std::size_t columns = g.n[0] * g.n[1];
  result.start.reserve(columns + 1);
  result.start.push_back(0);
  std::vector<double> z(g.n[2]);
  for (std::size_t k = 0; k < g.n[2]; ++k) z[k] = g.coordinate(2, k);
  std::vector<Side> side(g.n[2]);
  inside_count = 0;
  for (std::size_t j = 0; j < g.n[1]; ++j)
    for (std::size_t i = 0; i < g.n[0]; ++i) {
      inside.classify_column(g.coordinate(0, i), g.coordinate(1, j), z, side);
      for (std::size_t k = 0; k < g.n[2];) {
        if (side[k] != Side::Inside) { ++k; continue; }
        const std::size_t begin = k;
        while (k < g.n[2] && side[k] == Side::Inside) ++k;
        result.runs.push_back(static_cast<std::uint32_t>(begin));
        result.runs.push_back(static_cast<std::uint32_t>(k));
        inside_count += k - begin;
      }
      result.start.push_back(static_cast<std::uint32_t>(result.runs.size() / 2));
    }
  return result;
}

double percentile(const std::vector<double>& sorted, double fraction) {
  const auto at = static_cast<std::size_t>(std::floor(fraction * static_cast<double>(sorted.size() - 1) + 0.5));
  return sorted[at];
}

}  // namespace

SpacingRatioStats spacing_ratio_stats(const std::vector<Vec3>& surface_points, const std::vector<Vec3>& nodes,
                                      const std::vector<double>& target_spacing) {
  SpacingRatioStats stats;
  if (nodes.empty()) return stats;
  Box3 box;
  for (const Vec3& p : surface_points) box.add(p);
  for (const Vec3& p : nodes) box.add(p);
  double mean_spacing = 0.0;
  for (double s : target_spacing) mean_spacing += s / static_cast<double>(target_spacing.size());
  // Cells a little larger than the typical nearest distance (~ the spacing): the ring search
  // then stops after the first ring of 27 cells.
  PointGrid grid(box, 1.25 * mean_spacing, 4 * (surface_points.size() + nodes.size()) + 64);
  for (const Vec3& p : surface_points) grid.insert(p);
  const Index first_node = static_cast<Index>(grid.size());
  for (const Vec3& p : nodes) grid.insert(p);
  std::vector<double> ratio(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    double d2 = HUGE_VAL;
    const Index nearest = grid.nearest(nodes[i], first_node + static_cast<Index>(i), d2);
    ratio[i] = nearest == kNoIndex ? HUGE_VAL : std::sqrt(d2) / target_spacing[i];
  }
  std::sort(ratio.begin(), ratio.end());
  stats.min = ratio.front();
  stats.p5 = percentile(ratio, 0.05);
  stats.median = percentile(ratio, 0.5);
  stats.p95 = percentile(ratio, 0.95);
  stats.max = ratio.back();
  return stats;
}

namespace {

// A deterministic pseudo-random number in [-1, 1) from a key (splitmix64).
double unit_noise(std::uint64_t key) {
  key += 0x9E3779B97F4A7C15ull;
  key = (key ^ (key >> 30)) * 0xBF58476D1CE4E5B9ull;
  key = (key ^ (key >> 27)) * 0x94D049BB133111EBull;
  key ^= key >> 31;
  return static_cast<double>(key >> 11) * 0x1.0p-52 - 1.0;
}

// Moves a lattice point by up to jitter_fraction * delta per axis, from the point's lattice index
// and the run's seed: the nodes keep the spacing but lose the lattice's exact coplanar and
// cospherical configurations, which would otherwise send most predicate calls of the front to
// their slow exact path and leave it ties to break.
Vec3 jittered(const Vec3& p, std::uint64_t lattice_index, const SeedOptions& options, double delta) {
  if (options.jitter_fraction <= 0.0) return p;
  const double amplitude = options.jitter_fraction * delta;
  const std::uint64_t key = lattice_index * 3 + (options.random_seed << 40);
  return {p.x + amplitude * unit_noise(key), p.y + amplitude * unit_noise(key + 1), p.z + amplitude * unit_noise(key + 2)};
}

}  // namespace

SeedResult seed_interior(const SurfaceMesh& surface, const SizingField& field, const SeedOptions& options,
                         StageReport& report) {
  check_options(options);
  SeedResult result;
  Box3 box;
  for (const TriangleIds& t : surface.triangles)
    for (Index v : t) box.add(surface.points[v]);
  if (box.empty()) {
    report.note("seed: the surface has no facets; no interior nodes");
    return result;
  }

  // Interval: delta = s_min / 3 unless given; enlarged if the grid would be too large.
  double delta = options.interval > 0.0 ? options.interval : field.minimum() / 3.0;
  InterrogationGrid grid = make_grid(box, delta);
  if (grid.total() > options.max_interrogation_points) {
    const double given = delta;
    while (grid.total() > options.max_interrogation_points) grid = make_grid(box, delta *= 1.1);
    report.note(fmt::format("seed: interrogation interval enlarged from {:.6g} to {:.6g} m to keep the grid under "
                            "{:.3g} points",
                            given, delta, options.max_interrogation_points));
  }
  result.interval = delta;
  result.interrogation_points = static_cast<std::size_t>(grid.total());

  // Pass 1: the inside test, one exact column at a time.
  auto start = Clock::now();
  const ColumnInsideTest inside(surface);
  const ColumnRuns runs = classify_columns(inside, grid, result.inside_points);
  const double inside_seconds = seconds_since(start);

  // Pass 2: the sweep, bottom plane first.
  start = Clock::now();
  const double alpha = options.exclusion_fraction;
  const double typical = std::sqrt(field.minimum() * field.maximum());
  PointGrid points(box, alpha * typical, 2 * result.inside_points + surface.points.size() + 64);
  for (const Vec3& p : surface.points) points.insert(p);
  const double clearance = options.boundary_clearance;
  const FacetGrid facets(surface, std::max(clearance, 0.25) * typical, 4 * surface.size() + 64);
  const std::size_t columns = grid.n[0] * grid.n[1];
  std::vector<std::uint32_t> cursor(runs.start.begin(), runs.start.end() - 1);  // next run per column
  const std::size_t progress_every = std::max<std::size_t>(1, grid.n[2] / 100);
  Index witness = kNoIndex;  // the point that excluded the previous lattice point, tried first
  const double floor_radius2 = (alpha * field.minimum()) * (alpha * field.minimum());
  for (std::size_t k = 0; k < grid.n[2]; ++k) {
    const double z = grid.coordinate(2, k);
    for (std::size_t c = 0; c < columns; ++c) {
      // Advance this column's run cursor past runs that end at or below k.
      std::uint32_t& r = cursor[c];
      while (r < runs.start[c + 1] && runs.runs[2 * r + 1] <= k) ++r;
      if (r == runs.start[c + 1] || runs.runs[2 * r] > k) continue;
      const Vec3 p{grid.coordinate(0, c % grid.n[0]), grid.coordinate(1, c / grid.n[0]), z};
      // The spacing is at least field.minimum(): a witness closer than alpha times that excludes
      // p whatever its spacing, and spares the field's interpolation (the sweep's largest cost).
      if (witness != kNoIndex && squared_distance(points.point(witness), p) < floor_radius2) continue;
      const double s = field.spacing_at(p);
      if (points.any_within(p, alpha * s, witness)) continue;
      if (clearance > 0.0 && facets.any_facet_within(p, clearance * s)) continue;
      const Vec3 node = jittered(p, k * columns + c, options, delta);
      points.insert(node);
      result.nodes.push_back(node);
      result.target_spacing.push_back(s);
    }
    if (k % progress_every == 0) report.report_progress(static_cast<double>(k + 1) / static_cast<double>(grid.n[2]));
  }
  const double sweep_seconds = seconds_since(start);

  start = Clock::now();
  result.ratio = spacing_ratio_stats(surface.points, result.nodes, result.target_spacing);
  const double statistics_seconds = seconds_since(start);

  double s_min = HUGE_VAL, s_max = 0.0, s_sum = 0.0;
  for (double s : result.target_spacing) s_min = std::min(s_min, s), s_max = std::max(s_max, s), s_sum += s;
  const bool any = !result.nodes.empty();
  report.add("interval", delta);
  report.add("interrogation points", static_cast<double>(result.interrogation_points));
  report.add("inside points", static_cast<double>(result.inside_points));
  report.add("interior nodes", static_cast<double>(result.nodes.size()));
  report.add("target spacing min", any ? s_min : 0.0);
  report.add("target spacing mean", any ? s_sum / static_cast<double>(result.nodes.size()) : 0.0);
  report.add("target spacing max", any ? s_max : 0.0);
  report.add("nn ratio min", result.ratio.min);
  report.add("nn ratio p5", result.ratio.p5);
  report.add("nn ratio median", result.ratio.median);
  report.add("nn ratio p95", result.ratio.p95);
  report.add("interpolation fallbacks", static_cast<double>(field.stats().fallbacks));
  report.add("inside test seconds", inside_seconds);
  report.add("sweep seconds", sweep_seconds);
  report.add("statistics seconds", statistics_seconds);
  if (!any) report.note("seed: no interior node (the domain is thinner than the clearance, or the spacing is coarse)");
  return result;
}

}  // namespace tetfront
