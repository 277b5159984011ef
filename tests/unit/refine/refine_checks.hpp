// Test helpers for divide(): small meshes, and the checks every result must pass, written from
// the output arrays alone (the validator of quality/validate.hpp and plain geometry).
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <catch2/catch.hpp>

#include "../quality/box_mesh.hpp"
#include "geom/predicates.hpp"
#include "geom/tet_measures.hpp"
#include "quality/validate.hpp"
#include "refine/divide.hpp"

namespace tetfront::test {

inline double mesh_volume(const TetMesh& mesh) {
  double sum = 0.0;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    sum += tet_volume(c[0], c[1], c[2], c[3]);
  }
  return sum;
}

inline Vec3 area_vector(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * cross(b - a, c - a); }

// Whether p lies in triangle abc (within a tolerance relative to its size).
inline bool in_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double n2 = dot(n, n);
  const double scale = std::sqrt(std::max({squared_distance(a, b), squared_distance(b, c), squared_distance(c, a)}));
  if (std::abs(dot(p - a, n)) > 1e-12 * scale * std::sqrt(n2)) return false;
  const double u = dot(cross(c - b, p - b), n) / n2, v = dot(cross(a - c, p - c), n) / n2,
               w = dot(cross(b - a, p - a), n) / n2;
  return u >= -1e-12 && v >= -1e-12 && w >= -1e-12;
}

// `out` is a valid division of `in`: the validator passes (with its own boundary as the
// surface), the volume is the input's to 1e-12 relative, the input points keep their ids, and
// the boundary is the input's subdivided: each output face lies inside an input face of the same
// tag with the same orientation, and the area vectors per tag add up to the input's.
inline void require_division_of(const TetMesh& out, const TetMesh& in) {
  const SurfaceMesh surface = boundary_surface(out);
  const ValidationReport report = validate_mesh(out, &surface);
  INFO(report.summary());
  REQUIRE(report.valid());
  const double volume = mesh_volume(in);
  CHECK(std::abs(mesh_volume(out) - volume) <= 1e-12 * volume);
  REQUIRE(out.points.size() >= in.points.size());
  for (Index p = 0; p < in.points.size(); ++p) REQUIRE(out.points[p] == in.points[p]);
  CHECK(out.region_names == in.region_names);
  CHECK(out.boundary_names == in.boundary_names);

  REQUIRE(out.boundary.size() == out.boundary_tags.size());
  std::map<Tag, Vec3> in_area, out_area;
  double total = 0.0;
  for (Index b = 0; b < in.boundary.size(); ++b) {
    const auto& f = in.boundary[b];
    const Vec3 a = area_vector(in.points[f[0]], in.points[f[1]], in.points[f[2]]);
    in_area[in.boundary_tags[b]] += a;
    total += norm(a);
  }
  for (Index b = 0; b < out.boundary.size(); ++b) {
    const auto& f = out.boundary[b];
    const Vec3 p0 = out.points[f[0]], p1 = out.points[f[1]], p2 = out.points[f[2]];
    const Vec3 a = area_vector(p0, p1, p2);
    out_area[out.boundary_tags[b]] += a;
    bool inside = false;
    for (Index k = 0; k < in.boundary.size() && !inside; ++k) {
      if (in.boundary_tags[k] != out.boundary_tags[b]) continue;
      const auto& g = in.boundary[k];
      const Vec3 q0 = in.points[g[0]], q1 = in.points[g[1]], q2 = in.points[g[2]];
      inside = dot(a, area_vector(q0, q1, q2)) > 0 && in_triangle(p0, q0, q1, q2) && in_triangle(p1, q0, q1, q2) &&
               in_triangle(p2, q0, q1, q2);
    }
    INFO("output boundary face " << b);
    REQUIRE(inside);
  }
  REQUIRE(in_area.size() == out_area.size());
  for (const auto& [tag, a] : in_area) CHECK(norm(out_area[tag] - a) <= 1e-12 * total);
}

// One positive tet, its four faces on the boundary with tags 1..4.
inline TetMesh single_tet() {
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0.2, 0.9, 0}, {0.3, 0.4, 1.1}};
  mesh.tets = {{0, 1, 2, 3}};
  mesh.tet_regions = {1};
  for (int i = 0; i < 4; ++i) {
    mesh.boundary.push_back(tet_face(mesh.tets[0], i));
    mesh.boundary_tags.push_back(1 + i);
  }
  mesh.region_names = {{1, "solid"}};
  mesh.boundary_names = {{1, "a"}, {2, "b"}, {3, "c"}, {4, "d"}};
  return mesh;
}

// Two tets on the triangle (0, 1, 2), one above and one below: six boundary faces, tags 1..6.
inline TetMesh bipyramid() {
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0.1, 1, 0}, {0.3, 0.3, 1}, {0.4, 0.2, -0.9}};
  mesh.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  mesh.tet_regions = {1, 1};
  for (Index t = 0; t < 2; ++t)
    for (int i = 0; i < 3; ++i) {  // face 3 of each is the shared triangle
      mesh.boundary.push_back(tet_face(mesh.tets[t], i));
      mesh.boundary_tags.push_back(static_cast<Tag>(1 + mesh.boundary_tags.size()));
    }
  return mesh;
}

// Every call of a target function over a run, so that a test can look at the last round (the
// final leaves, in output order).
struct LeafLog {
  std::vector<refine::LeafView> calls;
  std::vector<refine::LeafView> last(std::size_t leaves) const {
    return {calls.end() - static_cast<std::ptrdiff_t>(leaves), calls.end()};
  }
};

}  // namespace tetfront::test
