#include "surface/detail/remesh_mesh.hpp"

namespace tetfront::detail {

std::size_t RemeshMesh::valence(Index v) const {
  std::size_t n = 0;
  for_each_outgoing(v, [&](Index) { ++n; });
  return n;
}

Index RemeshMesh::find_halfedge(Index v, Index w) const {
  Index found = kNoIndex;
  for_each_outgoing(v, [&](Index h) {
    if (target(h) == w) found = h;
  });
  return found;
}

Vec3 RemeshMesh::face_normal_unnormalized(Index f) const {
  const Vec3 a = position[origin[3 * f]], b = position[origin[3 * f + 1]], c = position[origin[3 * f + 2]];
  return cross(b - a, c - a);
}

Index RemeshMesh::add_face(Index region, Tag tag) {
  const Index f = static_cast<Index>(face_region.size());
  face_region.push_back(region);
  face_tag.push_back(tag);
  face_alive.push_back(1);
  face_frozen.push_back(0);
  origin.resize(origin.size() + 3, kNoIndex);
  opposite.resize(opposite.size() + 3, kNoIndex);
  chain.resize(chain.size() + 3, kNoIndex);
  return f;
}

Index RemeshMesh::split(Index h, const Vec3& p, NodeKind k, Index vertex_chain_id) {
  const Index g = opposite[h];
  const Index f0 = face(h), f1 = face(g);
  const Index h1 = next_halfedge(h), h2 = prev_halfedge(h), g1 = next_halfedge(g), g2 = prev_halfedge(g);
  const Index a = origin[h], b = origin[h1], c = origin[h2], d = origin[g2];
  const Index o1 = opposite[h1], o2 = opposite[h2], p1 = opposite[g1], p2 = opposite[g2];
  const Index ch = chain[h], ch1 = chain[h1], ch2 = chain[h2], cg1 = chain[g1], cg2 = chain[g2];

  const Index m = static_cast<Index>(position.size());
  position.push_back(p);
  vertex_halfedge.push_back(kNoIndex);
  kind.push_back(k);
  vertex_chain.push_back(vertex_chain_id);
  const Index fa = add_face(face_region[f0], face_tag[f0]);
  const Index fb = add_face(face_region[f1], face_tag[f1]);

  // f0 = (a, m, c), fa = (m, b, c), f1 = (b, m, d), fb = (m, a, d)
  const auto set = [&](Index f, Index v0, Index v1, Index v2, Index c0, Index c1, Index c2) {
    origin[3 * f] = v0, origin[3 * f + 1] = v1, origin[3 * f + 2] = v2;
    chain[3 * f] = c0, chain[3 * f + 1] = c1, chain[3 * f + 2] = c2;
  };
  set(f0, a, m, c, ch, kNoIndex, ch2);
  set(fa, m, b, c, ch, ch1, kNoIndex);
  set(f1, b, m, d, ch, kNoIndex, cg2);
  set(fb, m, a, d, ch, cg1, kNoIndex);
  link(3 * f0, 3 * fb);          // a-m
  link(3 * f0 + 1, 3 * fa + 2);  // m-c
  link(3 * f0 + 2, o2);          // c-a
  link(3 * fa, 3 * f1);          // m-b
  link(3 * fa + 1, o1);          // b-c
  link(3 * f1 + 1, 3 * fb + 2);  // m-d
  link(3 * f1 + 2, p2);          // d-b
  link(3 * fb + 1, p1);          // a-d
  vertex_halfedge[a] = 3 * f0;
  vertex_halfedge[b] = 3 * fa + 1;
  vertex_halfedge[c] = 3 * f0 + 2;
  vertex_halfedge[d] = 3 * f1 + 2;
  vertex_halfedge[m] = 3 * f0 + 1;
  return m;
}

void RemeshMesh::collapse(Index h) {
  const Index g = opposite[h];
  const Index h1 = next_halfedge(h), h2 = prev_halfedge(h), g1 = next_halfedge(g), g2 = prev_halfedge(g);
  const Index a = origin[h], b = origin[h1], c = origin[h2], d = origin[g2];
  const Index o1 = opposite[h1], o2 = opposite[h2], p1 = opposite[g1], p2 = opposite[g2];
  const Index chain_bc = chain[h1] != kNoIndex ? chain[h1] : chain[h2];
  const Index chain_bd = chain[g2] != kNoIndex ? chain[g2] : chain[g1];
  for_each_outgoing(a, [&](Index x) { origin[x] = b; });
  link(o1, o2);
  chain[o1] = chain[o2] = chain_bc;
  link(p1, p2);
  chain[p1] = chain[p2] = chain_bd;
  face_alive[face(h)] = 0;
  face_alive[face(g)] = 0;
  vertex_halfedge[a] = kNoIndex;
  vertex_halfedge[b] = o2;
  vertex_halfedge[c] = o1;
  vertex_halfedge[d] = p1;
}

void RemeshMesh::flip(Index h) {
  const Index g = opposite[h];
  const Index f0 = face(h), f1 = face(g);
  const Index h1 = next_halfedge(h), h2 = prev_halfedge(h), g1 = next_halfedge(g), g2 = prev_halfedge(g);
  const Index a = origin[h], b = origin[h1], c = origin[h2], d = origin[g2];
  const Index o1 = opposite[h1], o2 = opposite[h2], p1 = opposite[g1], p2 = opposite[g2];
  const Index ch1 = chain[h1], ch2 = chain[h2], cg1 = chain[g1], cg2 = chain[g2];
  // f0 = (a, d, c), f1 = (d, b, c)
  origin[3 * f0] = a, origin[3 * f0 + 1] = d, origin[3 * f0 + 2] = c;
  origin[3 * f1] = d, origin[3 * f1 + 1] = b, origin[3 * f1 + 2] = c;
  chain[3 * f0] = cg1, chain[3 * f0 + 1] = kNoIndex, chain[3 * f0 + 2] = ch2;
  chain[3 * f1] = cg2, chain[3 * f1 + 1] = ch1, chain[3 * f1 + 2] = kNoIndex;
  link(3 * f0, p1);
  link(3 * f0 + 1, 3 * f1 + 2);
  link(3 * f0 + 2, o2);
  link(3 * f1, p2);
  link(3 * f1 + 1, o1);
  vertex_halfedge[a] = 3 * f0;
  vertex_halfedge[b] = 3 * f1 + 1;
  vertex_halfedge[c] = 3 * f0 + 2;
  vertex_halfedge[d] = 3 * f1;
}

}  // namespace tetfront::detail
