// The smooth stage: passes over the free vertices (not on a boundary or region-interface face),
// each vertex moved by the deck's method and the move kept only when no tet of its star inverts
// (exact orient3d) and the star's worst quality does not drop (repair/improver.hpp). The first
// two passes visit every free vertex, later ones only the vertices of the tets below
// smooth.flip_below_quality (smooth.cpp, pass_bar); a vertex whose star has not changed since
// its last try is skipped. After each pass, flips at every tet below smooth.flip_below_quality
// (a higher bar than the repair target: the moves open new flips that raise the mean) and a
// repair round (flips, moves and insertion at the tets below the repair target), so smoothing
// and repair alternate. Passes stop when the paper's measure, the geometric mean of the radius
// ratios prod rho_i^(1/n), rises by less than the tolerance, or when a pass moves nothing.
//
// Cost per pass: one star evaluation per visited vertex (about 24 tets, 2-3 candidate
// positions), plus the ascent on the stars whose worst tet is poor; linear in the mesh.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "deck/deck.hpp"
#include "mesh/tet_mesh.hpp"
#include "repair/repair.hpp"

namespace tetfront::smooth {

struct SmoothPass {
  std::size_t vertices_moved = 0;
  repair::RoundsRecord repair;  // what the flips and the repair round after the pass did
  double geometric_mean_rho = 0.0;  // after the pass and its repair round
  double worst_quality = 0.0;
  double move_seconds = 0.0, flip_seconds = 0.0, repair_seconds = 0.0;  // wall time of each part
};

struct SmoothReport {
  double geometric_mean_rho_before = 0.0;
  std::vector<SmoothPass> passes;
  std::optional<repair::Improver::SkewPass> skew;  // when SkewOptions were given
};

// After the last pass: the boundary faces whose OpenFOAM skewness with z divided by
// `vertical_scale` (the output's coordinates) is above `bound` (checkMesh fails above 4) get the
// improver's skew pass (repair/improver.hpp). It keeps the worst quality of what it changes at
// least min(its old worst, floor), floor = min(the repair target, max(the mesh's worst quality,
// `min_quality`)): a skew face costs quality only down to what the mesh already has (its worst
// quality stays), and never below `min_quality` (0.2: every dihedral at least 10.9 deg, over the
// sliver bound).
struct SkewOptions {
  double vertical_scale = 1.0;
  double bound = 3.5;
  double min_quality = 0.2;
};

// The paper's measure prod rho_i^(1/n) over the tets (0 when a tet is flat).
double geometric_mean_radius_ratio(const TetMesh& mesh);

// `progress` (may be empty) gets the fraction of the largest number of passes done, after each.
TetMesh smooth_mesh(TetMesh mesh, const deck::SmoothOptions& options, const deck::RepairOptions& repair_options,
                    SmoothReport& report, const std::function<void(double)>& progress = {},
                    const std::optional<SkewOptions>& skew = std::nullopt);

}  // namespace tetfront::smooth
