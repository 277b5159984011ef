// The exact geometry of an analytic shape (shapes.hpp) as smooth pieces and feature curves, for
// remeshing a shape on its true surface (shapes_sized.hpp, through RemeshOptions::exact).
//
//   box        pieces 2 a + s: the face of axis a (0 x, 1 y, 2 z) at min (s = 0) or max (s = 1);
//              the curve between two faces of different axes is their common box edge.
//   sphere     one piece (0); no curves.
//   cylinder   pieces 0 bottom cap, 1 top cap, 2 side; the curve between a cap and the side is
//              that cap's rim circle.
// Every projection is the exact closest point of the piece (the face rectangle, the cap disc, the
// side between its rims, the edge segment, the rim circle) to q, in closed form: the result lies
// on the exact surface to rounding (a few ulps of the shape's size). Cost O(1) each.
// Limits: q on the axis of a cylinder (or at a sphere's centre) has no unique closest point of the
// side; a fixed direction is taken. Not meaningful for q far from the surface.
#pragma once

#include "surface/shapes.hpp"

namespace tetfront::detail {

class ShapeGeometry {
 public:
  // `spec` must be valid (mesh_shape checks it).
  explicit ShapeGeometry(const ShapeSpec& spec);

  // The piece holding the facet (a, b, c) of a mesh of this shape (corners on the surface to
  // rounding): the box face or cylinder cap holding all three corners, else the sphere / the side.
  int piece_of(const Vec3& a, const Vec3& b, const Vec3& c) const;
  // Nearest point of piece `piece` to q.
  Vec3 onto_piece(int piece, const Vec3& q) const;
  // Nearest point to q of the curve shared by pieces a and b; onto_piece(a, q) when they share
  // none (same piece, opposite box faces, the two cylinder caps, the sphere).
  Vec3 onto_curve(int piece_a, int piece_b, const Vec3& q) const;
  // Unsigned distance from p to the shape's boundary (length unit).
  double distance_to_surface(const Vec3& p) const;
  // A length of the shape: the box's diagonal, the sphere's or cylinder's largest extent.
  double size() const { return size_; }

 private:
  // Cylinder frame: q = base + t w + radial, radial orthogonal to the unit axis w.
  struct Local {
    double t;
    Vec3 radial;
  };
  Local local(const Vec3& q) const;
  Vec3 unit_radial(const Vec3& radial) const;

  ShapeSpec spec_;
  Vec3 w_{0, 0, 1}, u_{1, 0, 0};  // cylinder: unit axis, a unit vector orthogonal to it
  double height_ = 0.0;           // cylinder: |axis|
  double size_ = 1.0;
};

}  // namespace tetfront::detail
