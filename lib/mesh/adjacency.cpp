#include "mesh/adjacency.hpp"

#include <algorithm>
#include <numeric>

namespace tetfront {

FaceKey face_key(const TriangleIds& f) {
  FaceKey k{f[0], f[1], f[2]};
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  if (k[1] > k[2]) std::swap(k[1], k[2]);
  if (k[0] > k[1]) std::swap(k[0], k[1]);
  return k;
}

EdgeKey edge_key(Index a, Index b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

namespace {

// Groups (key, value) pairs by key into the compressed layout used by EdgeTriangles: sorted by
// key then value, so the result is the same on every run.
template <typename Key>
void group_by_key(std::vector<std::pair<Key, Index>>& pairs, std::vector<Key>& keys,
                  std::vector<Index>& offsets, std::vector<Index>& values) {
  std::sort(pairs.begin(), pairs.end());
  keys.clear();
  offsets.clear();
  values.clear();
  values.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (i == 0 || pairs[i].first != pairs[i - 1].first) {
      keys.push_back(pairs[i].first);
      offsets.push_back(static_cast<Index>(i));
    }
    values.push_back(pairs[i].second);
  }
  offsets.push_back(static_cast<Index>(pairs.size()));
}

// The two smallest point ids of a tet (equal when the smallest is repeated).
std::array<Index, 2> two_smallest(const TetIds& t) {
  Index lo = std::min(t[0], t[1]), hi = std::max(t[0], t[1]);
  for (int i = 2; i < 4; ++i) {
    if (t[i] < lo) hi = lo, lo = t[i];
    else if (t[i] < hi) hi = t[i];
  }
  return {lo, hi};
}

// Tets by owner point, CSR: the tets listed under v are those with a face whose smallest point
// is v. Every face's smallest point is the tet's smallest or (the face opposite it) its second
// smallest, so each tet is listed under those one or two distinct ids, in ascending tet order.
struct TetsByOwner {
  std::vector<Index> start;  // per point + 1
  std::vector<Index> tets;
};

TetsByOwner index_tets_by_owner(const TetMesh& mesh) {
  Index points = 0;
  for (const TetIds& t : mesh.tets)
    for (Index v : t) points = std::max(points, v + 1);
  TetsByOwner index;
  index.start.assign(static_cast<std::size_t>(points) + 1, 0);
  for (const TetIds& t : mesh.tets) {
    const auto [lo, hi] = two_smallest(t);
    ++index.start[lo + 1];
    if (hi != lo) ++index.start[hi + 1];
  }
  std::partial_sum(index.start.begin(), index.start.end(), index.start.begin());
  index.tets.resize(index.start.back());
  std::vector<Index> fill(index.start.begin(), index.start.end() - 1);
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto [lo, hi] = two_smallest(mesh.tets[t]);
    index.tets[fill[lo]++] = t;
    if (hi != lo) index.tets[fill[hi]++] = t;
  }
  return index;
}

// One use of a face owned by the point being visited: the face's other two ids, and its entry.
struct OwnedFace {
  Index second, third, entry;
  bool operator<(const OwnedFace& o) const {
    if (second != o.second) return second < o.second;
    if (third != o.third) return third < o.third;
    return entry < o.entry;
  }
};

// Sorts the four (point id, local index) pairs of a tet by id (a 5-comparator network).
std::array<std::pair<Index, int>, 4> sorted_corners(const TetIds& tet) {
  std::array<std::pair<Index, int>, 4> c{{{tet[0], 0}, {tet[1], 1}, {tet[2], 2}, {tet[3], 3}}};
  auto order = [&](int a, int b) {
    if (c[b].first < c[a].first) std::swap(c[a], c[b]);
  };
  order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
  return c;
}

}  // namespace

void for_each_face(const TetMesh& mesh, const FaceVisitor& visit) {
  const TetsByOwner index = index_tets_by_owner(mesh);
  std::vector<OwnedFace> owned;
  std::vector<Index> entries;
  for (Index v = 0; v + 1 < index.start.size(); ++v) {
    owned.clear();
    for (Index k = index.start[v]; k < index.start[v + 1]; ++k) {
      const Index t = index.tets[k];
      const auto c = sorted_corners(mesh.tets[t]);
      // Face i omits corner i; its key is the other three ids in sorted order.
      auto emit = [&](int omitted, int a, int b) {
        owned.push_back({c[a].first, c[b].first, 4 * t + static_cast<Index>(c[omitted].second)});
      };
      if (c[0].first == v) {  // the faces that keep the smallest corner
        emit(3, 1, 2);
        emit(2, 1, 3);
        emit(1, 2, 3);
      }
      if (c[1].first == v) emit(0, 2, 3);  // the face opposite the smallest corner
    }
    std::sort(owned.begin(), owned.end());
    for (std::size_t a = 0; a < owned.size();) {
      std::size_t b = a;
      entries.clear();
      while (b < owned.size() && owned[b].second == owned[a].second && owned[b].third == owned[a].third)
        entries.push_back(owned[b++].entry);
      visit(FaceKey{v, owned[a].second, owned[a].third}, entries);
      a = b;
    }
  }
}

EdgeTriangles build_edge_triangles(const SurfaceMesh& surface) {
  std::vector<std::pair<EdgeKey, Index>> pairs;
  pairs.reserve(3 * surface.triangles.size());
  for (Index t = 0; t < surface.triangles.size(); ++t) {
    const TriangleIds& f = surface.triangles[t];
    for (int i = 0; i < 3; ++i) pairs.push_back({edge_key(f[i], f[(i + 1) % 3]), t});
  }
  EdgeTriangles result;
  group_by_key(pairs, result.edges, result.offsets, result.triangles);
  return result;
}

FaceTets build_face_tets(const TetMesh& mesh) {
  FaceTets result;
  // A closed mesh has about 2 faces per tet; reserving that avoids most regrowth.
  result.faces.reserve(2 * mesh.tets.size() + 16);
  result.offsets.reserve(2 * mesh.tets.size() + 17);
  result.tet_faces.reserve(4 * mesh.tets.size());
  for_each_face(mesh, [&](const FaceKey& key, std::span<const Index> entries) {
    result.faces.push_back(key);
    result.offsets.push_back(static_cast<Index>(result.tet_faces.size()));
    result.tet_faces.insert(result.tet_faces.end(), entries.begin(), entries.end());
  });
  result.offsets.push_back(static_cast<Index>(result.tet_faces.size()));
  return result;
}

std::vector<Index> build_tet_neighbors(const TetMesh& mesh) {
  std::vector<Index> neighbors(4 * mesh.tets.size(), kNoIndex);
  for_each_face(mesh, [&](const FaceKey&, std::span<const Index> entries) {
    if (entries.size() != 2) return;
    neighbors[entries[0]] = entries[1];
    neighbors[entries[1]] = entries[0];
  });
  return neighbors;
}

}  // namespace tetfront
