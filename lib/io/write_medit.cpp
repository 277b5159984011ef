// Medit ASCII .mesh writer (layout in write_mesh.hpp). 1-based indices. Cost O(mesh size).
#include "io/detail/mesh_view.hpp"

namespace tetfront::io_detail {

void write_medit(const MeshView& mesh, AtomicFile& file) {
  TextSink out(file);
  out.print("MeshVersionFormatted 2\n\nDimension 3\n\n");
  write_name_comments(out, "boundary", used_tags(mesh.triangle_tags, mesh.boundary_names), mesh.boundary_names);
  write_name_comments(out, "region", used_tags(mesh.regions, mesh.region_names), mesh.region_names);
  out.print("\nVertices\n{}\n", mesh.points.size());
  for (const Vec3& p : mesh.points) out.print_compiled(FMT_COMPILE("{:.17g} {:.17g} {:.17g} 0\n"), p.x, p.y, p.z);
  if (!mesh.triangles.empty()) {
    out.print("\nTriangles\n{}\n", mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const TriangleIds& f = mesh.triangles[i];
      out.print_compiled(FMT_COMPILE("{} {} {} {}\n"), f[0] + 1, f[1] + 1, f[2] + 1, mesh.triangle_tags[i]);
    }
  }
  if (!mesh.tets.empty()) {
    out.print("\nTetrahedra\n{}\n", mesh.tets.size());
    for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
      const TetIds& e = mesh.tets[i];
      out.print_compiled(FMT_COMPILE("{} {} {} {} {}\n"), e[0] + 1, e[1] + 1, e[2] + 1, e[3] + 1, mesh.regions[i]);
    }
  }
  out.print("\nEnd\n");
  out.flush();
}

}  // namespace tetfront::io_detail
