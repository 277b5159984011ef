// The stages after the front: repair and smooth, each a thin map from the deck's options to its
// module and from the module's report to the StageReport.
#include <fmt/format.h>

#include "pipeline/stages.hpp"
#include "repair/repair.hpp"
#include "smooth/smooth.hpp"

namespace tetfront::stages {
namespace {

void add_operations(StageReport& report, const repair::OperationCounts& ops, const std::string& prefix = "") {
  report.add(prefix + "edge_removals", static_cast<double>(ops.edge_removals));
  report.add(prefix + "face_removals", static_cast<double>(ops.face_removals));
  report.add(prefix + "vertex_moves", static_cast<double>(ops.vertex_moves));
  report.add(prefix + "insertions", static_cast<double>(ops.insertions));
  report.add(prefix + "vertex_removals", static_cast<double>(ops.removals));
}

void add_slivers_removed(StageReport& report, const repair::RoundsRecord& record, const std::string& prefix = "") {
  report.add(prefix + "slivers_removed_by_flips", static_cast<double>(record.slivers_removed.flips));
  report.add(prefix + "slivers_removed_by_moves", static_cast<double>(record.slivers_removed.moves));
  report.add(prefix + "slivers_removed_by_vertex_removal", static_cast<double>(record.slivers_removed.removals));
  report.add(prefix + "slivers_removed_by_insertion", static_cast<double>(record.slivers_removed.insertions));
}

}  // namespace

TetMesh repair_stage(const deck::RepairOptions& options, TetMesh mesh, StageReport& report) {
  if (!options.enabled) {
    report.note("repair.enabled is false: the front's mesh goes on unchanged");
    return mesh;
  }
  repair::RepairReport result;
  TetMesh repaired = repair::repair_mesh(std::move(mesh), options, result);
  report.add("slivers_before", static_cast<double>(result.slivers_before));
  report.add("slivers_after", static_cast<double>(result.slivers_after));
  report.add("below_target_before", static_cast<double>(result.below_target_before));
  report.add("below_target_after", static_cast<double>(result.below_target_after));
  report.add("worst_quality_before", result.worst_quality_before);
  report.add("worst_quality_after", result.worst_quality_after);
  add_operations(report, result.rounds_record.operations);
  add_slivers_removed(report, result.rounds_record);
  report.add("points_removed", static_cast<double>(result.points_removed));
  report.add("rounds", result.rounds_record.rounds);
  report.add("tets", static_cast<double>(repaired.tets.size()));
  return repaired;
}

TetMesh smooth_stage(const deck::SmoothOptions& options, const deck::RepairOptions& repair_options, TetMesh mesh,
                     double vertical_scale, StageReport& report) {
  if (options.iterations == 0) {
    report.note("smooth.iterations is 0: no smoothing");
    return mesh;
  }
  smooth::SmoothReport result;
  TetMesh smoothed = smooth::smooth_mesh(std::move(mesh), options, repair_options, result,
                                         [&report](double fraction) { report.report_progress(fraction); },
                                         smooth::SkewOptions{vertical_scale});
  report.add("geometric_mean_rho_before", result.geometric_mean_rho_before);
  repair::RoundsRecord repaired;
  std::size_t moved = 0;
  for (std::size_t k = 0; k < result.passes.size(); ++k) {
    const smooth::SmoothPass& pass = result.passes[k];
    const std::string prefix = fmt::format("pass{}_", k + 1);
    report.add(prefix + "vertices_moved", static_cast<double>(pass.vertices_moved));
    report.add(prefix + "geometric_mean_rho", pass.geometric_mean_rho);
    report.add(prefix + "worst_quality", pass.worst_quality);
    report.add(prefix + "move_seconds", pass.move_seconds);
    report.add(prefix + "flip_seconds", pass.flip_seconds);
    report.add(prefix + "repair_seconds", pass.repair_seconds);
    repaired.operations += pass.repair.operations;
    repaired.slivers_removed.flips += pass.repair.slivers_removed.flips;
    repaired.slivers_removed.moves += pass.repair.slivers_removed.moves;
    repaired.slivers_removed.removals += pass.repair.slivers_removed.removals;
    repaired.slivers_removed.insertions += pass.repair.slivers_removed.insertions;
    moved += pass.vertices_moved;
  }
  report.add("passes", static_cast<double>(result.passes.size()));
  report.add("vertices_moved", static_cast<double>(moved));
  add_operations(report, repaired.operations, "repair_");
  add_slivers_removed(report, repaired, "repair_");
  if (result.skew) {
    // OpenFOAM's boundary-face skewness in true coordinates (repair/skew_pass.cpp).
    report.add("boundary_skewness_max_before", result.skew->max_before);
    report.add("boundary_skewness_max", result.skew->max_after);
    report.add("skew_faces_before", static_cast<double>(result.skew->faces_above_before));
    report.add("skew_faces_after", static_cast<double>(result.skew->faces_above_after));
    report.add("skew_edge_removals", static_cast<double>(result.skew->operations.edge_removals));
    report.add("skew_face_removals", static_cast<double>(result.skew->operations.face_removals));
    report.add("skew_vertex_moves", static_cast<double>(result.skew->operations.vertex_moves));
  }
  report.add("tets", static_cast<double>(smoothed.tets.size()));
  return smoothed;
}

}  // namespace tetfront::stages
