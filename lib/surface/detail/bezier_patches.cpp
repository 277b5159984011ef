#include "surface/detail/bezier_patches.hpp"

namespace tetfront::detail {

namespace {

// Unit tangent of the feature polyline at vertex `a` of crease edge e, pointing toward the edge's
// other end: the bisector of the two chain edges at a Feature vertex, the chord at a corner.
Vec3 crease_tangent(const SurfaceMesh& m, const SurfaceFeatures& s, Index e, Index a,
                    const std::vector<Index>& other_feature_edge_end) {
  const Index b = s.edges[e][0] == a ? s.edges[e][1] : s.edges[e][0];
  const Vec3 chord = normalized(m.points[b] - m.points[a]);
  if (s.vertex_kind[a] != NodeKind::Feature) return chord;
  // The other feature edge at a ends at p (other_feature_edge_end holds one end per vertex
  // slot: the first and the second feature neighbour).
  const Index n0 = other_feature_edge_end[2 * a], n1 = other_feature_edge_end[2 * a + 1];
  const Index p = n0 == b ? n1 : n0;
  if (p == kNoIndex || p == b) return chord;
  const Vec3 back = normalized(m.points[a] - m.points[p]);
  const Vec3 t = normalized(chord + back);
  return dot(t, chord) > 0.0 ? t : chord;
}

}  // namespace

BezierSurface::BezierSurface(const SurfaceMesh& m, const SurfaceFeatures& s, bool flat)
    : mesh_(m), features_(s), edge_inner_(s.edges.size()), centre_(m.triangles.size()) {
  // The two feature neighbours of every Feature vertex.
  std::vector<Index> feature_neighbour(2 * m.points.size(), kNoIndex);
  for (Index e = 0; e < s.edges.size(); ++e) {
    if (s.edge_chain[e] == kNoIndex) continue;
    for (int side = 0; side < 2; ++side) {
      const Index v = s.edges[e][side], other = s.edges[e][1 - side];
      Index* slot = &feature_neighbour[2 * v];
      if (slot[0] == kNoIndex)
        slot[0] = other;
      else
        slot[1] = other;
    }
  }
  // One half-edge per edge gives the sector normals both facets share on a smooth edge.
  std::vector<Index> some_halfedge(s.edges.size(), kNoIndex);
  for (Index h = 0; h < s.edge_of_halfedge.size(); ++h)
    if (some_halfedge[s.edge_of_halfedge[h]] == kNoIndex) some_halfedge[s.edge_of_halfedge[h]] = h;

  for (Index e = 0; e < s.edges.size(); ++e) {
    const Index ia = s.edges[e][0], ib = s.edges[e][1];
    const Vec3 a = m.points[ia], b = m.points[ib];
    if (flat) {
      edge_inner_[e] = {(2.0 * a + b) / 3.0, (a + 2.0 * b) / 3.0};
    } else if (s.edge_crease[e]) {
      const double third = distance(a, b) / 3.0;
      edge_inner_[e] = {a + third * crease_tangent(m, s, e, ia, feature_neighbour),
                        b + third * crease_tangent(m, s, e, ib, feature_neighbour)};
    } else {
      const Index h = some_halfedge[e];
      const Index g = next_halfedge(h);  // the corner at the half-edge's target
      const bool h_from_a = m.triangles[h / 3][h % 3] == ia;
      const Vec3 na = s.corner_normal[h_from_a ? h : g], nb = s.corner_normal[h_from_a ? g : h];
      edge_inner_[e] = {(2.0 * a + b - dot(b - a, na) * na) / 3.0, (2.0 * b + a - dot(a - b, nb) * nb) / 3.0};
    }
  }
  for (Index f = 0; f < m.triangles.size(); ++f) {
    Vec3 edge_sum{0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      const auto& inner = edge_inner_[s.edge_of_halfedge[3 * f + i]];
      edge_sum += inner[0] + inner[1];
    }
    const auto [p0, p1, p2] = m.corners(f);
    const Vec3 e = edge_sum / 6.0, v = (p0 + p1 + p2) / 3.0;
    centre_[f] = flat ? v : e + 0.5 * (e - v);
  }
}

Vec3 BezierSurface::point_on_facet(Index f, const std::array<double, 3>& w) const {
  const TriangleIds& t = mesh_.triangles[f];
  Vec3 sum = (6.0 * w[0] * w[1] * w[2]) * centre_[f];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const double wi = w[i], wj = w[j];
    sum += (wi * wi * wi) * mesh_.points[t[i]];
    // The control points of edge i (corner i to corner j): near i, then near j.
    const Index e = features_.edge_of_halfedge[3 * f + i];
    const bool forward = features_.edges[e][0] == t[i];
    const Vec3& near_i = edge_inner_[e][forward ? 0 : 1];
    const Vec3& near_j = edge_inner_[e][forward ? 1 : 0];
    sum += (3.0 * wi * wi * wj) * near_i + (3.0 * wi * wj * wj) * near_j;
  }
  return sum;
}

Vec3 BezierSurface::point_on_edge(Index e, double t) const {
  const double u = 1.0 - t;
  const Vec3 a = mesh_.points[features_.edges[e][0]], b = mesh_.points[features_.edges[e][1]];
  return (u * u * u) * a + (3.0 * u * u * t) * edge_inner_[e][0] + (3.0 * u * t * t) * edge_inner_[e][1] +
         (t * t * t) * b;
}

}  // namespace tetfront::detail
