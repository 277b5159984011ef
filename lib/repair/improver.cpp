#include "repair/improver.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geom/predicates.hpp"
#include "repair/tet_quality.hpp"

namespace tetfront::repair {
namespace {

constexpr double kGain = 1e-9;       // a change must raise the worst quality by more than this
// Edges with more tets around them are left alone: on the corpus sphere, of 500k tries, rings of
// 3 and 4 tets succeeded (12k and 9k), 5 tets 21 times, 6 to 11 tets never.
constexpr std::size_t kMaxRing = 5;
constexpr std::size_t kMaxCavity = 64;

bool all_positive(const std::vector<TetIds>& tets, const TetComplex& complex) {
  for (const TetIds& t : tets)
    if (orient3d(complex.point(t[0]), complex.point(t[1]), complex.point(t[2]), complex.point(t[3])) !=
        Orientation::Positive)
      return false;
  return true;
}

}  // namespace

Improver::Improver(TetMesh mesh, double ascent_below) : complex_(std::move(mesh)), ascent_below_(ascent_below) {
  quality_.resize(complex_.slot_count());
  rho_.resize(complex_.slot_count());
  flips_failed_.assign(complex_.slot_count(), 0);
  insertion_failed_.assign(complex_.slot_count(), 0);
  removal_failed_.assign(complex_.slot_count(), 0);
  move_settled_.assign(complex_.point_count(), 0);
  for (Index t = 0; t < complex_.slot_count(); ++t) measure(t);
}

bool Improver::all_positive(const std::vector<TetIds>& tets) const { return repair::all_positive(tets, complex_); }

TetMesh Improver::finish() && { return std::move(complex_).to_mesh(); }

std::pair<double, Index> Improver::worst() const {
  std::pair<double, Index> result{2.0, kNoTet};
  for (Index t = 0; t < complex_.slot_count(); ++t)
    if (complex_.alive(t) && quality_[t] < result.first) result = {quality_[t], t};
  return result;
}

double Improver::geometric_mean_rho() const {
  double log_sum = 0.0;
  std::size_t counted = 0;
  for (Index t = 0; t < complex_.slot_count(); ++t) {
    if (!complex_.alive(t)) continue;
    if (!(rho_[t] > 0.0)) return 0.0;
    log_sum += std::log(rho_[t]);
    ++counted;
  }
  return counted == 0 ? 0.0 : std::exp(log_sum / static_cast<double>(counted));
}

std::vector<Index> Improver::tets_below(double threshold) const {
  std::vector<Index> bad;
  for (Index t = 0; t < complex_.slot_count(); ++t)
    if (complex_.alive(t) && quality_[t] < threshold) bad.push_back(t);
  std::sort(bad.begin(), bad.end(), [&](Index a, Index b) {
    return quality_[a] != quality_[b] ? quality_[a] < quality_[b] : a < b;
  });
  return bad;
}

void Improver::measure(Index t) {
  const auto c = complex_.corners(t);
  const TetShape shape = tet_shape(c[0], c[1], c[2], c[3]);
  quality_[t] = shape.quality;
  rho_[t] = shape.radius_ratio;
}

void Improver::touch_tet(Index t) {
  flips_failed_[t] = 0;
  insertion_failed_[t] = 0;
  removal_failed_[t] = 0;
  for (Index v : complex_.tet(t)) move_settled_[v] = 0;
}

// A tet next to a changed one may now flip or take a point: its tries are open again.
void Improver::touch_neighbours(Index t) {
  for (int i = 0; i < 4; ++i) {
    const Index across = complex_.neighbor(4 * t + i);
    if (across == kNoIndex) continue;
    flips_failed_[across / 4] = 0;
    insertion_failed_[across / 4] = 0;
    removal_failed_[across / 4] = 0;
  }
}

// v's star changed shape: its tets and their neighbours may now flip, its link vertices move.
void Improver::touch_star_of(Index v) {
  for (Index t : star_) {
    touch_tet(t);
    touch_neighbours(t);
  }
  move_settled_[v] = 1;
}

std::size_t Improver::count_slivers(double sine, double below) const {
  const double bar = std::max(below, sine / kRegularTetSine);
  std::size_t count = 0;
  for (Index t = 0; t < complex_.slot_count(); ++t) {
    if (!complex_.alive(t) || !(quality_[t] < bar)) continue;
    const auto c = complex_.corners(t);
    if (tet_shape(c[0], c[1], c[2], c[3]).min_sine < sine) ++count;
  }
  return count;
}

void Improver::commit(const std::vector<Index>& removed, const std::vector<TetIds>& added, Tag region) {
  last_flips_ = complex_.replace(removed, added, region);
  quality_.resize(complex_.slot_count(), kInvertedQuality);
  rho_.resize(complex_.slot_count(), 0.0);
  flips_failed_.resize(complex_.slot_count(), 0);
  insertion_failed_.resize(complex_.slot_count(), 0);
  removal_failed_.resize(complex_.slot_count(), 0);
  move_settled_.resize(complex_.point_count(), 0);
  for (Index s : last_flips_) {
    measure(s);
    touch_tet(s);
    touch_neighbours(s);
  }
}

bool Improver::remove_edge(Index a, Index b, Index tet) {
  if (!complex_.edge_ring(a, b, tet, ring_tets_, ring_, kMaxRing)) return false;
  const std::size_t n = ring_.size();
  if (n < 3 || n > kMaxRing) return false;
  double old_min = 2.0;
  for (Index t : ring_tets_) old_min = std::min(old_min, quality_[t]);

  // Shewchuk's dynamic program over the ring polygon r_0 .. r_{n-1} (counter-clockwise seen
  // from b): best[i][j] is the best worst-quality of the triangulated sub-polygon r_i .. r_j,
  // split[i][j] the apex k of its triangle on chord (i, j). Triangle (i, k, j) gives the tets
  // (r_i, r_k, r_j, b) and (r_i, r_j, r_k, a).
  std::array<std::array<double, kMaxRing>, kMaxRing> best{};
  std::array<std::array<unsigned char, kMaxRing>, kMaxRing> split{};
  // Only a triangulation whose worst beats old_min can be kept: a sub-polygon at or below that
  // bar is as good as infeasible, so the tets that would use it are not measured (the choice
  // among the others is the same).
  const double bar = old_min + kGain;
  const Vec3 pa = complex_.point(a), pb = complex_.point(b);
  for (std::size_t i = 0; i + 1 < n; ++i) best[i][i + 1] = 2.0;
  for (std::size_t length = 2; length < n; ++length) {
    for (std::size_t i = 0; i + length < n; ++i) {
      const std::size_t j = i + length;
      double best_here = bar;
      unsigned char best_k = 0;
      for (std::size_t k = i + 1; k < j; ++k) {
        double q = std::min(best[i][k], best[k][j]);
        if (q <= best_here) continue;
        const Vec3 ri = complex_.point(ring_[i]), rk = complex_.point(ring_[k]), rj = complex_.point(ring_[j]);
        q = std::min(q, tet_quality(ri, rk, rj, pb));
        if (q <= best_here) continue;
        q = std::min(q, tet_quality(ri, rj, rk, pa));
        if (q > best_here) best_here = q, best_k = static_cast<unsigned char>(k);
      }
      best[i][j] = best_here;
      split[i][j] = best_k;
    }
  }
  if (!(best[0][n - 1] > bar)) return false;

  std::vector<TetIds> added;
  added.reserve(2 * (n - 2));
  std::vector<std::pair<std::size_t, std::size_t>> chords{{0, n - 1}};
  while (!chords.empty()) {
    const auto [i, j] = chords.back();
    chords.pop_back();
    if (j - i < 2) continue;
    const std::size_t k = split[i][j];
    added.push_back({ring_[i], ring_[k], ring_[j], b});
    added.push_back({ring_[i], ring_[j], ring_[k], a});
    chords.emplace_back(i, k);
    chords.emplace_back(k, j);
  }
  if (!all_positive(added)) return false;
  const std::vector<Index> removed = ring_tets_;
  commit(removed, added, complex_.region(removed.front()));
  ++counts_.edge_removals;
  return true;
}

bool Improver::remove_face(Index tet, int face) {
  if (complex_.constrained(tet, face)) return false;
  // Multi-face removal (Shewchuk 2002): a = tet's vertex off the face, b = the vertex across it.
  // The faces "sandwiched" between a and b (each the shared face of a tet with a and one with b)
  // that form a disk S are taken out with their 2|S| tets, and the edge ab goes in with one tet
  // (a, b, u, v) per edge uv of S's boundary: |S| + 2 tets. One face is the 2-3 flip. The faces
  // around the first grow as a tree (a face's neighbour across edge uv is sandwiched when the
  // edge has exactly the four tets a, w, b, c around it), and a dynamic program over the tree
  // picks the disk whose new tets have the best worst quality.
  struct Node {
    Index ta, tb;     // the tets (a, face) and (b, face)
    TriangleIds f;    // counter-clockwise seen from b: (a, b, f[k], f[k+1]) is positive
    int parent_edge;  // the edge shared with the parent, -1 at the root
    std::array<int, 3> child{-1, -1, -1};
    std::array<double, 3> edge_quality{};
    double value = 0.0;  // best worst quality of the new tets of this face's subtree
  };
  constexpr std::size_t kMaxFaces = 12;
  std::array<Node, kMaxFaces> nodes;
  std::size_t count = 1;
  const Index a = complex_.tet(tet)[face];
  const Index across = complex_.neighbor(4 * tet + face);
  const Index b = complex_.tet(across / 4)[across % 4];
  nodes[0] = Node{tet, across / 4, tet_face(complex_.tet(tet), face), -1};
  const Vec3 pa = complex_.point(a), pb = complex_.point(b);
  // The tet across the face of t opposite its vertex w, when that face is not constrained.
  auto across_from = [&](Index t, Index w) -> Index {
    const int i = complex_.local_index(t, w);
    return complex_.constrained(t, i) ? kNoTet : complex_.neighbor(4 * t + i) / 4;
  };
  auto fourth = [&](Index t, Index x, Index y, Index z) {
    for (Index v : complex_.tet(t))
      if (v != x && v != y && v != z) return v;
    return kNoPoint;
  };
  for (std::size_t n = 0; n < count; ++n) {
    for (int k = 0; k < 3; ++k) {
      const Index u = nodes[n].f[k], v = nodes[n].f[(k + 1) % 3], w = nodes[n].f[(k + 2) % 3];
      nodes[n].edge_quality[k] = tet_quality(pa, pb, complex_.point(u), complex_.point(v));
      if (k == nodes[n].parent_edge || count == kMaxFaces) continue;
      const Index ta = across_from(nodes[n].ta, w), tb = across_from(nodes[n].tb, w);
      if (ta == kNoTet || tb == kNoTet) continue;
      const Index c = fourth(ta, a, u, v);
      if (c != fourth(tb, b, u, v) || c == a || c == b) continue;
      // ta = (a, u, v, c) and tb = (b, u, v, c) must share their face (u, v, c), unconstrained.
      const int ia = complex_.local_index(ta, a);
      if (complex_.constrained(ta, ia) || complex_.neighbor(4 * ta + ia) / 4 != tb) continue;
      bool seen = false;
      for (std::size_t m = 0; m < count; ++m) seen = seen || nodes[m].ta == ta;
      if (seen) continue;
      nodes[n].child[k] = static_cast<int>(count);
      nodes[count] = Node{ta, tb, TriangleIds{v, u, c}, 0};  // edge 0 = (v, u), the shared one
      ++count;
    }
  }
  // Children come after their parents: evaluate from the last.
  for (std::size_t n = count; n-- > 0;) {
    double worst = 2.0;
    for (int k = 0; k < 3; ++k) {
      if (k == nodes[n].parent_edge) continue;
      const int c = nodes[n].child[k];
      worst = std::min(worst, c < 0 ? nodes[n].edge_quality[k] : std::max(nodes[n].edge_quality[k], nodes[c].value));
    }
    nodes[n].value = worst;
  }
  // The chosen disk: its tets out, one new tet per boundary edge in.
  std::vector<Index> removed;
  std::vector<TetIds> added;
  double old_min = 2.0;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    removed.push_back(node.ta);
    removed.push_back(node.tb);
    old_min = std::min({old_min, quality_[node.ta], quality_[node.tb]});
    for (int k = 0; k < 3; ++k) {
      if (k == node.parent_edge) continue;
      const int c = node.child[k];
      if (c >= 0 && nodes[static_cast<std::size_t>(c)].value > node.edge_quality[k]) {
        stack.push_back(c);
      } else {
        added.push_back({a, b, node.f[k], node.f[(k + 1) % 3]});
      }
    }
  }
  if (!(nodes[0].value > old_min + kGain)) return false;
  // Exact positivity is also what makes the disk a disk: the new tets are wedges around the
  // axis ab whose outer edges run once around it, so a face set closing around a vertex (an
  // edge met from both sides, one wedge negative) or touching itself at a vertex (a direction
  // met twice in one turn) cannot pass.
  if (!all_positive(added)) return false;
  commit(removed, added, complex_.region(tet));
  ++counts_.face_removals;
  return true;
}

bool Improver::improve_tet_by_flips(Index t) {
  static constexpr int kEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const TetIds vertices = complex_.tet(t);
  for (const auto& e : kEdge)
    if (remove_edge(vertices[e[0]], vertices[e[1]], t)) return true;
  for (int face = 0; face < 4; ++face)
    if (remove_face(t, face)) return true;
  return false;
}

OperationCounts Improver::flip_pass(double threshold) {
  const OperationCounts before = counts_;
  std::vector<Index> work = tets_below(threshold);
  const std::size_t budget = 8 * work.size() + 1024;  // new bad tets are revisited, up to this
  for (std::size_t k = 0; k < work.size() && k < budget; ++k) {
    const Index t = work[k];
    if (!complex_.alive(t) || !(quality_[t] < threshold) || flips_failed_[t]) continue;
    if (!improve_tet_by_flips(t)) {
      flips_failed_[t] = 1;
      continue;
    }
    for (Index s : last_flips_)
      if (quality_[s] < threshold) work.push_back(s);
  }
  OperationCounts gained = counts_;
  gained.edge_removals -= before.edge_removals, gained.face_removals -= before.face_removals;
  gained.vertex_moves = 0, gained.insertions = 0, gained.removals = 0;
  return gained;
}

void Improver::gather_link(Index v) {
  complex_.star(v, star_);
  link_.clear();
  link_ids_.clear();
  for (Index t : star_) {
    const TriangleIds f = tet_face(complex_.tet(t), complex_.local_index(t, v));
    link_.push_back({complex_.point(f[0]), complex_.point(f[1]), complex_.point(f[2])});
    link_ids_.insert(link_ids_.end(), f.begin(), f.end());
  }
}

Vec3 Improver::link_centroid() {
  if (point_mark_.size() < complex_.point_count()) point_mark_.resize(complex_.point_count(), 0);
  if (++mark_stamp_ == 0) {  // wrapped: clear once every 2^32 calls
    std::fill(point_mark_.begin(), point_mark_.end(), 0);
    mark_stamp_ = 1;
  }
  Vec3 sum{};
  std::size_t distinct = 0;
  for (Index u : link_ids_) {
    if (point_mark_[u] == mark_stamp_) continue;
    point_mark_[u] = mark_stamp_;
    sum += complex_.point(u);
    ++distinct;
  }
  return distinct == 0 ? sum : sum / static_cast<double>(distinct);
}

bool Improver::move_vertex(Index v, MoveRule rule) {
  if (complex_.fixed(v) || move_settled_[v]) return false;
  gather_link(v);
  move_settled_[v] = 1;  // whatever comes of this try, it is not worth repeating until the star changes
  if (link_.empty()) return false;
  const Vec3 here = complex_.point(v);
  LinkQuality now{2.0, 0.0};  // from the cache: the star's tets are these now
  for (Index t : star_) now.min = std::min(now.min, quality_[t]), now.sum += rho_[t];
  Vec3 chosen = here;
  LinkQuality chosen_quality = now;
  auto consider = [&](const Vec3& candidate) {
    const LinkQuality q = link_quality(link_, candidate, chosen_quality.min);
    // Never let the worst drop; among those, the larger sum (mean) wins.
    if (q.min >= chosen_quality.min && q.sum > chosen_quality.sum + kGain) chosen = candidate, chosen_quality = q;
  };
  const Vec3 centroid = link_centroid();
  consider(centroid);
  if (rule == MoveRule::Optimize) {
    const Vec3 odt = link_odt_target(link_, here);
    consider(odt);
    if (chosen == here) {  // both full steps would lower the worst: try half of each
      consider(0.5 * (here + odt));
      consider(0.5 * (here + centroid));
    }
    if (chosen_quality.min < ascent_below_) {
      const PointResult ascent = optimize_point(link_, chosen);
      if (ascent.min_quality > chosen_quality.min + kGain) {
        chosen = ascent.position;
        chosen_quality = link_quality(link_, chosen);
      }
    }
  }
  if (chosen == here || !link_valid_exact(link_, chosen)) return false;
  complex_.move_point(v, chosen);
  for (Index t : star_) measure(t);
  touch_star_of(v);
  ++counts_.vertex_moves;
  return true;
}

OperationCounts Improver::smooth_pass(MoveRule rule, double threshold) {
  const std::size_t before = counts_.vertex_moves;
  std::vector<Index> vertices;
  if (threshold > 1.0) {
    vertices.reserve(complex_.point_count());
    for (Index v = 0; v < complex_.point_count(); ++v) vertices.push_back(v);
  } else {
    for (Index t : tets_below(threshold))
      for (Index v : complex_.tet(t)) vertices.push_back(v);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  }
  for (Index v : vertices) move_vertex(v, rule);
  OperationCounts gained;
  gained.vertex_moves = counts_.vertex_moves - before;
  return gained;
}

bool Improver::insert_vertex(Index tet) {
  return insert_vertex_in_cavity(tet, true) || insert_vertex_in_cavity(tet, false);
}

bool Improver::insert_vertex_in_cavity(Index tet, bool delaunay) {
  const auto c = complex_.corners(tet);
  const Vec3 start = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  const Tag region = complex_.region(tet);

  // The cavity, grown from `tet` through unconstrained faces: the tets whose circumsphere holds
  // the new point (delaunay), or just the tets across the bad tet's faces (a small cavity, for
  // thin layers where the Delaunay one runs into the boundary); then grown until every outer
  // face sees the point.
  std::vector<Index>& cavity = star_;
  cavity.assign(1, tet);
  auto in_cavity = [&](Index t) { return std::find(cavity.begin(), cavity.end(), t) != cavity.end(); };
  for (std::size_t k = 0; k < cavity.size() && cavity.size() < kMaxCavity && (delaunay || k == 0); ++k) {
    for (int i = 0; i < 4; ++i) {
      if (complex_.constrained(cavity[k], i)) continue;
      const Index u = complex_.neighbor(4 * cavity[k] + i) / 4;
      if (in_cavity(u)) continue;
      const auto uc = complex_.corners(u);
      if (!delaunay || insphere(uc[0], uc[1], uc[2], uc[3], start) == Orientation::Positive) cavity.push_back(u);
    }
  }
  std::vector<std::pair<Index, int>> outer;  // (tet, face) on the cavity's boundary
  // A face that hides the point: beyond an unconstrained one the cavity grows; a constrained one
  // (the boundary) cannot go, so the tet behind it leaves the cavity instead, unless it is the
  // bad tet itself.
  for (int round = 0;; ++round) {
    if (round > 16) return false;
    outer.clear();
    bool changed = false;
    for (std::size_t k = 0; k < cavity.size() && !changed; ++k) {
      const Index t = cavity[k];
      for (int i = 0; i < 4; ++i) {
        const Index across = complex_.neighbor(4 * t + i);
        if (across != kNoIndex && in_cavity(across / 4)) continue;
        const TriangleIds f = tet_face(complex_.tet(t), i);
        const bool sees = orient3d(complex_.point(f[0]), complex_.point(f[1]), complex_.point(f[2]), start) ==
                          Orientation::Negative;
        if (sees) {
          outer.emplace_back(t, i);
        } else if (!complex_.constrained(t, i) && cavity.size() < kMaxCavity) {
          cavity.push_back(across / 4);
          changed = true;
          break;
        } else if (k > 0) {
          cavity.erase(cavity.begin() + static_cast<std::ptrdiff_t>(k));
          changed = true;
          break;
        } else {
          return false;  // the bad tet's own constrained face hides the point
        }
      }
    }
    if (!changed) break;
  }

  double old_min = 2.0;
  for (Index t : cavity) old_min = std::min(old_min, quality_[t]);
  link_.clear();
  link_ids_.clear();
  for (const auto& [t, i] : outer) {
    const TriangleIds f = tet_face(complex_.tet(t), i);
    link_.push_back({complex_.point(f[0]), complex_.point(f[1]), complex_.point(f[2])});
    link_ids_.insert(link_ids_.end(), f.begin(), f.end());
  }
  PointResult placed = optimize_point(link_, start);
  const Vec3 centroid = link_centroid();
  if (link_min_quality(link_, centroid) > placed.min_quality) {
    const PointResult from_centroid = optimize_point(link_, centroid);
    if (from_centroid.min_quality > placed.min_quality) placed = from_centroid;
  }
  if (!(placed.min_quality > old_min + kGain) || !link_valid_exact(link_, placed.position)) return false;

  std::vector<TetIds> added;
  added.reserve(outer.size());
  const Index v = complex_.add_point(placed.position);
  for (const auto& [t, i] : outer) {
    const TriangleIds f = tet_face(complex_.tet(t), i);
    added.push_back({v, f[0], f[1], f[2]});
  }
  const std::vector<Index> removed = cavity;
  commit(removed, added, region);
  ++counts_.insertions;
  return true;
}

bool Improver::remove_vertex(Index v) {
  if (complex_.fixed(v)) return false;
  gather_link(v);
  if (star_.empty()) return false;
  double old_min = 2.0;
  for (Index t : star_) old_min = std::min(old_min, quality_[t]);
  // Candidates u: v's neighbours, in id order (deterministic).
  std::vector<Index> neighbours = link_ids_;
  std::sort(neighbours.begin(), neighbours.end());
  neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  Index best_u = kNoPoint;
  double best_min = old_min + kGain;
  for (Index u : neighbours) {
    // Collapsing v onto u: the tets with both go, the others get u for v.
    double worst = 2.0;
    for (std::size_t k = 0; k < star_.size() && worst > best_min; ++k) {
      const TetIds& tet = complex_.tet(star_[k]);
      if (std::find(tet.begin(), tet.end(), u) != tet.end()) continue;
      const LinkFace& f = link_[k];
      worst = std::min(worst, tet_quality(complex_.point(u), f[0], f[1], f[2]));
    }
    if (worst > best_min) best_min = worst, best_u = u;
  }
  if (best_u == kNoPoint) return false;
  std::vector<TetIds> added;
  for (std::size_t k = 0; k < star_.size(); ++k) {
    const TetIds& tet = complex_.tet(star_[k]);
    if (std::find(tet.begin(), tet.end(), best_u) != tet.end()) continue;
    const TriangleIds f = tet_face(tet, complex_.local_index(star_[k], v));
    added.push_back({best_u, f[0], f[1], f[2]});
  }
  if (!all_positive(added)) return false;
  const std::vector<Index> removed = star_;
  commit(removed, added, complex_.region(removed.front()));
  ++counts_.removals;
  return true;
}

OperationCounts Improver::remove_pass(double threshold) {
  const std::size_t before = counts_.removals;
  for (Index t : tets_below(threshold)) {
    if (!complex_.alive(t) || !(quality_[t] < threshold) || removal_failed_[t]) continue;
    const TetIds vertices = complex_.tet(t);
    bool removed = false;
    for (Index v : vertices)
      if (remove_vertex(v)) {
        removed = true;
        break;
      }
    if (!removed) removal_failed_[t] = 1;
  }
  OperationCounts gained;
  gained.removals = counts_.removals - before;
  return gained;
}

OperationCounts Improver::insert_pass(double threshold) {
  const std::size_t before = counts_.insertions;
  for (Index t : tets_below(threshold))
    if (complex_.alive(t) && quality_[t] < threshold && !insertion_failed_[t] && !insert_vertex(t))
      insertion_failed_[t] = 1;
  OperationCounts gained;
  gained.insertions = counts_.insertions - before;
  return gained;
}

}  // namespace tetfront::repair
