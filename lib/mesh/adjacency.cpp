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

// Groups (key, value) pairs by key into the compressed layout used by EdgeTriangles and
// FaceTets: sorted by key then value, so the result is the same on every run.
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

}  // namespace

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
  std::vector<std::pair<FaceKey, Index>> pairs;
  pairs.reserve(4 * mesh.tets.size());
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    for (int i = 0; i < 4; ++i) pairs.push_back({face_key(tet_face(mesh.tets[t], i)), 4 * t + i});
  }
  FaceTets result;
  group_by_key(pairs, result.faces, result.offsets, result.tet_faces);
  return result;
}

std::vector<Index> build_tet_neighbors(const TetMesh& mesh) {
  const FaceTets faces = build_face_tets(mesh);
  std::vector<Index> neighbors(4 * mesh.tets.size(), kNoIndex);
  for (std::size_t k = 0; k < faces.face_count(); ++k) {
    if (faces.degree(k) != 2) continue;
    const Index first = faces.tet_faces[faces.offsets[k]];
    const Index second = faces.tet_faces[faces.offsets[k] + 1];
    neighbors[first] = second;
    neighbors[second] = first;
  }
  return neighbors;
}

}  // namespace tetfront
