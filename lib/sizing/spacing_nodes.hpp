// Spacing-information nodes (paper section 3, steps 1-2): points that carry a target edge length.
// The surface nodes carry their local facet size; clustering nodes are phantom points given by
// the deck (never mesh nodes).
#pragma once

#include <vector>

#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront {

struct SpacingNode {
  Vec3 position;
  double spacing = 0.0;  // target edge length at `position`, m, > 0
};

// One node per surface point used by a triangle, carrying the mean length of its incident
// edges (each geometric edge counted once, however many facets share it). Points used by no
// triangle, and points whose incident edges all have zero length, are skipped. Output order is
// the point order. Cost O(T log T).
std::vector<SpacingNode> surface_spacing_nodes(const SurfaceMesh& surface);

}  // namespace tetfront
