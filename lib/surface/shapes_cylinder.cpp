// Cylinder: side rings with alternate half-step turns, caps by concentric rings zipped together
// and improved by planar Delaunay edge flips (Lawson). See shapes.hpp for the parameters.
// The end rings of the side are the caps' boundaries by id, so the shell is watertight.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "surface/detail/cylinder.hpp"

namespace tetfront::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Frame {
  Vec3 base, u, v, axis;  // u, v unit and orthogonal to axis; axis of full height length
  double radius;
  Vec3 at(double angle, double radius_fraction, double height_fraction) const {
    return base + (radius * radius_fraction * std::cos(angle)) * u + (radius * radius_fraction * std::sin(angle)) * v +
           height_fraction * axis;
  }
};

Frame make_frame(const ShapeSpec& s) {
  const Vec3 w = normalized(s.axis);
  // The coordinate axis least aligned with w seeds u.
  Vec3 seed{1, 0, 0};
  if (std::fabs(w.y) < std::fabs(w.x) && std::fabs(w.y) <= std::fabs(w.z)) seed = {0, 1, 0};
  else if (std::fabs(w.z) < std::fabs(w.x) && std::fabs(w.z) < std::fabs(w.y)) seed = {0, 0, 1};
  const Vec3 u = normalized(cross(w, seed));
  return {s.base, u, cross(w, u), s.axis, s.radius};
}

// A ring of points: ids in angle order, their first angle and angular step.
struct Ring {
  std::vector<Index> ids;
  std::size_t count = 0;  // points on the ring (ids are filled in angle order)
  double first_angle = 0.0;
  double angle(std::size_t i) const { return first_angle + 2.0 * kPi * static_cast<double>(i) / count; }
};

using Tri = std::array<Index, 3>;

// Triangles between two concentric rings (inner has fewer or equal points), by advancing on
// the ring whose next point comes first in angle.
void zip_rings(const Ring& inner, const Ring& outer, std::vector<Tri>& out) {
  const std::size_t ni = inner.ids.size(), no = outer.ids.size();
  // Start the outer walk at the last outer point not after inner point 0 (unwrapped angles).
  const double a0 = inner.angle(0);
  std::size_t j0 = 0;
  double b0 = outer.angle(0);
  while (b0 > a0) b0 -= 2.0 * kPi;
  while (b0 + 2.0 * kPi / no <= a0) {
    b0 += 2.0 * kPi / no;
    ++j0;
  }
  auto A = [&](std::size_t c) { return a0 + 2.0 * kPi * c / ni; };
  auto B = [&](std::size_t c) { return b0 + 2.0 * kPi * c / no; };
  auto I = [&](std::size_t c) { return inner.ids[c % ni]; };
  auto O = [&](std::size_t c) { return outer.ids[(j0 + c) % no]; };
  std::size_t ci = 0, cj = 0;
  while (ci < ni || cj < no) {
    const bool advance_inner = cj == no || (ci < ni && A(ci + 1) < B(cj + 1));
    if (advance_inner) {
      out.push_back({I(ci), O(cj), I(ci + 1)});
      ++ci;
    } else {
      out.push_back({I(ci), O(cj), O(cj + 1)});
      ++cj;
    }
  }
}

// Lawson flips in the cap's plane until every interior edge is locally Delaunay (a bounded
// number of sweeps). The positions are 2D (u, v) coordinates of the cap's points.
void delaunay_flips(std::vector<Tri>& tris, const std::map<Index, std::array<double, 2>>& xy) {
  auto P = [&](Index i) { return xy.at(i); };
  auto orient = [&](Index a, Index b, Index c) {
    const auto pa = P(a), pb = P(b), pc = P(c);
    return (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
  };
  auto incircle = [&](Index a, Index b, Index c, Index d) {  // > 0: d inside circle abc (abc ccw)
    const auto pa = P(a), pb = P(b), pc = P(c), pd = P(d);
    const double ax = pa[0] - pd[0], ay = pa[1] - pd[1], bx = pb[0] - pd[0], by = pb[1] - pd[1];
    const double cx = pc[0] - pd[0], cy = pc[1] - pd[1];
    return (ax * ax + ay * ay) * (bx * cy - by * cx) - (bx * bx + by * by) * (ax * cy - ay * cx) +
           (cx * cx + cy * cy) * (ax * by - ay * bx);
  };
  for (Tri& t : tris)
    if (orient(t[0], t[1], t[2]) < 0) std::swap(t[1], t[2]);
  for (int sweep = 0; sweep < 32; ++sweep) {
    std::map<std::pair<Index, Index>, std::size_t> directed;  // directed edge -> triangle
    for (std::size_t k = 0; k < tris.size(); ++k)
      for (int e = 0; e < 3; ++e) directed[{tris[k][e], tris[k][(e + 1) % 3]}] = k;
    std::vector<char> changed(tris.size(), 0);
    bool any = false;
    for (std::size_t k = 0; k < tris.size(); ++k) {
      if (changed[k]) continue;
      for (int e = 0; e < 3 && !changed[k]; ++e) {
        const Index a = tris[k][e], b = tris[k][(e + 1) % 3], c = tris[k][(e + 2) % 3];
        const auto it = directed.find({b, a});
        if (it == directed.end() || changed[it->second]) continue;
        const Tri& o = tris[it->second];
        const Index d = o[0] != a && o[0] != b ? o[0] : (o[1] != a && o[1] != b ? o[1] : o[2]);
        const double scale = 1e-12;  // flip only on a clear violation: no cycling on cocircular points
        if (incircle(a, b, c, d) <= scale * std::pow(std::max(std::fabs(orient(a, b, c)), 1e-300), 2)) continue;
        if (orient(c, a, d) <= 0 || orient(c, d, b) <= 0) continue;  // not convex: keep
        changed[k] = changed[it->second] = 1;
        tris[it->second] = {c, d, b};
        tris[k] = {c, a, d};
        any = true;
      }
    }
    if (!any) break;
  }
}

}  // namespace

SurfaceMesh mesh_cylinder(const ShapeSpec& spec, double h) {
  const Frame frame = make_frame(spec);
  const double height = norm(spec.axis);
  const int m = std::max(6, static_cast<int>(std::lround(2.0 * kPi * spec.radius / h)));
  const double step = 2.0 * kPi * spec.radius / m;
  const double row = step * std::sqrt(3.0) / 2.0;
  const int k = std::max(1, static_cast<int>(std::lround(height / row)));
  SurfaceMesh mesh;
  auto add = [&](const Vec3& p) {
    mesh.points.push_back(p);
    return static_cast<Index>(mesh.points.size() - 1);
  };
  std::vector<Ring> side(k + 1);
  for (int j = 0; j <= k; ++j) {
    side[j].count = m;
    side[j].first_angle = (j % 2) * kPi / m;
    const double t = j == k ? 1.0 : double(j) / k;
    for (int i = 0; i < m; ++i) side[j].ids.push_back(add(frame.at(side[j].angle(i), 1.0, t)));
  }
  std::vector<Tri> tris;
  for (int j = 0; j < k; ++j) {
    const Ring &lo = side[j], &hi = side[j + 1];
    for (int i = 0; i < m; ++i) {
      const int i1 = (i + 1) % m;
      if (j % 2 == 0) {  // hi turned by +half a step
        tris.push_back({lo.ids[i], lo.ids[i1], hi.ids[i]});
        tris.push_back({hi.ids[i], lo.ids[i1], hi.ids[i1]});
      } else {           // lo turned by +half a step
        tris.push_back({lo.ids[i], lo.ids[i1], hi.ids[i1]});
        tris.push_back({lo.ids[i], hi.ids[i1], hi.ids[i]});
      }
    }
  }
  // Caps: q rings, ring i (1 <= i < q) at radius i/q with about m i / q points, the centre point.
  const int q = std::max(1, static_cast<int>(std::lround(spec.radius / row)));
  for (int cap = 0; cap < 2; ++cap) {
    const double t = cap == 0 ? 0.0 : 1.0;
    std::map<Index, std::array<double, 2>> xy;
    auto record = [&](const Ring& r, double fraction) {
      for (std::size_t i = 0; i < r.ids.size(); ++i)
        xy[r.ids[i]] = {fraction * std::cos(r.angle(i)), fraction * std::sin(r.angle(i))};
    };
    const Ring& boundary = side[cap == 0 ? 0 : k];
    record(boundary, 1.0);
    const Index centre = add(frame.at(0.0, 0.0, t));
    xy[centre] = {0.0, 0.0};
    std::vector<Tri> cap_tris;
    const Ring* outer = &boundary;
    std::vector<Ring> rings(q);
    for (int i = q - 1; i >= 1; --i) {
      Ring& r = rings[i];
      const int count = std::max(6, static_cast<int>(std::lround(double(m) * i / q)));
      r.count = count;
      r.first_angle = (i % 2) * kPi / count;
      const double fraction = double(i) / q;
      for (int p = 0; p < count; ++p) r.ids.push_back(add(frame.at(r.angle(p), fraction, t)));
      record(r, fraction);
      zip_rings(r, *outer, cap_tris);
      outer = &r;
    }
    for (std::size_t p = 0; p < outer->ids.size(); ++p)
      cap_tris.push_back({centre, outer->ids[p], outer->ids[(p + 1) % outer->ids.size()]});
    delaunay_flips(cap_tris, xy);
    tris.insert(tris.end(), cap_tris.begin(), cap_tris.end());
  }
  // Outward: away from the axis on the side, along -axis / +axis on the caps. The shape is
  // convex, so the direction from the centre to the centroid tells every triangle.
  const Vec3 middle = spec.base + 0.5 * spec.axis;
  for (Tri t : tris) {
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    if (dot(cross(b - a, c - a), (a + b + c) / 3.0 - middle) < 0.0) std::swap(t[1], t[2]);
    mesh.triangles.push_back({t[0], t[1], t[2]});
  }
  return mesh;
}

}  // namespace tetfront::detail
