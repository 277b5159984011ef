// The surface and order stages in one call, for the pipeline: weld -> (repair) -> check ->
// order -> stage figures. Nothing is written; every defect is an InputError before any output.
#pragma once

#include "core/stage_report.hpp"
#include "surface/check.hpp"
#include "surface/orient.hpp"
#include "surface/weld.hpp"

namespace tetfront {

struct SurfaceOptions {
  // Weld tolerance as a fraction of the bounding-box diagonal of all input points.
  // Default 1e-9 (merges float round-off of STL files); range [0, 1e-3].
  double weld_tolerance_rel = 1e-9;
  CheckOptions check;    // defect checks (all on by default)
  RepairOptions repair;  // opt-in repairs (none by default)
  // Target spacing for the edge-length figures (length unit); 0 = not reported.
  double target_spacing = 0.0;
};

struct PreparedSurface {
  OrderedSurface ordered;
  WeldReport weld;
  RepairReport repair;
};

// Throws InputError on an out-of-range option or on any defect (check.hpp, orient.hpp).
// Fills `report` with the weld and repair counts, the figures of report_surface and one note
// per repair change.
PreparedSurface prepare_surface(const SurfaceMesh& soup, const SurfaceOptions& options, StageReport& report);

}  // namespace tetfront
