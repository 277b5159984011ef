// Test helpers for the improvers: the validator and boundary checks, and the Kuhn box mesh of tests/unit/quality/box_mesh.hpp with its interior points
// moved by a fixed pseudo-random field (each move halved until every tet around the point stays
// positive by exact orient3d), which leaves slivers and other bad tets for the improvers. The
// boundary points stay where they are.
#pragma once

#include <cstdint>

#include <catch2/catch.hpp>

#include "../quality/box_mesh.hpp"
#include "geom/predicates.hpp"
#include "quality/validate.hpp"

namespace tetfront::test {

// The independent validator against `surface` (positive tets, conforming faces, boundary =
// its facets, volume); fails the test with the validator's summary.
inline void require_valid(const TetMesh& mesh, const SurfaceMesh& surface) {
  const ValidationReport report = validate_mesh(mesh, &surface);
  INFO(report.summary());
  REQUIRE(report.valid());
}

// The same boundary faces, in the same order with the same tags and the same point positions
// bit for bit (the point ids may shift down when a free vertex was removed).
inline void require_same_boundary(const TetMesh& output, const TetMesh& input) {
  REQUIRE(output.boundary.size() == input.boundary.size());
  CHECK(output.boundary_tags == input.boundary_tags);
  for (std::size_t k = 0; k < input.boundary.size(); ++k)
    for (int i = 0; i < 3; ++i) REQUIRE(output.points[output.boundary[k][i]] == input.points[input.boundary[k][i]]);
}

inline TetMesh perturbed_box_mesh(int n, double amplitude, std::uint64_t seed) {
  TetMesh mesh = box_mesh(n);
  std::vector<std::vector<Index>> tets_of(mesh.points.size());
  for (Index t = 0; t < mesh.tets.size(); ++t)
    for (Index v : mesh.tets[t]) tets_of[v].push_back(t);
  std::uint64_t state = seed;
  auto uniform = [&state] {  // splitmix64, in [-1, 1)
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / 4503599627370496.0 - 1.0;
  };
  for (Index v = 0; v < mesh.points.size(); ++v) {
    const Vec3 p = mesh.points[v];
    const bool interior = p.x > 0 && p.x < n && p.y > 0 && p.y < n && p.z > 0 && p.z < n;
    const Vec3 offset{uniform() * amplitude, uniform() * amplitude, uniform() * amplitude};
    if (!interior) continue;
    for (double f = 1.0; f > 1e-3; f *= 0.5) {
      mesh.points[v] = p + f * offset;
      bool positive = true;
      for (Index t : tets_of[v]) {
        const auto c = mesh.corners(t);
        positive = positive && orient3d(c[0], c[1], c[2], c[3]) == Orientation::Positive;
      }
      if (positive) break;
      mesh.points[v] = p;
    }
  }
  return mesh;
}

}  // namespace tetfront::test
