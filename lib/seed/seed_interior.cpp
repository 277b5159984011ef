#include "seed/seed_interior.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <span>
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
  require_option(o.max_level >= 0 && o.max_level <= kMaxLevel, "seed", "max_level", o.max_level, "[0, 16]");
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

// Fine lattice points per spacing: the paper's delta = s_min / 3.
constexpr double kPointsPerSpacing = 3.0;
// A block's interval is at most a sixth of its spacing, one level finer than the paper's third:
// the sweep puts a node at the first lattice point past 0.95 s, and an interval of s / 3 thinned
// the nodes of graded decks by up to a fifth (mean radius ratio down 0.3-1 %; at s / 6, 0.2 %).
constexpr double kBlockPointsPerSpacing = 6.0;
// Blocks are at least 2^4 fine cells on a side: even a uniform field then needs one level byte
// per 4096 fine points, not one per point.
constexpr int kMinBlockShift = 4;

// The level of a block proven outside the surface: it visits no point.
constexpr std::uint8_t kOutside = 0xFF;

// The number of multiples of 2^level in [lo, hi).
std::size_t multiples_in(std::size_t lo, std::size_t hi, int level) {
  if (hi <= lo) return 0;
  const std::size_t step = std::size_t{1} << level;
  return (hi + step - 1) / step - (lo + step - 1) / step;
}

// The largest level L <= max_level whose interval delta 2^L serves the spacing `bound`.
int level_for(double bound, double delta, int max_level) {
  int level = 0;
  while (level < max_level && std::ldexp(delta, level + 1) * kBlockPointsPerSpacing <= bound) ++level;
  return level;
}

// The adaptive interrogation lattice: the fine grid cut into blocks of 2^shift fine cells per
// axis (the last block of an axis cut short), each with a level L <= shift: the block visits
// the fine points it owns whose three indices are multiples of 2^L, or none (kOutside). A block
// starts at a multiple of 2^shift, so a coarse block's points are points of its finer
// neighbours' lattices and the borders need no stitching.
struct AdaptiveLattice {
  InterrogationGrid grid;
  int shift = kMinBlockShift;
  std::size_t blocks[3] = {0, 0, 0};
  std::vector<std::uint8_t> level;  // by block, (bk * blocks[1] + bj) * blocks[0] + bi
  double visited = 0.0;             // points visited, over all blocks
  int coarsest = 0;                 // the largest level of any block

  std::size_t block(std::size_t bi, std::size_t bj, std::size_t bk) const {
    return (bk * blocks[1] + bj) * blocks[0] + bi;
  }
  std::size_t first(std::size_t b) const { return b << shift; }  // the block's first fine index
  std::size_t end(int axis, std::size_t b) const { return std::min((b + 1) << shift, grid.n[axis]); }
  double total_blocks() const {
    return static_cast<double>(blocks[0]) * static_cast<double>(blocks[1]) * static_cast<double>(blocks[2]);
  }
};

// Every block's level from the field's lower bound over the block's points; `max_level` 0
// gives the full fine lattice without querying the field. The blocks of a block column that no
// facet's projection meets are outside (kOutside): land beside a coastal domain, most of the
// box.
AdaptiveLattice make_lattice(const Box3& box, double delta, const SizingField& field, const ColumnInsideTest& inside,
                             int max_level) {
  AdaptiveLattice lattice;
  lattice.grid = make_grid(box, delta);
  const InterrogationGrid& g = lattice.grid;
  max_level = level_for(field.maximum(), delta, max_level);
  lattice.shift = std::max(max_level, kMinBlockShift);
  for (int a = 0; a < 3; ++a) lattice.blocks[a] = ((g.n[a] - 1) >> lattice.shift) + 1;
  lattice.level.assign(static_cast<std::size_t>(lattice.total_blocks()), 0);
  for (std::size_t bj = 0; bj < lattice.blocks[1]; ++bj)
    for (std::size_t bi = 0; bi < lattice.blocks[0]; ++bi) {
      // The block column's points, and whether any of its columns crosses the surface.
      Box3 points;
      points.lo = {g.coordinate(0, lattice.first(bi)), g.coordinate(1, lattice.first(bj)), g.coordinate(2, 0)};
      points.hi = {g.coordinate(0, lattice.end(0, bi) - 1), g.coordinate(1, lattice.end(1, bj) - 1),
                   g.coordinate(2, g.n[2] - 1)};
      const bool crossed = inside.may_cross(points.lo.x, points.lo.y, points.hi.x, points.hi.y);
      for (std::size_t bk = 0; bk < lattice.blocks[2]; ++bk) {
        std::uint8_t& level = lattice.level[lattice.block(bi, bj, bk)];
        if (!crossed) { level = kOutside; continue; }
        points.lo.z = g.coordinate(2, lattice.first(bk));
        points.hi.z = g.coordinate(2, lattice.end(2, bk) - 1);
        if (max_level > 0) level = static_cast<std::uint8_t>(level_for(field.minimum_over(points), delta, max_level));
        lattice.coarsest = std::max<int>(lattice.coarsest, level);
        const std::size_t b[3] = {bi, bj, bk};
        double count = 1.0;
        for (int a = 0; a < 3; ++a)
          count *= static_cast<double>(multiples_in(lattice.first(b[a]), lattice.end(a, b[a]), level));
        lattice.visited += count;
      }
    }
  return lattice;
}

// The grid columns some block visits, numbered block column by block column: in block column
// (bi, bj), whose finest block has level L, the columns (i, j) with i and j multiples of 2^L.
struct ColumnSlots {
  std::vector<std::uint8_t> level;  // per block column bj * blocks[0] + bi (kOutside: no slot)
  std::vector<std::size_t> first;   // per block column: its first slot (one more entry: the total)
  std::vector<std::size_t> per_row; // per block column: its slots per row of columns

  explicit ColumnSlots(const AdaptiveLattice& lattice) {
    const std::size_t count = lattice.blocks[0] * lattice.blocks[1];
    level.assign(count, kOutside);  // then the min over the block column's blocks
    per_row.resize(count);
    first.assign(1, 0);
    for (std::size_t bj = 0; bj < lattice.blocks[1]; ++bj)
      for (std::size_t bi = 0; bi < lattice.blocks[0]; ++bi) {
        const std::size_t c = bj * lattice.blocks[0] + bi;
        for (std::size_t bk = 0; bk < lattice.blocks[2]; ++bk)
          level[c] = std::min(level[c], lattice.level[lattice.block(bi, bj, bk)]);
        per_row[c] = level[c] == kOutside ? 0 : multiples_in(lattice.first(bi), lattice.end(0, bi), level[c]);
        const std::size_t rows = level[c] == kOutside ? 0 : multiples_in(lattice.first(bj), lattice.end(1, bj), level[c]);
        first.push_back(first.back() + per_row[c] * rows);
      }
  }
  std::size_t size() const { return first.back(); }
  // The slot of the first column of row j (a multiple of 2^level) in block column c.
  std::size_t row_start(std::size_t c, std::size_t j_in_block) const {
    return first[c] + (j_in_block >> level[c]) * per_row[c];
  }
};

// Inside runs [begin, end) of fine z indices for every column slot, CSR by slot. A column is
// classified only at the heights its block column's finest level visits.
struct ColumnRuns {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> runs;  // flattened begin, end pairs
};

// The points of column (i, j)'s runs that its blocks visit.
std::size_t visited_inside(const AdaptiveLattice& lattice, std::size_t i, std::size_t j,
                           std::span<const std::uint32_t> runs) {
  std::size_t count = 0;
  for (std::size_t bk = 0; bk < lattice.blocks[2]; ++bk) {
    const int level = lattice.level[lattice.block(i >> lattice.shift, j >> lattice.shift, bk)];
    if (level == kOutside || ((i | j) & ((std::size_t{1} << level) - 1)) != 0) continue;
    const std::size_t lo = lattice.first(bk), hi = lattice.end(2, bk);
    for (std::size_t r = 0; r < runs.size(); r += 2)
      count += multiples_in(std::max<std::size_t>(runs[r], lo), std::min<std::size_t>(runs[r + 1], hi), level);
  }
  return count;
}

ColumnRuns classify_columns(const ColumnInsideTest& inside, const AdaptiveLattice& lattice, const ColumnSlots& slots,
                            std::size_t& inside_count) {
  const InterrogationGrid& g = lattice.grid;
  ColumnRuns result;
  result.start.reserve(slots.size() + 1);
  result.start.push_back(0);
  std::vector<double> z;
  std::vector<Side> side;
  inside_count = 0;
  for (std::size_t bj = 0; bj < lattice.blocks[1]; ++bj)
    for (std::size_t bi = 0; bi < lattice.blocks[0]; ++bi) {
      const int level = slots.level[bj * lattice.blocks[0] + bi];
      if (level == kOutside) continue;
      const std::size_t step = std::size_t{1} << level;
      z.clear();
      for (std::size_t k = 0; k < g.n[2]; k += step) z.push_back(g.coordinate(2, k));
      side.resize(z.size());
      for (std::size_t j = lattice.first(bj); j < lattice.end(1, bj); j += step)
        for (std::size_t i = lattice.first(bi); i < lattice.end(0, bi); i += step) {
          inside.classify_column(g.coordinate(0, i), g.coordinate(1, j), z, side);
          const std::size_t first_run = result.runs.size();
          for (std::size_t m = 0; m < z.size();) {
            if (side[m] != Side::Inside) { ++m; continue; }
            const std::size_t begin = m;
            while (m < z.size() && side[m] == Side::Inside) ++m;
            // Back to fine indices: the column is only ever asked at multiples of `step`.
            result.runs.push_back(static_cast<std::uint32_t>(begin * step));
            result.runs.push_back(static_cast<std::uint32_t>((m - 1) * step + 1));
          }
          inside_count += visited_inside(lattice, i, j, std::span(result.runs).subspan(first_run));
          result.start.push_back(static_cast<std::uint32_t>(result.runs.size() / 2));
        }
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

  // Interval: delta = s_min / 3 unless given; enlarged if the lattice would visit too many points.
  double delta = options.interval > 0.0 ? options.interval : field.minimum() / kPointsPerSpacing;
  auto start = Clock::now();
  const ColumnInsideTest inside(surface);
  AdaptiveLattice lattice = make_lattice(box, delta, field, inside, options.max_level);
  if (lattice.visited > options.max_interrogation_points) {
    const double given = delta;
    while (lattice.visited > options.max_interrogation_points)
      lattice = make_lattice(box, delta *= 1.1, field, inside, options.max_level);
    report.note(fmt::format("seed: interrogation interval enlarged from {:.6g} to {:.6g} m to keep the grid under "
                            "{:.3g} points",
                            given, delta, options.max_interrogation_points));
  }
  const InterrogationGrid& grid = lattice.grid;
  result.interval = delta;
  result.coarsest_interval = std::ldexp(delta, lattice.coarsest);
  result.interrogation_points = static_cast<std::size_t>(lattice.visited);

  const double level_seconds = seconds_since(start);

  // Pass 1: the inside test, one exact column at a time, only the columns some block visits.
  start = Clock::now();
  const ColumnSlots slots(lattice);
  const ColumnRuns runs = classify_columns(inside, lattice, slots, result.inside_points);
  const double inside_seconds = seconds_since(start);

  // Pass 2: the sweep, bottom plane first; within a row, block by block at each block's stride.
  start = Clock::now();
  const double alpha = options.exclusion_fraction;
  const double typical = std::sqrt(field.minimum() * field.maximum());
  PointGrid points(box, alpha * typical, 2 * result.inside_points + surface.points.size() + 64);
  for (const Vec3& p : surface.points) points.insert(p);
  const double clearance = options.boundary_clearance;
  const FacetGrid facets(surface, std::max(clearance, 0.25) * typical, 4 * surface.size() + 64);
  const std::size_t columns = grid.n[0] * grid.n[1];
  std::vector<std::uint32_t> cursor(runs.start.begin(), runs.start.end() - 1);  // next run per slot
  const std::size_t progress_every = std::max<std::size_t>(1, grid.n[2] / 100);
  Index witness = kNoIndex;  // the point that excluded the previous lattice point, tried first
  const double floor_radius2 = (alpha * field.minimum()) * (alpha * field.minimum());
  // Lattice point (i, j, k), whose column has slot `slot`.
  auto visit = [&](std::size_t i, std::size_t j, std::size_t k, std::size_t slot) {
    // Advance this column's run cursor past runs that end at or below k.
    std::uint32_t& r = cursor[slot];
    while (r < runs.start[slot + 1] && runs.runs[2 * r + 1] <= k) ++r;
    if (r == runs.start[slot + 1] || runs.runs[2 * r] > k) return;
    const Vec3 p{grid.coordinate(0, i), grid.coordinate(1, j), grid.coordinate(2, k)};
    // The spacing is at least field.minimum(): a witness closer than alpha times that excludes
    // p whatever its spacing, and spares the field's interpolation (the sweep's largest cost).
    if (witness != kNoIndex && squared_distance(points.point(witness), p) < floor_radius2) return;
    const double s = field.spacing_at(p);
    if (points.any_within(p, alpha * s, witness)) return;
    if (clearance > 0.0 && facets.any_facet_within(p, clearance * s)) return;
    // The fine lattice's index: a node keeps its jitter whatever the level of its block.
    const Vec3 node = jittered(p, k * columns + j * grid.n[0] + i, options, delta);
    points.insert(node);
    result.nodes.push_back(node);
    result.target_spacing.push_back(s);
  };
  for (std::size_t k = 0; k < grid.n[2]; ++k) {
    const std::size_t bk = k >> lattice.shift;
    for (std::size_t j = 0; j < grid.n[1]; ++j) {
      const std::size_t bj = j >> lattice.shift;
      for (std::size_t bi = 0; bi < lattice.blocks[0]; ++bi) {
        const int level = lattice.level[lattice.block(bi, bj, bk)];
        if (level == kOutside || ((j | k) & ((std::size_t{1} << level) - 1)) != 0) continue;  // not on its planes
        const std::size_t c = bj * lattice.blocks[0] + bi;
        const std::size_t row = slots.row_start(c, j - lattice.first(bj)), i0 = lattice.first(bi);
        for (std::size_t i = i0; i < lattice.end(0, bi); i += std::size_t{1} << level)
          visit(i, j, k, row + ((i - i0) >> slots.level[c]));
      }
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
  report.add("coarsest interval", result.coarsest_interval);
  report.add("fine lattice points", grid.total());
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
  report.add("level seconds", level_seconds);
  report.add("inside test seconds", inside_seconds);
  report.add("sweep seconds", sweep_seconds);
  report.add("statistics seconds", statistics_seconds);
  if (!any) report.note("seed: no interior node (the domain is thinner than the clearance, or the spacing is coarse)");
  return result;
}

}  // namespace tetfront
