// Small surfaces built in code for the surface tests: cubes (12 facets), soups made from them.
#pragma once

#include <cmath>

#include "mesh/surface_mesh.hpp"

namespace tetfront::test {

// Axis-aligned cube [lo, lo + size]^3 with 8 points and 12 outward facets.
inline SurfaceMesh cube(Vec3 lo, double size, Tag tag = 1) {
  SurfaceMesh m;
  for (int i = 0; i < 8; ++i)
    m.points.push_back({lo.x + size * (i & 1), lo.y + size * ((i >> 1) & 1), lo.z + size * ((i >> 2) & 1)});
  // Outward quads (right-hand normals out), each split into two triangles.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({Index(q[0]), Index(q[1]), Index(q[2])});
    m.triangles.push_back({Index(q[0]), Index(q[2]), Index(q[3])});
  }
  m.tags.assign(m.triangles.size(), tag);
  return m;
}

// `a` followed by `b`, point ids of b shifted (no welding).
inline SurfaceMesh concatenate(const SurfaceMesh& a, const SurfaceMesh& b) {
  SurfaceMesh m = a;
  const Index shift = static_cast<Index>(a.points.size());
  m.points.insert(m.points.end(), b.points.begin(), b.points.end());
  for (const TriangleIds& f : b.triangles) m.triangles.push_back({f[0] + shift, f[1] + shift, f[2] + shift});
  m.tags.insert(m.tags.end(), b.tags.begin(), b.tags.end());
  return m;
}

// Every facet with its own three points (a soup as an STL reader returns it).
inline SurfaceMesh explode(const SurfaceMesh& m) {
  SurfaceMesh s;
  s.tags = m.tags;
  s.tag_names = m.tag_names;
  for (const TriangleIds& f : m.triangles) {
    const Index base = static_cast<Index>(s.points.size());
    for (Index v : f) s.points.push_back(m.points[v]);
    s.triangles.push_back({base, base + 1, base + 2});
  }
  return s;
}

// The same surface with every facet's orientation reversed.
inline SurfaceMesh flipped(SurfaceMesh m) {
  for (TriangleIds& f : m.triangles) std::swap(f[1], f[2]);
  return m;
}

// A torus (major radius R, minor r, around the z axis) as an n x m grid of quads split into
// triangles, outward. With `twist`, the seam at u = 0 is glued with v reversed: a Klein bottle
// (immersed, so its coordinates self-intersect; only its topology matters to the tests).
inline SurfaceMesh torus(double R, double r, int n, int m, bool twist = false) {
  SurfaceMesh s;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      s.points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  auto id = [&](int i, int j) {
    if (i == n && twist) return Index((m - j % m) % m);
    return Index((i % n) * m + (j % m));
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  s.tags.assign(s.triangles.size(), 1);
  return s;
}

}  // namespace tetfront::test
