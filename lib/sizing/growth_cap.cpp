#include "sizing/growth_cap.hpp"

#include <algorithm>
#include <cmath>

namespace tetfront {

GrowthCap::GrowthCap(std::span<const SpacingNode> nodes, double growth)
    : nodes_(nodes.begin(), nodes.end()), growth_(growth) {
  if (nodes_.empty()) return;
  Box3 box;
  smallest_ = nodes_.front().spacing;
  std::vector<Vec3> positions;
  positions.reserve(nodes_.size());
  for (const SpacingNode& n : nodes_) {
    box.add(n.position);
    positions.push_back(n.position);
    smallest_ = std::min(smallest_, n.spacing);
  }
  // About one node per cell; a flat or thin box measured with every side at least 1% of its
  // diagonal.
  const Vec3 extent = box.hi - box.lo;
  const double diagonal = norm(extent);
  double volume = 1.0;
  for (int a = 0; a < 3; ++a) volume *= std::max(extent[a], 0.01 * diagonal);
  const double cell = std::cbrt(volume / static_cast<double>(nodes_.size()));
  layout_ = fit_grid(box, cell, nodes_.size() + 64);
  cells_ = bucket_points(layout_, positions);
}

double GrowthCap::apply(const Vec3& p, double value) {
  if (nodes_.empty() || !(value > smallest_)) return value;  // every term is >= s_min
  const double reach = (value - smallest_) / growth_ * (1.0 + 1e-9);
  layout_.for_each_cell_in_ball(p, reach, [&](std::size_t c) {
    for (std::uint32_t i : cells_.items(c)) {
      const SpacingNode& n = nodes_[i];
      value = std::min(value, n.spacing + growth_ * distance(p, n.position));
      ++terms_;
    }
  });
  return value;
}

}  // namespace tetfront
