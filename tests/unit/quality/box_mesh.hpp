// Test helper: a structured tet mesh of the box [0, n]^3 (integer coordinates, so every
// predicate is exact in doubles), each unit cube split into the 6 Kuhn tets around its main
// diagonal. Boundary faces carry tag 1 + the side's index (x-, x+, y-, y+, z-, z+).
#pragma once

#include <algorithm>
#include <array>

#include "geom/predicates.hpp"
#include "mesh/adjacency.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront::test {

inline TetMesh box_mesh(int n) {
  TetMesh mesh;
  const auto id = [n](int i, int j, int k) { return static_cast<Index>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) mesh.points.push_back({double(i), double(j), double(k)});
  const std::array<std::array<int, 3>, 3> unit{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<int, 3> axes{0, 1, 2};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::sort(axes.begin(), axes.end());
        do {
          std::array<int, 3> c{i, j, k};
          TetIds tet{};
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            for (int d = 0; d < 3; ++d) c[d] += unit[axes[s]][d];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          const auto& p = mesh.points;
          if (orient3d(p[tet[0]], p[tet[1]], p[tet[2]], p[tet[3]]) == Orientation::Negative) std::swap(tet[2], tet[3]);
          mesh.tets.push_back(tet);
          mesh.tet_regions.push_back(1);
        } while (std::next_permutation(axes.begin(), axes.end()));
      }
  const FaceTets faces = build_face_tets(mesh);
  for (std::size_t f = 0; f < faces.face_count(); ++f) {
    if (faces.degree(f) != 1) continue;
    const Index entry = faces.tet_faces[faces.offsets[f]];
    const TriangleIds tri = tet_face(mesh.tets[entry / 4], static_cast<int>(entry % 4));
    const Vec3 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    int side = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (a[axis] == b[axis] && b[axis] == c[axis]) side = 2 * axis + (a[axis] == 0.0 ? 0 : 1);
    }
    mesh.boundary.push_back(tri);
    mesh.boundary_tags.push_back(1 + side);
  }
  mesh.region_names = {{1, "water"}};
  mesh.boundary_names = {{1, "west"}, {2, "east"}, {3, "south"}, {4, "north"}, {5, "seabed"}, {6, "free_surface"}};
  return mesh;
}

}  // namespace tetfront::test
