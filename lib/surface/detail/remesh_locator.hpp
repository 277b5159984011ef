// Closest-point queries on the flat input surface for remeshing: the nearest input facet of a
// given smooth region (with the barycentric coordinates of the nearest point), or the nearest
// input edge of a given feature chain (with its parameter).
//
// Two uniform grids (facets, feature edges) as CellLists (geom/cell_lists.hpp): cell side = the
// mean largest extent of the items' boxes, raised until the grid has at most 8 n + 64 cells. A
// query visits the cells ring by ring (GridLayout::for_each_cell_in_ring) and stops once the best
// distance is below the ring's clearance (GridLayout::ring_clearance, >= r * side): nothing in a
// farther ring can be closer. Items met twice are skipped
// by a stamp per item (the only mutable state, owned by the object; not thread-safe).
// Cost: O(n) to build; a query near the surface visits O(1) cells expected.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geom/cell_lists.hpp"
#include "surface/detail/remesh_features.hpp"

namespace tetfront::detail {

class RemeshLocator {
 public:
  RemeshLocator(const SurfaceMesh& surface, const SurfaceFeatures& features);

  struct FacetHit {
    Index facet = kNoTriangle;
    std::array<double, 3> weights{1, 0, 0};  // barycentric, of the facet's corners
    double distance = HUGE_VAL;
  };
  // Nearest facet of region `region` (kNoIndex: any facet).
  FacetHit nearest_facet(const Vec3& q, Index region);

  struct EdgeHit {
    Index edge = kNoIndex;
    double t = 0.0;  // from features.edges[edge][0]
    double distance = HUGE_VAL;
  };
  // Nearest feature edge of chain `chain`.
  EdgeHit nearest_feature_edge(const Vec3& q, Index chain);

 private:
  struct Grid {
    GridLayout layout;
    CellLists items;
    std::vector<std::uint32_t> stamp;
    std::uint32_t query = 0;
  };
  static void build(Grid& grid, const std::vector<Box3>& boxes, const Box3& bounds);
  template <class Visit>
  static void search(Grid& grid, const Vec3& q, double& best, Visit&& visit);

  const SurfaceMesh& mesh_;
  const SurfaceFeatures& features_;
  std::vector<Index> feature_edges_;  // grid item -> edge id
  Grid facet_grid_, edge_grid_;
};

// Nearest point of triangle (a, b, c) to p, as barycentric weights (Ericson, Real-Time Collision
// Detection, 5.1.5).
std::array<double, 3> closest_point_weights(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace tetfront::detail
