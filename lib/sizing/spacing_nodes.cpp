#include "sizing/spacing_nodes.hpp"

#include <algorithm>
#include <utility>

namespace tetfront {

std::vector<SpacingNode> surface_spacing_nodes(const SurfaceMesh& surface) {
  // Unique undirected edges, so that an edge shared by two facets counts once.
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(surface.triangles.size() * 3);
  for (const TriangleIds& t : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const Index a = t[k], b = t[(k + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  std::vector<double> length_sum(surface.points.size(), 0.0);
  std::vector<Index> edge_count(surface.points.size(), 0);
  for (const auto& [a, b] : edges) {
    const double length = distance(surface.points[a], surface.points[b]);
    length_sum[a] += length;
    length_sum[b] += length;
    ++edge_count[a];
    ++edge_count[b];
  }
  std::vector<SpacingNode> nodes;
  nodes.reserve(surface.points.size());
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    if (edge_count[i] > 0 && length_sum[i] > 0.0)
      nodes.push_back({surface.points[i], length_sum[i] / edge_count[i]});
  return nodes;
}

}  // namespace tetfront
