// Helpers of the coastal tests: a scratch directory per test case, small file writers, and the
// exact simplicity check of a set of rings.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "geom/predicates.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::coastal::test {

// A fresh, empty directory under the system temp dir, named after the test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tetfront_coastal_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

inline int orient(plan::Vec2 a, plan::Vec2 b, plan::Vec2 c) {
  return sign_of(orient2d_projected(Vec3{a.x, a.y, 0.0}, Vec3{b.x, b.y, 0.0}, Vec3{c.x, c.y, 0.0}, 2));
}

inline bool on_segment(plan::Vec2 p, plan::Vec2 a, plan::Vec2 b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Closed segments pq and rs share a point (exact orient2d).
inline bool segments_meet(plan::Vec2 p, plan::Vec2 q, plan::Vec2 r, plan::Vec2 s) {
  const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(r, p, q)) || (o2 == 0 && on_segment(s, p, q)) || (o3 == 0 && on_segment(p, r, s)) ||
         (o4 == 0 && on_segment(q, r, s));
}

// The number of pairs of segments of the rings that meet where they should not: any two
// segments of different rings, two non-adjacent segments of one ring, or two adjacent segments
// that fold back onto each other. Brute force, O(n^2): for small test rings only.
inline std::size_t count_bad_contacts(const std::vector<plan::Ring>& rings) {
  struct Seg {
    std::size_t ring, index;
    plan::Vec2 a, b;
  };
  std::vector<Seg> segs;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const auto& pts = rings[r].points;
    for (std::size_t k = 0; k < pts.size(); ++k) segs.push_back({r, k, pts[k], pts[(k + 1) % pts.size()]});
  }
  std::size_t bad = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      const Seg &s = segs[i], &t = segs[j];
      if (s.ring == t.ring) {
        const std::size_t n = rings[s.ring].points.size();
        const bool s_then_t = (s.index + 1) % n == t.index, t_then_s = (t.index + 1) % n == s.index;
        if (s_then_t || t_then_s) {
          const plan::Vec2 shared = s_then_t ? s.b : s.a, far_s = s_then_t ? s.a : s.b, far_t = s_then_t ? t.b : t.a;
          if (orient(far_s, shared, far_t) == 0 && plan::dot(far_t - shared, far_s - shared) > 0.0) ++bad;
          continue;
        }
      }
      if (segments_meet(s.a, s.b, t.a, t.b)) ++bad;
    }
  }
  return bad;
}

inline double signed_area(const plan::Ring& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.points.size(); ++k) twice += plan::cross(ring.points[k], ring.points[(k + 1) % ring.points.size()]);
  return 0.5 * twice;
}

// Crossing parity: p strictly inside the ring (p not on it).
inline bool inside(const plan::Ring& ring, plan::Vec2 p) {
  bool in = false;
  const auto& v = ring.points;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const plan::Vec2 a = v[k], b = v[(k + 1) % v.size()];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

}  // namespace tetfront::coastal::test
