#include "plan/detail/improve_2d.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>

#include "plan/detail/exact_2d.hpp"
#include "plan/detail/triangle_2d.hpp"

namespace tetfront::plan::detail {
namespace {

using Triangle = std::array<Index, 3>;
// cos(30 degrees): smoothing may lower the smallest incident angle down to 30 degrees.
const double kSmoothingFloorCosine = std::sqrt(3.0) / 2.0;

// neighbour[t][i]: the triangle across edge (v[i], v[i+1]) of t, or kNoTriangle.
std::vector<std::array<Index, 3>> build_neighbours(const std::vector<Triangle>& triangles) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sides;  // (undirected key, 3t + i)
  sides.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const Index u = triangles[t][i], v = triangles[t][(i + 1) % 3];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
      sides.emplace_back(key, static_cast<std::uint32_t>(3 * t + i));
    }
  std::sort(sides.begin(), sides.end());
  std::vector<std::array<Index, 3>> neighbour(triangles.size(), {kNoTriangle, kNoTriangle, kNoTriangle});
  for (std::size_t k = 0; k + 1 < sides.size(); ++k) {
    if (sides[k].first != sides[k + 1].first) continue;
    const std::uint32_t s = sides[k].second, r = sides[k + 1].second;
    neighbour[s / 3][s % 3] = r / 3;
    neighbour[r / 3][r % 3] = s / 3;
    ++k;
  }
  return neighbour;
}


void repoint(std::array<Index, 3>& slots, Index from, Index to) {
  for (Index& slot : slots)
    if (slot == from) {
      slot = to;
      return;
    }
}

std::size_t swap_pass(const std::vector<Vec2>& p, std::vector<Triangle>& tri, std::vector<std::array<Index, 3>>& nb) {
  std::size_t swaps = 0;
  for (Index t = 0; t < tri.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      const Index u = nb[t][i];
      if (u == kNoTriangle || u < t) continue;
      const Index a = tri[t][i], b = tri[t][(i + 1) % 3], c = tri[t][(i + 2) % 3];
      int j = 0;
      while (tri[u][j] != b) ++j;
      const Index d = tri[u][(j + 2) % 3];
      if (orient(p[a], p[d], p[c]) <= 0 || orient(p[d], p[b], p[c]) <= 0) continue;
      // Cosines of the smallest angles: lower is better.
      const double before = std::max(min_angle_cosine(p[a], p[b], p[c]), min_angle_cosine(p[b], p[a], p[d]));
      const double after = std::max(min_angle_cosine(p[a], p[d], p[c]), min_angle_cosine(p[d], p[b], p[c]));
      if (after >= before - 1e-12) continue;
      const Index n_bc = nb[t][(i + 1) % 3], n_ca = nb[t][(i + 2) % 3];
      const Index n_ad = nb[u][(j + 1) % 3], n_db = nb[u][(j + 2) % 3];
      tri[t] = {a, d, c};
      nb[t] = {n_ad, u, n_ca};
      tri[u] = {d, b, c};
      nb[u] = {n_db, n_bc, t};
      if (n_bc != kNoTriangle) repoint(nb[n_bc], t, u);
      if (n_ad != kNoTriangle) repoint(nb[n_ad], u, t);
      ++swaps;
      i = -1;  // t changed: look at its new edges again
    }
  }
  return swaps;
}

std::size_t smooth_pass(std::vector<Vec2>& p, const std::vector<Triangle>& tri, std::size_t fixed_count) {
  // Incident triangles per node (CSR).
  std::vector<std::size_t> start(p.size() + 1, 0);
  for (const Triangle& t : tri)
    for (Index v : t) ++start[v + 1];
  for (std::size_t v = 0; v < p.size(); ++v) start[v + 1] += start[v];
  std::vector<Index> incident(start.back());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (Index t = 0; t < tri.size(); ++t)
    for (Index v : tri[t]) incident[fill[v]++] = t;

  std::size_t moves = 0;
  for (std::size_t v = fixed_count; v < p.size(); ++v) {
    if (start[v] == start[v + 1]) continue;
    Vec2 sum{};
    double old_worst = -1.0;  // cosine of the smallest incident angle
    for (std::size_t k = start[v]; k < start[v + 1]; ++k) {
      const Triangle& t = tri[incident[k]];
      int at = 0;
      while (t[at] != v) ++at;
      // Each neighbour appears in two incident triangles (v is interior): sum both ends.
      sum = sum + p[t[(at + 1) % 3]] + p[t[(at + 2) % 3]];
      old_worst = std::max(old_worst, min_angle_cosine(p[t[0]], p[t[1]], p[t[2]]));
    }
    const Vec2 target = (0.5 / static_cast<double>(start[v + 1] - start[v])) * sum;
    const Vec2 old = p[v];
    p[v] = target;
    bool ok = true;
    double new_worst = -1.0;
    for (std::size_t k = start[v]; k < start[v + 1] && ok; ++k) {
      const Triangle& t = tri[incident[k]];
      if (orient(p[t[0]], p[t[1]], p[t[2]]) <= 0) ok = false;
      else new_worst = std::max(new_worst, min_angle_cosine(p[t[0]], p[t[1]], p[t[2]]));
    }
    if (!ok || new_worst > std::max(old_worst, kSmoothingFloorCosine)) p[v] = old;
    else ++moves;
  }
  return moves;
}

}  // namespace

ImproveResult improve_triangulation(std::vector<Vec2>& points, std::vector<Triangle>& triangles,
                                    std::size_t fixed_count, const ImproveOptions& options) {
  ImproveResult result;
  for (int round = 0; round <= options.rounds; ++round) {
    auto neighbours = build_neighbours(triangles);
    for (int pass = 0; pass < options.max_swap_passes; ++pass) {
      const std::size_t swaps = swap_pass(points, triangles, neighbours);
      result.swaps += swaps;
      if (swaps == 0) break;
    }
    if (round == options.rounds) break;
    for (int pass = 0; pass < options.smoothing_passes; ++pass)
      result.moves += smooth_pass(points, triangles, fixed_count);
  }
  return result;
}

}  // namespace tetfront::plan::detail
