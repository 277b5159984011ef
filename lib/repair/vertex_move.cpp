#include "repair/vertex_move.hpp"

#include <algorithm>
#include <cmath>

#include "geom/predicates.hpp"
#include "repair/tet_quality.hpp"

namespace tetfront::repair {

double link_min_quality(const std::vector<LinkFace>& link, const Vec3& p) {
  double worst = 1.0;
  for (const LinkFace& f : link) {
    const double q = tet_quality(p, f[0], f[1], f[2]);
    if (q < worst) {
      worst = q;
      if (worst == kInvertedQuality) break;
    }
  }
  return worst;
}

LinkQuality link_quality(const std::vector<LinkFace>& link, const Vec3& p, double floor) {
  LinkQuality result{1.0, 0.0};
  for (const LinkFace& f : link) {
    const TetShape shape = tet_shape(p, f[0], f[1], f[2]);
    const double q = shape.quality;
    result.min = std::min(result.min, q);
    result.sum += shape.radius_ratio;
    if (q < floor || q == kInvertedQuality) break;
  }
  return result;
}

bool link_valid_exact(const std::vector<LinkFace>& link, const Vec3& p) {
  for (const LinkFace& f : link)
    if (orient3d(p, f[0], f[1], f[2]) != Orientation::Positive) return false;
  return true;
}

Vec3 link_odt_target(const std::vector<LinkFace>& link, const Vec3& p) {
  Vec3 weighted{};
  double total = 0.0;
  for (const LinkFace& f : link) {
    const Vec3 ab = f[0] - p, ac = f[1] - p, ad = f[2] - p;
    const double v6 = dot(ab, cross(ac, ad));
    if (!(v6 > 0.0)) return p;
    const Vec3 offset =
        (dot(ab, ab) * cross(ac, ad) + dot(ac, ac) * cross(ad, ab) + dot(ad, ad) * cross(ab, ac)) / (2.0 * v6);
    weighted += v6 * (p + offset);
    total += v6;
  }
  return total > 0.0 ? weighted / total : p;
}

namespace {

// The local length: mean distance from p to the link's corners.
double local_scale(const std::vector<LinkFace>& link, const Vec3& p) {
  double sum = 0.0;
  for (const LinkFace& f : link) sum += distance(p, f[0]) + distance(p, f[1]) + distance(p, f[2]);
  return sum / (3.0 * static_cast<double>(link.size()));
}

Vec3 quality_gradient(const LinkFace& f, const Vec3& p, double h) {
  Vec3 g{};
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 plus = p, minus = p;
    plus[axis] += h;
    minus[axis] -= h;
    g[axis] = (tet_quality(plus, f[0], f[1], f[2]) - tet_quality(minus, f[0], f[1], f[2])) / (2.0 * h);
  }
  return g;
}

}  // namespace

PointResult optimize_point(const std::vector<LinkFace>& link, const Vec3& start, const PointSearch& search) {
  PointResult best{start, link_min_quality(link, start)};
  if (link.empty() || best.min_quality == kInvertedQuality) return best;
  const double scale = local_scale(link, start);
  const double h = 1e-5 * scale;
  double step = 0.05 * scale;
  for (int iteration = 0; iteration < search.max_iterations; ++iteration) {
    // The two worst tets: when the runner-up is close, ascend along both gradients' bisector.
    std::size_t worst = 0, second = link.size();
    double q_worst = 2.0, q_second = 2.0;
    for (std::size_t k = 0; k < link.size(); ++k) {
      const double q = tet_quality(best.position, link[k][0], link[k][1], link[k][2]);
      if (q < q_worst) {
        second = worst, q_second = q_worst;
        worst = k, q_worst = q;
      } else if (q < q_second) {
        second = k, q_second = q;
      }
    }
    Vec3 direction = normalized(quality_gradient(link[worst], best.position, h));
    if (second < link.size() && q_second - q_worst < 0.02) {
      const Vec3 other = normalized(quality_gradient(link[second], best.position, h));
      const Vec3 bisector = direction + other;
      // Opposed gradients: the worst two pull apart and the maximum is here.
      if (squared_norm(bisector) < 1e-6) break;
      direction = normalized(bisector);
    }
    if (squared_norm(direction) == 0.0) break;
    bool improved = false;
    double trial = step;
    for (int halving = 0; halving <= search.max_halvings; ++halving, trial *= 0.5) {
      const Vec3 candidate = best.position + trial * direction;
      const double q = link_min_quality(link, candidate);
      if (q > best.min_quality + 1e-9) {
        best = {candidate, q};
        improved = true;
        break;
      }
    }
    if (!improved) break;
    step = std::min(2.0 * trial, 0.25 * scale);
  }
  return best;
}

}  // namespace tetfront::repair
