// The independent mesh validator: decides whether a TetMesh is a valid tetrahedrization of
// its boundary (and of a given surface), using only the exact predicates and the mesh arrays.
// It shares no code with the stages that build meshes, so a bug there cannot hide here.
//
// Checks, in order (each defect is reported by element id, the first few of each kind kept):
//   1. every point id in range;
//   2. every tet positively oriented (exact orient3d; Zero = flat, Negative = inverted);
//   3. no duplicated tet; every face used by one tet (boundary) or two tets with opposite
//      orientation (interior); a face used by three or more is non-manifold;
//   4. the stored boundary triangles are exactly the faces used by one tet, with the same
//      orientation (a flipped stored face, or a one-tet face not stored, is a hole or a gap);
//   5. with a surface: its triangles are exactly the mesh's one-tet faces (points matched by
//      bit-equal coordinates, or within a tolerance if asked; orientation not compared, since
//      input files are often unordered);
//   6. no duplicated points, no unused points;
//   7. the tet volumes sum to the volume enclosed by the boundary to 1e-9 relative;
//   0. at least one tet (an empty file or a mesh of points only is not a mesh);
//   8. no two tets that do not share a face overlap (exact, pairs found through a uniform grid
//      of bounding boxes; O(#tets) expected).
// Together 2-4 and 7 imply 8 for a consistent mesh (the tets cover each point as often as the
// boundary winds around it); 8 is still run, as an independent witness, unless disabled.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront {

enum class DefectKind {
  PointIdOutOfRange,
  InvertedTet,
  FlatTet,
  DuplicateTet,
  NonManifoldFace,
  SameOrientationFace,   // two tets on the same side of their common face
  FlippedBoundaryFace,   // a stored boundary face oriented into the mesh
  BoundaryNotOnMesh,     // a stored boundary face that is not a face used by exactly one tet
  UnlistedBoundaryFace,  // a face used by one tet that the boundary does not list: a hole
  SurfaceFacetMissing,   // a facet of the given surface that is not a mesh boundary face
  ExtraBoundaryFace,     // a mesh boundary face that is not a facet of the given surface
  SurfacePointMissing,   // a point of the given surface that the mesh does not have
  DuplicatePoint,
  UnusedPoint,
  VolumeMismatch,
  OverlappingTets,
  NoTets,                // the mesh has no tet at all: nothing to mesh with
};
inline constexpr int kDefectKindCount = 17;

const char* to_string(DefectKind kind);

struct Defect {
  DefectKind kind;
  std::int64_t element = -1;  // the tet, face, point or facet id the defect is about
  std::int64_t other = -1;    // a second element (the other tet of a pair), or -1
  std::string message;
};

struct ValidateOptions {
  bool check_overlaps = true;     // run check 8
  double volume_tolerance_rel = 1e-9;
  // Check 5 matches surface points to mesh points by bit-equal coordinates; a tolerance > 0
  // (relative to the mesh's bounding-box diagonal) also accepts the nearest point within it, for
  // meshes written by tools that print fewer digits than a double needs. Default 0, range [0, 1e-3].
  double surface_match_tolerance_rel = 0.0;
  std::size_t max_defects_per_kind = 20;  // defects listed per kind; all are counted
};

struct ValidationReport {
  std::vector<Defect> defects;                            // the first few of each kind
  std::array<std::size_t, kDefectKindCount> counts{};     // all, per kind
  double tet_volume = 0.0;       // sum of tet volumes
  double boundary_volume = 0.0;  // volume enclosed by the mesh's boundary faces (which check 5
                                 // matches to the surface's facets: input files are often
                                 // unordered, so the surface's own orientation is not used)
  std::size_t boundary_faces = 0, interior_faces = 0;
  std::size_t overlap_pairs_tested = 0;
  bool overlaps_checked = false;
  double seconds = 0.0;

  bool valid() const;
  std::size_t defect_count() const;
  std::size_t count(DefectKind kind) const { return counts[static_cast<int>(kind)]; }
  // One line per kind with a count, then the listed defects.
  std::string summary() const;
};

ValidationReport validate_mesh(const TetMesh& mesh, const SurfaceMesh* surface = nullptr,
                               const ValidateOptions& options = {});

}  // namespace tetfront
