// Quality statistics of a tet mesh: the figures the anchors are compared on (design.md).
// Radius ratio rho = 3 r_in / R_circ: 1 for the regular tetrahedron, 0 for a flat one (the Gmsh
// and DOLFIN convention; ParaView's "radius ratio" is its inverse). A sliver is a tet with a
// dihedral angle under 10 deg or over 170 deg. Cost O(#tets) plus a sort for the percentile.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace tetfront {

struct QualityOptions {
  double sliver_min_dihedral_deg = 10.0;  // a dihedral below this (or above 180 - this) is a sliver
  double poor_radius_ratio = 0.3;         // tets below this rho are counted as poor
  int histogram_bins = 20;                // bins of rho over [0, 1]
};

struct QualityStats {
  std::size_t tet_count = 0;
  std::size_t point_count = 0;
  double rho_mean = 0.0;
  double rho_min = 0.0;
  double rho_p1 = 0.0;              // 1st percentile
  double rho_geometric_mean = 0.0;  // the paper's prod rho_i^(1/n); 0 if any tet is flat
  double dihedral_min_deg = 0.0;
  double dihedral_max_deg = 0.0;
  double edge_min = 0.0, edge_mean = 0.0, edge_max = 0.0;  // over tet edges (each counted per tet)
  double volume = 0.0;              // sum of signed tet volumes
  std::size_t poor_count = 0;       // rho < poor_radius_ratio
  std::size_t sliver_count = 0;
  std::size_t worst_tet = 0;        // id of the tet with the smallest rho
  std::vector<std::size_t> histogram;  // tets per rho bin, bins of width 1 / bins over [0, 1]
  QualityOptions options;
};

QualityStats compute_quality(const TetMesh& mesh, const QualityOptions& options = {});

// Per-tet radius ratio, in tet order (for the VTU `quality` field and for tests).
std::vector<double> radius_ratios(const TetMesh& mesh);

}  // namespace tetfront
