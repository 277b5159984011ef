// GrowthCap: the clustering_growth bound of the size stage, min(v, s_c + g |p - c|) over the
// clustering nodes c (spacing s_c), at a lattice point p whose interpolated value is v.
//
// Only a node with s_c + g |p - c| < v lowers v, and such a node lies within (v - s_min) / g of
// p (s_min: the smallest clustering spacing). The nodes sit in a uniform grid of about one node
// per cell (geom/cell_lists.hpp); apply() evaluates the nodes of the cells that meet that ball
// (its radius widened by 1e-9 relative, far beyond the rounding of the terms and of the cell
// test), so a point costs O(nodes near it) instead of O(nodes), and the result is the min over
// all nodes exactly (min is exact, and every node left out has a term >= v). terms() counts the
// node terms evaluated (the size stage's figure "growth terms").
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "geom/cell_lists.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront {

class GrowthCap {
 public:
  // growth > 0.
  GrowthCap(std::span<const SpacingNode> nodes, double growth);

  double apply(const Vec3& p, double value);
  std::size_t terms() const { return terms_; }

 private:
  std::vector<SpacingNode> nodes_;
  double growth_;
  double smallest_ = 0.0;  // s_min
  GridLayout layout_;
  CellLists cells_;
  std::size_t terms_ = 0;
};

}  // namespace tetfront
