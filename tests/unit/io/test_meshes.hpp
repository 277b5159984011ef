// Meshes and helpers for the io tests.
#pragma once

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cmath>
#include <vector>
#include <string>
#include <unistd.h>

#include "geom/tet_measures.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront::test {

// nx by ny by nz cubes of size h, each split into 6 positive tets around its main diagonal
// (Kuhn), interior points perturbed by a small deterministic amount so the coordinates are not
// short decimals. Region 1 for x < nx/2 cubes, region 2 for the others. Boundary: every face
// used by one tet, tagged 1 (z = 0, "seabed"), 2 (z = top, "free surface"), 3 (sides, "walls").
inline TetMesh make_box_mesh(int nx, int ny, int nz, double h = 1.0 / 3.0) {
  TetMesh mesh;
  auto id = [&](int i, int j, int k) { return static_cast<Index>((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool interior = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
        const double wiggle = interior ? 0.01 * h * std::sin(1.0 + i * 7.0 + j * 13.0 + k * 29.0) : 0.0;
        mesh.points.push_back({i * h + wiggle, j * h - wiggle, k * h + 0.5 * wiggle});
      }
  // The 6 Kuhn tets of the cube with corners c[0..7] (bit 0 = x, 1 = y, 2 = z): paths 0 -> 7.
  constexpr int kPaths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Index c[8];
        for (int b = 0; b < 8; ++b) c[b] = id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        for (const auto& path : kPaths) {
          TetIds t{c[0], c[path[0]], c[path[1]], c[7]};
          const auto& p = mesh.points;
          if (tet_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[2], t[3]);
          mesh.tets.push_back(t);
          mesh.tet_regions.push_back(2 * i < nx ? 1 : 2);
        }
      }
  // Boundary faces: those used by one tet (sorted vertex triples, counted after a sort).
  struct Face {
    std::array<Index, 3> key;
    TriangleIds oriented;
  };
  std::vector<Face> faces;
  faces.reserve(4 * mesh.tets.size());
  for (const TetIds& t : mesh.tets)
    for (int f = 0; f < 4; ++f) {
      const TriangleIds tri = tet_face(t, f);
      std::array<Index, 3> key = tri;
      std::sort(key.begin(), key.end());
      faces.push_back({key, tri});
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key; });
  const double top = nz * h;
  for (std::size_t a = 0; a < faces.size();) {
    std::size_t b = a + 1;
    while (b < faces.size() && faces[b].key == faces[a].key) ++b;
    if (b - a == 1) {
      const TriangleIds& f = faces[a].oriented;
      const auto& p = mesh.points;
      Tag tag = 3;
      if (p[f[0]].z == 0 && p[f[1]].z == 0 && p[f[2]].z == 0) tag = 1;
      if (p[f[0]].z == top && p[f[1]].z == top && p[f[2]].z == top) tag = 2;
      mesh.boundary.push_back(f);
      mesh.boundary_tags.push_back(tag);
    }
    a = b;
  }
  mesh.boundary_names = {{1, "seabed"}, {2, "free surface"}, {3, "walls"}};
  mesh.region_names = {{1, "water"}, {2, "sponge layer"}};
  return mesh;
}

// A fresh empty folder under the system temp folder, removed by the destructor.
struct TempFolder {
  std::filesystem::path path;
  explicit TempFolder(const std::string& name) {
    path = std::filesystem::temp_directory_path() / ("tetfront_io_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

}  // namespace tetfront::test
