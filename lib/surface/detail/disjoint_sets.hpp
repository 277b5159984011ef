// Union-find over ids 0..n-1 with path halving; the root of a set is its lowest member, so the
// result does not depend on the order of the unions.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "mesh/ids.hpp"

namespace tetfront::detail {

struct DisjointSets {
  std::vector<Index> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), Index{0}); }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace tetfront::detail
