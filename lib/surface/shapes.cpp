// Box, sphere and cylinder surface meshes; the algorithms and their angle bounds are in
// shapes.hpp. Every shape is convex, so each triangle is oriented outward by comparing its
// normal with the direction from the shape's centre to the triangle's centroid.
#include "surface/shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/error.hpp"
#include "surface/detail/cylinder.hpp"
#include "surface/detail/format.hpp"

namespace tetfront {

namespace {

struct Builder {
  SurfaceMesh mesh;
  Vec3 centre;

  Index add_point(const Vec3& p) {
    mesh.points.push_back(p);
    return static_cast<Index>(mesh.points.size() - 1);
  }
  void add_triangle(Index a, Index b, Index c) {
    const Vec3 &pa = mesh.points[a], &pb = mesh.points[b], &pc = mesh.points[c];
    const Vec3 normal = cross(pb - pa, pc - pa);
    const Vec3 out = (pa + pb + pc) / 3.0 - centre;
    if (dot(normal, out) < 0.0) std::swap(b, c);
    mesh.triangles.push_back({a, b, c});
  }
};

// ---- box ----------------------------------------------------------------------------------

SurfaceMesh mesh_box(const ShapeSpec& s, double h) {
  const Vec3 size = s.max - s.min;
  const double h_eff = std::min({h, size.x, size.y, size.z});
  std::array<int, 3> n{};
  for (int i = 0; i < 3; ++i) n[i] = std::max(1, static_cast<int>(std::lround(size[i] / h_eff)));
  Builder b;
  b.centre = 0.5 * (s.min + s.max);
  // Lattice points on the box's surface only, created once: key (i, j, k) on the grid.
  std::map<std::array<int, 3>, Index> ids;
  auto point = [&](std::array<int, 3> g) {
    const auto it = ids.find(g);
    if (it != ids.end()) return it->second;
    Vec3 p;
    for (int a = 0; a < 3; ++a)
      // The end points are the spec's coordinates exactly, so faces meet bit for bit.
      p[a] = g[a] == 0 ? s.min[a] : (g[a] == n[a] ? s.max[a] : s.min[a] + size[a] * g[a] / n[a]);
    const Index id = b.add_point(p);
    ids.emplace(g, id);
    return id;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[v]; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[axis] = side * n[axis];
            g[u] = i + di;
            g[v] = j + dj;
            return point(g);
          };
          // Diagonals alternate (a "union jack" pattern): no preferred direction on the face.
          if ((i + j) % 2 == 0) {
            b.add_triangle(at(0, 0), at(1, 0), at(1, 1));
            b.add_triangle(at(0, 0), at(1, 1), at(0, 1));
          } else {
            b.add_triangle(at(0, 0), at(1, 0), at(0, 1));
            b.add_triangle(at(1, 0), at(1, 1), at(0, 1));
          }
        }
  }
  return std::move(b.mesh);
}

// ---- sphere -------------------------------------------------------------------------------

SurfaceMesh mesh_sphere(const ShapeSpec& s, double h) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Vec3, 12> ico = {{{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                     {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                     {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const int n = std::max(1, static_cast<int>(std::lround(1.0515 * s.radius / h)));
  Builder b;
  b.centre = s.center;
  auto project = [&](const Vec3& p) { return s.center + s.radius * normalized(p); };
  std::array<Index, 12> corner{};
  for (int i = 0; i < 12; ++i) corner[i] = b.add_point(project(ico[i]));
  // Points inside an icosahedron edge (lo < hi), k = 1..n-1 counted from lo; created once.
  std::map<std::pair<int, int>, std::vector<Index>> edge_points;
  auto edge_point = [&](int p, int q, int k) {  // k-th of n steps from p towards q
    if (k == 0) return corner[p];
    if (k == n) return corner[q];
    const int lo = std::min(p, q), hi = std::max(p, q);
    auto [it, fresh] = edge_points.try_emplace({lo, hi});
    if (fresh)
      for (int i = 1; i < n; ++i)
        it->second.push_back(b.add_point(project(ico[lo] + (ico[hi] - ico[lo]) * (double(i) / n))));
    return it->second[(p == lo ? k : n - k) - 1];
  };
  for (const auto& f : faces) {
    const Vec3 A = ico[f[0]], B = ico[f[1]], C = ico[f[2]];
    // grid[i][j]: A + (B - A) i/n + (C - A) j/n, i + j <= n.
    std::vector<std::vector<Index>> grid(n + 1);
    for (int i = 0; i <= n; ++i) {
      grid[i].resize(n + 1 - i);
      for (int j = 0; i + j <= n; ++j) {
        if (j == 0) grid[i][j] = edge_point(f[0], f[1], i);
        else if (i == 0) grid[i][j] = edge_point(f[0], f[2], j);
        else if (i + j == n) grid[i][j] = edge_point(f[1], f[2], j);
        else grid[i][j] = b.add_point(project(A + (B - A) * (double(i) / n) + (C - A) * (double(j) / n)));
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        b.add_triangle(grid[i][j], grid[i + 1][j], grid[i][j + 1]);
        if (i + j + 1 < n) b.add_triangle(grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]);
      }
  }
  return std::move(b.mesh);
}

}  // namespace

SurfaceMesh mesh_shape(const ShapeSpec& shape, double h, Index shape_index) {
  auto fail = [&](const std::string& what) {
    throw InputError(detail::at_element(shape_index), fmt::format("shape {}: {}", shape_index, what));
  };
  if (!(h > 0.0) || !std::isfinite(h)) fail(fmt::format("spacing {} must be > 0", h));
  if (shape.tag < 1) fail(fmt::format("tag {} must be >= 1", shape.tag));
  SurfaceMesh m;
  switch (shape.kind) {
    case ShapeKind::Box:
      if (!(shape.min.x < shape.max.x && shape.min.y < shape.max.y && shape.min.z < shape.max.z))
        fail(fmt::format("box min {} must be below max {} on every axis", detail::format_point(shape.min),
                         detail::format_point(shape.max)));
      m = mesh_box(shape, h);
      break;
    case ShapeKind::Sphere:
      if (!(shape.radius > 0.0)) fail(fmt::format("sphere radius {} must be > 0", shape.radius));
      m = mesh_sphere(shape, h);
      break;
    case ShapeKind::Cylinder:
      if (!(shape.radius > 0.0)) fail(fmt::format("cylinder radius {} must be > 0", shape.radius));
      if (!(norm(shape.axis) > 0.0)) fail("cylinder axis must be a non-zero vector");
      m = detail::mesh_cylinder(shape, h);
      break;
  }
  m.tags.assign(m.triangles.size(), shape.tag);
  if (!shape.name.empty()) m.tag_names[shape.tag] = shape.name;
  return m;
}

SurfaceMesh mesh_shapes(const std::vector<ShapeSpec>& shapes, double default_spacing) {
  SurfaceMesh all;
  for (Index i = 0; i < shapes.size(); ++i) {
    const ShapeSpec& s = shapes[i];
    const SurfaceMesh m = mesh_shape(s, s.spacing > 0.0 ? s.spacing : default_spacing, i);
    const Index shift = static_cast<Index>(all.points.size());
    all.points.insert(all.points.end(), m.points.begin(), m.points.end());
    for (const TriangleIds& f : m.triangles) all.triangles.push_back({f[0] + shift, f[1] + shift, f[2] + shift});
    all.tags.insert(all.tags.end(), m.tags.begin(), m.tags.end());
    for (const auto& [tag, name] : m.tag_names) all.tag_names[tag] = name;
  }
  return all;
}

}  // namespace tetfront
