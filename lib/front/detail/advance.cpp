#include "front/detail/advance.hpp"

#include <algorithm>
#include <cmath>

#include "front/detail/plane_side.hpp"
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
  const TriangleIds f = s_.face(face).v;
  const Vec3& c1 = s_.points[f[0]];
  const Vec3& c2 = s_.points[f[1]];
  const Vec3& c3 = s_.points[f[2]];
  const Vec3& pp = s_.points[p];
  // 1. P strictly on the inner side: the paper's C1C3 x C1C2 . C1P > 0.
  if (orient3d(c1, c2, c3, pp) != Orientation::Negative) return Verdict::WrongSide;

  // The tet, positively oriented: t = (c1, c3, c2, P). Its four face planes, each with the
  // tet on its positive side; plane k holds every tet vertex but t[kOpposite[k]].
  const Index t[4] = {f[0], f[2], f[1], p};
  const PlaneSide planes[4] = {{c1, c3, c2}, {c1, pp, c3}, {c1, c2, pp}, {c3, pp, c2}};
  static constexpr int kOpposite[4] = {3, 2, 1, 0};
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
    for (const PlaneSide& plane : planes)
      if (plane.sign(x) < 0) return;
    node_inside = true;
  });
  if (node_inside) return Verdict::NodeInside;

  // 3. The three new faces meet the front only in shared vertices or edges. A front face with
  // the vertices of a new face must be that face seen from outside the tet (it gets closed).
  // Out-of-tet orientations: (c2, c1, P), (c3, c2, P), (c1, c3, P).
  // Most nearby front faces are settled without classify_triangles: a face g whose vertices
  // all lie strictly outside one face plane of the tet, but for tet vertices on that plane,
  // meets the closed tet at most in those shared vertices (a vertex or an edge of both), which
  // is conforming with every new face. Each vertex gets a mask once per check (bit k: strictly
  // outside plane k, or a tet vertex on plane k), so that the test is the AND of three masks;
  // only the faces no plane separates so (~1 per check on the sphere) are classified.
  constexpr unsigned kTetVertex = 16, kApex = 32;
  if (vertex_tag_.size() < s_.points.size()) vertex_tag_.resize(s_.points.size(), 0);
  if (++vertex_epoch_ >= (1u << 24)) {
    std::fill(vertex_tag_.begin(), vertex_tag_.end(), 0u);
    vertex_epoch_ = 1;
  }
  const std::uint32_t epoch = vertex_epoch_;
  for (int j = 0; j < 4; ++j) {
    unsigned on_planes = 0;
    for (int k = 0; k < 4; ++k) on_planes |= unsigned(kOpposite[k] != j) << k;
    vertex_tag_[t[j]] = (epoch << 8) | on_planes | kTetVertex | (j == 3 ? kApex : 0u);
  }
  const auto mask_of = [&](Index v) {
    std::uint32_t& tag = vertex_tag_[v];
    if ((tag >> 8) == epoch) return tag & 0xffu;
    const Vec3& x = s_.points[v];
    unsigned m = 0;
    for (int k = 0; k < 4; ++k) m |= unsigned(planes[k].sign(x) < 0) << k;
    tag = (epoch << 8) | m;
    return m;
  };
  const Index new_faces[3][3] = {{f[1], f[0], p}, {f[2], f[1], p}, {f[0], f[2], p}};
  const Triangle3 tri[3] = {{c2, c1, pp}, {c3, c2, pp}, {c1, c3, pp}};
  const TriBox tri_box[3] = {box_of(c2, c1, pp), box_of(c3, c2, pp), box_of(c1, c3, pp)};
  bool crossing = false;
  const std::uint32_t stamp = s_.next_visit();
  s_.face_grid.for_each_near(tet_box.lo, tet_box.hi, [&](Index g, const TriangleIds& gv) {
    if (crossing || g == face || !s_.first_visit(g, stamp)) return;
    const unsigned m0 = mask_of(gv[0]), m1 = mask_of(gv[1]), m2 = mask_of(gv[2]);
    const unsigned common = m0 & m1 & m2;
    if ((common & kTetVertex) && ((m0 | m1 | m2) & kApex)) {
      // Same vertex set as a new face: it must be that face seen from outside (it closes).
      for (const auto& nf : new_faces)
        if ((gv[0] == nf[0] || gv[0] == nf[1] || gv[0] == nf[2]) && (gv[1] == nf[0] || gv[1] == nf[1] || gv[1] == nf[2]) &&
            (gv[2] == nf[0] || gv[2] == nf[1] || gv[2] == nf[2])) {
          if (!same_cycle(gv, nf[0], nf[1], nf[2])) crossing = true;
          return;
        }
    }
    if (common & 0xfu) return;  // separated by a face plane of the tet
    const Triangle3 gt{s_.points[gv[0]], s_.points[gv[1]], s_.points[gv[2]]};
    const TriBox gb = box_of(gt[0], gt[1], gt[2]);
    for (int i = 0; i < 3 && !crossing; ++i) {
      if (!overlap(gb, tri_box[i])) continue;
      if (!is_conforming(classify_triangles(tri[i], gt))) crossing = true;
    }
  });
  return crossing ? Verdict::Intersection : Verdict::Valid;
}

double Advancer::gamma(Index face, Index q, double length) const {
  // The paper's shape factor with the future tets' factors: for the deferral rule and the report.
  const TriangleIds f = s_.face(face).v;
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
  const TriangleIds f = s_.face(face).v;
  const Vec3& c1 = s_.points[f[0]];
  const Vec3& c2 = s_.points[f[1]];
  const Vec3& c3 = s_.points[f[2]];
  const PlaneSide inner_side(c1, c3, c2);  // positive: strictly on the inner side
  // The Delaunay order of the candidates, in floating point: the sphere through the face and x
  // has its centre at c0 + key(x) n on the face's axis (c0, r0: the face's circumcircle, n its
  // inner normal); x lies inside the sphere of y iff key(x) < key(y). The exact tournament of
  // delaunay_best decides; taking the candidates in this order only makes its first pick the
  // winner almost always, so that it seldom compares two nearly cospherical candidates (the
  // exact insphere's slow path: a sphere's surface points are all cospherical).
  const Vec3 u = c2 - c1, v = c3 - c1;
  const Vec3 normal = cross(u, v);
  const double normal2 = squared_norm(normal);
  const Vec3 c0 = normal2 > 0.0 ? c1 + (squared_norm(u) * cross(v, normal) + squared_norm(v) * cross(normal, u)) /
                                         (2.0 * normal2)
                                : (c1 + c2 + c3) / 3.0;
  const double r0 = squared_distance(c0, c1);
  // sin^2 of the face's angle at c1 above 1e-8 (0.006 deg): the float circumcentre, and so the
  // keys, are then accurate to far less than delaunay_best's cutoff margin.
  keys_reliable_ = normal2 > 1e-8 * squared_norm(u) * squared_norm(v);
  key_scale_ = keys_reliable_ ? std::sqrt(r0 / normal2) : 0.0;
  const Vec3 inner = -normal;
  const double radius2 = radius * radius;
  s_.point_grid.for_each_in_ball(centre, radius, [&](Index q) {
    const Vec3& x = s_.points[q];
    if (squared_distance(x, centre) > radius2) return;
    if (q == f[0] || q == f[1] || q == f[2] || !s_.is_candidate(q)) return;
    if (checked_stamp_[q] == checked_epoch_) return;  // checked in a smaller ball already
    if (inner_side.sign(x) <= 0) return;  // not strictly on the inner side
    const Vec3 d = x - c0;
    const double num = squared_norm(d) - r0, den = dot(inner, d);
    const double key = den > 0.0 ? num / den : (num < 0.0 ? -HUGE_VAL : HUGE_VAL);
    candidates_.push_back({key, q});
  });
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    return a.key != b.key ? a.key < b.key : a.node < b.node;
  });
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
  // tetrahedrization. For candidates strictly on the inner side "x inside the sphere of y" is
  // a strict total order (the perturbed key of gather), so the scan finds its minimum whatever
  // the order; gather's floating order only makes the first candidate the winner, which keeps
  // the comparisons away from near-ties.
  //
  // The candidates come sorted by key, so once a candidate's key exceeds the best's by a clear
  // margin, it and every later one lie outside the best's sphere: the scan stops there. The
  // margin (1e-6 relative) is far above the keys' rounding on a face whose angles are not
  // tiny (keys_reliable_), and infinite keys (a candidate nearly in the face's plane) are
  // always compared exactly. On needle faces, where hundreds of candidates are gathered and
  // each rejected pick rescans them, the exact tests were a third of the front's time.
  const TriangleIds f = s_.face(face).v;
  std::size_t best = candidates_.size();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (candidates_[i].node == kNoIndex) continue;
    if (best == candidates_.size()) {
      best = i;
      continue;
    }
    const double kb = candidates_[best].key, ki = candidates_[i].key;
    if (keys_reliable_ && std::isfinite(kb) && std::isfinite(ki) &&
        ki - kb > 1e-6 * (std::fabs(kb) + std::fabs(ki) + key_scale_))
      break;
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
  // The ball is centred where the sphere of a regular tet on the face would be centred, at
  // height length / (2 sqrt 6) ~ 0.2 length on the inner side, not at the centroid: the
  // spheres of good picks then fit in the first ball (no second gather), and the half of the
  // ball behind the face, where no candidate can be, is mostly not searched.
  const Vec3 normal = cross(c[1] - c[0], c[2] - c[0]);  // outward: the inner side is -normal
  const double normal_norm = norm(normal);
  const Vec3 centre = normal_norm > 0.0 ? centroid - (0.2 * length / normal_norm) * normal : centroid;
  double radius = s_.options.search_radius_factor * std::max(edge, h);
  const double max_radius = std::ldexp(radius, s_.options.search_radius_growths);
  // Candidates checked in this call, by stamp: a face with no valid candidate checks up to
  // max_candidates_checked per ball, and a list scanned per gathered node made gather
  // quadratic on such faces (half the time of a jammed thin slab).
  if (checked_stamp_.size() < s_.points.size()) checked_stamp_.resize(s_.points.size(), 0);
  if (++checked_epoch_ == 0) {
    std::fill(checked_stamp_.begin(), checked_stamp_.end(), 0u);
    checked_epoch_ = 1;
  }
  ++s_.counters.faces_tried;
  for (;;) {
    gather(face, centre, radius);
    bool widened = false;
    for (int budget = s_.options.max_candidates_checked; budget > 0; --budget) {
      const std::size_t pick = delaunay_best(face);
      if (pick == candidates_.size()) break;
      const Candidate cand = candidates_[pick];
      // The pick is the Delaunay choice among all nodes, not only among those gathered, when its
      // sphere lies inside the searched ball: otherwise search the ball that holds the sphere.
      // A choice that is Delaunay only locally is what jams a gift-wrapping front.
      const double reach = sphere_reach(c[0], c[2], c[1], s_.points[cand.node], centre);
      if (reach > radius && radius < max_radius) {
        radius = std::min(max_radius, 1.01 * reach);
        widened = true;
        break;
      }
      candidates_[pick].node = kNoIndex;  // tried
      ++s_.counters.candidates_examined;
      checked_stamp_[cand.node] = checked_epoch_;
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
