// New boundary points of a divided mesh moved onto the true boundary geometry (issue 14: "new
// nodes on a remeshed or analytic boundary placed on the surface geometry ... so that
// refinement follows the true boundary, not the facets").
//
// divide() puts every new point at an edge midpoint, so a new point of a boundary face lies on
// the old facet: inside a sphere, off a Bezier patch, above or below the seabed. This pass takes
// each NEW point on the boundary (id >= first_new_point, in increasing id: deterministic) and
// asks the projector of its faces' tag where it belongs:
//   - every boundary face around the point carries one tag T: the projector of T, onto_surface
//     (it may still decline, e.g. on a crease inside the tag it cannot place);
//   - the faces carry two or more tags (a tag border: a shoreline, the foot of a wall): only when
//     one projector serves all of them, through onto_border, which answers only where it knows
//     the curve (a cylinder's rim, a box edge); by default it declines;
//   - a tag without a projector (a plain triangulated surface: the facets are the geometry): the
//     point is not a candidate and is never touched.
// A move from p to the target q is tried in full, then to p + (q - p) / 2, then p + (q - p) / 4,
// and the first that passes is taken, else the point stays. A position passes when
//   1. every tet around the point is positive by the exact orient3d (geom/predicates.hpp), and
//      every boundary face around it keeps the adjacent tet's opposite vertex strictly on its
//      inner side (exact orient3d: the face stays outward);
//   2. the star does not collapse: with w0 the worst quality (repair/tet_quality.hpp, min of the
//      radius ratio and the normalised smallest dihedral sine) of the tets around the point
//      before the move and w1 after it, w1 >= min(keep_fraction x w0, target_quality): the star
//      keeps at least half its worst quality (the default), and is never asked for more than
//      repair's target (repair runs after the refine stage and works on what is below it).
// The points are visited in rounds (SnapOptions::rounds, default 3): the first tries every
// candidate in id order, each further one the candidates not yet at their target, again in id
// order and from where they got to (a neighbour's move often unblocks a refused one). The targets
// are asked once, in the first round, on the divided mesh. Deterministic.
// Every tet keeps its vertex ids; no point but the candidates moves; the boundary faces keep
// their ids, order and tags. The enclosed volume changes (that is the point): the report sums
// the change of the moved stars' volumes, so a caller can check the mesh's volume against it.
// Cost: O(P + T) for the adjacency, then O(star) per candidate and trial.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>

#include "mesh/tet_mesh.hpp"

namespace tetfront::refine {

// A boundary face around the point being placed, as its projector sees it (positions in the
// mesh's space).
struct BoundaryFaceView {
  std::array<Vec3, 3> corners;
  Tag tag = 1;
};

// The geometry of one or more boundary tags. Called in point id order, one call at a time; a
// projector may keep caches (not thread-safe), but its answers must be a pure function of its
// arguments. nullopt: no target, the point stays.
class BoundaryProjector {
 public:
  virtual ~BoundaryProjector() = default;
  // `p` on the boundary, every face around it (`faces`, at least one) tagged `tag`.
  virtual std::optional<Vec3> onto_surface(Tag tag, const Vec3& p, std::span<const BoundaryFaceView> faces) = 0;
  // `p` on a border between two or more tags, all served by this projector.
  virtual std::optional<Vec3> onto_border(const Vec3& p, std::span<const BoundaryFaceView> faces) {
    (void)p, (void)faces;
    return std::nullopt;
  }
};

// Boundary tag -> its projector (one object may serve several tags). A tag absent: no geometry
// beyond the facets.
using BoundaryProjectors = std::map<Tag, std::shared_ptr<BoundaryProjector>>;

struct SnapOptions {
  // Rule 2 above: a star at or above this quality before stays at or above it. Repair's own
  // target (deck repair.target_quality, default 0.45). (0, 1].
  double target_quality = 0.45;
  // Rule 2 above: a star below target_quality keeps at least this fraction of its worst
  // quality. Default 0.5, range (0, 1].
  double keep_fraction = 0.5;
  // Rounds over the points: the first tries every point, each further one the points not yet at
  // their target, from where they are (a neighbour's move may have unblocked them). [1, 10].
  int rounds = 3;
};

struct SnapReport {
  std::size_t candidates = 0;      // new boundary points whose tags have a projector
  std::size_t moved = 0;           // moved all the way to their target
  std::size_t moved_partly = 0;    // moved half or a quarter of the way
  std::size_t left = 0;            // not moved: no target (left_no_target) or every trial refused
  std::size_t left_no_target = 0;  // of `left`: the projector declined (a border or crease it does not know)
  std::size_t already_on = 0;      // the target was the point itself (counted in `moved`)
  double largest_move = 0.0;       // longest distance a point was moved (mesh space)
  double largest_miss = 0.0;       // longest distance between a candidate with a target and its target, after
  double volume_change = 0.0;      // sum over moves of the change of the star's volume (mesh space)
};

// Moves the new boundary points of `mesh` (valid, conforming, boundary listed) as described
// above. first_new_point: the input's point count (divide() appends its new points).
void snap_boundary_points(TetMesh& mesh, std::size_t first_new_point, const BoundaryProjectors& projectors,
                          const SnapOptions& options, SnapReport& report);

}  // namespace tetfront::refine
