// ColumnInsideTest: exact inside/outside classification of points on vertical lines ("grid
// columns"), by counting the crossings of a ray cast in +z from below (design.md: replaces the
// paper's P.N < 0 entrance test, which is wrong near concave edges and in thin parts).
//
// Algorithm, for the column through (x, y) and the sorted heights z_0 < z_1 < ...:
//   1. the facets whose xy-projection contains (x, y) are found through a 2D uniform grid over
//      the facets' xy bounding boxes (GridLayout with one layer and CellLists,
//      geom/cell_lists.hpp), and confirmed with the exact orient2d_projected (drop z).
//      Ties are broken by simulation of simplicity: the column is treated as standing at
//      (x + e, y + e^2) for an infinitesimal e > 0, so a column through an edge or a vertex
//      is counted in exactly one of the facets around it, and vertical facets (zero projected
//      area) are never crossed;
//   2. for every crossing facet abc the heights are split exactly: z_k is above the facet's
//      plane iff orient3d(a, b, c, (x, y, z_k)) has the sign of the projected orientation of
//      abc. The sign is monotone in z_k, so a binary search with the exact predicate finds the
//      first height above the plane; no computed crossing height is ever compared;
//   3. a point is Inside when an odd number of facets lie strictly below it, Boundary when it
//      lies on the plane of a crossing facet (it is then on the closed facet).
// Needs only a closed surface in the sense of crossing parity (every edge shared by an even
// number of facets): orientation and welding are not used, so triangle soups with
// inconsistent normals are fine. Points exactly on a vertical facet are reported by the
// parity of the neighbouring column (Inside or Outside), never as Boundary: callers that
// need a clearance from the surface test it separately. Every other point is exact.
//
// Cost: build O(T + cells); a column O(F_c + m F_x log Z) for F_c facets in its grid cell,
// F_x crossing facets and Z heights; memory 4 bytes per (facet, cell) pair.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geom/cell_lists.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront {

enum class Side : std::uint8_t { Outside, Inside, Boundary };

class ColumnInsideTest {
 public:
  // Keeps a reference to `surface`, which must outlive this object.
  explicit ColumnInsideTest(const SurfaceMesh& surface);

  // Classifies the points (x, y, z[k]); `z` must be sorted increasing; out.size() == z.size().
  void classify_column(double x, double y, std::span<const double> z, std::span<Side> out) const;

  // One point (a column with one height).
  Side classify(const Vec3& p) const;

  // False only when no column through the closed rectangle [x0, x1] x [y0, y1] crosses a facet
  // (every point above it is Outside): no facet's xy bounding box meets it. O(facets of its
  // cells).
  bool may_cross(double x0, double y0, double x1, double y1) const;

  // Ids of the facets whose projection contains the perturbed column through (x, y), sorted.
  std::vector<Index> crossing_facets(double x, double y) const;

 private:
  bool column_crosses(Index facet, double x, double y) const;

  const SurfaceMesh& surface_;
  GridLayout layout_;     // over the facets' xy box, z = 0
  CellLists cell_facets_;  // empty when the surface has no facets
};

}  // namespace tetfront
