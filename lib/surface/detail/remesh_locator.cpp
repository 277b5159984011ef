#include "surface/detail/remesh_locator.hpp"

#include <algorithm>

namespace tetfront::detail {

std::array<double, 3> closest_point_weights(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

void RemeshLocator::build(Grid& grid, const std::vector<Box3>& boxes, const Box3& bounds) {
  const std::size_t n = boxes.size();
  double extent_sum = 0.0;
  for (const Box3& b : boxes) extent_sum += std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
  const Vec3 size = bounds.hi - bounds.lo;
  const double largest = std::max({size.x, size.y, size.z, 1e-300});
  double side = n ? extent_sum / static_cast<double>(n) : largest;
  side = std::max(side, largest * 1e-6);
  grid.layout = fit_grid(bounds, side, 8 * n + 64);
  grid.items = bucket_boxes(grid.layout, boxes);
  grid.stamp.assign(n, 0);
}

template <class Visit>
void RemeshLocator::search(Grid& grid, const Vec3& q, double& best, Visit&& visit) {
  if (++grid.query == 0) {  // stamp wrap-around: clear once every 2^32 queries
    std::fill(grid.stamp.begin(), grid.stamp.end(), 0);
    grid.query = 1;
  }
  const GridLayout& layout = grid.layout;
  const std::array<long, 3> c{layout.signed_coordinate(q.x, 0), layout.signed_coordinate(q.y, 1),
                              layout.signed_coordinate(q.z, 2)};
  const long reach = layout.ring_reach(c);
  for (long r = 0; r <= reach; ++r) {
    layout.for_each_cell_in_ring(c, r, [&](std::size_t cell) {
      for (Index item : grid.items.items(cell)) {
        if (grid.stamp[item] == grid.query) continue;
        grid.stamp[item] = grid.query;
        visit(item);
      }
    });
    if (best < layout.ring_clearance(q, c, r)) return;
  }
}

RemeshLocator::RemeshLocator(const SurfaceMesh& m, const SurfaceFeatures& s) : mesh_(m), features_(s) {
  Box3 bounds;
  for (const Vec3& p : m.points) bounds.add(p);
  std::vector<Box3> boxes(m.triangles.size());
  for (Index f = 0; f < m.triangles.size(); ++f)
    for (const Vec3& p : m.corners(f)) boxes[f].add(p);
  build(facet_grid_, boxes, bounds);
  boxes.clear();
  for (Index e = 0; e < s.edges.size(); ++e)
    if (s.edge_chain[e] != kNoIndex) {
      feature_edges_.push_back(e);
      Box3 b;
      b.add(m.points[s.edges[e][0]]);
      b.add(m.points[s.edges[e][1]]);
      boxes.push_back(b);
    }
  build(edge_grid_, boxes, bounds);
}

RemeshLocator::FacetHit RemeshLocator::nearest_facet(const Vec3& q, Index region) {
  FacetHit hit;
  search(facet_grid_, q, hit.distance, [&](Index f) {
    if (region != kNoIndex && features_.facet_region[f] != region) return;
    const auto [a, b, c] = mesh_.corners(f);
    const std::array<double, 3> w = closest_point_weights(q, a, b, c);
    const double d = distance(q, w[0] * a + w[1] * b + w[2] * c);
    if (d < hit.distance || (d == hit.distance && f < hit.facet)) hit = {f, w, d};  // ties: lowest id
  });
  return hit;
}

RemeshLocator::EdgeHit RemeshLocator::nearest_feature_edge(const Vec3& q, Index chain) {
  EdgeHit hit;
  search(edge_grid_, q, hit.distance, [&](Index item) {
    const Index e = feature_edges_[item];
    if (features_.edge_chain[e] != chain) return;
    const Vec3 a = mesh_.points[features_.edges[e][0]], b = mesh_.points[features_.edges[e][1]];
    const Vec3 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d = distance(q, a + t * ab);
    if (d < hit.distance || (d == hit.distance && e < hit.edge)) hit = {e, t, d};
  });
  return hit;
}

}  // namespace tetfront::detail
