// Helpers shared by the remesh tests: inputs (a coarse icosphere, a box of 12 skinny facets) and
// independent measures of an output (validity, edge lengths against a spacing, angles).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "mesh/adjacency.hpp"
#include "surface/check.hpp"
#include "surface/orient.hpp"
#include "surface/remesh.hpp"
#include "surface/shapes.hpp"

namespace tetfront::remesh_test {

inline constexpr double kPi = 3.14159265358979323846;

// The 320-facet icosahedral sphere of radius 1 at the origin (shapes.hpp: n = 4 per edge).
inline SurfaceMesh icosphere_320() {
  ShapeSpec spec;
  spec.kind = ShapeKind::Sphere;
  spec.radius = 1.0;
  return mesh_shape(spec, 1.0515 / 4.0);
}

// The box [0,3] x [0,1] x [0,0.5] as 12 triangles (two per face, each face's diagonal), outward,
// one tag per face (1..6) when `tags_per_face`, else tag 1.
inline SurfaceMesh skinny_box(bool tags_per_face) {
  SurfaceMesh m;
  const double X = 3.0, Y = 1.0, Z = 0.5;
  for (int i = 0; i < 8; ++i) m.points.push_back({(i & 1) ? X : 0.0, (i & 2) ? Y : 0.0, (i & 4) ? Z : 0.0});
  // Faces as quads (outward, counter-clockwise seen from outside).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int q = 0; q < 6; ++q) {
    const auto* v = quads[q];
    m.triangles.push_back({Index(v[0]), Index(v[1]), Index(v[2])});
    m.triangles.push_back({Index(v[0]), Index(v[2]), Index(v[3])});
    m.tags.push_back(tags_per_face ? q + 1 : 1);
    m.tags.push_back(tags_per_face ? q + 1 : 1);
  }
  return m;
}

inline double mean_edge_length(const SurfaceMesh& m) {
  const EdgeTriangles et = build_edge_triangles(m);
  double sum = 0.0;
  for (const EdgeKey& e : et.edges) sum += distance(m.points[e[0]], m.points[e[1]]);
  return sum / static_cast<double>(et.edges.size());
}

struct Measures {
  double min_angle_deg = 180.0;
  double within_1_5 = 0.0;      // fraction of edges within [s/1.5, 1.5 s] of s at their midpoint
  double mean_ratio = 0.0;      // mean of length / s
  double max_ratio = 0.0, min_ratio = HUGE_VAL;
};

inline Measures measure(const SurfaceMesh& m, const std::function<double(const Vec3&)>& s) {
  Measures r;
  for (Index t = 0; t < m.size(); ++t) {
    const auto c = m.corners(t);
    for (int i = 0; i < 3; ++i) {
      const Vec3 u = c[(i + 1) % 3] - c[i], v = c[(i + 2) % 3] - c[i];
      r.min_angle_deg = std::min(r.min_angle_deg, std::atan2(norm(cross(u, v)), dot(u, v)) * 180.0 / kPi);
    }
  }
  const EdgeTriangles et = build_edge_triangles(m);
  std::size_t within = 0;
  for (const EdgeKey& e : et.edges) {
    const Vec3 a = m.points[e[0]], b = m.points[e[1]];
    const double ratio = distance(a, b) / s(0.5 * (a + b));
    if (ratio >= 1 / 1.5 && ratio <= 1.5) ++within;
    r.mean_ratio += ratio;
    r.max_ratio = std::max(r.max_ratio, ratio);
    r.min_ratio = std::min(r.min_ratio, ratio);
  }
  r.within_1_5 = static_cast<double>(within) / static_cast<double>(et.edges.size());
  r.mean_ratio /= static_cast<double>(et.edges.size());
  return r;
}

// Closed, manifold, no self-intersection (check_surface throws otherwise), and already oriented
// outward as one shell: ordering flips nothing. Returns the ordered surface.
inline OrderedSurface require_valid(const SurfaceMesh& m) {
  check_surface(m);
  return order_surface(m);
}

}  // namespace tetfront::remesh_test
