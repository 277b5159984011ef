// Format choice, precondition checks and dispatch for the writers (write_mesh.hpp).
#include "io/write_mesh.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

#include "io/detail/mesh_view.hpp"
#include "io/detail/text_cursor.hpp"

namespace tetfront {

namespace io_detail {

void check_view(const MeshView& mesh, const std::filesystem::path& path) {
  auto bug = [&](const std::string& what) {
    throw InternalError(fmt::format("writing {}: {} (a bug upstream of the writer: please report it with the deck)",
                                    path.string(), what));
  };
  if (mesh.tets.size() != mesh.regions.size()) bug(fmt::format("{} tets but {} region tags", mesh.tets.size(), mesh.regions.size()));
  if (mesh.triangles.size() != mesh.triangle_tags.size())
    bug(fmt::format("{} triangles but {} boundary tags", mesh.triangles.size(), mesh.triangle_tags.size()));
  const std::size_t n = mesh.points.size();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (Index v : mesh.tets[t])
      if (v >= n) bug(fmt::format("tet {} refers to point {} of {}", t, v, n));
    if (mesh.regions[t] < 1) bug(fmt::format("tet {} has region tag {} (tags must be >= 1)", t, mesh.regions[t]));
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (Index v : mesh.triangles[t])
      if (v >= n) bug(fmt::format("triangle {} refers to point {} of {}", t, v, n));
    if (mesh.triangle_tags[t] < 1) bug(fmt::format("triangle {} has tag {} (tags must be >= 1)", t, mesh.triangle_tags[t]));
  }
}

std::vector<Tag> used_tags(std::span<const Tag> tags, const TagNames* names) {
  // Few distinct tags among many cells, in runs: a sorted insert on a change of tag costs one
  // comparison per cell (a sort of a copy of the tags cost ~100 instructions per tet).
  std::vector<Tag> used;
  for (std::size_t i = 0; i < tags.size(); ++i) {
    if (i > 0 && tags[i] == tags[i - 1]) continue;
    const auto at = std::lower_bound(used.begin(), used.end(), tags[i]);
    if (at == used.end() || *at != tags[i]) used.insert(at, tags[i]);
  }
  if (names != nullptr) {
    for (const auto& [tag, name] : *names)
      if (tag >= 1 && !std::binary_search(used.begin(), used.end(), tag)) used.insert(std::lower_bound(used.begin(), used.end(), tag), tag);
  }
  return used;
}

std::string clean_name(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    if (c == '"') c = '\'';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

void write_name_comments(TextSink& out, std::string_view kind, const std::vector<Tag>& tags, const TagNames* names) {
  for (Tag t : tags) {
    const auto it = names->find(t);
    if (it != names->end()) out.print("# tetfront {} {} {}\n", kind, t, clean_name(it->second));
  }
}

}  // namespace io_detail

MeshFormat format_from_path(const std::filesystem::path& path, std::string_view explicit_format) {
  if (!explicit_format.empty()) {
    if (const auto format = format_from_name(explicit_format)) return *format;
    throw InputError(location_in(path.string()), fmt::format("unknown mesh format '{}'", explicit_format),
                     fmt::format("known formats: {}", kKnownFormatNames));
  }
  if (const auto format = format_from_extension(path)) return *format;
  const std::string ext = io_detail::lower_extension(path);
  throw InputError(location_in(path.string()),
                   ext.empty() ? std::string("the output file has no extension")
                               : fmt::format("unknown mesh file extension '{}'", ext),
                   fmt::format("known extensions: {}", kKnownMeshExtensions));
}

namespace {

PendingFiles write_view_pending(const io_detail::MeshView& view, const std::filesystem::path& path, MeshFormat format) {
  using namespace io_detail;
  check_view(view, path);
  PendingFiles files;
  if (format == MeshFormat::TetGen) {
    std::filesystem::path base = path;
    const std::string ext = lower_extension(path);
    if (ext == ".node" || ext == ".ele" || ext == ".face") base.replace_extension();
    for (const char* part : {".node", ".ele", ".face"}) {
      std::filesystem::path file = base;
      file += part;
      files.push_back(std::make_unique<AtomicFile>(file));
    }
    write_tetgen(view, *files[0], *files[1], *files[2]);
  } else {
    files.push_back(std::make_unique<AtomicFile>(path));
    AtomicFile& file = *files.front();
    switch (format) {
      case MeshFormat::Msh22: write_msh22(view, file); break;
      case MeshFormat::Msh41: write_msh41(view, file); break;
      case MeshFormat::Vtu: write_vtu(view, file); break;
      case MeshFormat::Medit: write_medit(view, file); break;
      case MeshFormat::TetGen: break;
    }
  }
  for (const auto& file : files) file->finish();
  spdlog::debug("wrote {}: {} points, {} tets, {} triangles (not yet published)", path.string(), view.points.size(),
                view.tets.size(), view.triangles.size());
  return files;
}

std::vector<WrittenFile> write_view(const io_detail::MeshView& view, const std::filesystem::path& path,
                                    MeshFormat format) {
  PendingFiles files = write_view_pending(view, path, format);
  return publish_all(files);
}

}  // namespace

std::vector<WrittenFile> publish_all(const PendingFiles& files) {
  std::vector<AtomicFile*> all;
  for (const auto& file : files) all.push_back(file.get());
  commit_all(all);
  std::vector<WrittenFile> written;
  for (const auto& file : files) written.push_back(written_file(*file));
  return written;
}

PendingFiles write_tet_mesh_pending(const TetMesh& mesh, const std::filesystem::path& path, MeshFormat format) {
  return write_view_pending({mesh.points, mesh.tets, mesh.tet_regions, mesh.boundary, mesh.boundary_tags,
                             &mesh.region_names, &mesh.boundary_names},
                            path, format);
}

std::vector<WrittenFile> write_tet_mesh(const TetMesh& mesh, const std::filesystem::path& path, MeshFormat format) {
  PendingFiles files = write_tet_mesh_pending(mesh, path, format);
  return publish_all(files);
}

std::vector<WrittenFile> write_surface_mesh(const SurfaceMesh& surface, const std::filesystem::path& path,
                                            MeshFormat format) {
  if (format == MeshFormat::TetGen)
    throw InputError(location_in(path.string()), "TetGen files hold tet meshes, not surfaces",
                     "write the surface as .msh, .vtu or .mesh");
  const TagNames no_regions;
  return write_view({surface.points, {}, {}, surface.triangles, surface.tags, &no_regions, &surface.tag_names}, path, format);
}

}  // namespace tetfront
