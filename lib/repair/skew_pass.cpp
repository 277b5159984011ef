// Improver::skew_pass (improver.hpp): the boundary faces OpenFOAM would call highly skew, in the
// output's true coordinates, given another fourth vertex or a better placed one.
//
// Why they arise: a stretched domain (pipeline/vertical_scale.hpp) is meshed with z x S. On a
// bed steep in that space, a good tet on a seabed face has its fourth vertex on the face's
// stretched normal, which is far from vertical; with z divided by S again the face is nearly
// flat and thin in plan while that vertex stays where it was in plan, so the tet's centroid sits
// beside the face, several times its width away. Nothing in the meshing space sees it.
//
// What is tried at such a face (tet T, fourth vertex p): the 2-3 flip across each of T's other
// three faces and the removal of each edge from p to the face (rings of up to 5 tets, every
// triangulation of the ring), which give the face another fourth vertex; and moves of p toward
// the face's normal line in true coordinates (the point of that line at p's height, 1/64, 1/32,
// ... or all of the way). Each is kept only when every new tet is positive by exact orient3d, the largest
// skewness over the faces of its cavity (the faces inside and the outer faces with the tets
// beyond) drops, and the cavity's worst quality in the meshing space stays at least min(its old
// worst, floor). Of those, the one with the smallest skewness wins (below the bound they count
// as equal and the better worst quality wins). Repeated at the face while it is above the bound
// and something is kept, at most kTries times. Cost: a scan of the boundary faces, then a few
// dozen cavity evaluations per bad face; nothing when no face is above the bound.
#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/face_skewness.hpp"
#include "mesh/adjacency.hpp"
#include "repair/improver.hpp"

namespace tetfront::repair {
namespace {

constexpr double kSkewGain = 1e-9;  // a change must lower the cavity's largest skewness by this
constexpr int kTries = 8;          // operations at one face
constexpr int kMoveSteps = 6;      // move candidates: 2^-k of the way, k = kMoveSteps .. 0
constexpr std::size_t kMaxRing = 5;

Vec3 unstretched(Vec3 p, double scale) { return {p.x, p.y, p.z / scale}; }

// Every triangulation of the polygon i .. j (its chord (i, j) included), as triangles (i, k, j).
using Triangle = std::array<std::size_t, 3>;
void triangulations(std::size_t i, std::size_t j, std::vector<std::vector<Triangle>>& out) {
  out.clear();
  if (j - i < 2) {
    out.emplace_back();
    return;
  }
  std::vector<std::vector<Triangle>> left, right;
  for (std::size_t k = i + 1; k < j; ++k) {
    triangulations(i, k, left);
    triangulations(k, j, right);
    for (const auto& l : left)
      for (const auto& r : right) {
        std::vector<Triangle> t = l;
        t.insert(t.end(), r.begin(), r.end());
        t.push_back({i, k, j});
        out.push_back(std::move(t));
      }
  }
}

}  // namespace

void Improver::outer_faces(const std::vector<Index>& removed, std::vector<OuterFace>& outer) const {
  outer.clear();
  for (Index r : removed)
    for (int i = 0; i < 4; ++i) {
      const Index across = complex_.neighbor(4 * r + i);
      if (across != kNoIndex && std::find(removed.begin(), removed.end(), across / 4) != removed.end()) continue;
      outer.push_back({face_key(tet_face(complex_.tet(r), i)), across == kNoIndex ? kNoTet : across / 4});
    }
}

double Improver::cavity_skewness(const std::vector<TetIds>& tets, const std::vector<OuterFace>& outer,
                                 double scale) const {
  auto true_point = [&](Index v) { return unstretched(complex_.point(v), scale); };
  auto centroid = [&](const TetIds& t) {
    return tet_centroid(true_point(t[0]), true_point(t[1]), true_point(t[2]), true_point(t[3]));
  };
  struct Face {
    FaceKey key;
    std::size_t tet;
    int local;
  };
  std::vector<Face> faces;
  faces.reserve(4 * tets.size());
  for (std::size_t k = 0; k < tets.size(); ++k)
    for (int i = 0; i < 4; ++i) faces.push_back({face_key(tet_face(tets[k], i)), k, i});
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key; });
  double worst = 0.0;
  for (std::size_t n = 0; n < faces.size(); ++n) {
    const Face& f = faces[n];
    const TriangleIds ids = tet_face(tets[f.tet], f.local);
    const std::array<Vec3, 3> corners{true_point(ids[0]), true_point(ids[1]), true_point(ids[2])};
    const Vec3 owner = centroid(tets[f.tet]);
    if (n + 1 < faces.size() && faces[n + 1].key == f.key) {
      worst = std::max(worst, interior_face_skewness(corners, owner, centroid(tets[faces[n + 1].tet])));
      ++n;
      continue;
    }
    const auto beyond =
        std::find_if(outer.begin(), outer.end(), [&](const OuterFace& o) { return o.key == f.key; });
    if (beyond == outer.end()) return std::numeric_limits<double>::infinity();  // does not tile the cavity
    worst = std::max(worst, beyond->across == kNoTet
                                ? boundary_face_skewness(corners, owner)
                                : interior_face_skewness(corners, owner, centroid(complex_.tet(beyond->across))));
  }
  return worst;
}

bool Improver::reduce_face_skew(Index tet, int face, double scale, double bound, double floor) {
  const TetIds vertices = complex_.tet(tet);
  const Index apex = vertices[face];
  // The best change so far: tets out and in, or a move of the apex.
  struct Choice {
    double skew = 0.0, quality = 0.0;
    std::vector<Index> removed;
    std::vector<TetIds> added;
    bool move = false;
    Vec3 to;
    int kind = 0;  // 0 face removal, 1 edge removal, 2 vertex move
  };
  Choice best;
  bool found = false;
  auto better = [&](double skew, double quality) {
    if (!found) return true;
    const double a = std::max(skew, bound), b = std::max(best.skew, bound);
    return a != b ? a < b : quality > best.quality;
  };
  std::vector<OuterFace> outer;
  auto consider = [&](const std::vector<Index>& removed, const std::vector<TetIds>& added, int kind) {
    double old_min = 2.0, new_min = 2.0;
    for (Index r : removed) old_min = std::min(old_min, quality_[r]);
    for (const TetIds& t : added)
      new_min = std::min(new_min, tet_quality(complex_.point(t[0]), complex_.point(t[1]), complex_.point(t[2]),
                                              complex_.point(t[3])));
    outer_faces(removed, outer);
    std::vector<TetIds> old_tets;
    for (Index r : removed) old_tets.push_back(complex_.tet(r));
    const double old_skew = cavity_skewness(old_tets, outer, scale);
    const double new_skew = cavity_skewness(added, outer, scale);
    if (new_min < std::min(old_min, floor)) return;
    if (!(new_skew < old_skew - kSkewGain) || !better(new_skew, new_min) || !all_positive(added)) return;
    best = Choice{new_skew, new_min, removed, added, false, {}, kind};
    found = true;
  };

  // The 2-3 flips across T's other faces: the face gets the vertex beyond as its fourth.
  for (int j = 0; j < 4; ++j) {
    if (j == face || complex_.constrained(tet, j)) continue;
    const Index across = complex_.neighbor(4 * tet + j);
    const Index a = vertices[j], b = complex_.tet(across / 4)[across % 4];
    const TriangleIds f = tet_face(vertices, j);
    consider({tet, across / 4}, {{a, b, f[0], f[1]}, {a, b, f[1], f[2]}, {a, b, f[2], f[0]}}, 0);
  }
  // The removal of each edge from the apex to the face: every triangulation of its ring.
  std::vector<std::vector<Triangle>> all;
  for (int j = 0; j < 4; ++j) {
    if (j == face) continue;
    const Index x = vertices[j];
    if (!complex_.edge_ring(apex, x, tet, ring_tets_, ring_, kMaxRing)) continue;
    const std::size_t n = ring_.size();
    if (n < 3 || n > kMaxRing) continue;
    const std::vector<Index> removed = ring_tets_, ring = ring_;
    triangulations(0, n - 1, all);
    for (const std::vector<Triangle>& triangles : all) {
      std::vector<TetIds> added;
      for (const auto& [i, k, l] : triangles) {
        added.push_back({ring[i], ring[k], ring[l], x});
        added.push_back({ring[i], ring[l], ring[k], apex});
      }
      consider(removed, added, 1);
    }
  }
  // Moves of the apex toward the face's normal line in true coordinates.
  if (!complex_.fixed(apex)) {
    gather_link(apex);
    const std::vector<Index> star = star_;
    std::vector<TetIds> star_tets;
    double old_min = 2.0;
    for (Index t : star) star_tets.push_back(complex_.tet(t)), old_min = std::min(old_min, quality_[t]);
    outer_faces(star, outer);
    const double old_skew = cavity_skewness(star_tets, outer, scale);
    const TriangleIds ids = tet_face(vertices, face);
    const Vec3 a = unstretched(complex_.point(ids[0]), scale), b = unstretched(complex_.point(ids[1]), scale),
               c = unstretched(complex_.point(ids[2]), scale);
    const Vec3 cf = (a + b + c) / 3.0;
    const Vec3 normal = normalized(cross(b - a, c - a));
    const Vec3 here = complex_.point(apex);
    const Vec3 p = unstretched(here, scale);
    const Vec3 q = cf + dot(normal, p - cf) * normal;
    const Vec3 target{q.x, q.y, q.z * scale};
    const double bar = std::min(old_min, floor);
    for (int k = kMoveSteps; k >= 0; --k) {
      const Vec3 to = here + std::ldexp(1.0, -k) * (target - here);
      const double quality = link_quality(link_, to, bar).min;
      if (quality < bar) continue;
      complex_.move_point(apex, to);
      const double skew = cavity_skewness(star_tets, outer, scale);
      complex_.move_point(apex, here);
      if (!(skew < old_skew - kSkewGain) || !better(skew, quality) || !link_valid_exact(link_, to)) continue;
      best = Choice{skew, quality, star, {}, true, to, 2};
      found = true;
    }
  }
  if (!found) return false;
  if (best.move) {
    gather_link(apex);
    complex_.move_point(apex, best.to);
    for (Index t : star_) measure(t);
    touch_star_of(apex);
    ++counts_.vertex_moves;
    return true;
  }
  commit(best.removed, best.added, complex_.region(best.removed.front()));
  ++(best.kind == 0 ? counts_.face_removals : counts_.edge_removals);
  return true;
}

Improver::SkewPass Improver::skew_pass(double vertical_scale, double bound, double floor) {
  const double scale = vertical_scale;
  struct Bad {
    double skew;
    Index tet;
    FaceKey key;
  };
  auto face_skew = [&](Index t, int i) {
    const TriangleIds ids = tet_face(complex_.tet(t), i);
    const auto c = complex_.corners(t);
    return boundary_face_skewness({unstretched(complex_.point(ids[0]), scale), unstretched(complex_.point(ids[1]), scale),
                                   unstretched(complex_.point(ids[2]), scale)},
                                  unstretched(tet_centroid(c[0], c[1], c[2], c[3]), scale));
  };
  // The boundary faces over the bound, worst first, and the largest skewness.
  auto scan = [&](std::vector<Bad>& bad) {
    double largest = 0.0;
    for (Index t = 0; t < complex_.slot_count(); ++t) {
      if (!complex_.alive(t)) continue;
      for (int i = 0; i < 4; ++i) {
        if (complex_.neighbor(4 * t + i) != kNoIndex) continue;
        const double s = face_skew(t, i);
        largest = std::max(largest, s);
        if (s > bound) bad.push_back({s, t, face_key(tet_face(complex_.tet(t), i))});
      }
    }
    std::sort(bad.begin(), bad.end(), [](const Bad& a, const Bad& b) { return a.skew != b.skew ? a.skew > b.skew : a.key < b.key; });
    return largest;
  };
  SkewPass result;
  std::vector<Bad> bad;
  result.max_before = scan(bad);
  result.faces_above_before = bad.size();
  const OperationCounts before = counts_;
  std::vector<Index> star;
  for (const Bad& b : bad) {
    for (int attempt = 0; attempt < kTries; ++attempt) {
      // The tet that holds the face now (an operation may have replaced it).
      Index holder = kNoTet;
      int local = -1;
      complex_.star(b.key[0], star);
      for (Index t : star)
        for (int i = 0; i < 4 && holder == kNoTet; ++i)
          if (complex_.neighbor(4 * t + i) == kNoIndex && face_key(tet_face(complex_.tet(t), i)) == b.key) holder = t, local = i;
      if (holder == kNoTet || !(face_skew(holder, local) > bound)) break;
      if (!reduce_face_skew(holder, local, scale, bound, floor)) break;
    }
  }
  result.operations.edge_removals = counts_.edge_removals - before.edge_removals;
  result.operations.face_removals = counts_.face_removals - before.face_removals;
  result.operations.vertex_moves = counts_.vertex_moves - before.vertex_moves;
  std::vector<Bad> left;
  result.max_after = scan(left);
  result.faces_above_after = left.size();
  return result;
}

}  // namespace tetfront::repair
