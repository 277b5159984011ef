// Chebyshev centre of a set of half-spaces, for closure's Steiner points (closure.hpp): the
// point deepest inside all the face planes of a pocket is where a point is most likely to see
// every face, and how deep it is (negative: no point sees them all) tells which step to try.
// chebyshev_centre: the Chebyshev centre of the half-spaces n_k . p <= d_k (n_k unit) within
// the box: the point p maximizing t = min_k (d_k - n_k . p), by a dense simplex on the 4
// unknowns (p - lo, t + M) with Bland's rule (no cycling). Floating point: the result is only a candidate position,
// every use is settled by the exact predicates. O(pivots x planes), pivots ~ a few dozen.
#pragma once

#include <cmath>
#include <vector>

#include "geom/vec3.hpp"

namespace tetfront::front_detail {

struct Chebyshev {
  Vec3 centre;
  double depth = -HUGE_VAL;  // t: > 0 when the centre is strictly inside every half-space
};
Chebyshev chebyshev_centre(const std::vector<Vec3>& normals, const std::vector<double>& offsets, const Box3& box);

}  // namespace tetfront::front_detail
