#include "sizing/lattice_layout.hpp"

#include <algorithm>
#include <cmath>

namespace tetfront {

namespace {

constexpr double kAutoIntervalPerMedianSpacing = 2.0;
constexpr double kAutoMinIntervalsOnLongestSide = 16.0;
constexpr std::size_t kMinCellsPerAxis = 4;

LatticeLayout layout_for(const Box3& box, double h, bool exact_fit, std::size_t min_cells) {
  LatticeLayout layout;
  layout.origin = box.lo;
  for (int a = 0; a < 3; ++a) {
    const double extent = box.hi[a] - box.lo[a];
    if (!(extent > 0.0)) {
      layout.counts[a] = 1;
      layout.intervals[a] = h;
      continue;
    }
    const auto natural = static_cast<std::size_t>(std::ceil(extent / h));
    const std::size_t cells = std::max(natural, min_cells);
    layout.counts[a] = cells + 1;
    layout.intervals[a] = exact_fit || cells > natural ? extent / static_cast<double>(cells) : h;
  }
  return layout;
}

}  // namespace

LatticeLayout global_lattice_layout(const Box3& box, double requested_interval, double median_spacing,
                                    std::size_t max_points) {
  const Vec3 extent = box.hi - box.lo;
  const double longest = std::max(extent.x, std::max(extent.y, extent.z));
  const bool automatic = requested_interval <= 0.0;
  double h = requested_interval;
  if (automatic) {
    h = kAutoIntervalPerMedianSpacing * median_spacing;
    if (longest > 0.0) h = std::min(h, longest / kAutoMinIntervalsOnLongestSide);
  }
  // With a tiny cap the per-axis minimum could not be met: then one cell is the minimum.
  const std::size_t min_cells = max_points >= (kMinCellsPerAxis + 1) * (kMinCellsPerAxis + 1) * (kMinCellsPerAxis + 1)
                                    ? kMinCellsPerAxis
                                    : 1;
  LatticeLayout layout = layout_for(box, h, automatic, min_cells);
  while (layout.points() > max_points) {
    h *= 1.1;
    layout = layout_for(box, h, automatic, min_cells);
    layout.enlarged = true;
  }
  return layout;
}

std::vector<LatticeLayout> cluster_lattice_layouts(const SpacingNode& node, const LatticeLayout& global,
                                                   std::size_t half_cells, std::size_t max_levels, double reach) {
  std::vector<LatticeLayout> levels;
  const double coarse = std::max(global.intervals.x, std::max(global.intervals.y, global.intervals.z));
  const Vec3 lo = global.origin, hi = global.far_corner();
  const double most = static_cast<double>(half_cells);
  double interval = node.spacing;
  bool covered = false;  // the last level holds the whole reach: coarser ones would never answer
  for (std::size_t level = 0; level < max_levels && interval < coarse && !covered; ++level, interval *= 2.0) {
    LatticeLayout layout;
    covered = true;
    for (int a = 0; a < 3; ++a) {
      const double step = std::min(interval, global.intervals[a]);
      const double c = node.position[a];
      // Whole intervals from c, at most half_cells each way and at least one past the reach,
      // enough to cover [lo, hi] ∩ that.
      const double to_reach = std::isfinite(reach) ? std::max(1.0, std::ceil(reach / step)) : HUGE_VAL;
      if (to_reach > most) covered = false;
      const double cells = std::min(most, to_reach);
      const double first = -std::min(cells, std::max(0.0, std::ceil((c - lo[a]) / step)));
      const double last = std::min(cells, std::max(0.0, std::ceil((hi[a] - c) / step)));
      layout.origin[a] = c + first * step;
      layout.counts[a] = static_cast<std::size_t>(last - first) + 1;
      layout.intervals[a] = step;
    }
    levels.push_back(layout);
  }
  return levels;
}

double clustering_reach(double spacing, double growth, double largest) {
  if (!(growth > 0.0)) return HUGE_VAL;
  return std::max(0.0, largest - spacing) / growth * (1.0 + 1e-9);
}

}  // namespace tetfront
