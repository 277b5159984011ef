// The repair stage: removes the slivers and other bad tets the front leaves, by local
// operations that each raise the worst quality of the cavity they change (improver.hpp): flips
// (edge and face removal), vertex moves, and vertex insertion where those fail. Boundary faces,
// their tags and the input surface points are never changed.
//
// Rounds of: flips at every tet below the target, moves of the free vertices of the tets still
// below it, insertion in the ones left, until a round changes nothing or the worst quality
// stops rising. Only tets below the target are visited, so the cost is one scan of the
// qualities plus work proportional to the bad tets.
#pragma once

#include <cstddef>
#include <vector>

#include "deck/deck.hpp"
#include "mesh/tet_mesh.hpp"
#include "repair/improver.hpp"

namespace tetfront::repair {

// A tet that is still a sliver after the improvers, and why it may be forced.
struct Sliver {
  Index tet = kNoTet;
  Vec3 centroid;
  double min_dihedral_deg = 0.0;
  double max_dihedral_deg = 0.0;
  // The input surface forces it, and no interior operation can change it: its small dihedral
  // sits on a boundary edge where the domain itself is sharper than the bound (the tets around
  // the edge add up to less; `facets` are the two faces there), or one of its faces is a
  // boundary facet with an angle under the bound (a skinny input triangle: `facets[0]` is it,
  // facets[1] kNoIndex). A tet on a fixed 5 deg triangle has no apex that opens it to 10 deg.
  bool forced_by_surface = false;
  std::array<Index, 2> facets{kNoIndex, kNoIndex};  // TetMesh::boundary ids
  // When a small dihedral sits on a boundary edge: the domain's angle there (the sum over the
  // tets around the edge); 0 otherwise.
  double boundary_edge_angle_deg = 0.0;
};

// The slivers of `mesh`: tets with a dihedral below `min_dihedral_deg` or above 180 minus it.
std::vector<Sliver> find_slivers(const TetMesh& mesh, double min_dihedral_deg);

// What repair rounds did: operations kept, rounds run, and the slivers (repair.min_dihedral_deg)
// that went during each kind of pass.
struct RoundsRecord {
  OperationCounts operations;
  int rounds = 0;
  struct {
    std::size_t flips = 0, moves = 0, removals = 0, insertions = 0;
  } slivers_removed;
};

struct RepairReport {
  std::size_t slivers_before = 0;
  std::size_t slivers_after = 0;
  std::size_t below_target_before = 0;  // tets under the quality target
  std::size_t below_target_after = 0;
  double worst_quality_before = 0.0;
  double worst_quality_after = 0.0;
  RoundsRecord rounds_record;
  std::size_t points_removed = 0;  // vertex removals plus free vertices an insertion cavity took
};

// Improves `mesh` in place of returning a copy. Preconditions: a valid mesh (every tet positive,
// conforming, boundary faces listed).
TetMesh repair_mesh(TetMesh mesh, const deck::RepairOptions& options, RepairReport& report);

// The rounds on an existing improver (the smooth stage alternates them with its passes); adds
// what they did to `record`.
void repair_rounds(Improver& improver, const deck::RepairOptions& options, RoundsRecord& record);

}  // namespace tetfront::repair
