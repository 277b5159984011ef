// FacetGrid: the facets of a surface in a uniform grid (CellLists, geom/cell_lists.hpp: each
// facet listed in every cell its bounding box meets) answering "is any facet closer than r to
// p?", used to keep seeded nodes a clearance away from the boundary.
//
// Distances are floating point (closest point on a triangle, Ericson, "Real-Time Collision
// Detection", 5.1.5): the clearance is a spacing heuristic, not a topological decision.
// Cost: build O(T x cells per facet); a query visits (2 ceil(r / cell) + 1)^3 cells.
#pragma once

#include <cstddef>

#include "geom/cell_lists.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront {

// Squared distance from p to the closed triangle (a, b, c).
double squared_distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class FacetGrid {
 public:
  // Keeps a reference to `surface`. `cell` > 0, enlarged to keep at most `max_cells` cells.
  FacetGrid(const SurfaceMesh& surface, double cell, std::size_t max_cells);

  // True when some facet is at distance < r from p.
  bool any_facet_within(const Vec3& p, double r) const;

 private:
  const SurfaceMesh& surface_;
  GridLayout layout_;
  CellLists facets_;
};

}  // namespace tetfront
