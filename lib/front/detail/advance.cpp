#include "front/detail/advance.hpp"

#include <algorithm>
#include <cmath>

#include "front/detail/shape.hpp"
#include "geom/intersect.hpp"
#include "geom/predicates.hpp"

namespace tetfront::front_detail {

namespace {

struct TriBox {
  Vec3 lo, hi;
};
TriBox box_of(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {{std::min(a.x, std::min(b.x, c.x)), std::min(a.y, std::min(b.y, c.y)), std::min(a.z, std::min(b.z, c.z))},
          {std::max(a.x, std::max(b.x, c.x)), std::max(a.y, std::max(b.y, c.y)), std::max(a.z, std::max(b.z, c.z))}};
}
bool overlap(const TriBox& a, const TriBox& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
         b.lo.z <= a.hi.z;
}
bool in_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}
bool same_cycle(const TriangleIds& x, Index a, Index b, Index c) {
  return (x[0] == a && x[1] == b && x[2] == c) || (x[0] == b && x[1] == c && x[2] == a) ||
         (x[0] == c && x[1] == a && x[2] == b);
}

}  // namespace

Verdict Advancer::check_tet(Index face, Index p, bool ignore_unused_interior) {
  const TriangleIds f = s_.faces[face].v;
  const Vec3& c1 = s_.points[f[0]];
  const Vec3& c2 = s_.points[f[1]];
  const Vec3& c3 = s_.points[f[2]];
  const Vec3& pp = s_.points[p];
  // 1. P strictly on the inner side: the paper's C1C3 x C1C2 . C1P > 0.
  if (orient3d(c1, c2, c3, pp) != Orientation::Negative) return Verdict::WrongSide;

  // The tet, positively oriented: (c1, c3, c2, P).
  const TriBox tet_box = [&] {
    TriBox b = box_of(c1, c2, c3);
    b.lo = {std::min(b.lo.x, pp.x), std::min(b.lo.y, pp.y), std::min(b.lo.z, pp.z)};
    b.hi = {std::max(b.hi.x, pp.x), std::max(b.hi.y, pp.y), std::max(b.hi.z, pp.z)};
    return b;
  }();

  // 2. No other node in the closed tet (this also rejects a tet that swallows a front face).
  bool node_inside = false;
  s_.point_grid.for_each_near(tet_box.lo, tet_box.hi, [&](Index q) {
    if (node_inside || q == f[0] || q == f[1] || q == f[2] || q == p) return;
    const Vec3& x = s_.points[q];
    if (!in_box(x, tet_box.lo, tet_box.hi)) return;
    if (ignore_unused_interior && !s_.on_front(q) && s_.unused(q)) return;
    if (orient3d(c1, c3, c2, x) == Orientation::Negative) return;
    if (orient3d(c1, c3, x, pp) == Orientation::Negative) return;
    if (orient3d(c1, x, c2, pp) == Orientation::Negative) return;
    if (orient3d(x, c3, c2, pp) == Orientation::Negative) return;
    node_inside = true;
  });
  if (node_inside) return Verdict::NodeInside;

  // 3. The three new faces meet the front only in shared vertices or edges. A front face with
  // the vertices of a new face must be that face seen from outside the tet (it gets closed).
  // Out-of-tet orientations: (c2, c1, P), (c3, c2, P), (c1, c3, P).
  const Index new_faces[3][3] = {{f[1], f[0], p}, {f[2], f[1], p}, {f[0], f[2], p}};
  const Triangle3 tri[3] = {{c2, c1, pp}, {c3, c2, pp}, {c1, c3, pp}};
  const TriBox tri_box[3] = {box_of(c2, c1, pp), box_of(c3, c2, pp), box_of(c1, c3, pp)};
  bool crossing = false;
  const std::uint32_t stamp = s_.next_visit();
  s_.face_grid.for_each_near(tet_box.lo, tet_box.hi, [&](Index g) {
    if (crossing || g == face || !s_.first_visit(g, stamp)) return;
    const TriangleIds& gv = s_.faces[g].v;
    const Vec3& g0 = s_.points[gv[0]];
    const Vec3& g1 = s_.points[gv[1]];
    const Vec3& g2 = s_.points[gv[2]];
    const TriBox gb = box_of(g0, g1, g2);
    if (!overlap(gb, tet_box)) return;
    int shared_with_p = 0;
    for (Index v : gv) shared_with_p += (v == p);
    for (int i = 0; i < 3 && !crossing; ++i) {
      if (shared_with_p) {
        // Same vertex set as new face i?
        const Index* nf = new_faces[i];
        const bool same_set = (gv[0] == nf[0] || gv[0] == nf[1] || gv[0] == nf[2]) &&
                              (gv[1] == nf[0] || gv[1] == nf[1] || gv[1] == nf[2]) &&
                              (gv[2] == nf[0] || gv[2] == nf[1] || gv[2] == nf[2]);
        if (same_set) {
          if (!same_cycle(gv, nf[0], nf[1], nf[2])) crossing = true;
          continue;
        }
      }
      if (!overlap(gb, tri_box[i])) continue;
      if (!is_conforming(classify_triangles(tri[i], Triangle3{g0, g1, g2}))) crossing = true;
    }
  });
  return crossing ? Verdict::Intersection : Verdict::Valid;
}

double Advancer::gamma(Index face, Index q, double length) const {
  // The paper's shape factor with the future tets' factors: for the deferral rule and the report.
  const TriangleIds f = s_.faces[face].v;
  const Vec3& x = s_.points[q];
  double gamma = radius_ratio_fast(s_.points[f[0]], s_.points[f[2]], s_.points[f[1]], x);
  const Index nf[3][2] = {{f[0], f[1]}, {f[2], f[0]}, {f[1], f[2]}};
  for (const auto& e : nf) {
    if (s_.on_front(q) && s_.find_face(q, e[0], e[1]) != kNoIndex) continue;  // closes: 1
    gamma *= future_ratio(x, s_.points[e[0]], s_.points[e[1]], length);
  }
  return gamma;
}

void Advancer::gather(Index face, const Vec3& centre, double radius) {
  candidates_.clear();
  const TriangleIds f = s_.faces[face].v;
  const Vec3& c1 = s_.points[f[0]];
  const Vec3& c2 = s_.points[f[1]];
  const Vec3& c3 = s_.points[f[2]];
  const Vec3 reach{radius, radius, radius};
  const double radius2 = radius * radius;
  s_.point_grid.for_each_near(centre - reach, centre + reach, [&](Index q) {
    if (q == f[0] || q == f[1] || q == f[2] || !s_.is_candidate(q)) return;
    const Vec3& x = s_.points[q];
    if (squared_distance(x, centre) > radius2) return;
    for (Index done : checked_)
      if (done == q) return;
    if (orient3d(c1, c3, c2, x) != Orientation::Positive) return;  // not strictly on the inner side
    candidates_.push_back({0.0, q});
  });
  // Sorted by id so that the Delaunay tournament below sees them in a fixed order.
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.node < b.node; });
}

bool Advancer::inside_perturbed(const Index (&v)[5]) const {
  // Exact insphere with a symbolic perturbation for exact ties: every point's lifted coordinate
  // |p|^2 is raised by eps^(rank of its id), lower ids by more. Cospherical points (a lattice, the
  // corners of a voxel, a sphere's own surface) then still have one Delaunay choice, the same
  // whichever face asks; without it two faces can pick different tets on one sphere, and the
  // front jams. When the exact sign is zero the sign is that of the derivative for the most
  // perturbed point with a non-zero one: d/dw_4 = -orient3d(p0, p1, p2, p3) and, for k < 4,
  // d/dw_k = orient3d of (p0..p3) with p_k replaced by p_4 (the determinant is alternating).
  // (p0, p1, p2, p3) is positive, so the query point p_4 always settles it.
  const Vec3* p[5] = {&s_.points[v[0]], &s_.points[v[1]], &s_.points[v[2]], &s_.points[v[3]], &s_.points[v[4]]};
  const Orientation exact = insphere(*p[0], *p[1], *p[2], *p[3], *p[4]);
  if (exact != Orientation::Zero) return exact == Orientation::Positive;
  int order[5] = {0, 1, 2, 3, 4};
  std::sort(order, order + 5, [&v](int a, int b) { return v[a] < v[b]; });
  for (int k : order) {
    Orientation derivative;
    if (k == 4) {
      derivative = -orient3d(*p[0], *p[1], *p[2], *p[3]);
    } else {
      const Vec3* q[4] = {p[0], p[1], p[2], p[3]};
      q[k] = p[4];
      derivative = orient3d(*q[0], *q[1], *q[2], *q[3]);
    }
    if (derivative != Orientation::Zero) return derivative == Orientation::Positive;
  }
  return false;  // unreachable: (p0, p1, p2, p3) is not flat
}

std::size_t Advancer::delaunay_best(Index face) const {
  // The candidate whose sphere through the face holds no other candidate: a scan that replaces
  // the current best by any candidate inside its sphere (exact insphere, exact ties broken by
  // the symbolic perturbation). With the face's points this is the gift-wrapping step of a
  // Delaunay (constrained, once the validity test has removed the invisible candidates)
  // tetrahedrization.
  const TriangleIds f = s_.faces[face].v;
  std::size_t best = candidates_.size();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (candidates_[i].node == kNoIndex) continue;
    if (best == candidates_.size()) {
      best = i;
      continue;
    }
    const Index tet[5] = {f[0], f[2], f[1], candidates_[best].node, candidates_[i].node};
    if (inside_perturbed(tet)) best = i;
  }
  return best;
}

namespace {

// How far from `centre` the circumsphere of (a, b, c, d) reaches: |circumcentre - centre| + R, in
// floating point (it only sizes a search). Infinite for a flat tet.
double sphere_reach(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& centre) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double det = 2.0 * dot(u, cross(v, w));
  if (det == 0.0) return HUGE_VAL;
  const Vec3 offset = (squared_norm(u) * cross(v, w) + squared_norm(v) * cross(w, u) + squared_norm(w) * cross(u, v)) / det;
  return distance(a + offset, centre) + norm(offset);
}

}  // namespace

Choice Advancer::best_candidate(Index face) {
  const auto c = s_.corners(face);
  const Vec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
  const double edge = s_.face_mean_edge(face);
  const double h = s_.spacing(centroid);
  const double length = 0.5 * (edge + (h > 0.0 ? h : edge));
  double radius = s_.options.search_radius_factor * std::max(edge, h);
  const double max_radius = std::ldexp(radius, s_.options.search_radius_growths);
  checked_.clear();
  ++s_.counters.faces_tried;
  for (;;) {
    gather(face, centroid, radius);
    bool widened = false;
    for (int budget = s_.options.max_candidates_checked; budget > 0; --budget) {
      const std::size_t pick = delaunay_best(face);
      if (pick == candidates_.size()) break;
      const Candidate cand = candidates_[pick];
      // The pick is the Delaunay choice among all nodes, not only among those gathered, when its
      // sphere lies inside the searched ball: otherwise search the ball that holds the sphere.
      // A choice that is Delaunay only locally is what jams a gift-wrapping front.
      const double reach = sphere_reach(c[0], c[2], c[1], s_.points[cand.node], centroid);
      if (reach > radius && radius < max_radius) {
        radius = std::min(max_radius, 1.01 * reach);
        widened = true;
        break;
      }
      candidates_[pick].node = kNoIndex;  // tried
      ++s_.counters.candidates_examined;
      checked_.push_back(cand.node);
      switch (check_tet(face, cand.node)) {
        case Verdict::Valid:
          return {cand.node, gamma(face, cand.node, length)};
        case Verdict::WrongSide:
          ++s_.counters.rejected_wrong_side;
          break;
        case Verdict::NodeInside:
          ++s_.counters.rejected_node_inside;
          break;
        case Verdict::Intersection:
          ++s_.counters.rejected_intersection;
          break;
      }
    }
    if (widened) continue;
    if (radius >= max_radius) return {};
    radius = std::min(max_radius, 2.0 * radius);
  }
}

}  // namespace tetfront::front_detail
