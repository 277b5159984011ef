// validate_plan_mesh: an independent check that a PlanMesh is a valid triangulation of its
// boundary loops and that the loops follow the domain's rings. Exact predicates for every
// sign; shares no code with the mesher beyond detail/exact_2d.hpp.
//
// Checks (each defect one line, the first few of each kind):
//   1. ids in range, one region per triangle, every point used;
//   2. every triangle counter-clockwise with positive exact orientation;
//   3. every edge used by one triangle (then it is a loop edge, same direction) or by two
//      with opposite directions; every loop edge used by exactly one triangle, on its left;
//   4. one loop per ring of the domain, outer/hole and region as in the domain; the loop's
//      nodes on the ring's polyline (within 1e-9 of the domain's size) and every input vertex
//      where the tag changes present as a node, with the segment tags of the ring;
//   5. the triangles' total area equals the loops' enclosed area to 1e-9 relative.
// 2 + 3 + 5 imply that the triangles cover the region once (no overlap, no gap).
// Cost: O(n log n).
#pragma once

#include <string>
#include <vector>

#include "plan/mesh_plan.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan {

// Empty when the mesh is valid.
std::vector<std::string> validate_plan_mesh(const PlanDomain& domain, const PlanMesh& mesh);

}  // namespace tetfront::plan
