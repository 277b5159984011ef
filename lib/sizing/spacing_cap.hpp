// SpacingCap: an upper bound on the spacing given on a regular 2D raster (plan view), with a
// gradation limit, for spacing rules that come from a gridded field such as the water depth
// (coastal domains: spacing <= ratio x depth x vertical_scale, so that walls and shallow water
// get triangles and tets of sane shape).
//
// Raster: nx x ny values at the points (x0 + i dx, y0 + j dy), value(i, j) = values[j nx + i].
// Lookup: bilinear between the four surrounding raster points; a point outside the raster's
// box is clamped onto it (the border values extend outwards). O(1), no allocation.
//
// Gradation limit (limit_gradation): the largest field s' <= s with
//     s'(p) <= s'(q) + g d(p, q)   for all raster points p, q,
// where d is the 8-neighbour chamfer distance (moves along an axis cost dx or dy, a diagonal
// move sqrt(dx^2 + dy^2)), i.e. s'(p) = min over q of s(q) + g d(p, q). Computed exactly by two
// raster sweeps (forward: row by row upwards, each row left to right, taking the four
// neighbours already visited; backward: the reverse), as the chamfer distance transform
// (Rosenfeld and Pfaltz 1966; Borgefors 1986): every shortest chamfer path uses moves of one
// octant, and can be reordered into the moves of the forward mask followed by those of the
// backward mask. This is the discrete counterpart of Persson's gradient limiting
// |grad s| <= g ("PDE-based gradient limiting", Eng. with Computers 22, 2006), with the cost
// O(N) instead of O(N log N) for his fast marching.
// Guarantees: values only decrease; a field that already satisfies the bound (a constant one,
// for instance) is returned unchanged; neighbouring raster points (axis or diagonal) differ by
// at most g times their distance; any two raster points by at most g x 1.0824 x their
// Euclidean distance (the chamfer metric's largest excess over the Euclidean one, at 22.5 deg).
// The bilinear lookup then changes by at most g per unit length along each axis.
// Limits: features of the bound finer than the raster interval are smoothed by the bilinear
// lookup (callers that need an exact pointwise bound take the min with it).
#pragma once

#include <cstddef>
#include <vector>

namespace tetfront {

class SpacingCap {
 public:
  SpacingCap() = default;
  // Throws InternalError (core/error.hpp) unless nx, ny >= 1, dx, dy > 0 and finite, values.size() ==
  // nx ny, and every value is > 0 and finite.
  SpacingCap(double x0, double y0, double dx, double dy, std::size_t nx, std::size_t ny, std::vector<double> values);

  bool empty() const { return values_.empty(); }
  std::size_t nx() const { return nx_; }
  std::size_t ny() const { return ny_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double value(std::size_t i, std::size_t j) const { return values_[j * nx_ + i]; }
  const std::vector<double>& values() const { return values_; }

  // Bilinear lookup (clamped onto the raster's box); precondition: !empty().
  double at(double x, double y) const;

  // Smallest and largest raster value.
  double minimum() const;
  double maximum() const;

  // Applies limit_gradation() to the raster's values.
  void limit_gradation(double growth_per_length);

 private:
  double x0_ = 0.0, y0_ = 0.0, dx_ = 1.0, dy_ = 1.0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<double> values_;
};

// The gradation limit of the header on a raster of nx x ny values (row-major, values[j nx + i])
// with intervals dx, dy (> 0). growth_per_length: g >= 0 and finite (a spacing growth ratio r
// between points one spacing apart is g = r - 1). Two passes, O(nx ny), no allocation.
// Throws InternalError (core/error.hpp) on bad sizes or g.
void limit_gradation(std::vector<double>& values, std::size_t nx, std::size_t ny, double dx, double dy,
                            double growth_per_length);

}  // namespace tetfront
