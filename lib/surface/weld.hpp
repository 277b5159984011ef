// Weld and clean a triangle soup into an indexed surface (the paper's ordering step 1: deletion
// of the duplicate lines and facets where triangulated pieces meet).
//
// Algorithm
//   1. Points are merged by grid hashing: cells of side `tolerance_abs`; each point, taken in
//      increasing id order, looks for an earlier cluster representative within the tolerance in
//      its 27 neighbouring cells and joins the nearest one (ties: the lowest id); otherwise it
//      becomes a representative. The representative of a cluster is therefore its lowest id,
//      and its coordinates are kept bit for bit. Clustering is greedy, not transitive: a chain
//      of points each within the tolerance of the next does not collapse into one point unless
//      every member is within the tolerance of the representative. A tolerance of 0 merges
//      bit-identical points only (which are always merged).
//   2. Facets whose welded ids repeat (two equal ids) are degenerate and dropped.
//   3. Duplicate facets (the same three ids, either orientation) are collapsed to the copy with
//      the lowest input id. Decision on internal walls: a repeated face is the wall between two
//      closed pieces of material glued along it when keeping one copy leaves one of its edges
//      non-manifold (shared by more than two distinct faces); then every copy is removed and
//      the two pieces become one body. Otherwise (patches of one shell overlapping at a seam, or
//      a facet listed twice) one copy is kept. The rule looks at the topology only, not at the
//      orientations: before ordering, a piece's orientation is not trusted.
//   4. Unused points are removed; the surviving points keep their relative order.
// Tags and tag names are carried through; a kept facet keeps its own tag.
//
// Cost: O(P) expected for the hashing (a hash map used for look-ups only, never iterated into
// the output), O(T log T) for the facet sorting. Deterministic: the output depends only on the
// input arrays and the tolerance.
#pragma once

#include <cstddef>

#include "mesh/surface_mesh.hpp"

namespace tetfront {

// What weld_surface changed, as counts.
struct WeldReport {
  std::size_t points_in = 0;
  std::size_t facets_in = 0;
  std::size_t points_merged = 0;               // points that joined an earlier point's cluster
  std::size_t degenerate_facets_removed = 0;   // two equal ids after welding
  std::size_t duplicate_facets_removed = 0;    // extra copies of a face (either orientation)
  std::size_t wall_facets_removed = 0;         // internal-wall faces removed (the kept copy;
                                               //   the other copies count as duplicates)
  std::size_t unused_points_removed = 0;       // points no kept facet uses (after merging)
  std::size_t points_out = 0;
  std::size_t facets_out = 0;
};

// Absolute weld tolerance from one relative to the bounding-box diagonal of the soup's points:
// tolerance_rel * diagonal. tolerance_rel must be >= 0 (1e-9 is a sane default for STL input).
double weld_tolerance_from_relative(const SurfaceMesh& soup, double tolerance_rel);

// Welds `soup` (points may repeat, triangles index them; tags parallel to triangles, or empty
// meaning tag 1 everywhere) with the absolute tolerance `tolerance_abs` (length unit of the
// input, >= 0). Returns the cleaned indexed surface; `report` is overwritten with the counts.
// Throws InputError (element_id = the triangle) on a point id out of range or a NaN/inf point.
SurfaceMesh weld_surface(const SurfaceMesh& soup, double tolerance_abs, WeldReport& report);

}  // namespace tetfront
