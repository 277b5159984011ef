#include "pipeline/run.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "pipeline/estimate.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"
#include "quality/quality_report.hpp"
#include "quality/validate.hpp"

namespace tetfront {
namespace {

namespace fs = std::filesystem;

std::string format_figure(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) return fmt::format("{}", static_cast<long long>(value));
  return fmt::format("{:.6g}", value);
}

// Runs one stage: times it, wires its progress, logs its figures and notes.
class StageRunner {
 public:
  StageRunner(const RunOptions& options, RunResult& result) : options_(options), result_(result) {}

  template <typename Body>
  auto run(Stage stage, Body&& body) {
    StageReport report;
    report.stage = std::string(stage_name(stage));
    if (options_.progress) report.progress = [this, stage](double f) { options_.progress(stage, f); };
    spdlog::debug("{}: start", stage_name(stage));
    const auto start = std::chrono::steady_clock::now();
    auto value = body(report);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.report_progress(1.0);
    std::string figures;
    for (const auto& [name, v] : report.figures) figures += fmt::format("{}{}={}", figures.empty() ? "" : ", ", name, format_figure(v));
    spdlog::info("{:<7} {:>8.3f} s  {}", stage_name(stage), report.seconds, figures);
    for (const std::string& note : report.notes) spdlog::info("{:<7} {}", stage_name(stage), note);
    result_.stages.push_back(std::move(report));
    result_.last_stage = stage;
    return value;
  }

  bool stop_after(Stage stage) const { return options_.until && *options_.until == stage; }

 private:
  const RunOptions& options_;
  RunResult& result_;
};

// The postcondition of every mesh stage: cheap checks always, the full validator with --check.
void check_mesh(Stage stage, const TetMesh& mesh, const SurfaceMesh& surface, bool full) {
  ValidateOptions options;
  options.check_overlaps = full;
  const ValidationReport report = validate_mesh(mesh, &surface, options);
  spdlog::log(full ? spdlog::level::info : spdlog::level::debug, "{}: mesh {} ({} checks in {:.3f} s)",
              stage_name(stage), report.valid() ? "valid" : "INVALID", full ? "all" : "topology",
              report.seconds);
  if (!report.valid()) {
    throw InternalError(fmt::format(
        "stage '{}' produced an invalid mesh ({} defects); nothing was written:\n{}", stage_name(stage),
        report.defect_count(), report.summary()));
  }
}

}  // namespace

RunResult run_deck(const deck::Deck& deck, const RunOptions& options) {
  RunResult result;
  StageRunner stages(options, result);
  const Outputs outputs(deck, options.output_dir);
  spdlog::info("deck {} ({}), seed {}", deck.name, deck.deck_file.string(), deck.seed);
  spdlog::debug("{}", deck::describe_deck(deck));
  for (const std::string& warning : deck::deck_warnings(deck)) spdlog::warn("{}", warning);
  check_memory(deck, estimate_from_deck(deck), options.max_memory_bytes, "estimated from the shapes and the spacing");
  if (options.threads > 1) spdlog::info("--threads {}: the stages are serial in this version; running on one", options.threads);

  // Thin domains are meshed stretched in z (vertical_scale.hpp): every stage after the surface
  // works in the stretched space; dumps and outputs are mapped back to true coordinates.
  const double scale = exact_vertical_scale(deck.domain.vertical_scale);
  const bool stretched = scale != 1.0;
  if (stretched)
    spdlog::info("meshing with z stretched by {} (domain.vertical_scale {}, rounded to a power of two so that the "
                 "mapping back is exact)", scale, deck.domain.vertical_scale);
  auto in_true_z = [scale](auto stretched_value) { return stretch_z(std::move(stretched_value), 1.0 / scale); };

  const stages::DomainSurface domain =
      stages.run(Stage::Surface, [&](StageReport& r) { return stages::surface_stage(deck, scale, r); });
  const SurfaceMesh& surface = domain.surface;
  if (options.dump_stages) result.written.push_back(outputs.dump_surface(Stage::Surface, surface));
  if (stages.stop_after(Stage::Surface)) return result;

  const OrderedSurface ordered = stages.run(Stage::Order, [&](StageReport& r) {
    return stages::order_stage(deck, stretched ? stretch_z(surface, scale) : surface, scale, r);
  });
  if (options.dump_stages) result.written.push_back(outputs.dump_surface(Stage::Order, in_true_z(ordered.mesh)));
  if (stages.stop_after(Stage::Order)) return result;

  const SizingField sizing =
      stages.run(Stage::Size, [&](StageReport& r) { return stages::size_stage(deck, ordered.mesh, domain.bathymetry ? &*domain.bathymetry : nullptr, scale, r); });
  check_memory(deck, estimate_from_field(ordered, sizing), options.max_memory_bytes, "estimated from the sizing field");
  if (stages.stop_after(Stage::Size)) return result;

  const std::vector<Vec3> nodes =
      stages.run(Stage::Seed, [&](StageReport& r) { return stages::seed_stage(deck, ordered.mesh, sizing, r); });
  if (options.dump_stages) result.written.push_back(outputs.dump_points(Stage::Seed, nodes, sizing, scale));
  if (stages.stop_after(Stage::Seed)) return result;

  TetMesh mesh = stages.run(Stage::Front, [&](StageReport& r) {
    return stages::front_stage(deck, ordered.mesh, nodes, sizing, r);
  });
  check_mesh(Stage::Front, mesh, ordered.mesh, options.check);
  if (stretched) {
    result.quality_stretched = compute_quality(mesh);
    spdlog::info("front quality in the stretched space (z x {}), where the front shaped the tets:\n{}", scale,
                 format_quality_table(*result.quality_stretched));
    mesh = in_true_z(std::move(mesh));
    check_mesh(Stage::Front, mesh, in_true_z(ordered.mesh), false);  // exact by construction; cheap
  }
  result.quality = compute_quality(mesh);
  spdlog::info("front quality, before repair and smoothing{}:\n{}", stretched ? ", in true coordinates" : "",
               format_quality_table(*result.quality));
  if (options.dump_stages) result.written.push_back(outputs.dump_mesh(Stage::Front, mesh));
  if (stages.stop_after(Stage::Front)) return result;

  // Repair and smoothing are their own issues; until they land the front's mesh is final.
  for (Stage missing : {Stage::Repair, Stage::Smooth}) {
    spdlog::info("{:<7} not implemented yet: the front's mesh goes on unchanged", stage_name(missing));
    if (stages.stop_after(missing)) return result;
  }

  stages.run(Stage::Write, [&](StageReport& r) {
    for (const WrittenFile& file : outputs.write_all(mesh, result, r)) result.written.push_back(file.path);
    return 0;
  });
  return result;
}

}  // namespace tetfront
