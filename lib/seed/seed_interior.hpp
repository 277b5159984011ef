// seed_interior: the interior nodes of the paper's section 3, steps 4-5.
//
// The bounding cuboid of the surface is cut into cubes of side delta (the interrogation
// interval); the cube corners (interrogation points) are swept plane by plane from the bottom
// up (z slowest, then y, then x). A point is kept as a node when
//   1. it is strictly inside the closed surface (ColumnInsideTest: exact crossing parity along
//      each grid column, computed once per column before the sweep);
//   2. no existing point (surface node or earlier interior node) lies within the sphere of
//      radius exclusion_fraction x s(p), s = the sizing field's spacing at p (the paper's
//      "circumsphere defined by the node spacing function");
//   3. no surface facet is closer than boundary_clearance x s(p), so that the front has room
//      to close against the boundary.
// The exclusion fraction 0.95 with delta = s/3 puts the median (nearest-neighbour distance /
// target spacing) near 1 for a uniform field (measured in tests/unit/seed; see the report).
// Deterministic: the sweep order is fixed, every decision is a comparison of doubles computed
// the same way each run, and nothing is iterated in hash order.
//
// Cost: O(G) for G interrogation points (each: one O(1) spacing query, one grid query) plus the
// column tests (O(columns x crossings x log nz)); memory O(columns x runs + cells + nodes). The
// interrogation points are never stored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/stage_report.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"
#include "sizing/sizing_field.hpp"

namespace tetfront {

// The largest level of the adaptive lattice (a stride of 2^16 fine points; uint32 indices).
inline constexpr int kMaxLevel = 16;

struct SeedOptions {
  double interval = 0.0;             // delta, the interrogation interval (m); 0 = automatic:
                                     //   the field's minimum spacing / 3; range >= 0
  double exclusion_fraction = 0.95;  // radius of the empty sphere, as a fraction of the local
                                     //   spacing; range (0, 2]; 0.95 gives nn/target ~ 1
  double jitter_fraction = 0.25;     // each node moves off its lattice point by up to this
                                     //   fraction of delta per axis (deterministic, from
                                     //   random_seed); range [0, 0.4]; 0 = on the lattice.
                                     //   Safe: the clearance keeps nodes >= 1.5 delta inside
  std::uint64_t random_seed = 1;     // seed of the jitter (the deck's `seed`)
  double boundary_clearance = 0.5;   // minimum distance to the surface facets, as a fraction
                                     //   of the local spacing; range [0, 2]
  int max_level = kMaxLevel;         // the coarsest level of the adaptive lattice: a block
                                     //   visits every 2^L-th fine point per axis, L <= this;
                                     //   0 = the full fine lattice (the paper's); range [0, 16]
  double max_interrogation_points = 2.0e9;  // cap on the points visited; delta is enlarged (and
                                     //   a note added) to respect it; range >= 1
};

// The distribution of (nearest-neighbour distance / target spacing) over the interior nodes;
// the neighbour is the nearest other point, surface node or interior node.
struct SpacingRatioStats {
  double min = 0.0, p5 = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};

struct SeedResult {
  std::vector<Vec3> nodes;             // the interior nodes, in sweep order
  std::vector<double> target_spacing;  // s at each node (for colouring, statistics)
  double interval = 0.0;               // the delta used (m), the finest interval
  double coarsest_interval = 0.0;      // delta x 2^L for the coarsest level L of any block (m)
  std::size_t interrogation_points = 0;  // the points visited
  std::size_t inside_points = 0;       // interrogation points visited strictly inside
  SpacingRatioStats ratio;             // all zeros when there are no nodes
};

// `surface` must be closed (every edge shared by an even number of facets); its orientation
// is not used. Throws InternalError (core/error.hpp) on options out of range. Adds the "seed" figures
// (counts, spacing and ratio statistics, time per pass) to `report`.
SeedResult seed_interior(const SurfaceMesh& surface, const SizingField& field, const SeedOptions& options,
                         StageReport& report);

// The ratio statistics of `nodes` against all of `surface_points` and `nodes`, with the target
// spacings given. Cost O(N) expected. Exposed for tests and for later stages' reports.
SpacingRatioStats spacing_ratio_stats(const std::vector<Vec3>& surface_points, const std::vector<Vec3>& nodes,
                                      const std::vector<double>& target_spacing);

}  // namespace tetfront
