// OpenFOAM's face skewness over a whole tet mesh (geom/face_skewness.hpp), the figure checkMesh
// fails a mesh on above 4: the largest over the boundary faces and over the interior faces,
// and how many of each are above the limit. Measured in the mesh's own coordinates (the run
// passes the output mesh, in true coordinates). Cost: one pass over the faces (for_each_face).
#pragma once

#include <cstddef>
#include <string>

#include "geom/face_skewness.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront {

struct SkewnessStats {
  double boundary_max = 0.0, interior_max = 0.0;
  std::size_t boundary_over_limit = 0, interior_over_limit = 0;  // above kFoamSkewnessLimit
  Vec3 worst_boundary_face;  // the centre of the boundary face with the largest skewness
};

SkewnessStats face_skewness(const TetMesh& mesh);

// "boundary max 3.48 (0 over 4), interior max 0.559 (0 over 4)": the run's log line and the
// quality command's.
std::string skewness_summary(const SkewnessStats& stats);

}  // namespace tetfront
