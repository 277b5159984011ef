// Feature analysis of the input surface for remeshing (remesh.hpp): half-edge adjacency, crease
// and tag-boundary edges, feature chains between corners, smooth regions, and the sector normal
// of every facet corner (the normal used by the PN patches).
//
//   half-edge 3 f + i runs from corner i to corner (i + 1) % 3 of facet f
//   edge       an undirected input edge, numbered in sorted (low id, high id) order
//   feature    crease (unit facet normals with dot < cos(feature angle)) or tags that differ
//   corner     a vertex with 1 or >= 3 feature edges, or 2 that turn by more than the feature angle
//   chain      the feature edges joined at non-corner vertices (numbered by lowest edge id)
//   region     facets joined over non-feature edges (numbered by lowest facet id)
//   sector     the facets around a vertex between two crease edges (tag-only boundaries do not
//              end a sector: the surface is smooth across them)
// Cost: O(T log T) (sorting of the half-edges), O(sum of valence^2) for the sector normals.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/adjacency.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront::detail {

enum class NodeKind : std::uint8_t { Smooth, Feature, Corner, Fixed };  // Fixed: region border

inline Index next_halfedge(Index h) { return h % 3 == 2 ? h - 2 : h + 1; }
inline Index prev_halfedge(Index h) { return h % 3 == 0 ? h + 2 : h - 1; }

struct SurfaceFeatures {
  std::vector<Vec3> facet_normal;          // #T unit normals
  std::vector<Index> opposite;             // #3T opposite half-edge
  std::vector<Index> edge_of_halfedge;     // #3T undirected edge id
  std::vector<EdgeKey> edges;              // #E sorted
  std::vector<Index> edge_halfedge;        // #E the edge's lower half-edge id
  std::vector<std::uint8_t> edge_crease;   // #E 1 when the dihedral exceeds the feature angle
  std::vector<Index> edge_chain;           // #E feature chain, kNoIndex on a non-feature edge
  std::vector<Index> facet_region;         // #T smooth region
  std::vector<NodeKind> vertex_kind;       // #P Smooth, Feature or Corner
  std::vector<Index> vertex_chain;         // #P chain of a Feature vertex, else kNoIndex
  std::vector<Vec3> corner_normal;         // #3T unit sector normal at corner i of facet f
  std::size_t region_count = 0, chain_count = 0, feature_edge_count = 0, corner_count = 0;
};

// Throws InputError when an edge does not have exactly two facets traversing it in opposite
// directions (open, non-manifold or inconsistently oriented input).
SurfaceFeatures analyse_features(const SurfaceMesh& surface, double feature_angle_deg);

}  // namespace tetfront::detail
