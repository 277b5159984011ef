#include "surface/exact_shape.hpp"

#include "surface/detail/shape_geometry.hpp"

namespace tetfront {

ExactShape::ExactShape(const ShapeSpec& spec)
    : spec_(spec), geometry_(std::make_shared<const detail::ShapeGeometry>(spec)) {}

int ExactShape::piece_of(const Vec3& a, const Vec3& b, const Vec3& c) const { return geometry_->piece_of(a, b, c); }

Vec3 ExactShape::onto_piece(int piece, const Vec3& q) const { return geometry_->onto_piece(piece, q); }

std::optional<Vec3> ExactShape::onto_curve(int piece_a, int piece_b, const Vec3& q) const {
  bool shared = false;
  switch (spec_.kind) {
    case ShapeKind::Sphere:
      break;
    case ShapeKind::Box:
      shared = piece_a / 2 != piece_b / 2;
      break;
    case ShapeKind::Cylinder:
      shared = (piece_a == 2) != (piece_b == 2);  // one cap and the side
      break;
  }
  if (!shared) return std::nullopt;
  return geometry_->onto_curve(piece_a, piece_b, q);
}

double ExactShape::distance_to_surface(const Vec3& p) const { return geometry_->distance_to_surface(p); }

double ExactShape::size() const { return geometry_->size(); }

}  // namespace tetfront
