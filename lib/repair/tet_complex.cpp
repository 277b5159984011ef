#include "repair/tet_complex.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "mesh/adjacency.hpp"

namespace tetfront::repair {
namespace {

// The permutation of a tet's local indices that puts (i, j) first with the same orientation:
// kOtherTwo[i][j] = the other two locals (k, l) such that (i, j, k, l) is an even permutation
// of 0..3. A table, from the parity of each permutation: edge_ring asks it at every tet of
// every ring.
using LocalPair = std::array<int, 2>;
constexpr std::array<std::array<LocalPair, 4>, 4> make_other_two() {
  std::array<std::array<LocalPair, 4>, 4> table{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i == j) continue;
      int rest[2] = {0, 0}, n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != i && k != j) rest[n++] = k;
      const int perm[4] = {i, j, rest[0], rest[1]};
      int inversions = 0;
      for (int x = 0; x < 4; ++x)
        for (int y = x + 1; y < 4; ++y)
          if (perm[x] > perm[y]) ++inversions;
      table[i][j] = inversions % 2 == 0 ? LocalPair{rest[0], rest[1]} : LocalPair{rest[1], rest[0]};
    }
  return table;
}
constexpr auto kOtherTwo = make_other_two();

}  // namespace

TetComplex::TetComplex(TetMesh mesh) : mesh_(std::move(mesh)) {
  neighbors_ = build_tet_neighbors(mesh_);
  const std::size_t tets = mesh_.tets.size();
  alive_.assign(tets, 1);
  live_ = tets;
  walk_mark_.assign(tets, 0);
  vertex_tet_.assign(mesh_.points.size(), kNoTet);
  fixed_.assign(mesh_.points.size(), 0);
  for (Index t = 0; t < tets; ++t) {
    for (Index v : mesh_.tets[t])
      if (vertex_tet_[v] == kNoTet) vertex_tet_[v] = t;
    for (int i = 0; i < 4; ++i)
      if (constrained(t, i))
        for (Index v : tet_face(mesh_.tets[t], i)) fixed_[v] = 1;
  }
  // The boundary faces as given are fixed too, whatever the adjacency says (a non-manifold face
  // has no single neighbour and is therefore already constrained).
  for (const TriangleIds& f : mesh_.boundary)
    for (Index v : f) fixed_[v] = 1;
}

TetMesh TetComplex::to_mesh() && {
  std::size_t out = 0;
  for (std::size_t t = 0; t < mesh_.tets.size(); ++t) {
    if (!alive_[t]) continue;
    mesh_.tets[out] = mesh_.tets[t];
    mesh_.tet_regions[out] = mesh_.tet_regions[t];
    ++out;
  }
  mesh_.tets.resize(out);
  mesh_.tet_regions.resize(out);
  // A cavity that swallowed a free vertex's whole star removed it: drop such points, keeping the
  // others in order (the numbering changes only when one was removed).
  std::vector<Index> renumber(mesh_.points.size(), kNoPoint);
  for (const TetIds& t : mesh_.tets)
    for (Index v : t) renumber[v] = 0;
  Index next = 0;
  for (Index v = 0; v < mesh_.points.size(); ++v)
    if (renumber[v] == 0) {
      mesh_.points[next] = mesh_.points[v];
      renumber[v] = next++;
    }
  if (next != mesh_.points.size()) {
    mesh_.points.resize(next);
    for (TetIds& t : mesh_.tets)
      for (Index& v : t) v = renumber[v];
    for (TriangleIds& f : mesh_.boundary)
      for (Index& v : f) v = renumber[v];
  }
  return std::move(mesh_);
}

Index TetComplex::add_point(const Vec3& p) {
  mesh_.points.push_back(p);
  vertex_tet_.push_back(kNoTet);
  fixed_.push_back(0);
  return static_cast<Index>(mesh_.points.size() - 1);
}

bool TetComplex::constrained(Index t, int i) const {
  const Index across = neighbors_[4 * t + i];
  if (across == kNoIndex) return true;
  return mesh_.tet_regions[across / 4] != mesh_.tet_regions[t];
}

int TetComplex::local_index(Index t, Index v) const {
  const TetIds& e = mesh_.tets[t];
  for (int i = 0; i < 4; ++i)
    if (e[i] == v) return i;
  return -1;
}

void TetComplex::star(Index v, std::vector<Index>& tets) const {
  tets.clear();
  const Index start = vertex_tet_[v];
  if (start == kNoTet) return;
  if (++walk_stamp_ == 0) {  // wrapped: clear the marks once every 2^32 walks
    std::fill(walk_mark_.begin(), walk_mark_.end(), 0);
    walk_stamp_ = 1;
  }
  tets.push_back(start);
  walk_mark_[start] = walk_stamp_;
  for (std::size_t k = 0; k < tets.size(); ++k) {
    const Index t = tets[k];
    const int iv = local_index(t, v);
    for (int i = 0; i < 4; ++i) {
      if (i == iv) continue;  // the face opposite v does not contain it
      const Index across = neighbors_[4 * t + i];
      if (across == kNoIndex) continue;
      const Index u = across / 4;
      if (walk_mark_[u] == walk_stamp_) continue;
      walk_mark_[u] = walk_stamp_;
      tets.push_back(u);
    }
  }
}

bool TetComplex::edge_ring(Index a, Index b, Index start_tet, std::vector<Index>& tets, std::vector<Index>& ring,
                           std::size_t max_tets) const {
  tets.clear();
  ring.clear();
  Index t = start_tet;
  const int ia0 = local_index(t, a), ib0 = local_index(t, b);
  if (ia0 < 0 || ib0 < 0) return false;
  const auto [k0, l0] = kOtherTwo[ia0][ib0];
  ring.push_back(mesh_.tets[t][k0]);
  for (;;) {
    const int ia = local_index(t, a), ib = local_index(t, b);
    const auto [k, l] = kOtherTwo[ia][ib];
    const Index x = mesh_.tets[t][k];
    const Index y = mesh_.tets[t][l];
    if (x != ring.back()) return false;  // inconsistent orientation: not a rotation
    tets.push_back(t);
    ring.push_back(y);
    // Across the face (a, b, y), opposite x.
    if (constrained(t, k)) return false;
    const Index next = neighbors_[4 * t + k] / 4;
    if (next == start_tet) break;
    if (tets.size() >= max_tets) return false;
    t = next;
  }
  ring.pop_back();  // the first vertex again
  if (ring.front() != mesh_.tets[start_tet][k0]) return false;
  return true;
}

std::vector<Index> TetComplex::replace(const std::vector<Index>& removed, const std::vector<TetIds>& added,
                                       Tag region) {
  // The cavity's outer faces and who lies beyond each.
  struct OuterFace {
    FaceKey key;
    Index beyond;  // 4 t' + j or kNoIndex
  };
  std::vector<OuterFace> outer;
  outer.reserve(removed.size() * 4);
  auto removed_contains = [&](Index t) { return std::find(removed.begin(), removed.end(), t) != removed.end(); };
  for (Index t : removed) {
    for (int i = 0; i < 4; ++i) {
      const Index across = neighbors_[4 * t + i];
      if (across != kNoIndex && removed_contains(across / 4)) continue;
      outer.push_back({face_key(tet_face(mesh_.tets[t], i)), across});
    }
  }
  std::vector<Index> removed_vertices;
  for (Index t : removed) {
    alive_[t] = 0;
    --live_;
    for (Index v : mesh_.tets[t])
      if (std::find(removed_vertices.begin(), removed_vertices.end(), v) == removed_vertices.end())
        removed_vertices.push_back(v);
  }

  // Slots: the removed ones first (lowest first), then free ones, then new ones at the end.
  std::vector<Index> slots(removed);
  std::sort(slots.begin(), slots.end());
  std::vector<Index> result;
  result.reserve(added.size());
  std::size_t reused = 0;
  for (std::size_t n = 0; n < added.size(); ++n) {
    Index slot;
    if (reused < slots.size()) {
      slot = slots[reused++];
    } else if (!free_slots_.empty()) {
      slot = free_slots_.back();
      free_slots_.pop_back();
    } else {
      slot = static_cast<Index>(mesh_.tets.size());
      mesh_.tets.emplace_back();
      mesh_.tet_regions.push_back(region);
      neighbors_.insert(neighbors_.end(), 4, kNoIndex);
      alive_.push_back(0);
      walk_mark_.push_back(0);
    }
    mesh_.tets[slot] = added[n];
    mesh_.tet_regions[slot] = region;
    alive_[slot] = 1;
    ++live_;
    result.push_back(slot);
  }
  for (std::size_t k = slots.size(); k > reused; --k) free_slots_.push_back(slots[k - 1]);

  // Adjacency: each face of a new tet is an outer face of the cavity or a face of another new tet.
  std::vector<std::pair<FaceKey, Index>> inner;  // unmatched inner faces so far
  for (Index slot : result) {
    for (int i = 0; i < 4; ++i) {
      const FaceKey key = face_key(tet_face(mesh_.tets[slot], i));
      const Index here = 4 * slot + i;
      auto o = std::find_if(outer.begin(), outer.end(), [&](const OuterFace& f) { return f.key == key; });
      if (o != outer.end()) {
        neighbors_[here] = o->beyond;
        if (o->beyond != kNoIndex) neighbors_[o->beyond] = here;
        *o = outer.back();
        outer.pop_back();
        continue;
      }
      auto m = std::find_if(inner.begin(), inner.end(), [&](const auto& f) { return f.first == key; });
      if (m != inner.end()) {
        neighbors_[here] = m->second;
        neighbors_[m->second] = here;
        *m = inner.back();
        inner.pop_back();
      } else {
        inner.emplace_back(key, here);
      }
    }
  }
  if (!outer.empty() || !inner.empty())
    throw InternalError("repair: a cavity's new tets do not fill it (unmatched faces); please report the deck");
  for (Index slot : result)
    for (Index v : mesh_.tets[slot]) vertex_tet_[v] = slot;
  // A vertex of the removed tets that no new tet contains is no longer in the mesh.
  for (Index v : removed_vertices)
    if (vertex_tet_[v] != kNoTet && (!alive_[vertex_tet_[v]] || local_index(vertex_tet_[v], v) < 0))
      vertex_tet_[v] = kNoTet;
  return result;
}

}  // namespace tetfront::repair
