// ClusterLattices: the nested lattices of lattice_layout.hpp around every clustering node,
// with an index that finds, in O(1 + nodes near p), the finest one containing a point.
//
// The index is a table over the cells of the global lattice (cells of the lattice's own
// per-axis intervals, so not a GridLayout's cubes): for each cell, the clustering nodes whose
// outermost level overlaps it (CellLists, geom/cell_lists.hpp: 4 bytes per global cell plus 4
// per entry). A query locates p's global cell (3 multiplications, clamped), then tests the levels
// of the cell's nodes finest first, stopping at the first one no finer than the best found.
// Ties between nodes (same interval): the node listed first in the deck. No allocation.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geom/cell_lists.hpp"
#include "sizing/lattice_layout.hpp"
#include "sizing/spacing_lattice.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront {

class ClusterLattices {
 public:
  ClusterLattices() = default;
  // The levels of every node of `clustering` inside `global` (values 0: fill them through
  // level()), each reaching `half_cells` intervals from its node, and with growth > 0 not more
  // than one interval past the node's reach (clustering_reach(s, growth, largest): `largest`
  // is the largest spacing the field can take).
  ClusterLattices(std::span<const SpacingNode> clustering, const LatticeLayout& global, std::size_t half_cells,
                  double growth = 0.0, double largest = HUGE_VAL);

  bool empty() const { return levels_.empty(); }
  std::size_t level_count() const { return levels_.size(); }
  std::size_t points() const;
  SpacingLattice& level(std::size_t i) { return levels_[i]; }
  const SpacingLattice& level(std::size_t i) const { return levels_[i]; }

  // The finest level whose (closed) box contains p, or nullptr when p is outside all levels.
  const SpacingLattice* finest_containing(const Vec3& p) const;

  // The smallest value finest_containing(p)->interpolate(p) can take at a point p of the closed
  // `box` that some level contains (HUGE_VAL when no level meets the box): the minimum over the
  // levels that meet it of SpacingLattice::minimum_over. O(nodes of the box's global cells x
  // their levels + the lattice points counted).
  double minimum_over(const Box3& box) const;

 private:
  std::size_t cell_of(const Vec3& p) const;
  std::size_t cell_axis(double coordinate, int axis) const;

  std::vector<SpacingLattice> levels_;       // grouped by node, finest first within a node
  std::vector<Box3> boxes_;                  // levels_[i]'s box
  std::vector<std::uint32_t> node_levels_;   // node n's levels: [node_levels_[n], node_levels_[n + 1])
  Vec3 origin_, inverse_;                    // global lattice origin and 1 / intervals
  std::array<std::size_t, 3> cells_{1, 1, 1};
  CellLists cell_nodes_;                     // global cell -> nodes
};

}  // namespace tetfront
