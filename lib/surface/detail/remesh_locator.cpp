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
  const auto cells_for = [&](double s) {
    double count = 1.0;
    for (int i = 0; i < 3; ++i) count *= std::floor(size[i] / s) + 1.0;
    return count;
  };
  while (cells_for(side) > 8.0 * static_cast<double>(n) + 64.0) side *= 1.25;
  grid.origin = bounds.lo;
  grid.side = side;
  for (int i = 0; i < 3; ++i) grid.dims[i] = static_cast<long>(std::floor(size[i] / side)) + 1;
  const auto cell_range = [&](const Box3& b, int i) {
    const long lo = std::clamp(static_cast<long>(std::floor((b.lo[i] - grid.origin[i]) / side)), 0L, grid.dims[i] - 1);
    const long hi = std::clamp(static_cast<long>(std::floor((b.hi[i] - grid.origin[i]) / side)), 0L, grid.dims[i] - 1);
    return std::array<long, 2>{lo, hi};
  };
  const std::size_t cells = static_cast<std::size_t>(grid.dims[0] * grid.dims[1] * grid.dims[2]);
  grid.cell_start.assign(cells + 1, 0);
  // Two passes (count, fill) in item order: each cell lists its items in increasing id.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Index> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
      grid.items.assign(grid.cell_start[cells], 0);
      fill.assign(grid.cell_start.begin(), grid.cell_start.end() - 1);
    }
    for (Index k = 0; k < n; ++k) {
      const auto rx = cell_range(boxes[k], 0), ry = cell_range(boxes[k], 1), rz = cell_range(boxes[k], 2);
      for (long z = rz[0]; z <= rz[1]; ++z)
        for (long y = ry[0]; y <= ry[1]; ++y)
          for (long x = rx[0]; x <= rx[1]; ++x) {
            const std::size_t c = static_cast<std::size_t>((z * grid.dims[1] + y) * grid.dims[0] + x);
            if (pass == 0)
              ++grid.cell_start[c + 1];
            else
              grid.items[fill[c]++] = k;
          }
    }
  }
  grid.stamp.assign(n, 0);
}

template <class Visit>
void RemeshLocator::search(Grid& grid, const Vec3& q, double& best, Visit&& visit) {
  if (++grid.query == 0) {  // stamp wrap-around: clear once every 2^32 queries
    std::fill(grid.stamp.begin(), grid.stamp.end(), 0);
    grid.query = 1;
  }
  std::array<long, 3> c{};
  long reach = 0;  // rings beyond which no cell of the grid remains
  for (int i = 0; i < 3; ++i) {
    const double u = std::floor((q[i] - grid.origin[i]) / grid.side);
    c[i] = static_cast<long>(std::clamp(u, -1e9, 1e9));
    reach = std::max({reach, std::abs(c[i]), std::abs(grid.dims[i] - 1 - c[i])});
  }
  for (long r = 0; r <= reach; ++r) {
    for (long z = c[2] - r; z <= c[2] + r; ++z) {
      if (z < 0 || z >= grid.dims[2]) continue;
      for (long y = c[1] - r; y <= c[1] + r; ++y) {
        if (y < 0 || y >= grid.dims[1]) continue;
        const bool face_zy = std::abs(z - c[2]) == r || std::abs(y - c[1]) == r;
        // Only the shell of the ring: all x on its faces, the two end cells elsewhere.
        const long step = face_zy ? 1 : 2 * r;
        for (long x = c[0] - r; x <= c[0] + r; x += std::max(step, 1L)) {
          if (x < 0 || x >= grid.dims[0]) continue;
          const std::size_t cell = static_cast<std::size_t>((z * grid.dims[1] + y) * grid.dims[0] + x);
          for (Index k = grid.cell_start[cell]; k < grid.cell_start[cell + 1]; ++k) {
            const Index item = grid.items[k];
            if (grid.stamp[item] == grid.query) continue;
            grid.stamp[item] = grid.query;
            visit(item);
          }
        }
      }
    }
    if (best <= static_cast<double>(r) * grid.side) return;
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
