#include "pipeline/outputs.hpp"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "core/json_writer.hpp"
#include "io/atomic_file.hpp"
#include "io/write_mesh.hpp"
#include "pipeline/vertical_scale.hpp"
#include "quality/quality_report.hpp"

namespace tetfront {
namespace {

namespace fs = std::filesystem;

// Sizes and hashes come from the writers, which count and hash the bytes as they write them.
void log_written(const std::vector<WrittenFile>& files) {
  for (const WrittenFile& file : files)
    spdlog::info("wrote {} ({} bytes, fnv1a64 {})", file.path.string(), file.bytes, file.fnv1a64_hex());
}

// Figures that measure time differ from run to run: they go to the log, never into a file.
bool is_timing(const std::string& name) {
  return name.find("seconds") != std::string::npos || name.find("time") != std::string::npos ||
         name.find("per_second") != std::string::npos;
}

}  // namespace

Outputs::Outputs(const deck::Deck& deck, const fs::path& output_dir) : deck_(deck), dir_(output_dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    throw InputError(location_in(dir_.string()), "cannot create the output folder: " + ec.message(),
                     "choose another folder with -o");
  }
}

fs::path Outputs::dump_path(Stage stage) const {
  const fs::path folder = dir_ / "stages";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(location_in(folder.string()), "cannot create the folder for --dump-stages: " + ec.message());
  return folder / fmt::format("{:02}-{}.vtu", static_cast<int>(stage) + 1, stage_name(stage));
}

fs::path Outputs::dump_surface(Stage stage, const SurfaceMesh& surface) const {
  // VTU for ParaView, and MSH 2.2 beside it for Gmsh, which does not read VTU.
  const fs::path file = dump_path(stage);
  log_written(write_surface_mesh(surface, file, MeshFormat::Vtu));
  fs::path msh = file;
  msh.replace_extension(".msh");
  log_written(write_surface_mesh(surface, msh, MeshFormat::Msh22));
  return file;
}

fs::path Outputs::dump_points(Stage stage, const std::vector<Vec3>& points, const SizingField& sizing,
                              double vertical_scale) const {
  const fs::path file = dump_path(stage);
  std::vector<double> spacing(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) spacing[i] = sizing.spacing_at(points[i]);
  log_written({write_points_vtu(stretch_z(points, 1.0 / vertical_scale), spacing, "target_spacing", file)});
  return file;
}

fs::path Outputs::dump_mesh(Stage stage, const TetMesh& mesh) const {
  const fs::path file = dump_path(stage);
  log_written(write_tet_mesh(mesh, file, MeshFormat::Vtu));
  return file;
}

std::vector<WrittenFile> Outputs::write_meshes(const TetMesh& mesh, StageReport& report) const {
  std::vector<WrittenFile> written;
  for (const deck::OutputSpec& spec : deck_.output) {
    const fs::path file = spec.file.is_absolute() ? spec.file : dir_ / spec.file;
    const std::vector<WrittenFile> files = write_tet_mesh(mesh, file, spec.format);
    log_written(files);
    written.insert(written.end(), files.begin(), files.end());
  }
  report.add("files", static_cast<double>(written.size()));
  return written;
}

std::optional<fs::path> Outputs::write_report(const RunResult& result, const StageReport& write_stage,
                                              const std::vector<WrittenFile>& meshes) const {
  if (!deck_.report) return std::nullopt;
  const fs::path file = deck_.report->is_absolute() ? *deck_.report : dir_ / *deck_.report;
  JsonWriter json;
  json.begin_object();
  json.field("tetfront_report", 1);
  json.field("deck", deck_.name);
  json.field("seed", static_cast<std::uint64_t>(deck_.seed));
  json.key("stages").begin_array();
  auto write_stage_report = [&](const StageReport& stage) {
    json.begin_object();
    json.field("stage", stage.stage);
    json.key("figures").begin_object();
    for (const auto& [name, value] : stage.figures)
      if (!is_timing(name)) json.field(name, value);
    json.end_object();
    json.key("notes").begin_array();
    for (const std::string& note : stage.notes) json.value(note);
    json.end_array();
    json.end_object();
  };
  for (const StageReport& stage : result.stages) write_stage_report(stage);
  write_stage_report(write_stage);
  json.end_array();
  if (result.quality) {
    json.key("quality");
    write_quality_json(json, *result.quality);
  }
  if (result.quality_stretched) {
    json.key("quality_stretched");
    write_quality_json(json, *result.quality_stretched);
  }
  if (result.quality_front) {
    json.key("quality_front");
    write_quality_json(json, *result.quality_front);
  }
  json.key("slivers_left").begin_array();
  for (const repair::Sliver& s : result.slivers_left) {
    json.begin_object();
    json.field("tet", static_cast<std::uint64_t>(s.tet));
    json.key("centroid").begin_array();
    json.value(s.centroid.x).value(s.centroid.y).value(s.centroid.z);
    json.end_array();
    json.field("min_dihedral_deg", s.min_dihedral_deg);
    json.field("max_dihedral_deg", s.max_dihedral_deg);
    json.field("forced_by_surface", s.forced_by_surface);
    if (s.boundary_edge_angle_deg > 0.0) json.field("boundary_edge_angle_deg", s.boundary_edge_angle_deg);
    if (s.forced_by_surface) {
      json.key("boundary_faces").begin_array();
      json.value(static_cast<std::uint64_t>(s.facets[0])).value(static_cast<std::uint64_t>(s.facets[1]));
      json.end_array();
    }
    json.end_object();
  }
  json.end_array();
  json.key("outputs").begin_array();
  for (const deck::OutputSpec& spec : deck_.output) {
    const fs::path mesh_file = spec.file.is_absolute() ? spec.file : dir_ / spec.file;
    json.begin_object();
    json.field("file", spec.file.generic_string());
    json.field("format", format_extension(spec.format));
    const auto written = std::find_if(meshes.begin(), meshes.end(), [&](const WrittenFile& w) { return w.path == mesh_file; });
    if (written == meshes.end()) throw InternalError("the report lists an output that was not written: " + mesh_file.string());
    json.field("fnv1a64", written->fnv1a64_hex());
    json.end_object();
  }
  json.end_array();
  json.end_object();
  AtomicFile out(file);
  out.write(json.str());
  out.commit();
  log_written({written_file(out)});
  return file;
}

}  // namespace tetfront
