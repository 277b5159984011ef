#include "pipeline/outputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <map>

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

// A file name (one path component) of at most this many bytes: NAME_MAX (255 on Linux file
// systems) less what the temporary ".<name>.tmp.<pid>[.N]" adds around it.
constexpr std::size_t kNameMax = 255;
constexpr std::size_t kTemporaryExtra = 1 + 5 + 10 + 4;
// The slivers the report lists one by one (all are counted).
constexpr std::size_t kMaxSliversListed = 1000;

InputLocation target_location(const deck::Deck& deck, const OutputTarget& target) {
  if (target.where.line > 0) return deck.locate(target.where);
  return location_in(target.file.string());
}

// Creates and removes a probe file in `folder`: the one sure way to know that a file can be
// created there (permissions, read-only mounts, /proc, ACLs). Returns errno, or 0.
int probe_folder(const fs::path& folder) {
  const fs::path probe = folder / fmt::format(".tetfront-probe.{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return errno == EEXIST ? 0 : errno;
  ::close(fd);
  ::unlink(probe.c_str());
  return 0;
}

}  // namespace

std::vector<OutputTarget> output_targets(const deck::Deck& deck, const fs::path& output_dir) {
  std::vector<OutputTarget> targets;
  for (const deck::OutputSpec& spec : deck.output) {
    const fs::path file = spec.file.is_absolute() ? spec.file : output_dir / spec.file;
    if (spec.format != MeshFormat::TetGen) {
      targets.push_back({file, spec.where});
      continue;
    }
    fs::path base = file;
    base.replace_extension();
    for (const char* part : {".node", ".ele", ".face"}) targets.push_back({fs::path(base) += part, spec.where});
  }
  if (deck.report)
    targets.push_back({deck.report->is_absolute() ? *deck.report : output_dir / *deck.report, deck.report_where});
  return targets;
}

void check_output_targets(const deck::Deck& deck, const fs::path& output_dir, bool create_output_dir) {
  std::error_code ec;
  const bool dir_missing = create_output_dir && !fs::exists(output_dir, ec);
  std::map<fs::path, int> probed;  // folder -> errno of its probe
  if (dir_missing) {
    // The folder is made when the first file is written: its nearest existing ancestor must
    // let it be made.
    fs::path ancestor = fs::absolute(output_dir, ec).lexically_normal();
    while (!ancestor.empty() && !fs::exists(ancestor, ec) && ancestor != ancestor.root_path()) ancestor = ancestor.parent_path();
    if (!fs::is_directory(ancestor, ec))
      throw InputError(location_in(output_dir.string()),
                       fmt::format("cannot create the output folder: '{}' is not a folder", ancestor.string()),
                       "choose another folder with -o");
    if (const int error = probe_folder(ancestor); error != 0)
      throw InputError(location_in(output_dir.string()),
                       fmt::format("cannot create the output folder in '{}' ({})", ancestor.string(), std::strerror(error)),
                       "choose another folder with -o");
  } else if (create_output_dir && !fs::is_directory(output_dir, ec)) {
    throw InputError(location_in(output_dir.string()), "the output folder is a file, not a folder",
                     "choose another folder with -o");
  }
  std::map<fs::path, const OutputTarget*> seen;  // the resolved targets: two may not meet
  const std::vector<OutputTarget> targets = output_targets(deck, output_dir);
  for (const OutputTarget& target : targets) {
    const InputLocation where = target_location(deck, target);
    const fs::path resolved = fs::absolute(target.file, ec).lexically_normal();
    if (const auto [at, added] = seen.try_emplace(resolved, &target); !added)
      throw InputError(where, fmt::format("'{}' would be written twice (also as '{}')", target.file.string(),
                                          at->second->file.string()),
                       "give each output and the report its own file");
    const std::string name = target.file.filename().string();
    if (name.size() + kTemporaryExtra > kNameMax)
      throw InputError(where, fmt::format("the output file name is {} bytes long; at most {} fit the file system "
                                          "with the temporary file's extra characters", name.size(),
                                          kNameMax - kTemporaryExtra),
                       "choose a shorter name");
    for (const fs::path& part : target.file.parent_path())
      if (part.string().size() > kNameMax)
        throw InputError(where, fmt::format("a folder name in the output path is {} bytes long; the file system "
                                            "allows {}", part.string().size(), kNameMax));
    const fs::path folder = target.file.parent_path().empty() ? fs::path(".") : target.file.parent_path();
    if (dir_missing && folder.lexically_normal() == (output_dir / "x").parent_path().lexically_normal())
      continue;  // run creates it
    const auto status = fs::status(folder, ec);
    if (!fs::exists(status))
      throw InputError(where, fmt::format("cannot write '{}': folder '{}' does not exist", target.file.string(),
                                          folder.string()),
                       "create it first: only the output folder (-o) is created by tetfront");
    if (!fs::is_directory(status))
      throw InputError(where, fmt::format("cannot write '{}': '{}' is not a folder", target.file.string(),
                                          folder.string()));
    if (fs::is_directory(target.file, ec))
      throw InputError(where, fmt::format("cannot write '{}': a folder of that name exists", target.file.string()));
    auto [at, added] = probed.try_emplace(folder, 0);
    if (added) at->second = probe_folder(folder);
    if (at->second != 0)
      throw InputError(where, fmt::format("cannot write '{}': no file can be created in folder '{}' ({})",
                                          target.file.string(), folder.string(), std::strerror(at->second)),
                       at->second == EACCES || at->second == EPERM ? "check the folder's permissions, or choose another with -o"
                                                                   : "choose another folder with -o");
  }
}

Outputs::Outputs(const deck::Deck& deck, const fs::path& output_dir) : deck_(deck), dir_(output_dir) {
  check_output_targets(deck, dir_, true);
}

void Outputs::create_output_dir() const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    throw InputError(location_in(dir_.string()), "cannot create the output folder: " + ec.message(),
                     "choose another folder with -o");
  }
}

fs::path Outputs::dump_path(Stage stage) const {
  create_output_dir();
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

std::vector<WrittenFile> Outputs::write_all(const TetMesh& mesh, const RunResult& result, StageReport& write_stage) const {
  create_output_dir();
  PendingFiles pending;
  for (const deck::OutputSpec& spec : deck_.output) {
    const fs::path file = spec.file.is_absolute() ? spec.file : dir_ / spec.file;
    for (auto& written : write_tet_mesh_pending(mesh, file, spec.format)) pending.push_back(std::move(written));
  }
  write_stage.add("files", static_cast<double>(pending.size()));
  if (deck_.report) {
    std::vector<WrittenFile> meshes;
    for (const auto& file : pending) meshes.push_back({file->target(), file->bytes_written(), file->content_hash()});
    const std::string json = report_json(result, write_stage, meshes);
    pending.push_back(std::make_unique<AtomicFile>(deck_.report->is_absolute() ? *deck_.report : dir_ / *deck_.report));
    pending.back()->write(json);
    pending.back()->finish();
  }
  // Only now, with every file complete, are they renamed into place.
  const std::vector<WrittenFile> written = publish_all(pending);
  log_written(written);
  return written;
}

std::string Outputs::report_json(const RunResult& result, const StageReport& write_stage,
                                 const std::vector<WrittenFile>& meshes) const {
  JsonWriter json;
  json.begin_object();
  json.field("tetfront_report", 1);
  json.field("deck", deck_.name);
  json.field("seed", static_cast<std::uint64_t>(deck_.seed));
  if (result.crs) {  // the CRS of the mesh's x and y (coastal decks whose files or deck name one)
    json.key("crs").begin_object();
    json.field("id", result.crs->id);
    json.field("name", result.crs->name);
    json.field("wkt", result.crs->wkt);
    json.end_object();
  }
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
  if (result.skewness) {
    const SkewnessStats& skew = *result.skewness;
    json.key("skewness").begin_object();
    json.field("definition", "OpenFOAM's face skewness (checkMesh), in the mesh's coordinates");
    json.field("limit", kFoamSkewnessLimit);
    json.field("boundary_skewness_max", skew.boundary_max);
    json.field("boundary_faces_over_limit", static_cast<std::uint64_t>(skew.boundary_over_limit));
    json.field("interior_skewness_max", skew.interior_max);
    json.field("interior_faces_over_limit", static_cast<std::uint64_t>(skew.interior_over_limit));
    json.end_object();
  }
  // The count, then the worst kMaxSliversListed (smallest dihedral first, ties by tet): a real
  // coast at vertical_scale 1 can leave 239k, a 71 MB report when all were listed.
  std::vector<repair::Sliver> listed = result.slivers_left;
  std::sort(listed.begin(), listed.end(), [](const repair::Sliver& a, const repair::Sliver& b) {
    return a.min_dihedral_deg != b.min_dihedral_deg ? a.min_dihedral_deg < b.min_dihedral_deg : a.tet < b.tet;
  });
  if (listed.size() > kMaxSliversListed) listed.resize(kMaxSliversListed);
  std::size_t forced = 0;
  for (const repair::Sliver& s : result.slivers_left) forced += s.forced_by_surface ? 1 : 0;
  json.field("slivers_left_count", static_cast<std::uint64_t>(result.slivers_left.size()));
  json.field("slivers_left_forced_by_surface", static_cast<std::uint64_t>(forced));
  json.key("slivers_left").begin_array();
  for (const repair::Sliver& s : listed) {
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
      for (Index f : s.facets)
        if (f != kNoIndex) json.value(static_cast<std::uint64_t>(f));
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
  return json.str();
}

}  // namespace tetfront
