// SizingField: the target edge length (spacing) at any point of the domain, the one object the
// seed, front, repair and refinement stages query (paper section 3). Built from the surface
// nodes' facet sizes, the deck's clustering nodes (spacing or Courant), global min/max clamps and
// refinement regions, by inverse-power interpolation.
//
// CONTRACT (other stages rely on it; extend, do not change):
//   double spacing_at(const Vec3& p) const;  // > 0, finite, clamped to [min, max]
//   static SizingField uniform(double spacing);  // the same spacing everywhere
// Queries are const and thread-safe.
//
// How a built field answers (the two passes of section 3.1):
//   build:  the spacing nodes (surface nodes with their mean incident edge length, plus the
//           phantom clustering nodes) feed an InversePowerInterpolator (section 3.2 selection);
//           it is evaluated once at every point of a regular lattice over the nodes' bounding
//           box ("coarse pass"), cost O(L (log N + K)) for L lattice points, N nodes.
//   query:  trilinear interpolation of the lattice (points outside its box are clamped onto
//           it), then min with the spacing of every refinement region containing p, then the
//           global clamps. O(1 + #regions); no allocation, no state.
// Limits: features of the field smaller than the coarse interval are smoothed by the lattice;
// the automatic interval is the smallest node spacing, enlarged only when the lattice would
// exceed max_lattice_points (then a note says so). No general gradation limit is applied; the
// optional clustering_growth caps the growth of the spacing away from clustering nodes.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/stage_report.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"
#include "sizing/inverse_power.hpp"
#include "sizing/refinement_region.hpp"
#include "sizing/spacing_lattice.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront {

struct SizingOptions {
  InversePowerOptions interpolation;  // m (power), n (points): see inverse_power.hpp
  double min_spacing = 0.0;           // global lower clamp (m); 0 = none; range [0, max_spacing]
  double max_spacing = 0.0;           // global upper clamp (m); 0 = none (no upper bound)
  double coarse_interval = 0.0;       // lattice interval of the coarse pass (m); 0 = automatic:
                                      //   the smallest node spacing, or coarser so that the
                                      //   lattice has at most max_lattice_points; range >= 0
  std::size_t max_lattice_points = std::size_t{1} << 16;  // cap on the lattice size (the
                                      //   coarse pass costs ~10-200 us per point); an explicit
                                      //   interval is enlarged too (with a note); range >= 8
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
  std::size_t lattice_points = 0;
  double coarse_interval = 0.0;       // m
  std::size_t fallbacks = 0;          // lattice points interpolated from the n nearest
  std::size_t coplanar = 0;           // lattice points that needed the two-sided perturbation
  double coarse_pass_seconds = 0.0;
};

class SizingField {
 public:
  // The same spacing everywhere. Throws std::invalid_argument unless spacing is finite, > 0.
  static SizingField uniform(double spacing);

  // The field of the paper: surface nodes (surface_spacing_nodes) plus clustering nodes
  // (phantom; their spacing from the deck, or courant_spacing()), then the regions and the
  // clamps. Throws std::invalid_argument on a non-positive spacing or an option out of range.
  // Adds the "size" figures to `report`.
  static SizingField build(const SurfaceMesh& surface, std::span<const SpacingNode> clustering,
                           std::span<const RefinementRegion> regions, const SizingOptions& options,
                           StageReport& report);

  // As build(), from an explicit list of spacing nodes (at least one); clustering_growth is not
  // applied (there are no clustering nodes).
  static SizingField from_nodes(std::vector<SpacingNode> nodes, std::span<const RefinementRegion> regions,
                                const SizingOptions& options, StageReport& report);

  // The target spacing at p (m): > 0, finite, within [minimum(), maximum()].
  double spacing_at(const Vec3& p) const;

  // Bounds of the values spacing_at can return (tight for the lattice values and the regions).
  double minimum() const { return minimum_; }
  double maximum() const { return maximum_; }

  const SizingStats& stats() const { return stats_; }
  bool is_uniform() const { return lattice_.size() == 0; }

 private:
  SizingField() = default;
  static SizingField make(std::vector<SpacingNode> nodes, std::span<const SpacingNode> growth_sources,
                          std::span<const RefinementRegion> regions, const SizingOptions& options,
                          StageReport& report);
  double clamp(double s) const;

  double constant_ = 0.0;  // the spacing when the field is uniform
  SpacingLattice lattice_;
  std::vector<RefinementRegion> regions_;
  double min_clamp_ = 0.0, max_clamp_ = 0.0;  // 0 = none
  double minimum_ = 0.0, maximum_ = 0.0;
  SizingStats stats_;
};

}  // namespace tetfront
