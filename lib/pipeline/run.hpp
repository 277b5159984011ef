// run_deck: the one driver. It runs the stages of design.md in order on plain data, logs each
// stage's counts, time and quality, checks postconditions between stages, and writes the
// output files and the quality report. Nothing is written unless the mesh passed the
// validator's essential checks; every file goes through a temporary file and a rename.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coastal/crs.hpp"
#include "core/stage_report.hpp"
#include "deck/deck.hpp"
#include "pipeline/stage.hpp"
#include "quality/quality_stats.hpp"
#include "quality/skewness.hpp"
#include "repair/repair.hpp"

namespace tetfront {

struct RunOptions {
  std::filesystem::path output_dir = ".";  // relative output paths of the deck start here
  std::optional<Stage> until;              // stop after this stage (nothing but dumps written)
  bool dump_stages = false;                // write each stage's result into output_dir/stages/
  bool check = false;                      // run the full validator after every mesh stage
  int threads = 1;                         // >= 1; the stages are serial for now
  // Refuse (InputError) a run whose estimated memory exceeds this (pipeline/estimate.hpp);
  // 0 = no limit. The CLI's default is the machine's memory (default_memory_limit_bytes).
  std::uint64_t max_memory_bytes = 0;
  // Progress of long stages: (stage, fraction done in [0, 1]). May be empty.
  std::function<void(Stage, double)> progress;
};

struct RunResult {
  std::vector<StageReport> stages;             // in the order run
  std::optional<QualityStats> quality;         // of the final mesh, when one was made
  std::optional<QualityStats> quality_stretched;  // of it in the stretched space, when
                                                  //   domain.vertical_scale is not 1
  std::optional<QualityStats> quality_front;     // of the front's mesh (true coordinates),
                                                  //   before repair and smoothing
  std::optional<SkewnessStats> skewness;         // OpenFOAM's face skewness of the final mesh
                                                  //   (true coordinates)
  std::vector<repair::Sliver> slivers_left;      // after repair and smoothing (meshing space)
  std::vector<std::filesystem::path> written;  // every file written, in order
  Stage last_stage = Stage::Surface;           // the last stage that ran
  std::optional<coastal::Crs> crs;             // coastal decks: the CRS the mesh is in, when known
};

// Runs the deck. Throws InputError (bad deck content found by a stage), NotImplementedError (a
// stage this build lacks), MeshingError (no valid mesh: the region is named) or InternalError.
RunResult run_deck(const deck::Deck& deck, const RunOptions& options);

}  // namespace tetfront
