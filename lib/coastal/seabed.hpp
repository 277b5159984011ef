// The seabed of a coastal surface as one function z(x, y), for every step that puts a node on
// it: the build's seabed nodes (build_coastal.hpp), the seabed remesh's projector
// (pipeline/seabed_remesh.hpp) and the refine stage's new boundary points
// (pipeline/boundary_projectors.hpp). One function, so that they all put their nodes on the
// same bed.
//
// It is the bathymetry's bed, free_surface - seabed_depth(x, y) (the data extended over its
// edge, at least min_depth below the free surface), lifted around the wall feet that the wall
// slope limit raised (raise_bed_under_walls): a foot raised by r lifts the bed around it by
// max(0, r - taper x plan distance), the largest lift where several overlap, never above
// free_surface - min_depth. taper = bed_raise_slope / vertical_scale: the lift falls at
// bed_raise_slope in the meshing space.
//
// Why the lift: the limit shortens a wall where the bed falls fast along the shore. Raising
// only the wall's foot left a step between the foot and the seabed next to it: up to 545 m on
// the Cyclades at z x 64, 35 km in the meshing space. There the seabed triangles next to the
// shore stood vertical (0.2 deg) and the remesh was worse than the lifted plan in every region.
// With the lift the bed meets every foot at its own raise. A foot itself takes its raise and
// the lifts of other loops' feet, not those of its own loop's (foot_z): where a neighbour along
// the shore is raised more, the bed just inside rises above the foot by at most that excess
// less the taper over their distance.
//
// Cost: O(raises) to build; z() visits the lifts whose disc holds the point, through a bucket
// grid of their boxes, plus Bathymetry::elevation_near.
#pragma once

#include <memory>
#include <vector>

#include "coastal/bathymetry.hpp"
#include "plan/detail/grid_2d.hpp"
#include "plan/mesh_plan.hpp"

namespace tetfront::coastal {

// How far outside the bathymetry's data a point may lie and still take a value from the data
// extended over its edge (Bathymetry::elevation_near): a shoreline contour runs half a cell outside the last wet
// centres, an open boundary at the grid's edge half a cell outside the outermost ones, and a grid
// projected from longitude/latitude has a ragged no-data border. Without this, a sea that reaches
// the edge of its grid would end in a wall min_depth high, one element from the deep water.
inline constexpr int kDataEdgeReachCells = 2;

// Still-water depth at (x, y) as the sizing uses it: free_surface - min(seabed, free_surface -
// min_depth), so >= min_depth; min_depth where the bathymetry has no data (dry land next to the
// water keeps the shore's spacing fine).
double water_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth);

// The depth of the water at a point of the domain (the seabed's nodes, the depth limit of the
// spacing at a point, a Courant node's depth): water_depth, but a point just outside the data
// (within kDataEdgeReachCells) takes the data extended over its edge (Bathymetry::elevation_near), so
// that the bed, and the spacing with it, keep the sea's depth to the edge of the water. The
// spacing cap's samples at the cell centres keep water_depth: a dry centre is the shore.
double seabed_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth);

// A wall foot raised by the wall slope limit: where, and by how much (true units, > 0).
struct BedRaise {
  plan::Vec2 at;
  double raise = 0.0;
  std::size_t loop = 0;  // the plan's boundary loop of the foot
};

class Seabed {
 public:
  // The nodes of the plan the bed is raised under: where, the boundary loop of each (kNoLoop
  // inside) and its foot's raise (0: none). The raised ones are the lifts.
  static constexpr std::size_t kNoLoop = static_cast<std::size_t>(-1);
  struct PlanNodes {
    std::vector<plan::Vec2> at;
    std::vector<std::size_t> loop;
    std::vector<double> raise;
  };

  // `taper_per_length` > 0 when a node is raised: how fast a lift falls with plan distance
  // (true height per plan length).
  Seabed(std::shared_ptr<const Bathymetry> bathymetry, double free_surface, double min_depth, PlanNodes nodes = {},
         double taper_per_length = 1.0);

  // The bed's true z at (x, y).
  double z(double x, double y) const;
  // The lift at (x, y): z minus the bathymetry's bed there (>= 0).
  double lift(double x, double y) const;
  // The bed's true z at a wall foot of boundary loop `loop` raised by `raise` (0: not raised):
  // its own raise, or the lift of another loop's feet if higher. The feet of its own loop do not
  // lift it: along a loop the wall slope limit already keeps them consistent, and a lift there
  // would feed back (a foot lifted by its neighbour forces the next one higher, and so on: on
  // the Cyclades at z x 64 the whole open boundary went up to min_depth, 748 m).
  double foot_z(double x, double y, std::size_t loop, double raise) const;
  // The z of plan node v of the plan the bed was raised under (raise_bed_under_walls): foot_z
  // at a boundary node, z elsewhere.
  double node_z(Index v) const;

  const Bathymetry& bathymetry() const { return *bathymetry_; }
  double free_surface() const { return free_surface_; }
  double min_depth() const { return min_depth_; }
  const std::vector<BedRaise>& raises() const { return raises_; }
  double largest_raise() const;

 private:
  std::shared_ptr<const Bathymetry> bathymetry_;
  double free_surface_, min_depth_;
  PlanNodes nodes_;
  double taper_;
  std::vector<BedRaise> raises_;      // the raised nodes, in node order
  plan::detail::BucketGrid2d lifts_;  // each raise's disc of reach raise / taper, by its box

  // The bathymetry's bed at (x, y), and the largest lift there of the raises not on `loop`
  // (kNoLoop: of all).
  double bathymetry_z(double x, double y) const;
  double lift_from(double x, double y, std::size_t loop) const;
};

// What the bed needs of a coastal surface's options (CoastalSurfaceOptions extends it).
struct BedOptions {
  double free_surface = 0.0;   // z of the still water level
  double min_depth = 1.0;      // > 0
  double vertical_scale = 1.0; // > 0; the wall layers are sized for the volume meshed with z x this
  // Steepest fall of the seabed along the shore, in the meshing space (rise over run with z x
  // vertical_scale), at the boundary nodes: where the seabed falls faster along a boundary loop,
  // those nodes' seabed is raised (their wall shortened) to this slope. A wall strip whose
  // bottom edge has slope s has a corner of atan(1 / s) at the foot of its taller column, and
  // that foot fans over about s layers of the taller column: s = 1 (45 deg) keeps the fan's
  // triangles >= 25 deg on the example decks (1.5 left 22.4 deg on the archipelago, 2.14 left
  // 17 deg). 0 = off (the seabed as sampled). >= 0.
  double max_wall_slope = 1.0;
  // How steeply the bed lifted around a raised wall foot falls back to the bathymetry, in the
  // meshing space (Seabed). Measured on the example decks at 1, 2 and 4: see docs/coastal.md.
  // > 0.
  double bed_raise_slope = 2.0;
};

// The wall slope limit (BedOptions::max_wall_slope): along every boundary loop of
// the plan, the wall height H (true units; the depth of the bed at the node) is lowered to the
// min over the loop's nodes u of H(u) + max_wall_slope x path_length(u, v) / vertical_scale,
// i.e. the seabed at the boundary nodes is raised where it falls along the shore faster than
// max_wall_slope in the meshing space. Returns the bed with those raises as lifts; since a lift
// also raises other loops' feet near it, the limit is applied again to the feet until it holds.
// O(rounds x (boundary nodes x lifts near each)), 1 or 2 rounds on the example decks.
Seabed raise_bed_under_walls(const plan::PlanMesh& plan, std::shared_ptr<const Bathymetry> bathymetry,
                             const BedOptions& options);

}  // namespace tetfront::coastal
