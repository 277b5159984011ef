// The refine stage: the deck's refine block (refine/targets.hpp) applied by octree-type division
// (refine/divide.hpp), and what it did as figures: the tets each rule flagged, and per division
// step the flagged tets, the 1:8 splits and the closure cases used.
#include <fmt/format.h>

#include "core/error.hpp"

#include "pipeline/stages.hpp"
#include "refine/divide.hpp"
#include "refine/snap.hpp"
#include "refine/targets.hpp"

namespace tetfront::stages {

void check_refine_for_run(const deck::Deck& deck) {
  if (deck.refine && deck.refine->elements)
    throw InputError(deck.locate(deck.refine->elements->where),
                     "refine.elements names tets of an existing mesh, which tetfront run does not have",
                     "refine the written mesh with `tetfront refine MESH --deck DECK -o OUT`, or use regions, boundaries "
                     "or oversize here");
}

TetMesh refine_stage(const deck::Deck& deck, const TetMesh& mesh, refine::TargetInputs inputs, StageReport& report,
                     const refine::BoundaryProjectors& projectors) {
  const deck::RefineSection& options = *deck.refine;
  inputs.mesh = &mesh;
  if (options.elements && inputs.element_levels.empty())
    inputs.element_levels = refine::read_element_levels(*options.elements, mesh.tets.size());
  refine::TargetCounts counts;
  const refine::TargetDepth target = refine::target_depth_rule(deck, inputs, counts);
  report.add("flagged_in_regions", static_cast<double>(counts.in_regions));
  report.add("flagged_at_boundaries", static_cast<double>(counts.at_boundaries));
  report.add("flagged_listed", static_cast<double>(counts.listed));
  report.add("flagged_oversized", static_cast<double>(counts.oversized));
  report.add("flagged", static_cast<double>(counts.any));
  if (counts.any == 0) report.note("refine flags no tet: the mesh goes on unchanged");

  refine::DivideOptions divide_options;
  divide_options.max_depth = options.max_levels;
  refine::DivideReport result;
  TetMesh divided = refine::divide(mesh, target, divide_options, result);
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const refine::StepRecord& step = result.steps[k];
    // A step divides every tet below its target depth once; the steps past the deepest target
    // upgrade the closure tets the last one left inside a region (divided from their parent).
    const std::string prefix = fmt::format("step{}_", k + 1);
    report.add(prefix + "flagged", static_cast<double>(step.flagged));
    report.add(prefix + "split_1to8", static_cast<double>(step.regular));
    report.add(prefix + "closures_upgraded", static_cast<double>(step.upgraded));
    report.add(prefix + "closure_1to2", static_cast<double>(step.halves));
    report.add(prefix + "closure_1to4", static_cast<double>(step.quarters));
    report.add(prefix + "closure_centroidal", static_cast<double>(step.centroidal));
    report.add(prefix + "tets", static_cast<double>(step.tets_after));
  }
  report.add("steps", static_cast<double>(result.steps.size()));
  report.add("tets_before", static_cast<double>(result.tets_before));
  report.add("tets", static_cast<double>(result.tets_after));
  report.add("points_added", static_cast<double>(result.points_after - result.points_before));
  report.add("boundary_faces_before", static_cast<double>(result.boundary_before));
  report.add("boundary_faces", static_cast<double>(result.boundary_after));
  if (projectors.empty()) return divided;
  // The new boundary points onto the boundary's true geometry (refine/snap.hpp), the moves
  // guarded by the exact orientation and repair's target quality.
  refine::SnapOptions snap_options;
  snap_options.target_quality = deck.repair.target_quality;
  refine::SnapReport snapped;
  refine::snap_boundary_points(divided, result.points_before, projectors, snap_options, snapped);
  report.add("snap_candidates", static_cast<double>(snapped.candidates));
  report.add("snap_moved", static_cast<double>(snapped.moved));
  report.add("snap_moved_partly", static_cast<double>(snapped.moved_partly));
  report.add("snap_left", static_cast<double>(snapped.left));
  report.add("snap_left_no_target", static_cast<double>(snapped.left_no_target));
  report.add("snap_largest_move", snapped.largest_move);
  report.add("snap_largest_miss", snapped.largest_miss);
  report.add("snap_volume_change", snapped.volume_change);
  return divided;
}

}  // namespace tetfront::stages
