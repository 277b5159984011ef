#include "sizing/kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace tetfront {

namespace {

bool closer(const PointKdTree::Neighbour& a, const PointKdTree::Neighbour& b) {
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.id < b.id);
}

// Inserts `candidate` into the sorted list `best` of at most k entries.
void offer(std::vector<PointKdTree::Neighbour>& best, std::size_t k,
           const PointKdTree::Neighbour& candidate) {
  if (best.size() == k && !closer(candidate, best.back())) return;
  auto at = std::upper_bound(best.begin(), best.end(), candidate, closer);
  best.insert(at, candidate);
  if (best.size() > k) best.pop_back();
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
  if (hi - lo <= kLeafSize) return;
  Box3 box;
  for (std::size_t i = lo; i < hi; ++i) box.add(points_[order_[i]]);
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
  out.reserve(k + 1);
  search(q, 0, points_.size(), k, out);
}

void PointKdTree::search(const Vec3& q, std::size_t lo, std::size_t hi, std::size_t k,
                         std::vector<Neighbour>& best) const {
  if (hi - lo <= kLeafSize) {
    for (std::size_t i = lo; i < hi; ++i) offer(best, k, {order_[i], squared_distance(q, sorted_[i])});
    return;
  }
  const std::size_t mid = lo + (hi - lo) / 2;
  const int axis = axis_[mid];
  offer(best, k, {order_[mid], squared_distance(q, sorted_[mid])});
  const double diff = q[axis] - sorted_[mid][axis];
  const bool left_first = diff < 0.0;
  if (left_first) search(q, lo, mid, k, best);
  else search(q, mid + 1, hi, k, best);
  // The far side can only hold a closer point (or an equal one with a smaller id) when the
  // splitting plane is within the current k-th distance.
  if (best.size() < k || diff * diff <= best.back().squared_distance) {
    if (left_first) search(q, mid + 1, hi, k, best);
    else search(q, lo, mid, k, best);
  }
}

}  // namespace tetfront
