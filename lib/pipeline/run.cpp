#include "pipeline/run.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "pipeline/boundary_projectors.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/estimate.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/stage_options.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"
#include "pipeline/commands.hpp"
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

// One line for the slivers the improvers left, and one per sliver at debug level (the report
// lists them all).
void log_slivers_left(const std::vector<repair::Sliver>& slivers) {
  if (slivers.empty()) return;
  std::size_t forced = 0;
  for (const repair::Sliver& s : slivers) forced += s.forced_by_surface ? 1 : 0;
  const repair::Sliver& first = slivers.front();
  spdlog::info("{} sliver(s) left after repair and smoothing, {} of them forced by the input surface (a boundary edge "
               "sharper than the bound, or a boundary facet with an angle under it); first: tet {} at ({:.6g}, {:.6g}, {:.6g}), dihedral {:.2f} to {:.2f} deg",
               slivers.size(), forced, first.tet, first.centroid.x, first.centroid.y, first.centroid.z,
               first.min_dihedral_deg, first.max_dihedral_deg);
  for (const repair::Sliver& s : slivers)
    spdlog::debug("sliver: tet {} at ({:.6g}, {:.6g}, {:.6g}), dihedral {:.2f} to {:.2f} deg{}", s.tet, s.centroid.x,
                  s.centroid.y, s.centroid.z, s.min_dihedral_deg, s.max_dihedral_deg,
                  s.forced_by_surface
                      ? s.facets[1] == kNoIndex ? fmt::format(", forced by the skinny boundary face {}", s.facets[0])
                                                : fmt::format(", forced by boundary faces {} and {}", s.facets[0], s.facets[1])
                  : s.boundary_edge_angle_deg > 0.0 ? fmt::format(", on a boundary edge of {:.2f} deg", s.boundary_edge_angle_deg)
                                                    : "");
}

// The deck's `regress` block: the written mesh against its golden one; a difference beyond the
// tolerances is a DifferenceError (exit 7), the files staying written for a look.
void compare_with_golden(const deck::Deck& deck, const std::filesystem::path& output_dir) {
  const deck::RegressOptions& r = *deck.regress;
  const deck::OutputSpec* spec = &deck.output.front();
  for (const deck::OutputSpec& s : deck.output)
    if (s.file.string() == r.mesh) spec = &s;
  const std::filesystem::path mesh = spec->file.is_absolute() ? spec->file : output_dir / spec->file;
  CompareTolerances tolerances;
  tolerances.count_rel = r.count_rel, tolerances.quality_abs = r.quality_abs, tolerances.angle_deg = r.angle_deg;
  tolerances.volume_rel = r.volume_rel, tolerances.distance_rel = r.distance_rel;
  const CompareOutcome outcome = compare_mesh_files(mesh, r.golden, tolerances, r.exact);
  spdlog::info("regress: {}", outcome.text);
  if (!outcome.same)
    throw DifferenceError(fmt::format("{} differs from its golden mesh {} beyond the deck's regress tolerances",
                                      mesh.string(), r.golden.string()));
}

}  // namespace

RunResult run_deck(const deck::Deck& deck, const RunOptions& options) {
  RunResult result;
  StageRunner stages(options, result);
  const Outputs outputs(deck, options.output_dir);
  spdlog::info("deck {} ({}), seed {}", deck.name, deck.deck_file.string(), deck.seed);
  spdlog::debug("{}", deck::describe_deck(deck));
  for (const std::string& warning : deck::deck_warnings(deck)) spdlog::warn("{}", warning);
  stages::check_refine_for_run(deck);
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
  // The deck's geometry in the meshing space, once: every stage takes it from here.
  const stages::MeshingSpace space = stages::meshing_space(deck, scale);
  result.crs = space.crs;
  const stages::DomainInputs domain_inputs = stages::domain_inputs(deck);

  const stages::DomainSurface domain =
      stages.run(Stage::Surface, [&](StageReport& r) { return stages::surface_stage(domain_inputs, space, r); });
  const SurfaceMesh& surface = domain.surface;
  if (options.dump_stages) result.written.push_back(outputs.dump_surface(Stage::Surface, surface));
  if (stages.stop_after(Stage::Surface)) return result;

  // With domain.remesh and a refine block, the surface the remesher started from: its smooth
  // geometry is where the refine stage puts its new boundary points.
  SurfaceMesh before_remesh;
  const bool keep_before_remesh = deck.refine && deck.domain.is_surfaces() && deck.domain.remesh.enabled;
  const OrderedSurface ordered = stages.run(Stage::Order, [&](StageReport& r) {
    return stages::order_stage(domain_inputs, stretched ? stretch_z(surface, scale) : surface, space, r,
                               keep_before_remesh ? &before_remesh : nullptr);
  });
  if (options.dump_stages) result.written.push_back(outputs.dump_surface(Stage::Order, in_true_z(ordered.mesh)));
  if (stages.stop_after(Stage::Order)) return result;

  const SizingField sizing =
      stages.run(Stage::Size, [&](StageReport& r) { return stages::size_stage(stages::sizing_options(deck), ordered.mesh, space, r); });
  check_memory(deck, estimate_from_field(ordered, sizing), options.max_memory_bytes, "estimated from the sizing field");
  if (stages.stop_after(Stage::Size)) return result;

  const std::vector<Vec3> nodes =
      stages.run(Stage::Seed, [&](StageReport& r) { return stages::seed_stage(stages::seed_options(deck), ordered.mesh, sizing, r); });
  if (options.dump_stages) result.written.push_back(outputs.dump_points(Stage::Seed, nodes, sizing, scale));
  if (stages.stop_after(Stage::Seed)) return result;

  TetMesh mesh = stages.run(Stage::Front, [&](StageReport& r) {
    return stages::front_stage(stages::front_options(deck), ordered.mesh, nodes, sizing, r);
  });
  check_mesh(Stage::Front, mesh, ordered.mesh, options.check);
  // The quality of each mesh stage's result, logged in the space the stages work in (where
  // they shape the tets) and, for a stretched domain, in true coordinates too.
  auto log_quality = [&](Stage stage, const TetMesh& stage_mesh) {
    const QualityStats in_meshing_space = compute_quality(stage_mesh);
    spdlog::info("{} quality{}:\n{}", stage_name(stage), stretched ? fmt::format(" in the stretched space (z x {})", scale) : "",
                 format_quality_table(in_meshing_space));
    if (!stretched) return in_meshing_space;
    const QualityStats in_true_space = compute_quality(in_true_z(stage_mesh));
    spdlog::info("{} quality in true coordinates:\n{}", stage_name(stage), format_quality_table(in_true_space));
    return in_true_space;
  };
  result.quality_front = log_quality(Stage::Front, mesh);
  if (options.dump_stages) result.written.push_back(outputs.dump_mesh(Stage::Front, in_true_z(mesh)));
  if (stages.stop_after(Stage::Front)) return result;

  // The surface every later mesh must be bounded by: the ordered one, or after refinement its
  // subdivision (each new face inside a facet of the ordered surface, by construction), with the
  // new points of the shapes, seabed or remeshed surfaces moved onto their true geometry
  // (pipeline/boundary_projectors.hpp): no longer inside the ordered facets there.
  SurfaceMesh bounding = ordered.mesh;
  if (deck.refine) {
    mesh = stages.run(Stage::Refine, [&](StageReport& r) {
      refine::TargetInputs inputs;
      inputs.vertical_scale = scale;
      inputs.sizing = &sizing;
      const refine::BoundaryProjectors projectors = stages::boundary_projectors(
          deck, space, mesh.boundary_names, keep_before_remesh ? &before_remesh : nullptr, domain.seabed);
      return stages::refine_stage(deck, mesh, std::move(inputs), r, projectors);
    });
    bounding = boundary_surface(mesh);
    check_mesh(Stage::Refine, mesh, bounding, options.check);
    log_quality(Stage::Refine, mesh);
    if (options.dump_stages) result.written.push_back(outputs.dump_mesh(Stage::Refine, in_true_z(mesh)));
  }
  if (stages.stop_after(Stage::Refine)) return result;

  mesh = stages.run(Stage::Repair, [&](StageReport& r) { return stages::repair_stage(deck.repair, std::move(mesh), r); });
  check_mesh(Stage::Repair, mesh, bounding, options.check);
  if (options.dump_stages) result.written.push_back(outputs.dump_mesh(Stage::Repair, in_true_z(mesh)));
  if (stages.stop_after(Stage::Repair)) return result;

  mesh = stages.run(Stage::Smooth, [&](StageReport& r) {
    return stages::smooth_stage(deck.smooth, deck.repair, std::move(mesh), scale, r);
  });
  check_mesh(Stage::Smooth, mesh, bounding, options.check);
  // The sliver rule applies where the tets were shaped, the meshing space; positions are given
  // in true coordinates.
  result.slivers_left = repair::find_slivers(mesh, deck.repair.min_dihedral_deg);
  for (repair::Sliver& s : result.slivers_left) s.centroid.z /= scale;
  if (stretched) {
    result.quality_stretched = compute_quality(mesh);
    spdlog::info("final quality in the stretched space (z x {}), where repair and smoothing shaped the tets:\n{}", scale,
                 format_quality_table(*result.quality_stretched));
    mesh = in_true_z(std::move(mesh));
    check_mesh(Stage::Smooth, mesh, in_true_z(bounding), false);  // exact by construction; cheap
  }
  result.quality = compute_quality(mesh);
  spdlog::info("final quality{}:\n{}", stretched ? ", in true coordinates" : "", format_quality_table(*result.quality));
  // What OpenFOAM's checkMesh measures, in the coordinates the mesh is written in.
  const SkewnessStats& skew = result.skewness.emplace(face_skewness(mesh));
  spdlog::info("OpenFOAM face skewness{}: {}", stretched ? ", in true coordinates" : "", skewness_summary(skew));
  if (skew.boundary_over_limit + skew.interior_over_limit > 0)
    spdlog::warn("{} boundary and {} interior face(s) have an OpenFOAM skewness over {} (the largest on the boundary, "
                 "{:.3g}, at ({:.9g}, {:.9g}, {:.9g})): checkMesh will fail them as highly skew",
                 skew.boundary_over_limit, skew.interior_over_limit, kFoamSkewnessLimit, skew.boundary_max,
                 skew.worst_boundary_face.x, skew.worst_boundary_face.y, skew.worst_boundary_face.z);
  log_slivers_left(result.slivers_left);
  if (options.dump_stages) result.written.push_back(outputs.dump_mesh(Stage::Smooth, mesh));

  stages.run(Stage::Write, [&](StageReport& r) {
    for (const WrittenFile& file : outputs.write_all(mesh, result, r)) result.written.push_back(file.path);
    return 0;
  });
  if (deck.regress) compare_with_golden(deck, options.output_dir);
  return result;
}

}  // namespace tetfront
