#include "io/read_surface.hpp"

#include <spdlog/spdlog.h>

#include "io/detail/readers.hpp"
#include "io/detail/tags.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront {

SurfaceMesh read_surface(const std::filesystem::path& path) {
  using namespace io_detail;
  const std::string ext = lower_extension(path);
  const std::string file = path.string();
  auto content_of = [&] { return read_whole_file(path); };
  SurfaceMesh surface;
  if (ext == ".stl") {
    surface = read_stl(content_of(), file);
  } else if (ext == ".obj") {
    surface = read_obj(content_of(), file);
  } else if (ext == ".off") {
    surface = read_off(content_of(), file);
  } else if (ext == ".ply") {
    surface = read_ply(content_of(), file);
  } else if (ext == ".mesh" || ext == ".msh") {
    TetMesh mesh = ext == ".mesh" ? read_medit(content_of(), file) : read_msh(content_of(), file);
    surface.points = std::move(mesh.points);
    surface.triangles = std::move(mesh.boundary);
    surface.tags = std::move(mesh.boundary_tags);
    surface.tag_names = std::move(mesh.boundary_names);
  } else {
    throw InputError(location_in(file), fmt::format("unknown surface format '{}'", ext),
                     "known extensions: .stl .obj .off .ply .mesh .msh");
  }
  if (surface.triangles.empty())
    throw InputError(location_in(file), fmt::format("the surface has no facets ({} points, 0 triangles)", surface.points.size()),
                     "a surface file holds the triangles of a closed boundary");
  normalize_tags(surface.tags, surface.tag_names);
  spdlog::debug("read {}: {} points, {} triangles", file, surface.points.size(), surface.triangles.size());
  return surface;
}

}  // namespace tetfront
