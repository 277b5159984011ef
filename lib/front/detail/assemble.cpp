#include "front/detail/assemble.hpp"

#include <algorithm>
#include <string>

namespace tetfront::front_detail {

AssembledMesh assemble_mesh(FrontState& s, const SurfaceMesh& surface) {
  AssembledMesh out;
  TetMesh& mesh = out.mesh;
  // Everything below is in the caller's numbering (FrontState::external_id), so the output
  // keeps the input's node order whatever order the front worked in.
  const std::size_t n = s.points.size();
  std::vector<Index> new_id(n, kNoIndex);
  std::vector<std::uint8_t> used(n, 0);
  std::vector<Vec3> position(n);
  for (Index i = 0; i < n; ++i) position[s.external_id(i)] = s.points[i];
  for (const TriangleIds& f : surface.triangles)
    for (Index v : f) used[v] = 1;
  std::size_t live = 0;
  for (std::size_t t = 0; t < s.tets.size(); ++t)
    if (s.tet_alive(static_cast<Index>(t))) {
      ++live;
      for (Index v : s.tets[t]) used[s.external_id(v)] = 1;
    }
  for (std::size_t i = 0; i < n; ++i)
    if (used[i]) {
      new_id[i] = static_cast<Index>(mesh.points.size());
      mesh.points.push_back(position[i]);
      if (i >= s.interior_end()) ++out.steiner_points;
      else if (i >= s.surface_point_count()) ++out.interior_nodes_used;
    }

  // Regions: label roots ordered by their lowest facet id.
  std::vector<Index> root_region(s.label_parent.size(), 0);
  std::vector<std::pair<Index, Index>> roots;  // (lowest facet, root)
  for (Index l = 0; l < s.label_parent.size(); ++l)
    if (s.find_label(l) == l) roots.push_back({s.label_min_facet[l], l});
  std::sort(roots.begin(), roots.end());
  for (std::size_t r = 0; r < roots.size(); ++r) {
    root_region[roots[r].second] = static_cast<Index>(r + 1);
    mesh.region_names[static_cast<Tag>(r + 1)] = "region" + std::to_string(r + 1);
  }

  mesh.tets.reserve(live);
  mesh.tet_regions.reserve(live);
  for (std::size_t t = 0; t < s.tets.size(); ++t) {
    if (!s.tet_alive(static_cast<Index>(t))) continue;
    const TetIds& e = s.tets[t];
    mesh.tets.push_back({new_id[s.external_id(e[0])], new_id[s.external_id(e[1])], new_id[s.external_id(e[2])],
                         new_id[s.external_id(e[3])]});
    mesh.tet_regions.push_back(static_cast<Tag>(root_region[s.find_label(s.tet_label[t])]));
  }
  // Regions that got no tet (an unclosed body) keep their name: harmless, and it names them.
  mesh.boundary.reserve(surface.triangles.size());
  for (const TriangleIds& f : surface.triangles) mesh.boundary.push_back({new_id[f[0]], new_id[f[1]], new_id[f[2]]});
  mesh.boundary_tags = surface.tags;
  mesh.boundary_names = surface.tag_names;
  return out;
}

}  // namespace tetfront::front_detail
