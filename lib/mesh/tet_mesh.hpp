// TetMesh: a tetrahedral mesh as flat arrays.
//   points           #P list of positions
//   tets             #E by 4 list of point ids, each positively oriented (geom/predicates.hpp)
//   tet_regions      #E list, the region tag of each tet (>= 1)
//   boundary         #B by 3 list of point ids: the boundary faces, normals pointing out
//   boundary_tags    #B list, the boundary tag of each face (>= 1)
//   region_names, boundary_names: tag -> name
// Local numbering of a tet and of its faces: geom/tet_measures.hpp.
#pragma once

#include <vector>

#include "mesh/surface_mesh.hpp"

namespace tetfront {

struct TetMesh {
  std::vector<Vec3> points;
  std::vector<TetIds> tets;
  std::vector<Tag> tet_regions;
  std::vector<TriangleIds> boundary;
  std::vector<Tag> boundary_tags;
  TagNames region_names;
  TagNames boundary_names;

  std::size_t size() const { return tets.size(); }
  std::array<Vec3, 4> corners(Index t) const {
    const TetIds& e = tets[t];
    return {points[e[0]], points[e[1]], points[e[2]], points[e[3]]};
  }
};

// Face i of a tet is the one opposite vertex i, listed with its normal pointing out of a
// positively oriented tet: 0:(b,c,d) 1:(a,d,c) 2:(a,b,d) 3:(a,c,b).
inline constexpr int kTetFaceVertex[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

inline TriangleIds tet_face(const TetIds& tet, int face) {
  return {tet[kTetFaceVertex[face][0]], tet[kTetFaceVertex[face][1]], tet[kTetFaceVertex[face][2]]};
}

// The boundary faces as a SurfaceMesh that shares the mesh's points (unused points are kept).
SurfaceMesh boundary_surface(const TetMesh& mesh);

}  // namespace tetfront
