// compare_meshes: a mesh against a golden one, measure by measure, each within a tolerance -
// what `tetfront compare` prints and what a regression script reads from its exit code.
//
// Measures: point, tet and boundary-face counts; the boundary tags with their names and face
// counts; the quality statistics (mean and min radius ratio, min and max dihedral angle,
// slivers); the enclosed volume; and two distances, both as fractions of the golden mesh's
// bounding-box diagonal: every boundary node to the other mesh's nearest boundary node, and
// every node to the other's nearest node, each way (a discrete Hausdorff distance). A mesh
// re-run from the same deck gives 0 everywhere; a node moved by d shows as d.
// Cost: O(n log n) for the distances (kd-trees), O(n) for the rest.
#pragma once

#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace tetfront {

struct CompareTolerances {
  double count_rel = 0.0;      // counts (points, tets, faces, per-tag faces, slivers): relative
  double quality_abs = 1e-9;   // radius ratios: absolute
  double angle_deg = 1e-6;     // dihedral angles: absolute, degrees
  double volume_rel = 1e-9;    // enclosed volume: relative
  double distance_rel = 1e-9;  // node distances: fraction of the golden mesh's diagonal
};

struct CompareLine {
  std::string measure;
  std::string mesh, golden;  // the two values as printed
  std::string difference;    // e.g. "+6 (+0.68 %)", "1.2e-06 of the diagonal"
  bool within = true;
};

struct Comparison {
  std::vector<CompareLine> lines;
  bool same() const {
    for (const CompareLine& l : lines)
      if (!l.within) return false;
    return true;
  }
};

Comparison compare_meshes(const TetMesh& mesh, const TetMesh& golden, const CompareTolerances& tolerances);

// A table of the measures, those outside their tolerance marked, and a verdict line.
std::string format_comparison(const Comparison& comparison);

}  // namespace tetfront
