// Contact classification: hand-built cases for every Contact value, then randomized comparison
// with a rational oracle that computes the common set explicitly (small integer grids, which
// hit coplanar, collinear and shared-vertex cases all the time), and tetrahedra_overlap against
// an oracle that builds the vertices of the intersection polytope.
#include <catch2/catch.hpp>

#include <optional>
#include <vector>

#include "exact_oracle.hpp"
#include "geom/intersect.hpp"

using namespace tetfront;
using test::Q3;

namespace {

// ---- Rational oracle ------------------------------------------------------------------------

bool equal(const Q3& a, const Q3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
Q3 along(const Q3& p, const Q3& q, const mpq_class& lambda) {
  return {p.x + lambda * (q.x - p.x), p.y + lambda * (q.y - p.y), p.z + lambda * (q.z - p.z)};
}

// A non-degenerate triangle as its plane and three inward edge normals (in its plane).
struct QTriangle {
  Q3 v[3];
  Q3 normal;
  Q3 inward[3];  // inward[i] for the edge v[i] v[i+1]
  explicit QTriangle(const Triangle3& t)
      : v{Q3(t[0]), Q3(t[1]), Q3(t[2])},
        normal(test::cross(v[1] - v[0], v[2] - v[0])),
        inward{test::cross(normal, v[1] - v[0]), test::cross(normal, v[2] - v[1]), test::cross(normal, v[0] - v[2])} {}
  mpq_class height(const Q3& x) const { return test::dot(normal, x - v[0]); }
  mpq_class edge_value(int i, const Q3& x) const { return test::dot(inward[i], x - v[i]); }
  bool in_closed(const Q3& x) const {
    return height(x) == 0 && edge_value(0, x) >= 0 && edge_value(1, x) >= 0 && edge_value(2, x) >= 0;
  }
  bool in_open(const Q3& x) const {
    return height(x) == 0 && edge_value(0, x) > 0 && edge_value(1, x) > 0 && edge_value(2, x) > 0;
  }
  bool is_vertex(const Q3& x) const { return equal(x, v[0]) || equal(x, v[1]) || equal(x, v[2]); }
};

// S n T for a segment p != q as a parameter interval [lo, hi] of p + lambda (q - p).
std::optional<std::pair<mpq_class, mpq_class>> clip(const Q3& p, const Q3& q, const QTriangle& t) {
  mpq_class lo = 0, hi = 1;
  auto constrain = [&](const mpq_class& at_p, const mpq_class& at_q, bool equality) {
    // value(lambda) = at_p + lambda (at_q - at_p), required >= 0 (or == 0).
    const mpq_class slope = at_q - at_p;
    if (slope == 0) {
      if (at_p < 0 || (equality && at_p != 0)) hi = -1;  // empty
      return;
    }
    const mpq_class root = -at_p / slope;
    if (equality) {
      lo = std::max(lo, root);
      hi = std::min(hi, root);
    } else if (slope > 0) {
      lo = std::max(lo, root);
    } else {
      hi = std::min(hi, root);
    }
  };
  constrain(t.height(p), t.height(q), true);
  for (int i = 0; i < 3; ++i) constrain(t.edge_value(i, p), t.edge_value(i, q), false);
  if (lo > hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

Contact oracle_segment_triangle(const Segment3& s, const Triangle3& tri) {
  const QTriangle t(tri);
  const Q3 p(s[0]), q(s[1]);
  if (equal(p, q)) {
    if (!t.in_closed(p)) return Contact::Disjoint;
    return t.is_vertex(p) ? Contact::SharedVertex : Contact::Touching;
  }
  const auto range = clip(p, q, t);
  if (!range) return Contact::Disjoint;
  if (t.is_vertex(p) && t.is_vertex(q)) return Contact::SharedEdge;
  const Q3 x0 = along(p, q, range->first), x1 = along(p, q, range->second);
  if (equal(x0, x1) && t.is_vertex(x0) && (equal(x0, p) || equal(x0, q))) return Contact::SharedVertex;
  // Relative interiors: the midpoint of the clipped range is in both iff any point is (the
  // strict constraints define an open sub-interval of the closed one).
  const mpq_class mid = (range->first + range->second) / 2;
  const bool coplanar = t.height(p) == 0 && t.height(q) == 0;
  const bool interiors = mid > 0 && mid < 1 && t.in_open(along(p, q, mid));
  if (interiors) return coplanar ? Contact::CoplanarOverlap : Contact::Cutting;
  return Contact::Touching;
}

// The common set of two triangles is the convex hull of the endpoints of the six clipped
// edge intervals (every extreme point of it lies on an edge of one of them).
Contact oracle_triangles(const Triangle3& a, const Triangle3& b) {
  const QTriangle t(a), u(b);
  std::vector<Q3> points;
  for (int pass = 0; pass < 2; ++pass) {
    const QTriangle& x = pass == 0 ? t : u;
    const QTriangle& y = pass == 0 ? u : t;
    for (int i = 0; i < 3; ++i) {
      const auto r = clip(x.v[i], x.v[(i + 1) % 3], y);
      if (!r) continue;
      points.push_back(along(x.v[i], x.v[(i + 1) % 3], r->first));
      points.push_back(along(x.v[i], x.v[(i + 1) % 3], r->second));
    }
  }
  if (points.empty()) return Contact::Disjoint;
  int shared = 0;
  for (const Q3& v : u.v) shared += t.is_vertex(v);
  // Centroid of the points: in the relative interior of the common set.
  Q3 c{0, 0, 0};
  for (const Q3& p : points) c = {c.x + p.x, c.y + p.y, c.z + p.z};
  const mpq_class n(static_cast<long>(points.size()));
  c = {c.x / n, c.y / n, c.z / n};
  const bool coplanar = t.height(u.v[0]) == 0 && t.height(u.v[1]) == 0 && t.height(u.v[2]) == 0;
  if (t.in_open(c) && u.in_open(c)) return coplanar ? Contact::CoplanarOverlap : Contact::Cutting;
  if (shared == 1) {
    bool single = true;
    for (const Q3& p : points) single = single && equal(p, points[0]);
    if (single && t.is_vertex(points[0]) && u.is_vertex(points[0])) return Contact::SharedVertex;
  }
  if (shared == 2) {
    // All common points on the shared edge?
    std::vector<Q3> edge;
    for (const Q3& v : u.v)
      if (t.is_vertex(v)) edge.push_back(v);
    bool on_edge = true;
    for (const Q3& p : points) {
      const Q3 d = p - edge[0], e = edge[1] - edge[0];
      const Q3 cr = test::cross(d, e);
      const mpq_class along_e = test::dot(d, e);
      on_edge = on_edge && cr.x == 0 && cr.y == 0 && cr.z == 0 && along_e >= 0 && along_e <= test::dot(e, e);
    }
    if (on_edge) return Contact::SharedEdge;
  }
  return Contact::Touching;
}

// Interiors of two tets meet iff the centroid of the vertices of the intersection polytope
// (points where three of the eight face planes meet, inside both) is strictly inside both.
bool oracle_tetrahedra_overlap(const Tetrahedron3& a, const Tetrahedron3& b) {
  struct Plane {
    Q3 n;
    mpq_class offset;  // inside: n . x < offset
  };
  std::vector<Plane> planes;
  for (const Tetrahedron3* tet : {&a, &b}) {
    const Q3 v[4] = {Q3((*tet)[0]), Q3((*tet)[1]), Q3((*tet)[2]), Q3((*tet)[3])};
    for (int k = 0; k < 4; ++k) {
      const Q3 &p = v[(k + 1) % 4], &q = v[(k + 2) % 4], &r = v[(k + 3) % 4];
      Q3 n = test::cross(q - p, r - p);
      mpq_class off = test::dot(n, p);
      if (test::dot(n, v[k]) > off) {  // make the opposite vertex strictly inside
        n = {-n.x, -n.y, -n.z};
        off = -off;
      }
      if (test::dot(n, v[k]) == off) return false;  // flat
      planes.push_back({n, off});
    }
  }
  std::vector<Q3> vertices;
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      for (int k = j + 1; k < 8; ++k) {
        const Q3 &n0 = planes[i].n, &n1 = planes[j].n, &n2 = planes[k].n;
        const mpq_class det = test::det3(n0, n1, n2);
        if (det == 0) continue;
        // x = (d0 (n1 x n2) + d1 (n2 x n0) + d2 (n0 x n1)) / det
        const Q3 c12 = test::cross(n1, n2), c20 = test::cross(n2, n0), c01 = test::cross(n0, n1);
        const mpq_class &d0 = planes[i].offset, &d1 = planes[j].offset, &d2 = planes[k].offset;
        const Q3 x{(d0 * c12.x + d1 * c20.x + d2 * c01.x) / det, (d0 * c12.y + d1 * c20.y + d2 * c01.y) / det,
                   (d0 * c12.z + d1 * c20.z + d2 * c01.z) / det};
        bool inside = true;
        for (const Plane& pl : planes) inside = inside && test::dot(pl.n, x) <= pl.offset;
        if (inside) vertices.push_back(x);
      }
  if (vertices.empty()) return false;
  Q3 c{0, 0, 0};
  for (const Q3& p : vertices) c = {c.x + p.x, c.y + p.y, c.z + p.z};
  const mpq_class n(static_cast<long>(vertices.size()));
  c = {c.x / n, c.y / n, c.z / n};
  for (const Plane& pl : planes)
    if (!(test::dot(pl.n, c) < pl.offset)) return false;
  return true;
}

bool zero_area(const Triangle3& t) {
  const Q3 n = test::cross(Q3(t[1]) - Q3(t[0]), Q3(t[2]) - Q3(t[0]));
  return n.x == 0 && n.y == 0 && n.z == 0;
}

const Vec3 O{0, 0, 0}, X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
const Triangle3 kBase{O, Vec3{4, 0, 0}, Vec3{0, 4, 0}};  // in z = 0

}  // namespace

TEST_CASE("to_string and is_conforming", "[geom][intersect]") {
  CHECK(std::string(to_string(Contact::Cutting)) == "cutting");
  CHECK(std::string(to_string(Contact::CoplanarOverlap)) == "coplanar overlap");
  CHECK(is_conforming(Contact::SharedEdge));
  CHECK(!is_conforming(Contact::Touching));
}

TEST_CASE("segment-triangle: each contact by hand", "[geom][intersect]") {
  auto classify = [](Vec3 p, Vec3 q) { return classify_segment_triangle({p, q}, kBase); };
  CHECK(classify({1, 1, 1}, {1, 1, 2}) == Contact::Disjoint);        // above
  CHECK(classify({5, 5, -1}, {5, 5, 1}) == Contact::Disjoint);       // crosses the plane outside
  CHECK(classify({1, 1, -1}, {1, 1, 1}) == Contact::Cutting);        // through the interior
  CHECK(classify({2, 0, -1}, {2, 0, 1}) == Contact::Touching);       // through an edge
  CHECK(classify({0, 0, -1}, {0, 0, 1}) == Contact::Touching);       // through a vertex
  CHECK(classify({1, 1, 0}, {1, 1, 1}) == Contact::Touching);        // endpoint on the face
  CHECK(classify({2, 0, 0}, {2, 0, 1}) == Contact::Touching);        // endpoint on an edge
  CHECK(classify({0, 0, 0}, {1, 1, 1}) == Contact::SharedVertex);    // endpoint = vertex
  CHECK(classify({0, 0, 0}, {4, 0, 0}) == Contact::SharedEdge);      // the edge itself
  CHECK(classify({4, 0, 0}, {0, 0, 0}) == Contact::SharedEdge);
  CHECK(classify({1, 1, 0}, {2, 1, 0}) == Contact::CoplanarOverlap);  // inside, in the plane
  CHECK(classify({-1, 1, 0}, {1, 1, 0}) == Contact::CoplanarOverlap); // crossing in, in the plane
  CHECK(classify({0, 0, 0}, {1, 1, 0}) == Contact::CoplanarOverlap);  // from a vertex inwards
  CHECK(classify({1, 0, 0}, {3, 0, 0}) == Contact::Touching);        // along part of an edge
  CHECK(classify({0, 0, 0}, {8, 0, 0}) == Contact::Touching);        // contains an edge
  CHECK(classify({0, 0, 0}, {-1, -1, 0}) == Contact::SharedVertex);  // in the plane, leaving
  CHECK(classify({0, 0, 0}, {-1, 2, 0}) == Contact::SharedVertex);
  CHECK(classify({-1, 1, 0}, {1, -1, 0}) == Contact::Touching);      // crosses at the vertex
  CHECK(classify({5, 0, 0}, {6, 0, 0}) == Contact::Disjoint);        // collinear, beyond
  CHECK(classify({-1, -1, 0}, {-1, 5, 0}) == Contact::Disjoint);     // in the plane, outside
  CHECK(classify({2, 2, 0}, {3, 1, 0}) == Contact::Touching);        // on the hypotenuse
  // Degenerate segment (a point) and zero-area triangle: documented conservative answers.
  CHECK(classify({1, 1, 0}, {1, 1, 0}) == Contact::Touching);
  CHECK(classify({0, 4, 0}, {0, 4, 0}) == Contact::SharedVertex);
  CHECK(classify({9, 9, 0}, {9, 9, 0}) == Contact::Disjoint);
  const Triangle3 flat{O, X, Vec3{2, 0, 0}};
  CHECK(classify_segment_triangle({Vec3{1, -1, 0}, Vec3{1, 1, 0}}, flat) == Contact::Touching);
  CHECK(classify_segment_triangle({Vec3{5, 5, 5}, Vec3{6, 6, 6}}, flat) == Contact::Disjoint);
  CHECK(classify_segment_triangle({O, X}, Triangle3{O, O, O}) == Contact::Touching);
}

TEST_CASE("triangle-triangle: each contact by hand", "[geom][intersect]") {
  auto classify = [](Vec3 a, Vec3 b, Vec3 c) { return classify_triangles(kBase, {a, b, c}); };
  CHECK(classify({0, 0, 1}, {4, 0, 1}, {0, 4, 1}) == Contact::Disjoint);          // parallel above
  CHECK(classify({1, 1, -1}, {1, 1, 1}, {2, 2, 1}) == Contact::Cutting);          // pierces
  CHECK(classify({-1, 1, -1}, {5, 1, -1}, {2, 1, 3}) == Contact::Cutting);        // cuts through
  CHECK(classify({0, 0, 0}, {4, 0, 0}, {0, 0, 3}) == Contact::SharedEdge);        // hinge
  CHECK(classify({0, 0, 0}, {4, 0, 0}, {1, -1, 0}) == Contact::SharedEdge);       // coplanar, other side
  CHECK(classify({0, 0, 0}, {4, 0, 0}, {1, 1, 0}) == Contact::CoplanarOverlap);   // coplanar, same side
  CHECK(classify({0, 0, 0}, {-1, -1, 3}, {-2, 0, 3}) == Contact::SharedVertex);   // vertex only
  CHECK(classify({0, 0, 0}, {-1, -1, 0}, {-2, 1, 0}) == Contact::SharedVertex);   // coplanar vertex only
  CHECK(classify({0, 0, 0}, {2, 0, 0}, {1, -1, 0}) == Contact::Touching);         // coplanar, along an edge
  CHECK(classify({1, 1, 0}, {1, 1, 2}, {2, 1, 2}) == Contact::Touching);          // vertex on the face
  CHECK(classify({2, 0, 0}, {2, -1, 2}, {3, -1, 2}) == Contact::Touching);        // vertex on an edge
  CHECK(classify({1, 1, 0}, {2, 1, 0}, {1, 1, 2}) == Contact::Touching);          // edge lying in the face
  CHECK(classify({1, 1, 0}, {2, 1, 0}, {1, 2, 0}) == Contact::CoplanarOverlap);   // inside, coplanar
  CHECK(classify({-1, -1, 0}, {9, -1, 0}, {-1, 9, 0}) == Contact::CoplanarOverlap);  // contains it
  CHECK(classify({5, 5, 0}, {6, 5, 0}, {5, 6, 0}) == Contact::Disjoint);          // coplanar, apart
  CHECK(classify({2, 2, 0}, {3, 3, 0}, {2, 3, 0}) == Contact::Touching);          // coplanar, vertex on edge
  CHECK(classify_triangles(kBase, kBase) == Contact::CoplanarOverlap);
  CHECK(classify(kBase[2], kBase[0], kBase[1]) == Contact::CoplanarOverlap);
  // The "cross": two triangles meeting in a common segment from edge to shared vertex, their
  // relative interiors crossing along it (no edge of either pierces the other's interior).
  CHECK(classify_triangles({Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 2, 0}},
                           {Vec3{0, 0, -1}, Vec3{0, 0, 1}, Vec3{0, 2, 0}}) == Contact::Cutting);
  // Meeting in one point on the boundary of both, which is not a shared vertex.
  CHECK(classify_triangles({Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 2, 0}},
                           {Vec3{0, 0, -1}, Vec3{0, 0, 1}, Vec3{0, -2, 0}}) == Contact::Touching);
  // Zero-area triangle: conservative.
  CHECK(classify({1, 1, 0}, {2, 2, 0}, {3, 3, 0}) == Contact::Touching);
  CHECK(classify({9, 9, 9}, {9, 9, 9}, {9, 9, 9}) == Contact::Disjoint);
}

TEST_CASE("segment-triangle agrees with the rational oracle on grid input", "[geom][intersect]") {
  test::Generator g(31);
  int compared = 0, mismatches = 0;
  std::array<int, 6> seen{};
  while (compared < 10000) {
    const Triangle3 t{g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3)};
    if (zero_area(t)) continue;
    Segment3 s{g.grid_point(0, 3), g.grid_point(0, 3)};
    // Often in the triangle's plane or starting at a vertex, to exercise the coplanar cases.
    if (compared % 3 == 0) s[0] = t[g.integer(0, 2)];
    if (compared % 4 == 1) s[1] = t[0] + double(g.integer(-1, 2)) * (t[1] - t[0]) + double(g.integer(-1, 2)) * (t[2] - t[0]);
    if (compared % 5 == 2) s[0] = t[1] + double(g.integer(-1, 1)) * (t[2] - t[1]);
    const Contact expected = oracle_segment_triangle(s, t);
    const Contact got = classify_segment_triangle(s, t);
    ++seen[static_cast<int>(expected)];
    if (got != expected) {
      ++mismatches;
      if (mismatches <= 5) {
        INFO("seg " << s[0].x << ',' << s[0].y << ',' << s[0].z << " - " << s[1].x << ',' << s[1].y << ',' << s[1].z
                    << "  tri " << t[0].x << ',' << t[0].y << ',' << t[0].z << " / " << t[1].x << ',' << t[1].y << ','
                    << t[1].z << " / " << t[2].x << ',' << t[2].y << ',' << t[2].z << " expected "
                    << to_string(expected) << " got " << to_string(got));
        CHECK(false);
      }
    }
    ++compared;
  }
  CHECK(mismatches == 0);
  for (int k = 0; k < 6; ++k) {
    INFO("contact " << to_string(static_cast<Contact>(k)));
    CHECK(seen[k] > 50);  // every contact kind is exercised
  }
}

TEST_CASE("triangle-triangle agrees with the rational oracle on grid input", "[geom][intersect]") {
  test::Generator g(32);
  int compared = 0, mismatches = 0;
  std::array<int, 6> seen{};
  while (compared < 10000) {
    const Triangle3 t{g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3)};
    Triangle3 u{g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3)};
    if (compared % 3 == 0) u[0] = t[g.integer(0, 2)];
    if (compared % 6 == 0) u[1] = t[g.integer(0, 2)];
    if (compared % 4 == 1) u[2] = t[0] + double(g.integer(-1, 2)) * (t[1] - t[0]) + double(g.integer(-1, 2)) * (t[2] - t[0]);
    if (compared % 8 == 1) u[1] = t[0] + double(g.integer(-1, 2)) * (t[1] - t[0]) + double(g.integer(-1, 2)) * (t[2] - t[0]);
    if (zero_area(t) || zero_area(u)) continue;
    const Contact expected = oracle_triangles(t, u);
    const Contact got = classify_triangles(t, u);
    const Contact swapped = classify_triangles(u, t);
    ++seen[static_cast<int>(expected)];
    if (got != expected || swapped != expected) {
      ++mismatches;
      if (mismatches <= 5) {
        INFO("t " << t[0].x << ',' << t[0].y << ',' << t[0].z << " / " << t[1].x << ',' << t[1].y << ',' << t[1].z
                  << " / " << t[2].x << ',' << t[2].y << ',' << t[2].z << "  u " << u[0].x << ',' << u[0].y << ','
                  << u[0].z << " / " << u[1].x << ',' << u[1].y << ',' << u[1].z << " / " << u[2].x << ',' << u[2].y
                  << ',' << u[2].z << " expected " << to_string(expected) << " got " << to_string(got) << " / "
                  << to_string(swapped));
        CHECK(false);
      }
    }
    ++compared;
  }
  CHECK(mismatches == 0);
  for (int k = 0; k < 6; ++k) {
    INFO("contact " << to_string(static_cast<Contact>(k)));
    CHECK(seen[k] > 50);
  }
}

TEST_CASE("tetrahedra_overlap by hand", "[geom][intersect]") {
  const Tetrahedron3 unit{O, X, Y, Z};
  CHECK(tetrahedra_overlap(unit, unit));
  CHECK(tetrahedra_overlap(unit, {O, Y, X, Z}));  // orientation does not matter
  // Sharing the face x + y + z = 1 from the other side: no overlap.
  CHECK(!tetrahedra_overlap(unit, {X, Y, Z, Vec3{1, 1, 1}}));
  // Sharing an edge or a vertex only.
  CHECK(!tetrahedra_overlap(unit, {O, X, Vec3{0, -1, 0}, Vec3{0, -1, -1}}));
  CHECK(!tetrahedra_overlap(unit, {O, Vec3{-1, 0, 0}, Vec3{0, -1, 0}, Vec3{0, 0, -1}}));
  // Sharing a vertex but poking into the interior.
  CHECK(tetrahedra_overlap(unit, {O, Vec3{1, 1, 1}, Vec3{1, -1, 1}, Vec3{-1, 1, 1}}));
  // Remote, and a small one strictly inside.
  CHECK(!tetrahedra_overlap(unit, {Vec3{5, 5, 5}, Vec3{6, 5, 5}, Vec3{5, 6, 5}, Vec3{5, 5, 6}}));
  const double s = 0.1;
  CHECK(tetrahedra_overlap(unit, {Vec3{s, s, s}, Vec3{2 * s, s, s}, Vec3{s, 2 * s, s}, Vec3{s, s, 2 * s}}));
  // Edge-edge separation only: two tets whose edges cross skew, just touching or apart.
  // The shear z += x + 2y makes the separating plane (z = 0 before) oblique, so that neither
  // the bounding boxes nor any face plane separate them.
  auto shear = [](Vec3 p) { return Vec3{p.x, p.y, p.z + p.x + 2 * p.y}; };
  const Tetrahedron3 a{shear({-1, 0, 0}), shear({1, 0, 0}), shear({0, 1, -1}), shear({0, -1, -1})};
  const Tetrahedron3 b{shear({0, -1, 0}), shear({0, 1, 0}), shear({1, 0, 1}), shear({-1, 0, 1})};
  CHECK(!tetrahedra_overlap(a, b));  // the top edge of a crosses the bottom edge of b
  CHECK(!tetrahedra_overlap(a, {b[0] + Z, b[1] + Z, b[2] + Z, b[3] + Z}));
  CHECK(tetrahedra_overlap(a, {b[0] - 0.5 * Z, b[1] - 0.5 * Z, b[2] - 0.5 * Z, b[3] - 0.5 * Z}));
  // Flat tets have no interior.
  CHECK(!tetrahedra_overlap(unit, {O, X, Y, Vec3{1, 1, 0}}));
}

TEST_CASE("tetrahedra_overlap agrees with the rational oracle on grid tets", "[geom][intersect]") {
  test::Generator g(33);
  int compared = 0, mismatches = 0, overlaps = 0;
  while (compared < 2000) {
    Tetrahedron3 a{g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3)};
    Tetrahedron3 b{g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3), g.grid_point(0, 3)};
    // Share a vertex, an edge or a face often: the validator's case.
    const int share = compared % 4;
    for (int k = 0; k < share; ++k) b[k] = a[(k + compared / 4) % 4];
    if (test::exact_orient3d(a[0], a[1], a[2], a[3]) == 0 || test::exact_orient3d(b[0], b[1], b[2], b[3]) == 0) continue;
    const bool expected = oracle_tetrahedra_overlap(a, b);
    overlaps += expected;
    if (tetrahedra_overlap(a, b) != expected || tetrahedra_overlap(b, a) != expected) ++mismatches;
    ++compared;
  }
  CHECK(mismatches == 0);
  CHECK(overlaps > 200);
  CHECK(overlaps < 1800);
}
