// Ordering of a closed surface (the paper's ordering step 3): every facet oriented so that its
// right-hand normal points out of the material, for any number of shells.
//
// Algorithm
//   1. Shells: connected components of facets over shared edges (every edge must have exactly
//      two facets: the surface is a closed 2-manifold, see check.hpp). Seeds are taken in
//      increasing facet id, so shell numbering is deterministic.
//   2. Consistent orientation per shell: breadth-first over edges; two facets sharing an edge
//      must traverse it in opposite directions, so a neighbour is flipped when it does not. A
//      facet reached twice with contradicting demands makes the shell non-orientable (a Moebius
//      band or Klein bottle): InputError naming the facet.
//   3. Nesting, exactly: the test point of shell A is its lowest-id point. It lies inside shell
//      B iff a ray from it crosses B's facets an odd number of times. The ray is the segment from
//      the point to a far point outside B's bounding box along one of a fixed list of directions;
//      each crossing is decided by orient3d alone (both segment ends strictly on opposite sides
//      of the facet's plane, and the three orientations of the segment against the facet's edges
//      of one strict sign). A ray that meets an edge or a vertex of B is discarded and the next
//      direction tried, so the parity is exact. Shells must not touch or cross (check.hpp); a
//      test point lying on a facet of B is reported as an error. The nesting depth of A is the
//      number of shells containing it.
//   4. Even depth: an outer boundary of material (normals out, signed volume > 0); odd depth:
//      a cavity (normals into the cavity, i.e. out of the material, signed volume < 0). The
//      sign of a shell's volume is that of its divergence-theorem sum in doubles, accepted only
//      when larger than the sum's rounding-error bound; a flatter shell is an InputError.
//   5. Genus from the Euler characteristic of the shell: V - E + F = 2 - 2 g.
// The output mesh has the input's points and facets in the input's order (ids are kept); only
// orientations change.
//
// Cost: O(T log T) for the adjacency, O(T) for the orientation, O(S * T) orient3d calls for the
// nesting of S shells (a bounding-box test skips most pairs). Limits: nesting assumes shells
// neither cross nor touch (check_surface verifies it first).
#pragma once

#include <cstddef>
#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront {

enum class ShellKind { Outer, Inner };  // outer boundary of a body / boundary of a cavity
const char* to_string(ShellKind kind);

struct ShellInfo {
  Index first_facet = kNoTriangle;      // lowest facet id of the shell
  std::size_t facet_count = 0;
  std::size_t point_count = 0;
  std::size_t edge_count = 0;
  ShellKind kind = ShellKind::Outer;
  int nesting_depth = 0;                // number of other shells enclosing this one
  Index enclosing_shell = kNoIndex;     // the innermost enclosing shell, kNoIndex at depth 0
  int genus = 0;                        // handles: 0 for a sphere, 1 for a torus
  double signed_volume = 0.0;           // after ordering: > 0 outer, < 0 inner
};

struct OrderedSurface {
  SurfaceMesh mesh;                     // same points and facet ids as the input, reoriented
  std::vector<ShellInfo> shells;        // numbered by their lowest facet id
  std::vector<Index> shell_of_facet;    // #T list: shell of each facet
  std::size_t facets_flipped = 0;       // facets whose orientation changed
};

// Orders a welded closed 2-manifold surface (see the header comment). Throws InputError on an
// open or non-manifold edge, a non-orientable shell, a flat shell, or a shell whose test point
// lies on another shell.
OrderedSurface order_surface(const SurfaceMesh& welded);

// Material volume: the sum of the shells' signed volumes (outer minus cavities).
double enclosed_volume(const OrderedSurface& ordered);

// Exact point-in-shell test by ray parity (step 3 above): true when `p` is strictly inside the
// closed shell made of the given facets of `mesh`. Throws InputError when `p` lies on the shell.
bool point_inside_shell(const SurfaceMesh& mesh, const std::vector<Index>& shell_facets, const Vec3& p);

}  // namespace tetfront
