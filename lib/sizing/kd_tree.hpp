// PointKdTree: k-nearest-neighbour queries over a fixed point set.
//
// A balanced implicit kd-tree: the points are permuted so that every subrange [lo, hi) has its
// median at lo + (hi - lo) / 2, split on the subrange's widest axis; ranges of at most
// kLeafSize points are scanned. Build O(N log N), query O(log N + k) expected for well spread
// points, memory 32 bytes per point. Results are exact (squared distances in double) and ties
// are broken by the smaller id, so the answer does not depend on the build's permutation.
#pragma once

#include <cstddef>
#include <vector>

#include "geom/vec3.hpp"
#include "mesh/ids.hpp"

namespace tetfront {

class PointKdTree {
 public:
  struct Neighbour {
    Index id = kNoIndex;          // index into the constructor's point list
    double squared_distance = 0;  // |q - point|^2
  };

  PointKdTree() = default;
  explicit PointKdTree(std::vector<Vec3> points);

  std::size_t size() const { return points_.size(); }
  const Vec3& point(Index id) const { return points_[id]; }

  // The min(k, size()) points nearest to q, nearest first, equal distances by smaller id.
  // `out` is overwritten (passed in so that a caller's loop reuses its storage).
  void nearest(const Vec3& q, std::size_t k, std::vector<Neighbour>& out) const;

 private:
  static constexpr std::size_t kLeafSize = 8;

  void build(std::size_t lo, std::size_t hi);
  void search(const Vec3& q, std::size_t lo, std::size_t hi, std::size_t k,
              std::vector<Neighbour>& best) const;

  std::vector<Vec3> points_;        // in the caller's order
  std::vector<Index> order_;        // tree order -> caller's id
  std::vector<Vec3> sorted_;        // points_ in tree order (cache-friendly scans)
  std::vector<unsigned char> axis_; // split axis of the subrange whose median is at i
};

}  // namespace tetfront
