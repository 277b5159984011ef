// The exact geometry of an analytic shape (shapes.hpp) for callers outside the surface module:
// its smooth pieces and feature curves with closed-form closest-point projections (the ones
// mesh_shapes_sized places its nodes with; detail/shape_geometry.hpp).
//
//   box        pieces 2 a + s: the face of axis a (0 x, 1 y, 2 z) at min (s = 0) or max (s = 1);
//              two faces of different axes share their box edge.
//   sphere     one piece (0); no curves.
//   cylinder   pieces 0 bottom cap, 1 top cap, 2 side; a cap and the side share the cap's rim.
// Every projection lies on the exact surface to rounding (a few ulps of the shape's size).
// Coordinates are the shape's own (true coordinates: a caller working in a stretched space maps
// its points back first). O(1) per call; immutable, so safe to share.
#pragma once

#include <memory>
#include <optional>

#include "surface/shapes.hpp"

namespace tetfront {

namespace detail {
class ShapeGeometry;
}

class ExactShape {
 public:
  // `spec` must be valid (mesh_shape checks it).
  explicit ExactShape(const ShapeSpec& spec);

  const ShapeSpec& spec() const { return spec_; }
  // The piece holding the facet (a, b, c), corners on the surface to rounding (a box face or a
  // cylinder cap when all three lie in its plane, else the sphere or the side).
  int piece_of(const Vec3& a, const Vec3& b, const Vec3& c) const;
  // Nearest point of piece `piece` to q.
  Vec3 onto_piece(int piece, const Vec3& q) const;
  // Nearest point to q of the curve pieces a and b share; nullopt when they share none (the same
  // piece, opposite box faces, the two caps).
  std::optional<Vec3> onto_curve(int piece_a, int piece_b, const Vec3& q) const;
  // Unsigned distance from p to the shape's surface.
  double distance_to_surface(const Vec3& p) const;
  // The shape's size (box diagonal, sphere diameter, cylinder's largest extent).
  double size() const;

 private:
  ShapeSpec spec_;
  std::shared_ptr<const detail::ShapeGeometry> geometry_;
};

}  // namespace tetfront
