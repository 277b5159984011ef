#include "io/read_mesh.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "io/detail/readers.hpp"
#include "io/detail/tags.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront {

TetMesh read_tet_mesh(const std::filesystem::path& path) {
  using namespace io_detail;
  const std::string ext = lower_extension(path);
  const std::string file = path.string();
  TetMesh mesh;
  if (ext == ".msh") {
    mesh = read_msh(read_whole_file(path), file);
  } else if (ext == ".vtu") {
    mesh = read_vtu(read_whole_file(path), file);
  } else if (ext == ".mesh") {
    mesh = read_medit(read_whole_file(path), file);
  } else if (ext == ".node" || ext == ".ele" || ext == ".face" || ext.empty()) {
    std::filesystem::path base = path;
    if (!ext.empty()) base.replace_extension();
    mesh = read_tetgen(base);
  } else {
    throw InputError(location_in(file), fmt::format("unknown tet mesh format '{}'", ext),
                     "known extensions: .msh .vtu .mesh .node .ele .face");
  }
  normalize_tags(mesh.tet_regions, mesh.region_names);
  normalize_tags(mesh.boundary_tags, mesh.boundary_names);
  spdlog::debug("read {}: {} points, {} tets, {} boundary triangles", file, mesh.points.size(), mesh.tets.size(),
                mesh.boundary.size());
  return mesh;
}

std::string read_file_content(const std::filesystem::path& path) { return io_detail::read_whole_file(path); }

}  // namespace tetfront
