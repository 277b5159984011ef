// TetGen .node/.ele/.face writer (layout in write_mesh.hpp): 1-based, like tetgen without -z.
// The three files are written to temporaries; the caller publishes them together (commit_all).
// Cost O(mesh size).
#include "io/detail/mesh_view.hpp"

namespace tetfront::io_detail {

void write_tetgen(const MeshView& mesh, AtomicFile& node_file, AtomicFile& ele_file, AtomicFile& face_file) {
  {
    TextSink out(node_file);
    out.print("{} 3 0 0\n", mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
      const Vec3& p = mesh.points[i];
      out.print_compiled(FMT_COMPILE("{} {:.17g} {:.17g} {:.17g}\n"), i + 1, p.x, p.y, p.z);
    }
    out.flush();
  }
  {
    TextSink out(ele_file);
    // Comments first: meshio's reader allows '#' lines only before the header.
    write_name_comments(out, "region", used_tags(mesh.regions, mesh.region_names), mesh.region_names);
    out.print("{} 4 1\n", mesh.tets.size());
    for (std::size_t i = 0; i < mesh.tets.size(); ++i) {
      const TetIds& e = mesh.tets[i];
      out.print_compiled(FMT_COMPILE("{} {} {} {} {} {}\n"), i + 1, e[0] + 1, e[1] + 1, e[2] + 1, e[3] + 1, mesh.regions[i]);
    }
    out.flush();
  }
  {
    TextSink out(face_file);
    write_name_comments(out, "boundary", used_tags(mesh.triangle_tags, mesh.boundary_names), mesh.boundary_names);
    out.print("{} 1\n", mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const TriangleIds& f = mesh.triangles[i];
      // TetGen lists boundary faces with their normal pointing into the mesh: reversed here,
      // and again by the reader, so files match tetgen's own and round trips are exact.
      out.print_compiled(FMT_COMPILE("{} {} {} {} {}\n"), i + 1, f[0] + 1, f[2] + 1, f[1] + 1, mesh.triangle_tags[i]);
    }
    out.flush();
  }
}

}  // namespace tetfront::io_detail
