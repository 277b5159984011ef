// Output assembly of the front: the live tets of a FrontState as a TetMesh. Points are
// renumbered so that only used ones remain, in the order surface points, interior nodes,
// Steiner points (each group in its input order); the boundary is the input facets with
// their tags; tet_regions numbers the connected bodies 1, 2, ... by their lowest facet id.
// Cost: O(points + tets).
#pragma once

#include "front/detail/front_state.hpp"

namespace tetfront::front_detail {

struct AssembledMesh {
  TetMesh mesh;
  std::size_t steiner_points = 0;
  std::size_t interior_nodes_used = 0;
};

AssembledMesh assemble_mesh(FrontState& state, const SurfaceMesh& surface);

}  // namespace tetfront::front_detail
