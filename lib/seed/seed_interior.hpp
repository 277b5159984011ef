// seed_interior: the interior nodes of the paper's section 3, steps 4-5.
//
// The bounding cuboid of the surface is cut into cubes of side delta (the interrogation
// interval, the finest); the cube corners (interrogation points) are swept plane by plane from
// the bottom up (z slowest, then y, then x). The lattice is adaptive: the fine lattice is cut
// into blocks of 2^B fine cells per axis (B = the coarsest level the field's largest spacing
// allows, at least 4), and a block of level L visits only its fine points whose three indices
// are multiples of 2^L, L the largest (<= B) with delta 2^L <= s_low / 6, s_low a lower bound of
// the spacing over the block (SizingField::minimum_over). A sixth, not the paper's third: the
// sweep takes the first lattice point past 0.95 s, and at s / 3 the nodes of graded decks
// thinned by up to a fifth (mean radius ratio of the final mesh 0.3-1 % lower; at s / 6, 0.2 %). Blocks start at multiples of 2^B, so
// the levels nest (a coarse block's points are points of its finer neighbours' lattices) and
// borders need no stitching; the sweep visits the kept points in the fine lattice's order, so a
// field where every block is at level 0 (a uniform one) gives the paper's nodes exactly. Block
// columns over which no facet's projection lies are outside and visit nothing. A point is
// kept as a node when
//   1. it is strictly inside the closed surface (ColumnInsideTest: exact crossing parity along
//      each grid column some block visits, computed once per column before the sweep, at the
//      heights its finest block visits);
//   2. no existing point (surface node or earlier interior node) lies within the sphere of
//      radius exclusion_fraction x s(p), s = the sizing field's spacing at p (the paper's
//      "circumsphere defined by the node spacing function");
//   3. no surface facet is closer than boundary_clearance x s(p), so that the front has room
//      to close against the boundary.
// The exclusion fraction 0.95 with delta = s/3 puts the median (nearest-neighbour distance /
// target spacing) near 1 for a uniform field (measured in tests/unit/seed; see the report).
// On a graded field the fine lattice alone packed nodes closer where s >> 3 delta (the sweep
// finds a point just past 0.95 s); the adaptive one a little less (nn median 0.895 -> 0.909 on
// the reservoir below).
// Deterministic: the sweep order is fixed, every decision is a comparison of doubles computed
// the same way each run, and nothing is iterated in hash order.
//
// Cost: O(G) for G points visited (each: one O(1) spacing query, one grid query), about the
// domain's volume / (local spacing / 6)^3 rather than the box's volume / delta^3; per block
// row, O(blocks) to skip; the levels O(blocks x lattice points a block meets); the column tests
// O(columns visited x (crossings x log nz + nz / 2^L)). Memory O(blocks + columns visited x
// runs + cells + nodes). The interrogation points are never stored. Measured: a 16 x 12 km
// coastal reservoir, 12 to 300 m spacing, delta = 4 m: 102 M of 729 M fine points visited,
// seed 2.3 s instead of 6.0 s.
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
