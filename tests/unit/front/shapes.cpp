#include "shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "geom/predicates.hpp"

namespace tetfront::test {

SurfaceMesh voxel_surface(const VoxelShape& shape) {
  SurfaceMesh s;
  const int nx = static_cast<int>(shape.xs.size()) - 1, ny = static_cast<int>(shape.ys.size()) - 1,
            nz = static_cast<int>(shape.zs.size()) - 1;
  const auto occ = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && shape.occupied(i, j, k);
  };
  std::map<std::array<int, 3>, Index> ids;
  const auto point = [&](int i, int j, int k) {
    const auto [it, fresh] = ids.try_emplace({i, j, k}, static_cast<Index>(s.points.size()));
    if (fresh) s.points.push_back({shape.xs[i], shape.ys[j], shape.zs[k]});
    return it->second;
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!occ(i, j, k)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> n{i, j, k};
            n[axis] += side ? 1 : -1;
            if (occ(n[0], n[1], n[2])) continue;
            // The face's four corners in the plane axis = cell + side, counter-clockwise seen
            // from outside.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            std::array<std::array<int, 3>, 4> c;
            for (int q = 0; q < 4; ++q) {
              c[q] = {i, j, k};
              c[q][axis] += side;
            }
            c[1][u] += 1;
            c[2][u] += 1;
            c[2][v] += 1;
            c[3][v] += 1;
            if (!side) std::swap(c[1], c[3]);
            Index p[4];
            for (int q = 0; q < 4; ++q) p[q] = point(c[q][0], c[q][1], c[q][2]);
            const Tag tag = 1 + 2 * axis + side;
            s.triangles.push_back({p[0], p[1], p[2]});
            s.triangles.push_back({p[0], p[2], p[3]});
            s.tags.push_back(tag);
            s.tags.push_back(tag);
          }
      }
  const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  for (Tag t = 1; t <= 6; ++t) s.tag_names[t] = names[t - 1];
  return s;
}

std::vector<Vec3> voxel_seeds(const VoxelShape& shape) {
  const int nx = static_cast<int>(shape.xs.size()) - 1, ny = static_cast<int>(shape.ys.size()) - 1,
            nz = static_cast<int>(shape.zs.size()) - 1;
  const auto occ = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && shape.occupied(i, j, k);
  };
  std::vector<Vec3> seeds;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (occ(i, j, k))
          seeds.push_back({0.5 * (shape.xs[i] + shape.xs[i + 1]), 0.5 * (shape.ys[j] + shape.ys[j + 1]),
                           0.5 * (shape.zs[k] + shape.zs[k + 1])});
  for (int k = 1; k < nz; ++k)
    for (int j = 1; j < ny; ++j)
      for (int i = 1; i < nx; ++i) {
        bool all = true;
        for (int d = 0; d < 8 && all; ++d) all = occ(i - (d & 1), j - ((d >> 1) & 1), k - ((d >> 2) & 1));
        if (all) seeds.push_back({shape.xs[i], shape.ys[j], shape.zs[k]});
      }
  return seeds;
}

std::vector<double> uniform_coordinates(double lo, double hi, int cells) {
  std::vector<double> c(cells + 1);
  for (int i = 0; i <= cells; ++i) c[i] = lo + (hi - lo) * i / cells;
  c[cells] = hi;
  return c;
}

std::vector<double> graded_coordinates(double lo, double hi, double first, double last) {
  // Sizes first * r^i summing to the length; solve for the count, then rescale.
  const double length = hi - lo;
  const double r = (length - first) / (length - last);  // geometric series with last term `last`
  std::vector<double> sizes;
  for (double s = first; s < last * 1.0001 && sizes.size() < 10000; s *= r) sizes.push_back(s);
  double total = 0.0;
  for (double s : sizes) total += s;
  std::vector<double> c{lo};
  for (double s : sizes) c.push_back(c.back() + s * length / total);
  c.back() = hi;
  return c;
}

SurfaceMesh icosphere(int level, double radius) {
  SurfaceMesh s;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double raw[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : raw) s.points.push_back(normalized(Vec3{p[0], p[1], p[2]}));
  s.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<Index, Index>, Index> mid;
    const auto midpoint = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      const auto [it, fresh] = mid.try_emplace({key.first, key.second}, static_cast<Index>(s.points.size()));
      if (fresh) s.points.push_back(normalized(0.5 * (s.points[a] + s.points[b])));
      return it->second;
    };
    std::vector<TriangleIds> next;
    for (const TriangleIds& f : s.triangles) {
      const Index ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    s.triangles = next;
  }
  for (Vec3& p : s.points) p = radius * p;
  s.tags.assign(s.triangles.size(), 1);
  s.tag_names[1] = "sphere";
  return s;
}

namespace {
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Closest point on a triangle (Ericson, Real-Time Collision Detection 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return distance(p, a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return distance(p, b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return distance(p, a + (d1 / (d1 - d3)) * ab);
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return distance(p, c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return distance(p, a + (d2 / (d2 - d6)) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return distance(p, b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
  const double denom = 1.0 / (va + vb + vc);
  return distance(p, a + (vb * denom) * ab + (vc * denom) * ac);
}
}  // namespace

std::vector<Vec3> lattice_seeds(const SurfaceMesh& surface, double h, double clearance,
                                const std::function<bool(const Vec3&)>& inside) {
  Box3 box;
  for (const Vec3& p : surface.points) box.add(p);
  std::vector<Vec3> seeds;
  for (int pass = 0; pass < 2; ++pass) {
    const double shift = pass ? 0.5 * h : 0.0;
    for (double z = box.lo.z + shift; z <= box.hi.z; z += h)
      for (double y = box.lo.y + shift; y <= box.hi.y; y += h)
        for (double x = box.lo.x + shift; x <= box.hi.x; x += h) {
          const Vec3 p{x, y, z};
          if (!inside(p)) continue;
          double d = HUGE_VAL;
          for (Index t = 0; t < surface.size() && d >= clearance; ++t) {
            const auto c = surface.corners(t);
            d = std::min(d, point_triangle_distance(p, c[0], c[1], c[2]));
          }
          if (d >= clearance) seeds.push_back(p);
        }
  }
  return seeds;
}

SurfaceMesh schonhardt_prism(double twist_deg) {
  SurfaceMesh s;
  const double pi = std::acos(-1.0);
  const double twist = twist_deg * pi / 180.0;
  for (int i = 0; i < 3; ++i) s.points.push_back({std::cos(2 * pi * i / 3), std::sin(2 * pi * i / 3), 0.0});
  for (int i = 0; i < 3; ++i)
    s.points.push_back({std::cos(2 * pi * i / 3 + twist), std::sin(2 * pi * i / 3 + twist), 1.0});
  const Vec3 centre{0.0, 0.0, 0.5};
  const auto outward = [&](TriangleIds f) {
    if (orient3d(s.points[f[0]], s.points[f[1]], s.points[f[2]], centre) != Orientation::Negative)
      std::swap(f[1], f[2]);
    return f;
  };
  s.triangles.push_back(outward({0, 1, 2}));
  s.triangles.push_back(outward({3, 4, 5}));
  for (Index i = 0; i < 3; ++i) {
    const Index a = i, b = (i + 1) % 3, ta = 3 + i, tb = 3 + (i + 1) % 3;
    // Quad a, b, tb, ta. Diagonal a-tb is reflex when ta lies outside the plane of
    // (a, b, tb) seen from the centre, i.e. on the same side of it as nothing of the solid.
    const TriangleIds t1 = outward({a, b, tb});
    const bool a_tb_reflex = orient3d(s.points[t1[0]], s.points[t1[1]], s.points[t1[2]], s.points[ta]) ==
                             Orientation::Positive;
    if (a_tb_reflex) {
      s.triangles.push_back(t1);
      s.triangles.push_back(outward({a, tb, ta}));
    } else {
      s.triangles.push_back(outward({a, b, ta}));
      s.triangles.push_back(outward({b, tb, ta}));
    }
  }
  s.tags.assign(s.triangles.size(), 1);
  s.tag_names[1] = "wall";
  return s;
}

SurfaceMesh single_tet() {
  SurfaceMesh s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.triangles = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};  // normals out of the unit tet
  s.tags = {1, 2, 3, 4};
  s.tag_names = {{1, "a"}, {2, "b"}, {3, "c"}, {4, "d"}};
  return s;
}

SurfaceMesh merge(const SurfaceMesh& a, const SurfaceMesh& b) {
  SurfaceMesh s = a;
  const Index offset = static_cast<Index>(a.points.size());
  s.points.insert(s.points.end(), b.points.begin(), b.points.end());
  for (TriangleIds f : b.triangles) s.triangles.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  s.tags.insert(s.tags.end(), b.tags.begin(), b.tags.end());
  for (const auto& [tag, name] : b.tag_names) s.tag_names.emplace(tag, name);
  return s;
}

}  // namespace tetfront::test
