#include "test_surfaces.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

namespace tetfront::test {

SurfaceMesh read_corpus_stl(const std::string& name) {
  const std::string path = std::string(TETFRONT_TEST_DATA) + "/corpus/" + name + ".stl";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  char header[80];
  std::uint32_t count = 0;
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  SurfaceMesh mesh;
  std::map<std::array<float, 3>, Index> welded;
  for (std::uint32_t f = 0; f < count; ++f) {
    char record[50];
    if (!in.read(record, 50)) throw std::runtime_error("truncated " + path);
    TriangleIds tri{};
    for (int c = 0; c < 3; ++c) {
      std::array<float, 3> xyz{};
      std::memcpy(xyz.data(), record + 12 + 12 * c, 12);
      auto [it, fresh] = welded.emplace(xyz, static_cast<Index>(mesh.points.size()));
      if (fresh) mesh.points.push_back({xyz[0], xyz[1], xyz[2]});
      tri[c] = it->second;
    }
    mesh.triangles.push_back(tri);
    mesh.tags.push_back(1);
  }
  return mesh;
}

SurfaceMesh icosphere(double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<TriangleIds> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& v : p) v = normalized(v);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<Index, Index>, Index> midpoint;
    auto mid = [&](Index a, Index b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto [it, fresh] = midpoint.emplace(key, static_cast<Index>(p.size()));
      if (fresh) p.push_back(normalized(p[a] + p[b]));
      return it->second;
    };
    std::vector<TriangleIds> next;
    for (const TriangleIds& tri : f) {
      const Index ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  SurfaceMesh mesh;
  for (const Vec3& v : p) mesh.points.push_back(radius * v);
  mesh.triangles = f;
  mesh.tags.assign(f.size(), 1);
  return mesh;
}

// The closed surface of the box [lo, hi] with each face split into n x n squares, two
// triangles each, outward normals.
SurfaceMesh box_surface(Vec3 lo, Vec3 hi, int n) {
  SurfaceMesh s;
  auto add_face = [&](int axis, bool upper) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Index base = static_cast<Index>(s.points.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 p;
        p[axis] = upper ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
        p[v] = lo[v] + (hi[v] - lo[v]) * j / n;
        s.points.push_back(p);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Index a = base + static_cast<Index>(j * (n + 1) + i), b = a + 1,
                    c = a + static_cast<Index>(n + 1), d = c + 1;
        if (upper) {
          s.triangles.push_back({a, b, d});
          s.triangles.push_back({a, d, c});
        } else {
          s.triangles.push_back({a, d, b});
          s.triangles.push_back({a, c, d});
        }
        s.tags.push_back(1);
        s.tags.push_back(1);
      }
  };
  for (int axis = 0; axis < 3; ++axis) add_face(axis, false), add_face(axis, true);
  return s;  // points along the box edges are repeated: harmless where these are used
}

}  // namespace tetfront::test
