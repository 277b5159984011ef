// Exact contact classification of segments, triangles and tetrahedra, built only on the exact
// predicates (orient3d, orient2d_projected, orient3d_edge_pair); no constructed points, no
// tolerance.
//
// Segment S = [p, q] against a non-degenerate triangle T:
//   - p, q strictly on one side of T's plane: Disjoint;
//   - strictly on opposite sides: the crossing point is located in T by the signs of
//     orient3d(p, q, edge) for the three edges (all equal: interior; one zero: on an edge; two:
//     at a vertex), giving Cutting / Touching / Disjoint;
//   - one endpoint in the plane: that point is located in T in a 2D projection;
//   - both in the plane: a 2D problem. S meets T's open interior iff no line weakly separates
//     them, and meets T at all iff no line strictly separates them; the candidate lines are the
//     three edge lines and the line pq (the edge directions of the Minkowski difference S - T).
// Triangles T, U (non-degenerate): coplanar ones by the same separation argument over the six
// edge lines. Otherwise the common set lies on the line L = plane(T) n plane(U). If one
// triangle lies on one closed side of the other's plane, the contact is that of its vertex or
// edge in the plane; else both meet L in a segment whose relative interior is in the triangle's
// relative interior, and the two segments' endpoints (located as above) decide: the relative
// interiors cross iff an endpoint of one segment is interior to the other triangle, or both
// endpoints of one lie on the other's boundary (then the segments coincide).
// Tetrahedra: the open interiors meet iff no plane weakly separates them (for convex
// polytopes: 0 is interior to A - B iff it is strictly inside every facet of A - B); the facet
// normals of A - B are the 8 face normals and the cross products of the 6 x 6 edge directions.
// A face plane separates if all the other tet's vertices are on its closed outer side; the
// plane through edge pq of A parallel to edge rs of B separates if A's other two vertices and
// B's vertices are on opposite closed sides (orient3d_edge_pair; both of A's values are zero
// exactly when the edges are parallel, which gives no facet and is skipped).
//
// Projection axis for a plane: the largest component of the (double) normal, checked exactly:
// orient2d_projected of the triangle itself must be non-zero on that axis, else the next axis.
// Cost: a few to ~220 predicate calls (tetrahedra); all on the filtered fast path unless the
// input is degenerate. Compiled with -ffp-contract=off like the predicates.
#include "geom/intersect.hpp"

#include <algorithm>
#include <cmath>

#include "geom/predicates.hpp"

namespace tetfront {
namespace {

// Orientation signs with coincident points settled without arithmetic: two elements of a mesh
// share vertices, so asking on which side of a triangle's plane one of its own vertices lies is
// the common case here, and an exact zero is what the floating-point filter can never certify:
// without this every such call would take the slow exact path.
int side(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  if (d == a || d == b || d == c || a == b || a == c || b == c) return 0;
  return sign_of(orient3d(a, b, c, d));
}
int side2d(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  if (a == b || a == c || b == c) return 0;
  return sign_of(orient2d_projected(a, b, c, axis));
}

// Where a point known to lie in a triangle's plane is, relative to the (closed) triangle.
enum class Where { Outside, Interior, Edge, Vertex };

// A non-degenerate triangle with the projection in which it is seen non-degenerate: `sign` is
// the sign of its projected orientation, so `sign * orient2d_projected(...)` is orientation
// relative to the counter-clockwise triangle.
struct PlanarFrame {
  int axis = -1;  // -1: the triangle has zero area
  int sign = 0;
};

PlanarFrame planar_frame(const Triangle3& t) {
  const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return std::fabs(n[i]) > std::fabs(n[j]); });
  for (int axis : order) {
    const int s = side2d(t[0], t[1], t[2], axis);
    if (s != 0) return {axis, s};
  }
  return {};
}

int orient2d(const PlanarFrame& f, const Vec3& a, const Vec3& b, const Vec3& c) {
  return f.sign * side2d(a, b, c, f.axis);
}

Where where_from_signs(int s0, int s1, int s2) {
  if (s0 < 0 || s1 < 0 || s2 < 0) return Where::Outside;
  const int zeros = (s0 == 0) + (s1 == 0) + (s2 == 0);
  return zeros == 0 ? Where::Interior : (zeros == 1 ? Where::Edge : Where::Vertex);
}

// x must lie in the plane of t.
Where locate_in_plane(const Vec3& x, const Triangle3& t, const PlanarFrame& f) {
  return where_from_signs(orient2d(f, t[0], t[1], x), orient2d(f, t[1], t[2], x), orient2d(f, t[2], t[0], x));
}

// Where segment pq crosses the plane of t; p and q must be strictly on opposite sides.
Where locate_crossing(const Vec3& p, const Vec3& q, const Triangle3& t) {
  const int s0 = side(p, q, t[0], t[1]);
  const int s1 = side(p, q, t[1], t[2]);
  const int s2 = side(p, q, t[2], t[0]);
  // The line pq is seen from one side: flip so that "inside" is all non-negative.
  const int flip = (s0 < 0 || s1 < 0 || s2 < 0) ? -1 : 1;
  return where_from_signs(flip * s0, flip * s1, flip * s2);
}

Contact contact_of_point(Where w) {
  switch (w) {
    case Where::Outside: return Contact::Disjoint;
    case Where::Vertex: return Contact::SharedVertex;  // the point equals the vertex exactly
    default: return Contact::Touching;
  }
}

int vertex_index(const Vec3& x, const Triangle3& t) {
  for (int i = 0; i < 3; ++i)
    if (x == t[i]) return i;
  return -1;
}

Box3 box_of(std::initializer_list<Vec3> points) {
  Box3 b;
  for (const Vec3& p : points) b.add(p);
  return b;
}

// Zero-area input: not a mesh element. Conservative answer (documented in intersect.hpp).
Contact degenerate_contact(const Box3& a, const Box3& b) {
  return a.overlaps(b) ? Contact::Touching : Contact::Disjoint;
}

// Segment pq (p != q) in the plane of the non-degenerate triangle t, not equal to an edge.
Contact coplanar_segment_triangle(const Vec3& p, const Vec3& q, const Triangle3& t, const PlanarFrame& f) {
  int sp[3], sq[3], line[3];
  for (int i = 0; i < 3; ++i) {
    sp[i] = orient2d(f, t[i], t[(i + 1) % 3], p);
    sq[i] = orient2d(f, t[i], t[(i + 1) % 3], q);
    line[i] = orient2d(f, p, q, t[i]);
  }
  const bool line_weak = (line[0] >= 0 && line[1] >= 0 && line[2] >= 0) || (line[0] <= 0 && line[1] <= 0 && line[2] <= 0);
  const bool line_strict = (line[0] > 0 && line[1] > 0 && line[2] > 0) || (line[0] < 0 && line[1] < 0 && line[2] < 0);
  bool weak = line_weak, strict = line_strict;
  for (int i = 0; i < 3; ++i) {
    weak = weak || (sp[i] <= 0 && sq[i] <= 0);
    strict = strict || (sp[i] < 0 && sq[i] < 0);
  }
  if (!weak) return Contact::CoplanarOverlap;
  if (strict) return Contact::Disjoint;
  // Boundary contact only. It is just a shared vertex v when the segment leaves v outside the
  // closed angle of t at v (t lies in that angle, so nothing else can be common).
  for (int end = 0; end < 2; ++end) {
    const Vec3& v = end == 0 ? p : q;
    const Vec3& other = end == 0 ? q : p;
    const int i = vertex_index(v, t);
    if (i < 0) continue;
    const Vec3& next = t[(i + 1) % 3];
    const Vec3& prev = t[(i + 2) % 3];
    const bool in_angle = orient2d(f, v, next, other) >= 0 && orient2d(f, v, other, prev) >= 0;
    return in_angle ? Contact::Touching : Contact::SharedVertex;
  }
  return Contact::Touching;
}

// Segment against a non-degenerate triangle with its frame.
Contact segment_triangle(const Vec3& p, const Vec3& q, const Triangle3& t, const PlanarFrame& f) {
  const int op = side(t[0], t[1], t[2], p);
  if (p == q) return op != 0 ? Contact::Disjoint : contact_of_point(locate_in_plane(p, t, f));
  const int ip = vertex_index(p, t), iq = vertex_index(q, t);
  if (ip >= 0 && iq >= 0) return Contact::SharedEdge;
  const int oq = side(t[0], t[1], t[2], q);
  if (op * oq > 0) return Contact::Disjoint;
  if (op * oq < 0) {
    switch (locate_crossing(p, q, t)) {
      case Where::Outside: return Contact::Disjoint;
      case Where::Interior: return Contact::Cutting;
      default: return Contact::Touching;  // the open segment passes through an edge or vertex
    }
  }
  if (op != 0) return contact_of_point(locate_in_plane(q, t, f));
  if (oq != 0) return contact_of_point(locate_in_plane(p, t, f));
  return coplanar_segment_triangle(p, q, t, f);
}

// u lies on one closed side of the plane of t (sides[k] = orientation of u[k]), touching it
// with one vertex or one edge: the contact is that of the vertex or edge with t.
Contact touching_part_contact(const Triangle3& u, const int (&sides)[3], const Triangle3& t, const PlanarFrame& ft) {
  int on[3] = {0, 0, 0}, count = 0;
  for (int k = 0; k < 3; ++k)
    if (sides[k] == 0) on[count++] = k;
  if (count == 1) return contact_of_point(locate_in_plane(u[on[0]], t, ft));
  const Contact c = segment_triangle(u[on[0]], u[on[1]], t, ft);
  // An edge of u across t's interior is still only a touch: u's interior is off t's plane.
  return c == Contact::CoplanarOverlap ? Contact::Touching : c;
}

// Two non-degenerate coplanar triangles; f is t's frame (u is non-degenerate in it too).
Contact coplanar_triangles(const Triangle3& t, const Triangle3& u, const PlanarFrame& f, int shared) {
  const int u_sign = side2d(u[0], u[1], u[2], f.axis);
  const PlanarFrame fu{f.axis, u_sign};
  bool weak = false, strict = false;
  for (int pass = 0; pass < 2; ++pass) {
    const Triangle3& a = pass == 0 ? t : u;
    const Triangle3& b = pass == 0 ? u : t;
    const PlanarFrame& fa = pass == 0 ? f : fu;
    for (int i = 0; i < 3; ++i) {
      int s[3];
      for (int k = 0; k < 3; ++k) s[k] = orient2d(fa, a[i], a[(i + 1) % 3], b[k]);
      weak = weak || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0);
      strict = strict || (s[0] < 0 && s[1] < 0 && s[2] < 0);
    }
  }
  if (!weak) return Contact::CoplanarOverlap;
  if (strict) return Contact::Disjoint;
  if (shared == 2) return Contact::SharedEdge;  // interiors apart: on opposite sides of the edge
  if (shared == 1) {
    // The interiors are apart, so the common set is on both boundaries; if it is more than the
    // shared vertex v it runs from v along an edge of t.
    for (int i = 0; i < 3; ++i) {
      if (vertex_index(t[i], u) < 0) continue;
      for (int j : {(i + 1) % 3, (i + 2) % 3})
        if (segment_triangle(t[i], t[j], u, fu) != Contact::SharedVertex) return Contact::Touching;
      return Contact::SharedVertex;
    }
  }
  return Contact::Touching;
}

bool has_positive(const int (&s)[3]) { return s[0] > 0 || s[1] > 0 || s[2] > 0; }
bool has_negative(const int (&s)[3]) { return s[0] < 0 || s[1] < 0 || s[2] < 0; }

// t is split strictly by the plane of u (sides = orientations of t's vertices w.r.t. u): the
// locations in u of the two endpoints of t n plane(u).
void crossing_endpoints(const Triangle3& t, const int (&sides)[3], const Triangle3& u, const PlanarFrame& fu,
                        Where (&out)[2]) {
  int n = 0;
  for (int i = 0; i < 3 && n < 2; ++i) {
    const int j = (i + 1) % 3;
    if (sides[i] == 0) out[n++] = locate_in_plane(t[i], u, fu);
    if (n < 2 && sides[i] * sides[j] < 0) out[n++] = locate_crossing(t[i], t[j], u);
  }
}

bool on_boundary(Where w) { return w == Where::Edge || w == Where::Vertex; }

}  // namespace

const char* to_string(Contact c) {
  switch (c) {
    case Contact::Disjoint: return "disjoint";
    case Contact::SharedVertex: return "shared vertex";
    case Contact::SharedEdge: return "shared edge";
    case Contact::Touching: return "touching";
    case Contact::Cutting: return "cutting";
    case Contact::CoplanarOverlap: return "coplanar overlap";
  }
  return "unknown";
}

Contact classify_segment_triangle(const Segment3& s, const Triangle3& t) {
  const PlanarFrame f = planar_frame(t);
  if (f.axis < 0) return degenerate_contact(box_of({s[0], s[1]}), box_of({t[0], t[1], t[2]}));
  return segment_triangle(s[0], s[1], t, f);
}

namespace {

// When every vertex of `a` that is not shared with `b` lies strictly on one side of b's plane,
// `a` meets that plane only in its shared vertices, which are vertices of b too: the contact is
// decided (Disjoint, SharedVertex or SharedEdge by the number shared). Returns false otherwise.
// A zero-area b gives only zero sides, so it never decides here.
bool one_sided_contact(const int sides[3], const bool shared[3], Contact& contact) {
  int sign = 0, count = 0;
  for (int k = 0; k < 3; ++k) {
    if (shared[k]) {
      ++count;
      continue;
    }
    if (sides[k] == 0 || (sign != 0 && sides[k] != sign)) return false;
    sign = sides[k];
  }
  if (count == 3) return false;
  contact = count == 0 ? Contact::Disjoint : (count == 1 ? Contact::SharedVertex : Contact::SharedEdge);
  return true;
}

}  // namespace

Contact classify_triangles(const Triangle3& t, const Triangle3& u) {
  // Most pairs a mesher asks about are mesh neighbours that lie on one side of each other's
  // plane but for their shared vertices: settle those with at most six filtered orientations
  // before any planar work.
  bool u_shared[3], t_shared[3];
  for (int k = 0; k < 3; ++k) {
    u_shared[k] = vertex_index(u[k], t) >= 0;
    t_shared[k] = vertex_index(t[k], u) >= 0;
  }
  int u_sides[3], t_sides[3];
  Contact decided = Contact::Disjoint;
  for (int k = 0; k < 3; ++k) u_sides[k] = u_shared[k] ? 0 : side(t[0], t[1], t[2], u[k]);
  if (one_sided_contact(u_sides, u_shared, decided)) return decided;
  for (int k = 0; k < 3; ++k) t_sides[k] = t_shared[k] ? 0 : side(u[0], u[1], u[2], t[k]);
  if (one_sided_contact(t_sides, t_shared, decided)) return decided;

  const PlanarFrame ft = planar_frame(t), fu = planar_frame(u);
  if (ft.axis < 0 || fu.axis < 0) return degenerate_contact(box_of({t[0], t[1], t[2]}), box_of({u[0], u[1], u[2]}));
  int shared = 0;
  for (const Vec3& v : u) shared += vertex_index(v, t) >= 0;
  if (shared == 3) return Contact::CoplanarOverlap;

  if (u_sides[0] == 0 && u_sides[1] == 0 && u_sides[2] == 0) return coplanar_triangles(t, u, ft, shared);
  // Not coplanar: with a shared edge the planes meet in its line, and each triangle meets that
  // line in exactly the edge.
  if (shared == 2) return Contact::SharedEdge;
  if (!has_positive(u_sides) || !has_negative(u_sides)) {
    if (!has_positive(u_sides) && !has_negative(u_sides)) return Contact::Disjoint;  // unreachable: coplanar
    if ((u_sides[0] != 0 && u_sides[1] != 0 && u_sides[2] != 0)) return Contact::Disjoint;
    return touching_part_contact(u, u_sides, t, ft);
  }
  if (!has_positive(t_sides) || !has_negative(t_sides)) {
    if (t_sides[0] != 0 && t_sides[1] != 0 && t_sides[2] != 0) return Contact::Disjoint;
    return touching_part_contact(t, t_sides, u, fu);
  }
  // Both split strictly: t n L = [x0, x1] and u n L = [y0, y1], located in the other triangle.
  Where x[2], y[2];
  crossing_endpoints(t, t_sides, u, fu, x);
  crossing_endpoints(u, u_sides, t, ft, y);
  const bool interiors_cross = x[0] == Where::Interior || x[1] == Where::Interior || y[0] == Where::Interior ||
                               y[1] == Where::Interior || (on_boundary(x[0]) && on_boundary(x[1]));
  if (interiors_cross) return Contact::Cutting;
  if (x[0] == Where::Outside && x[1] == Where::Outside && y[0] == Where::Outside && y[1] == Where::Outside)
    return Contact::Disjoint;
  // Both segments start at the shared vertex and, as their interiors do not overlap, leave it
  // in opposite directions along L.
  return shared == 1 ? Contact::SharedVertex : Contact::Touching;
}

namespace {

constexpr int kFaces[4][4] = {{1, 2, 3, 0}, {0, 3, 2, 1}, {0, 1, 3, 2}, {0, 2, 1, 3}};  // face, then opposite
constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

// Some face plane of a has all of b on its closed outer side.
bool face_separates(const Tetrahedron3& a, const Tetrahedron3& b) {
  for (const auto& f : kFaces) {
    const Vec3 &p = a[f[0]], &q = a[f[1]], &r = a[f[2]];
    const int inner = side(p, q, r, a[f[3]]);
    bool all_outside = true;
    for (const Vec3& v : b) all_outside = all_outside && inner * side(p, q, r, v) <= 0;
    if (all_outside) return true;
  }
  return false;
}

// Some plane through an edge of a, parallel to an edge of b, has a and b on opposite closed sides.
bool edge_pair_separates(const Tetrahedron3& a, const Tetrahedron3& b) {
  for (const auto& ea : kEdges) {
    const Vec3 &p = a[ea[0]], &q = a[ea[1]];
    for (const auto& eb : kEdges) {
      const Vec3 &r = b[eb[0]], &s = b[eb[1]];
      const int a0 = sign_of(orient3d_edge_pair(p, q, r, s, a[ea[2]]));
      const int a1 = sign_of(orient3d_edge_pair(p, q, r, s, a[ea[3]]));
      if (a0 == 0 && a1 == 0) continue;  // parallel edges: not a facet direction
      if (a0 * a1 < 0) continue;         // a is on both sides
      const int side_a = a0 != 0 ? a0 : a1;
      bool opposite = true;
      for (int k : {eb[0], eb[2], eb[3]}) opposite = opposite && side_a * sign_of(orient3d_edge_pair(p, q, r, s, b[k])) <= 0;
      if (opposite) return true;
    }
  }
  return false;
}

}  // namespace

bool tetrahedra_overlap(const Tetrahedron3& a, const Tetrahedron3& b) {
  if (orient3d(a[0], a[1], a[2], a[3]) == Orientation::Zero || orient3d(b[0], b[1], b[2], b[3]) == Orientation::Zero)
    return false;  // a flat tet has no interior
  // Boxes that meet at most in a face of the box: an axis plane separates (cheap, exact).
  const Box3 ba = box_of({a[0], a[1], a[2], a[3]}), bb = box_of({b[0], b[1], b[2], b[3]});
  for (int i = 0; i < 3; ++i)
    if (ba.hi[i] <= bb.lo[i] || bb.hi[i] <= ba.lo[i]) return false;
  return !face_separates(a, b) && !face_separates(b, a) && !edge_pair_separates(a, b);
}

}  // namespace tetfront
