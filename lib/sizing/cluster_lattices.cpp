#include "sizing/cluster_lattices.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tetfront {

ClusterLattices::ClusterLattices(std::span<const SpacingNode> clustering, const LatticeLayout& global,
                                 std::size_t half_cells, double growth, double largest)
    : origin_(global.origin),
      inverse_{1.0 / global.intervals.x, 1.0 / global.intervals.y, 1.0 / global.intervals.z} {
  for (int a = 0; a < 3; ++a) cells_[a] = std::max<std::size_t>(global.counts[a], 2) - 1;
  node_levels_.push_back(0);
  for (const SpacingNode& node : clustering) {
    const double reach = clustering_reach(node.spacing, growth, largest);
    for (const LatticeLayout& layout : cluster_lattice_layouts(node, global, half_cells, 16, reach)) {
      levels_.emplace_back(layout.origin, layout.counts, layout.intervals);
      Box3 box;
      box.add(layout.origin);
      box.add(layout.far_corner());
      boxes_.push_back(box);
    }
    node_levels_.push_back(static_cast<std::uint32_t>(levels_.size()));
  }
  if (levels_.empty()) return;

  // The nodes per global cell (the outermost level of each node).
  cell_nodes_ = CellLists(cells_[0] * cells_[1] * cells_[2], clustering.size(), [&](std::size_t node, auto&& emit) {
    const std::uint32_t first = node_levels_[node], last = node_levels_[node + 1];
    if (first == last) return;
    const Box3& outer = boxes_[last - 1];
    std::array<std::size_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) lo[a] = cell_axis(outer.lo[a], a), hi[a] = cell_axis(outer.hi[a], a);
    for (std::size_t k = lo[2]; k <= hi[2]; ++k)
      for (std::size_t j = lo[1]; j <= hi[1]; ++j)
        for (std::size_t i = lo[0]; i <= hi[0]; ++i) emit((k * cells_[1] + j) * cells_[0] + i);
  });
}

std::size_t ClusterLattices::points() const {
  std::size_t total = 0;
  for (const SpacingLattice& l : levels_) total += l.size();
  return total;
}

std::size_t ClusterLattices::cell_axis(double coordinate, int axis) const {
  const double u = std::floor((coordinate - origin_[axis]) * inverse_[axis]);
  return static_cast<std::size_t>(std::clamp(u, 0.0, static_cast<double>(cells_[axis] - 1)));
}

std::size_t ClusterLattices::cell_of(const Vec3& p) const {
  return (cell_axis(p.z, 2) * cells_[1] + cell_axis(p.y, 1)) * cells_[0] + cell_axis(p.x, 0);
}

const SpacingLattice* ClusterLattices::finest_containing(const Vec3& p) const {
  if (levels_.empty()) return nullptr;
  const std::size_t cell = cell_of(p);
  const SpacingLattice* best = nullptr;
  double best_interval = HUGE_VAL;
  for (const std::uint32_t node : cell_nodes_.items(cell)) {
    for (std::uint32_t l = node_levels_[node]; l < node_levels_[node + 1]; ++l) {
      const double interval = levels_[l].interval();
      if (interval >= best_interval) break;  // this and the node's coarser levels: no finer
      const Box3& b = boxes_[l];
      if (p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z) {
        best = &levels_[l];
        best_interval = interval;
        break;
      }
    }
  }
  return best;
}

double ClusterLattices::minimum_over(const Box3& box) const {
  double minimum = HUGE_VAL;
  if (levels_.empty()) return minimum;
  // cell_axis() is monotone: a point of the box lies in one of these global cells, whose nodes
  // are the only ones finest_containing() can choose from.
  std::array<std::size_t, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) lo[a] = cell_axis(box.lo[a], a), hi[a] = cell_axis(box.hi[a], a);
  for (std::size_t k = lo[2]; k <= hi[2]; ++k)
    for (std::size_t j = lo[1]; j <= hi[1]; ++j)
      for (std::size_t i = lo[0]; i <= hi[0]; ++i)
        for (const std::uint32_t node : cell_nodes_.items((k * cells_[1] + j) * cells_[0] + i))
          for (std::uint32_t l = node_levels_[node]; l < node_levels_[node + 1]; ++l) {
            const Box3& b = boxes_[l];
            if (!b.overlaps(box)) continue;
            const Box3 common{{std::max(b.lo.x, box.lo.x), std::max(b.lo.y, box.lo.y), std::max(b.lo.z, box.lo.z)},
                              {std::min(b.hi.x, box.hi.x), std::min(b.hi.y, box.hi.y), std::min(b.hi.z, box.hi.z)}};
            minimum = std::min(minimum, levels_[l].minimum_over(common));
          }
  return minimum;
}

}  // namespace tetfront
