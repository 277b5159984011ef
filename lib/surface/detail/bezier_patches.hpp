// The smooth geometry of a triangulated surface: one cubic PN triangle per facet (Vlachos et al.
// 2001), with the edge curves stored once per edge so that neighbouring patches share them
// exactly (see remesh.hpp for the choice and its continuity).
//
// Control net of facet (P0, P1, P2), barycentric weights (w0, w1, w2):
//   B(w) = sum over i+j+k = 3 of  3!/(i! j! k!) w0^i w1^j w2^k b_ijk
//   b300 = P0, b030 = P1, b003 = P2; b210, b120 on edge P0P1; b021, b012 on P1P2; b102, b201 on
//   P2P0; b111 = E + (E - V) / 2 with E the mean of the six edge points and V the mean corner.
// Edge curve of edge (A, B), A the lower point id, at parameter t in [0, 1] from A:
//   smooth edge: c1 = (2A + B - ((B - A).nA) nA) / 3, c2 = (2B + A - ((A - B).nB) nB) / 3, with
//                nA, nB the sector normals both facets share there;
//   crease:      c1 = A + |AB|/3 tA, c2 = B - |AB|/3 tB, with tA the unit tangent of the feature
//                polyline at A (bisector of its two edges, or the chord at a corner).
// Cost: O(T) to build (7 points per facet, 2 per edge); O(1) per evaluation.
#pragma once

#include <array>
#include <vector>

#include "surface/detail/remesh_features.hpp"

namespace tetfront::detail {

class BezierSurface {
 public:
  // `flat`: every control point on the flat facet (the patches are the facets themselves).
  BezierSurface(const SurfaceMesh& surface, const SurfaceFeatures& features, bool flat);

  // Point of facet f's patch at barycentric weights w (w0 + w1 + w2 = 1, weight wi of corner i).
  Vec3 point_on_facet(Index f, const std::array<double, 3>& w) const;
  // Point of edge e's curve at t in [0, 1] from features.edges[e][0].
  Vec3 point_on_edge(Index e, double t) const;

 private:
  const SurfaceMesh& mesh_;
  const SurfaceFeatures& features_;
  std::vector<std::array<Vec3, 2>> edge_inner_;  // #E: c1 (near the low id), c2 (near the high id)
  std::vector<Vec3> centre_;                     // #T: b111
};

}  // namespace tetfront::detail
