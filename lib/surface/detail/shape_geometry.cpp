#include "surface/detail/shape_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tetfront::detail {

namespace {

// Pieces of a cylinder.
constexpr int kBottom = 0, kTop = 1, kSide = 2;

// A facet is in a face plane when all its corners are within this fraction of the shape's size
// of it: the meshers put them there to rounding, and a side facet's off-plane corner is at least
// a facet height away.
constexpr double kPlaneTolerance = 1e-9;

}  // namespace

ShapeGeometry::ShapeGeometry(const ShapeSpec& spec) : spec_(spec) {
  switch (spec.kind) {
    case ShapeKind::Box:
      size_ = norm(spec.max - spec.min);
      break;
    case ShapeKind::Sphere:
      size_ = 2.0 * spec.radius;
      break;
    case ShapeKind::Cylinder: {
      height_ = norm(spec.axis);
      w_ = spec.axis / height_;
      // The coordinate axis least aligned with w seeds u.
      const Vec3 seed = std::fabs(w_.x) <= std::fabs(w_.y) && std::fabs(w_.x) <= std::fabs(w_.z) ? Vec3{1, 0, 0}
                        : std::fabs(w_.y) <= std::fabs(w_.z)                                   ? Vec3{0, 1, 0}
                                                                                               : Vec3{0, 0, 1};
      u_ = normalized(cross(w_, seed));
      size_ = std::max(height_, 2.0 * spec.radius);
      break;
    }
  }
}

ShapeGeometry::Local ShapeGeometry::local(const Vec3& q) const {
  const Vec3 d = q - spec_.base;
  const double t = dot(d, w_);
  return {t, d - t * w_};
}

Vec3 ShapeGeometry::unit_radial(const Vec3& radial) const {
  const double length = norm(radial);
  return length > 0.0 ? radial / length : u_;
}

int ShapeGeometry::piece_of(const Vec3& a, const Vec3& b, const Vec3& c) const {
  const double tol = kPlaneTolerance * size_;
  const std::array<Vec3, 3> corners{a, b, c};
  switch (spec_.kind) {
    case ShapeKind::Sphere:
      return 0;
    case ShapeKind::Box:
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          const double plane = side ? spec_.max[axis] : spec_.min[axis];
          if (std::all_of(corners.begin(), corners.end(), [&](const Vec3& p) { return std::fabs(p[axis] - plane) <= tol; }))
            return 2 * axis + side;
        }
      return 0;  // not a facet of this box: any face (the remesher then keeps it near the input)
    case ShapeKind::Cylinder:
      for (int cap = 0; cap < 2; ++cap) {
        const double plane = cap ? height_ : 0.0;
        if (std::all_of(corners.begin(), corners.end(), [&](const Vec3& p) { return std::fabs(local(p).t - plane) <= tol; }))
          return cap ? kTop : kBottom;
      }
      return kSide;
  }
  return 0;
}

Vec3 ShapeGeometry::onto_piece(int piece, const Vec3& q) const {
  switch (spec_.kind) {
    case ShapeKind::Sphere:
      return spec_.center + spec_.radius * unit_radial(q - spec_.center);
    case ShapeKind::Box: {
      const int axis = piece / 2;
      Vec3 p;
      for (int i = 0; i < 3; ++i) p[i] = std::clamp(q[i], spec_.min[i], spec_.max[i]);
      p[axis] = piece % 2 ? spec_.max[axis] : spec_.min[axis];
      return p;
    }
    case ShapeKind::Cylinder: {
      const Local l = local(q);
      if (piece == kSide)
        return spec_.base + std::clamp(l.t, 0.0, height_) * w_ + spec_.radius * unit_radial(l.radial);
      const double r = norm(l.radial);
      const Vec3 radial = r > spec_.radius ? (spec_.radius / r) * l.radial : l.radial;
      return spec_.base + (piece == kTop ? height_ : 0.0) * w_ + radial;
    }
  }
  return q;
}

Vec3 ShapeGeometry::onto_curve(int piece_a, int piece_b, const Vec3& q) const {
  switch (spec_.kind) {
    case ShapeKind::Sphere:
      break;
    case ShapeKind::Box: {
      const int axis_a = piece_a / 2, axis_b = piece_b / 2;
      if (axis_a == axis_b) break;
      Vec3 p = onto_piece(piece_a, q);
      p[axis_b] = piece_b % 2 ? spec_.max[axis_b] : spec_.min[axis_b];
      return p;
    }
    case ShapeKind::Cylinder: {
      if ((piece_a == kSide) == (piece_b == kSide)) break;
      const int cap = piece_a == kSide ? piece_b : piece_a;
      return spec_.base + (cap == kTop ? height_ : 0.0) * w_ + spec_.radius * unit_radial(local(q).radial);
    }
  }
  return onto_piece(piece_a, q);
}

double ShapeGeometry::distance_to_surface(const Vec3& p) const {
  switch (spec_.kind) {
    case ShapeKind::Sphere:
      return std::fabs(norm(p - spec_.center) - spec_.radius);
    case ShapeKind::Box: {
      double inside = HUGE_VAL, outside2 = 0.0;
      bool in = true;
      for (int i = 0; i < 3; ++i) {
        const double below = spec_.min[i] - p[i], above = p[i] - spec_.max[i];
        const double excess = std::max({below, above, 0.0});
        if (excess > 0.0) in = false;
        outside2 += excess * excess;
        inside = std::min({inside, -below, -above});
      }
      return in ? inside : std::sqrt(outside2);
    }
    case ShapeKind::Cylinder: {
      const Local l = local(p);
      const double r = norm(l.radial);
      const double dr = r - spec_.radius, dt = std::max(-l.t, l.t - height_);
      if (dr <= 0.0 && dt <= 0.0) return std::min(-dr, -dt);
      return std::hypot(std::max(dr, 0.0), std::max(dt, 0.0));
    }
  }
  return 0.0;
}

}  // namespace tetfront::detail
