// SizingField: the target edge length (spacing) at any point of the domain, the one object the
// seed, front, repair and refinement stages query (paper section 3). Built from the surface
// nodes' facet sizes, the deck's clustering nodes (spacing or Courant), global min/max clamps and
// refinement regions, by inverse-power interpolation.
//
// CONTRACT (other stages rely on it; extend, do not change):
//   double spacing_at(const Vec3& p) const;  // > 0, finite, clamped to [min, max]
//   static SizingField uniform(double spacing);  // the same spacing everywhere
//   double minimum_over(const Box3& box) const;  // <= spacing_at(p) for every p in box
// Queries are const and thread-safe.
//
// How a built field answers (the two passes of section 3.1):
//   build:  the spacing nodes (surface nodes with their mean incident edge length, plus the
//           phantom clustering nodes) feed an InversePowerInterpolator (section 3.2 selection);
//           it is evaluated once at every point of a regular lattice over the nodes' bounding
//           box ("coarse pass"; interval per axis, lattice_layout.hpp), and at the points of
//           nested lattices centred on each clustering node whose spacing is below the
//           lattice interval (cluster_lattices.hpp), so that the field keeps the node's own
//           spacing and its grading at the node's scale, whatever the global interval. With
//           clustering_growth, a node's lattices end one interval past its reach, where its
//           cap s + g d passes the largest spacing of the field (lattice_layout.hpp, "Reach"):
//           beyond it the node lowers nothing, and the global lattice answers.
//   query:  trilinear interpolation in the finest lattice containing p (points outside the
//           global box are clamped onto it), then min with the spacing of every refinement
//           region containing p (exact: regions are not sampled), then the global clamps.
//           O(1 + #regions + #clustering nodes near p); no allocation, no virtual call.
// Cost of the coarse pass, per lattice point:
//   - global lattice: the section 3.2 selection with its rule searches capped at
//     lattice_search_budget (64) nodes examined. Deep inside a domain whose only nodes are on
//     its surface, every node is about equally far and a search would have to visit most of
//     them (O(N) per point): such points fall back to the n nearest after at most 5 x 64
//     steps, and are counted. When the field is nearly uniform (no clustering nodes, no
//     refinement regions, largest / smallest node spacing <= uniform_ratio) every global
//     point uses the n nearest directly (counted as fallbacks too): the selection could
//     only move the value within that narrow range.
//   - clustering lattices: the full selection with interpolation.search_budget (1024);
//     points provably outside the nodes' hull go straight to the fallback (inverse_power.hpp).
//     About 10 us per point on 2 shared cores: 125 clustering nodes in a unit sphere, half on
//     its surface (issue 13 D4), 0.35 M points, ~3.8 s; ~0.8 rule searches per point beyond
//     the 32 nearest, ~140 kd steps each, none out of budget (SizingStats::cluster_searches),
//     and a 32-nearest query (~170 points offered) per point.
//   - clustering_growth: min over the clustering nodes within reach of the point's value
//     (growth_cap.hpp), O(nodes near the point) rather than O(clustering nodes).
//   Measured (Release, tests/perf/sizing_bench.cpp, 2 shared cores): corpus sphere (6092
//   nodes, spacings 0.035-0.056) 0.03 s automatic (10648 points), 0.07 s with the pipeline's
//   2 x smallest spacing (27000 points); corpus basin (14547 nodes) 0.02 s either way; mean
//   deviation from the direct (lattice-free, unlimited budget) interpolation 1.4 % / 0.3 %.
//   Without the uniform shortcut the budgeted selection costs ~10 us per point deep inside
//   the sphere (nearly every point falls back there). Before: 2.8 s and 1.3 s.
// Limits: features of the field smaller than the local lattice interval are smoothed (2 x the
// median node spacing on the global lattice, the node's spacing at a clustering node); at the
// border of a clustering node's outermost lattice the field steps to the global lattice's
// interpolation (at most its trilinear error over one cell). No general gradation limit is
// applied; the optional clustering_growth caps the growth of the spacing away from clustering
// nodes.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/stage_report.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"
#include "sizing/cluster_lattices.hpp"
#include "sizing/inverse_power.hpp"
#include "sizing/refinement_region.hpp"
#include "sizing/spacing_lattice.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront {

struct SizingOptions {
  InversePowerOptions interpolation;  // m (power), n (points), search_budget (the clustering
                                      //   lattices' rule searches): see inverse_power.hpp
  double min_spacing = 0.0;           // global lower clamp (m); 0 = none; range [0, max_spacing]
  double max_spacing = 0.0;           // global upper clamp (m); 0 = none (no upper bound)
  double coarse_interval = 0.0;       // global lattice interval (m); 0 = automatic:
                                      //   min(2 x median node spacing, longest box side / 16);
                                      //   either way an axis gets >= 4 cells (a thin axis a
                                      //   finer interval) and the lattice at most
                                      //   max_lattice_points (see lattice_layout.hpp); >= 0
  std::size_t max_lattice_points = std::size_t{1} << 16;  // cap on the global lattice (the
                                      //   coarse pass costs ~0.1-10 us per point); an explicit
                                      //   interval is enlarged too (with a note); range >= 8
  int lattice_search_budget = 64;     // nodes examined at most per rule search at a global
                                      //   lattice point (then: the n nearest, counted as a
                                      //   fallback); range [16, 2^30]
  double uniform_ratio = 1.75;        // when there are no clustering nodes and no regions and
                                      //   max / min node spacing <= this, the global lattice
                                      //   uses the n nearest only (counted as fallbacks);
                                      //   1 = only for an exactly uniform field; range >= 1
  int cluster_half_cells = 8;         // each clustering lattice reaches this many of its
                                      //   intervals from its node on every side; range [1, 32]
  double clustering_growth = 0.0;     // extension beyond the paper: when > 0, the spacing at p
                                      //   is at most s_c + clustering_growth x |p - c| for every
                                      //   clustering node c (dimensionless, m per m); 0 = off
                                      //   (pure inverse-power, as the paper); range [0, 10].
                                      //   Use it where surface nodes with a much larger spacing
                                      //   lie within a few spacings of a clustering node (thin
                                      //   water layers): there the interpolation alone lets
                                      //   them dominate the node's neighbourhood.
};

// What the build did (also added to the StageReport as figures).
struct SizingStats {
  std::size_t surface_nodes = 0;
  std::size_t clustering_nodes = 0;
  std::size_t lattice_points = 0;     // global lattice
  std::array<std::size_t, 3> lattice_counts{0, 0, 0};
  double coarse_interval = 0.0;       // m, the largest of the global lattice's axis intervals
  Vec3 lattice_intervals;             // m, per axis
  std::size_t cluster_lattices = 0;   // nested lattices around clustering nodes
  std::size_t cluster_lattice_points = 0;
  std::size_t fallbacks = 0;          // lattice points interpolated from the n nearest
  std::size_t nearest_only = 0;       //   of which by the uniform-field shortcut
  std::size_t coplanar = 0;           // lattice points that needed the two-sided perturbation
  PointKdTree::SearchCounters global_searches;   // the selection's constrained kd searches
  PointKdTree::SearchCounters cluster_searches;  //   (inverse_power.hpp) at the global lattice's
                                      //   points and at the clustering lattices' points
  std::size_t growth_terms = 0;       // (clustering node, lattice point) terms of the growth cap
                                      //   evaluated (growth_cap.hpp: only nodes near a point)
  bool uniform_shortcut = false;      // the global lattice used the n nearest only
  double coarse_pass_seconds = 0.0;
};

// The clustering nodes that can change the field of a domain whose surface nodes are
// `surface_nodes`; the others are dropped (counted in `report`, a note and a warning naming the
// first). A node is out of reach when it is farther than twice the surface's bounding-box
// diagonal from the box (so that every point near the domain has all surface nodes nearer:
// it is never among the nodes an interpolation uses, given at least max(points, search_budget)
// surface nodes) and clustering_growth (> 0) has raised its cap s + g d above the largest
// spacing of any node there. With growth off, or too few surface nodes, all are kept. O(#nodes).
std::vector<SpacingNode> clustering_in_reach(std::span<const SpacingNode> surface_nodes,
                                             std::span<const SpacingNode> clustering, const SizingOptions& options,
                                             StageReport& report);

class SizingField {
 public:
  // The same spacing everywhere. Throws InternalError (core/error.hpp) unless spacing is finite, > 0.
  static SizingField uniform(double spacing);

  // The field of the paper: surface nodes (surface_spacing_nodes) plus clustering nodes
  // (phantom; their spacing from the deck, or courant_spacing()), then the regions and the
  // clamps. Throws InternalError (core/error.hpp) on a non-positive spacing or an option out of range.
  // Adds the "size" figures to `report`.
  static SizingField build(const SurfaceMesh& surface, std::span<const SpacingNode> clustering,
                           std::span<const RefinementRegion> regions, const SizingOptions& options,
                           StageReport& report);

  // As build(), from an explicit list of spacing nodes (at least one, counting `clustering`)
  // instead of a surface's: `nodes` are plain spacing nodes, `clustering` are interpolated with
  // them and are the sources of clustering_growth.
  static SizingField from_nodes(std::vector<SpacingNode> nodes, std::span<const RefinementRegion> regions,
                                const SizingOptions& options, StageReport& report,
                                std::span<const SpacingNode> clustering = {});

  // The target spacing at p (m): > 0, finite, within [minimum(), maximum()].
  double spacing_at(const Vec3& p) const;

  // A lower bound of spacing_at over the closed, non-empty `box`: the smallest lattice value spacing_at can interpolate from there (the finest cluster lattice
  // or the global one; the min over both is taken, as either may answer), the regions that
  // meet the box, then the clamps. Exact as a bound (no rounding can put spacing_at below it);
  // as tight as the lattices' cells, not the box. O(lattice points of the cells met).
  double minimum_over(const Box3& box) const;

  // Bounds of the values spacing_at can return (tight for the lattice values and the regions).
  double minimum() const { return minimum_; }
  double maximum() const { return maximum_; }

  const SizingStats& stats() const { return stats_; }
  bool is_uniform() const { return lattice_.size() == 0; }

 private:
  SizingField() = default;
  static SizingField make(std::vector<SpacingNode> nodes, std::span<const SpacingNode> growth_sources,
                          std::span<const RefinementRegion> regions, const Box3& domain, const SizingOptions& options,
                          StageReport& report);
  double clamp(double s) const;

  double constant_ = 0.0;  // the spacing when the field is uniform
  SpacingLattice lattice_;
  ClusterLattices clusters_;  // empty without clustering nodes finer than the lattice
  std::vector<RefinementRegion> regions_;
  double min_clamp_ = 0.0, max_clamp_ = 0.0;  // 0 = none
  double minimum_ = 0.0, maximum_ = 0.0;
  SizingStats stats_;
};

}  // namespace tetfront
