#include "quality/skewness.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "mesh/adjacency.hpp"

namespace tetfront {

SkewnessStats face_skewness(const TetMesh& mesh) {
  SkewnessStats stats;
  std::vector<Vec3> centroids(mesh.tets.size());
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    centroids[t] = tet_centroid(c[0], c[1], c[2], c[3]);
  }
  for_each_face(mesh, [&](const FaceKey&, std::span<const Index> entries) {
    if (entries.size() > 2) return;  // non-manifold: not a mesh OpenFOAM reads
    const Index owner = entries[0] / 4;
    const TriangleIds ids = tet_face(mesh.tets[owner], static_cast<int>(entries[0] % 4));
    const std::array<Vec3, 3> face{mesh.points[ids[0]], mesh.points[ids[1]], mesh.points[ids[2]]};
    if (entries.size() == 1) {
      const double s = boundary_face_skewness(face, centroids[owner]);
      if (s > stats.boundary_max) stats.boundary_max = s, stats.worst_boundary_face = (face[0] + face[1] + face[2]) / 3.0;
      if (s > kFoamSkewnessLimit) ++stats.boundary_over_limit;
    } else {
      const double s = interior_face_skewness(face, centroids[owner], centroids[entries[1] / 4]);
      stats.interior_max = std::max(stats.interior_max, s);
      if (s > kFoamSkewnessLimit) ++stats.interior_over_limit;
    }
  });
  return stats;
}

std::string skewness_summary(const SkewnessStats& s) {
  return fmt::format("boundary max {:.3g} ({} over {}), interior max {:.3g} ({} over {})", s.boundary_max,
                     s.boundary_over_limit, kFoamSkewnessLimit, s.interior_max, s.interior_over_limit, kFoamSkewnessLimit);
}

}  // namespace tetfront
