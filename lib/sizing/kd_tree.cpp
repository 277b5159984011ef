#include "sizing/kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace tetfront {

namespace {

bool closer(const PointKdTree::Neighbour& a, const PointKdTree::Neighbour& b) {
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.id < b.id);
}

// Offers `candidate` to `best`, a max-heap (by closer) of the at most k nearest so far: O(log k).
void offer(std::vector<PointKdTree::Neighbour>& best, std::size_t k,
           const PointKdTree::Neighbour& candidate) {
  if (best.size() < k) {
    best.push_back(candidate);
    std::push_heap(best.begin(), best.end(), closer);
  } else if (closer(candidate, best.front())) {
    std::pop_heap(best.begin(), best.end(), closer);
    best.back() = candidate;
    std::push_heap(best.begin(), best.end(), closer);
  }
}

}  // namespace

PointKdTree::PointKdTree(std::vector<Vec3> points) : points_(std::move(points)) {
  order_.resize(points_.size());
  std::iota(order_.begin(), order_.end(), Index{0});
  axis_.assign(points_.size(), 0);
  boxes_.resize(points_.size());
  build(0, points_.size());
  sorted_.resize(points_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) sorted_[i] = points_[order_[i]];
  for (const Vec3& p : points_) bounds_.add(p);
}

void PointKdTree::build(std::size_t lo, std::size_t hi) {
  if (hi == lo) return;
  Box3 box;
  for (std::size_t i = lo; i < hi; ++i) box.add(points_[order_[i]]);
  if (hi - lo <= kLeafSize) {  // a leaf: its box only, at its middle index (no median there)
    boxes_[lo + (hi - lo) / 2] = box;
    return;
  }
  const Vec3 extent = box.hi - box.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const std::size_t mid = lo + (hi - lo) / 2;
  std::nth_element(order_.begin() + lo, order_.begin() + mid, order_.begin() + hi,
                   [&](Index a, Index b) {
                     const double ca = points_[a][axis], cb = points_[b][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  axis_[mid] = static_cast<unsigned char>(axis);
  boxes_[mid] = box;
  build(lo, mid);
  build(mid + 1, hi);
}

void PointKdTree::nearest(const Vec3& q, std::size_t k, std::vector<Neighbour>& out) const {
  out.clear();
  if (k == 0 || points_.empty()) return;
  out.reserve(k);
  search(q, 0, points_.size(), k, out);
  std::sort_heap(out.begin(), out.end(), closer);  // nearest first; (distance, id) is a total order
}

void PointKdTree::search(const Vec3& q, std::size_t lo, std::size_t hi, std::size_t k,
                         std::vector<Neighbour>& best) const {
  if (hi == lo) return;
  const std::size_t mid = lo + (hi - lo) / 2;
  // The subrange's tight box is farther than the k-th distance: nothing in it can enter the list
  // (an equal distance can, with a smaller id). With points on a closed surface and q deep
  // inside, the splitting planes pass near q and their distance prunes little; the boxes do.
  if (best.size() == k && detail::squared_distance_to_box(q, boxes_[mid]) > best.front().squared_distance) return;
  if (hi - lo <= kLeafSize) {
    for (std::size_t i = lo; i < hi; ++i) offer(best, k, {order_[i], squared_distance(q, sorted_[i])});
    return;
  }
  const int axis = axis_[mid];
  offer(best, k, {order_[mid], squared_distance(q, sorted_[mid])});
  const double diff = q[axis] - sorted_[mid][axis];
  const bool left_first = diff < 0.0;
  if (left_first) search(q, lo, mid, k, best);
  else search(q, mid + 1, hi, k, best);
  // The far side can only hold a closer point (or an equal one with a smaller id) when the
  // splitting plane is within the current k-th distance.
  if (best.size() < k || diff * diff <= best.front().squared_distance) {
    if (left_first) search(q, mid + 1, hi, k, best);
    else search(q, lo, mid, k, best);
  }
}

}  // namespace tetfront
