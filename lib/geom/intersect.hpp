// Exact classification of segment-triangle and triangle-triangle contact, built on the exact
// predicates (orient3d, orient2d_projected); no tolerance anywhere. These are the cases of the
// paper's Figure 7 (remote, touching, cutting, edge, overlapping) in the form the front needs:
// two elements of a conforming mesh may meet only in a shared vertex or a shared edge; every
// other contact makes the mesh non-conforming.
//
// Shared vertices are recognised by equal coordinates (operator== on Vec3: identical values;
// +0.0 and -0.0 count as equal, which is the same point), which is how mesh vertices shared by
// id look once their coordinates are fetched.
//
// Precisely, with S, T the closed sets and relint their relative interiors (open segment, open
// triangle): Disjoint if S n T is empty; SharedEdge if the segment (triangle) has two vertices
// equal to two vertices of the triangle (and, for triangles, the common set is that edge);
// SharedVertex if the common set is one point which is a vertex of both; Cutting /
// CoplanarOverlap if relint S n relint T is not empty (non-coplanar / coplanar); otherwise
// Touching. Two identical triangles are CoplanarOverlap.
//
// Degenerate input (not a mesh element, but never a crash): a segment with p == q is a point:
// Disjoint, SharedVertex (it is a vertex of the triangle) or Touching (anywhere else on the
// closed triangle). A zero-area triangle (collinear or coincident vertices) gets the
// conservative answer Touching when the bounding boxes of the two elements meet and Disjoint
// otherwise: it is reported as non-conforming unless it is certainly remote.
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

// Contact of a closed segment with a closed triangle. A segment equal to an edge of the
// triangle is reported as SharedEdge (it is the mesh-edge case). A segment lying in the
// triangle's plane across its interior is CoplanarOverlap; along (part of) an edge, Touching.
Contact classify_segment_triangle(const Segment3& s, const Triangle3& t);

// Contact of two closed triangles.
Contact classify_triangles(const Triangle3& t, const Triangle3& u);

// True when the open interiors of two tetrahedra share a point (they overlap in volume). Exact;
// either orientation. Tets sharing a vertex, an edge or a face without overlapping give false;
// a flat (zero-volume) tet has no interior and gives false.
bool tetrahedra_overlap(const Tetrahedron3& a, const Tetrahedron3& b);

}  // namespace tetfront
