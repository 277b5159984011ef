// Defect checks of a welded surface, each a clear InputError naming element ids and coordinates,
// run before anything is written (issue 3, "Defects"); and an opt-in repair of the easy ones.
//
// Checks, in the order check_surface runs them (the first defect found is thrown; its message
// lists the first few offenders and their count):
//   open edges         an edge with one facet (a hole); element_id = that facet
//   non-manifold edges an edge with three or more facets; element_id = its lowest facet
//   non-manifold vertices  the facets around a vertex form more than one fan (two bodies
//                      touching at a point); element_id = the vertex (a point id)
//   zero-area facets   three distinct but collinear points, exact: all three projected orient2d
//                      vanish (they are the components of the cross product); element_id = facet
//   self-intersections two facets of one shell whose contact is not conforming (classify_triangles:
//                      anything but disjoint, a shared vertex or a shared edge; facets sharing ids
//                      must meet exactly in those ids); element_id = the lower facet
//   crossing shells    the same test for facets of two different shells
// The intersection test is exact; it is accelerated by a uniform grid over the facets' bounding
// boxes (cell side from the mean facet extent), each candidate pair tested once, in the cell of
// the low corner of their boxes' overlap, first by exact plane/edge-line separation, then by
// classify_triangles. Cost: O(T) grid + O(pairs) exact tests; 0.03-0.25 s for 10k-30k facets
// in Release (the corpus).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront {

struct CheckOptions {
  // Run the self-intersection and crossing-shell test (the only one above O(T log T)).
  // Default true.
  bool intersections = true;
  // Offenders listed in one message (the count is always given). Default 5, range >= 1.
  std::size_t max_listed = 5;
};

// Runs every check on a welded surface; throws InputError for the first defect kind found.
void check_surface(const SurfaceMesh& surface, const CheckOptions& options = {});

// The individual checks (same errors as check_surface).
void check_edges(const SurfaceMesh& surface, std::size_t max_listed = 5);
void check_vertices(const SurfaceMesh& surface, std::size_t max_listed = 5);
void check_zero_area(const SurfaceMesh& surface, std::size_t max_listed = 5);
void check_intersections(const SurfaceMesh& surface, std::size_t max_listed = 5);

// A pair of facets whose contact is not conforming.
struct FacetPair {
  Index first = kNoTriangle, second = kNoTriangle;  // first < second
  friend bool operator==(const FacetPair&, const FacetPair&) = default;
};
// All non-conforming facet pairs, sorted (the engine of check_intersections).
std::vector<FacetPair> find_intersecting_pairs(const SurfaceMesh& surface);

// Exact: true when the facet's three points are collinear (or two coincide).
bool is_zero_area(const SurfaceMesh& surface, Index facet);

// The opt-in `repair:` block. Defaults: nothing is changed.
struct RepairOptions {
  // Remove zero-area facets; the facet across the longest edge is split at the middle point, so
  // the surface stays closed. Default false.
  bool drop_zero_area_facets = false;
  // Close holes bounded by at most this many edges by a fan from the loop's lowest point id
  // (the new facets take the tag of the facet along the loop's first edge). 0 = never (default);
  // range 0..1000. A hole whose boundary touches itself at a vertex is left open.
  std::size_t max_hole_edges = 0;
};

struct RepairReport {
  std::size_t zero_area_facets_removed = 0;
  std::size_t facets_split = 0;         // neighbours split at the middle point of a removed facet
  std::size_t holes_closed = 0;
  std::size_t facets_added = 0;         // by hole closing
  std::size_t holes_left_open = 0;      // too long, or not a simple loop
  std::vector<std::string> changes;     // one line per change, for the stage report's notes
};

// Applies the repairs asked for; returns the repaired surface (the input when nothing applies).
SurfaceMesh repair_surface(const SurfaceMesh& surface, const RepairOptions& options, RepairReport& report);

}  // namespace tetfront
