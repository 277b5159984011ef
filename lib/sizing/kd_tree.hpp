// PointKdTree: k-nearest-neighbour queries over a fixed point set.
//
// A balanced implicit kd-tree: the points are permuted so that every subrange [lo, hi) has its
// median at lo + (hi - lo) / 2, split on the subrange's widest axis; ranges of at most
// kLeafSize points are scanned. Build O(N log N), query O(log N + k) expected for well spread
// points, memory ~90 bytes per point. Results are exact (squared distances in double) and ties
// are broken by the smaller id, so the answer does not depend on the build's permutation.
//
// Each subrange, leaves included, also keeps its points' tight bounding box (48 bytes), which
// both searches use to skip subtrees: with points on a closed surface and q deep inside, the
// splitting cells contain q's whole neighbourhood while the tight boxes stay near the surface.
// nearest() is depth-first, near side first, with a bounded max-heap of the k best (O(log k)
// per insertion), pruned by the splitting plane and by the box.
//
// nearest_if() is a best-first traversal (subtrees in order of their box distance) returning
// the nearest point that passes a test, skipping subtrees whose box a caller-supplied test
// rules out: the "nearest node satisfying a relation" queries of the paper's section 3.2,
// over all nodes rather than a fixed candidate list. Its cost grows with the number of points
// that are nearer than the answer but fail the test, and with the boxes straddling the
// region's boundary.
//
// Why a tree and not the uniform grid (geom/grid_layout.hpp): the sizing nodes are few and
// unevenly spread (clustering nodes, refinement regions, a surface's points), so no one cell
// side fits, and the enclosing-node queries need the nearest node that passes a test however
// far it is, which a grid can only answer ring by ring over empty cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <queue>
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

  // What nearest_if() did, summed over the calls given the same counters (a caller's stats).
  struct SearchCounters {
    std::size_t searches = 0;   // calls
    std::size_t steps = 0;      // points and boxes examined (what the budget counts)
    std::size_t exhausted = 0;  // calls that ran out of budget (and returned no point)
  };

  PointKdTree() = default;
  explicit PointKdTree(std::vector<Vec3> points);

  std::size_t size() const { return points_.size(); }
  const Vec3& point(Index id) const { return points_[id]; }

  // The min(k, size()) points nearest to q, nearest first, equal distances by smaller id.
  // `out` is overwritten (passed in so that a caller's loop reuses its storage).
  void nearest(const Vec3& q, std::size_t k, std::vector<Neighbour>& out) const;

  // The nearest point p (ties: smaller id) with accept(id) true, or {kNoIndex, inf} if none.
  // may_contain(box) must return true for every box holding an accepted point (it may return
  // true for others: it only prunes). At most `budget` points and boxes are examined; when the budget
  // runs out first, {kNoIndex, inf} is returned (counted in `counters`, if given, as exhausted),
  // so the answer is never a wrong "nearest".
  template <class Accept, class MayContain>
  Neighbour nearest_if(const Vec3& q, Accept&& accept, MayContain&& may_contain,
                       std::size_t budget = static_cast<std::size_t>(-1), SearchCounters* counters = nullptr) const;

 private:
  static constexpr std::size_t kLeafSize = 8;

  void build(std::size_t lo, std::size_t hi);
  void search(const Vec3& q, std::size_t lo, std::size_t hi, std::size_t k,
              std::vector<Neighbour>& best) const;

  std::vector<Vec3> points_;        // in the caller's order
  std::vector<Index> order_;        // tree order -> caller's id
  std::vector<Vec3> sorted_;        // points_ in tree order (cache-friendly scans)
  std::vector<unsigned char> axis_; // split axis of the subrange whose median is at i
  std::vector<Box3> boxes_;         // tight bounding box of the subrange whose middle index
                                    //   (lo + (hi - lo) / 2) is i: the median of an inner
                                    //   subrange, the middle of a leaf
  Box3 bounds_;

  // The tight bounding box of the non-empty subrange [lo, hi) of the tree order.
  const Box3& range_box(std::size_t lo, std::size_t hi) const { return boxes_[lo + (hi - lo) / 2]; }
};

namespace detail {
inline double squared_distance_to_box(const Vec3& q, const Box3& b) {
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = q[a] < b.lo[a] ? b.lo[a] - q[a] : (q[a] > b.hi[a] ? q[a] - b.hi[a] : 0.0);
    d2 += d * d;
  }
  return d2;
}
}  // namespace detail

template <class Accept, class MayContain>
PointKdTree::Neighbour PointKdTree::nearest_if(const Vec3& q, Accept&& accept, MayContain&& may_contain,
                                               std::size_t budget, SearchCounters* counters) const {
  struct Pending {  // a subrange [lo, hi) and its box's distance (the box: range_box)
    double d2;
    std::uint32_t lo, hi;
    bool operator<(const Pending& o) const { return d2 > o.d2; }  // min-heap on distance
  };
  Neighbour best{kNoIndex, HUGE_VAL};
  if (points_.empty()) return best;
  std::size_t examined = 0;
  struct Count {  // adds this call's work to the caller's counters on every return
    SearchCounters* counters;
    const std::size_t& examined;
    ~Count() {
      if (counters) ++counters->searches, counters->steps += examined;
    }
  } count{counters, examined};
  auto consider = [&](std::size_t i) {
    ++examined;
    const double d2 = squared_distance(q, sorted_[i]);
    if ((d2 < best.squared_distance || (d2 == best.squared_distance && order_[i] < best.id)) && accept(order_[i]))
      best = {order_[i], d2};
  };
  std::priority_queue<Pending> queue;
  queue.push({detail::squared_distance_to_box(q, bounds_), 0, static_cast<std::uint32_t>(points_.size())});
  while (!queue.empty()) {
    const Pending top = queue.top();
    queue.pop();
    if (top.d2 > best.squared_distance) break;  // every remaining box is farther
    if (++examined >= budget) {  // boxes visited count as work too
      if (counters) ++counters->exhausted;
      return {kNoIndex, HUGE_VAL};
    }
    if (!may_contain(range_box(top.lo, top.hi))) continue;
    if (top.hi - top.lo <= kLeafSize) {
      for (std::size_t i = top.lo; i < top.hi; ++i) consider(i);
      continue;
    }
    const std::size_t mid = top.lo + (top.hi - top.lo) / 2;
    consider(mid);
    if (mid > top.lo)
      queue.push({detail::squared_distance_to_box(q, range_box(top.lo, mid)), top.lo, static_cast<std::uint32_t>(mid)});
    if (top.hi > mid + 1)
      queue.push({detail::squared_distance_to_box(q, range_box(mid + 1, top.hi)), static_cast<std::uint32_t>(mid + 1),
                  top.hi});
  }
  return best;
}

}  // namespace tetfront
