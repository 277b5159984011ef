// Exact classification of segment-triangle and triangle-triangle contact, built on the exact
// predicates (orient3d, orient2d_projected); no tolerance anywhere. These are the cases of the
// paper's Figure 7 (remote, touching, cutting, edge, overlapping) in the form the front needs:
// two elements of a conforming mesh may meet only in a shared vertex or a shared edge; every
// other contact makes the mesh non-conforming.
//
// Shared vertices are recognised by equal coordinates (bit-identical doubles), which is how
// mesh vertices shared by id look once their coordinates are fetched.
#pragma once

#include <array>

#include "geom/vec3.hpp"

namespace tetfront {

using Triangle3 = std::array<Vec3, 3>;
using Segment3 = std::array<Vec3, 2>;
using Tetrahedron3 = std::array<Vec3, 4>;

enum class Contact {
  Disjoint,         // remote: no common point
  SharedVertex,     // the common set is exactly one vertex of both
  SharedEdge,       // the common set is exactly one edge of both (triangles only)
  Touching,         // they meet, not in their interiors, but not only in a shared vertex/edge:
                    //   e.g. a vertex of one on an edge or the face of the other
  Cutting,          // not coplanar, and the relative interiors cross
  CoplanarOverlap,  // coplanar (or the segment lies in the triangle's plane) and they share
                    //   more than a shared vertex/edge or a boundary point
};

// True for the contacts allowed between two elements of a conforming mesh.
constexpr bool is_conforming(Contact c) {
  return c == Contact::Disjoint || c == Contact::SharedVertex || c == Contact::SharedEdge;
}

const char* to_string(Contact c);

// Contact of a closed segment with a closed triangle. SharedEdge never occurs here: a segment
// equal to an edge of the triangle is reported as SharedEdge too (it is the mesh-edge case).
Contact classify_segment_triangle(const Segment3& s, const Triangle3& t);

// Contact of two closed triangles.
Contact classify_triangles(const Triangle3& t, const Triangle3& u);

// True when the open interiors of two tetrahedra share a point (they overlap in volume). Both
// must be non-degenerate. Exact.
bool tetrahedra_overlap(const Tetrahedron3& a, const Tetrahedron3& b);

}  // namespace tetfront
