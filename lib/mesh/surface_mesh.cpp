#include "mesh/surface_mesh.hpp"

#include <fmt/format.h>

namespace tetfront {

double enclosed_volume(const SurfaceMesh& surface) {
  // Sum of signed volumes of the tets (origin, facet): exact for a closed surface. The points
  // are shifted to the bounding-box centre first, so that a mesh far from the origin (UTM
  // coordinates) does not lose its digits to cancellation.
  Box3 box;
  for (const Vec3& p : surface.points) box.add(p);
  const Vec3 centre = box.empty() ? Vec3{} : 0.5 * (box.lo + box.hi);
  double six_volume = 0.0;
  for (const TriangleIds& f : surface.triangles) {
    const Vec3 a = surface.points[f[0]] - centre;
    const Vec3 b = surface.points[f[1]] - centre;
    const Vec3 c = surface.points[f[2]] - centre;
    six_volume += dot(a, cross(b, c));
  }
  return six_volume / 6.0;
}

std::string tag_name(const TagNames& names, Tag tag) {
  const auto it = names.find(tag);
  return it != names.end() ? it->second : fmt::format("tag{}", tag);
}

}  // namespace tetfront
