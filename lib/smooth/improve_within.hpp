// Repair and smoothing of a part of a mesh, the rest left exactly as it is: the way a refined
// zone is improved without touching the mesh around it (tetfront refine).
//
// The chosen tets become a mesh of their own whose boundary is the original boundary faces
// among them plus the faces they share with the other tets (the interface); repair and smooth
// never change a boundary face nor move a point on one (repair.hpp, smooth.hpp), so the
// interface stays as it is, and the improved part is put back in place of the chosen tets.
// Every tet outside the part keeps its corners bit for bit (its point ids may shift down where
// repair removed a point of the part: unused points are dropped).
#pragma once

#include <vector>

#include "deck/deck.hpp"
#include "mesh/tet_mesh.hpp"
#include "smooth/smooth.hpp"

namespace tetfront::smooth {

struct ImproveWithinReport {
  std::size_t tets_chosen = 0;      // the part, as given
  std::size_t interface_faces = 0;  // faces the part shares with the rest
  repair::RepairReport repair;
  SmoothReport smooth;
};

// The tets with a corner among `points` (true entries), and every tet sharing a corner with
// one of those: the part improve_within() should work on around a set of new points, one ring
// wider so that the old points next to them may move too.
std::vector<bool> tets_around_points(const TetMesh& mesh, const std::vector<bool>& points);

// Repairs (unless repair_options.enabled is false) and smooths (unless smooth_options.iterations
// is 0) the tets marked in `part`. Preconditions: `mesh` valid, part.size() == mesh.tets.size().
TetMesh improve_within(TetMesh mesh, const std::vector<bool>& part, const deck::RepairOptions& repair_options,
                       const deck::SmoothOptions& smooth_options, ImproveWithinReport& report);

}  // namespace tetfront::smooth
