#include "mesh/tet_mesh.hpp"

namespace tetfront {

SurfaceMesh boundary_surface(const TetMesh& mesh) {
  SurfaceMesh surface;
  surface.points = mesh.points;
  surface.triangles = mesh.boundary;
  surface.tags = mesh.boundary_tags;
  surface.tag_names = mesh.boundary_names;
  return surface;
}

}  // namespace tetfront
