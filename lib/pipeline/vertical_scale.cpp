#include "pipeline/vertical_scale.hpp"

#include <cmath>

namespace tetfront {

double exact_vertical_scale(double requested) { return std::exp2(std::round(std::log2(requested))); }

Vec3 stretch_z(Vec3 p, double scale) { return {p.x, p.y, p.z * scale}; }

std::vector<Vec3> stretch_z(std::vector<Vec3> points, double scale) {
  for (Vec3& p : points) p.z *= scale;
  return points;
}

SurfaceMesh stretch_z(SurfaceMesh surface, double scale) {
  surface.points = stretch_z(std::move(surface.points), scale);
  return surface;
}

TetMesh stretch_z(TetMesh mesh, double scale) {
  mesh.points = stretch_z(std::move(mesh.points), scale);
  return mesh;
}

}  // namespace tetfront
