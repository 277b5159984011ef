// The stages as functions of plain data, in pipeline order. Each maps the deck's options to its
// module's own options, calls the module, and fills its StageReport; none of them writes files
// (run.cpp does, after checking) or keeps state between calls.
#pragma once

#include <optional>
#include <vector>

#include "coastal/bathymetry.hpp"

#include "core/stage_report.hpp"
#include "deck/deck.hpp"
#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"
#include "sizing/sizing_field.hpp"
#include "surface/orient.hpp"

namespace tetfront::stages {

// The bounding surfaces as built, and what the later stages need from their source.
struct DomainSurface {
  SurfaceMesh surface;                            // true coordinates
  std::optional<coastal::Bathymetry> bathymetry;  // coastal domains: the depth for Courant nodes
};

// surface: the deck's domain as triangulated bounding surfaces, each facet tagged with the
// deck's tag (tag ids 1, 2, ... in order of first appearance in the deck; coastal domains:
// coastal/build_coastal.hpp). `vertical_scale` is the meshing space's z stretch, which sizes
// the coastal walls; the surface itself is in true coordinates.
DomainSurface surface_stage(const deck::Deck& deck, double vertical_scale, StageReport& report);

// order: welded, duplicate facets gone, checked (closed, manifold, no zero-area facet, no
// self-intersection), every shell oriented out of the material.
// With domain.remesh, the ordered surface is then remeshed at the deck's spacing
// (surface/remesh.hpp) and checked and ordered again. `surface` is in the meshing space.
OrderedSurface order_stage(const deck::Deck& deck, const SurfaceMesh& surface, double vertical_scale,
                           StageReport& report);

// size: the spacing field from the facet sizes, the clustering nodes and the regions, in the
// space stretched by `vertical_scale` (the deck's positions have their z multiplied by it).
SizingField size_stage(const deck::Deck& deck, const SurfaceMesh& ordered, const coastal::Bathymetry* bathymetry,
                       double vertical_scale, StageReport& report);

// seed: the interior nodes.
std::vector<Vec3> seed_stage(const deck::Deck& deck, const SurfaceMesh& ordered, const SizingField& sizing,
                             StageReport& report);

// front: the tetrahedrization. Throws MeshingError naming the unclosed regions.
TetMesh front_stage(const deck::Deck& deck, const SurfaceMesh& ordered, const std::vector<Vec3>& nodes,
                      const SizingField& sizing, StageReport& report);

}  // namespace tetfront::stages

namespace tetfront::stages {

// repair: slivers and bad tets removed by flips, vertex moves and insertion (repair/repair.hpp),
// in the meshing space; the boundary is kept bit for bit.
TetMesh repair_stage(const deck::RepairOptions& options, TetMesh mesh, StageReport& report);

// smooth: vertex smoothing passes alternating with repair rounds (smooth/smooth.hpp).
TetMesh smooth_stage(const deck::SmoothOptions& options, const deck::RepairOptions& repair_options, TetMesh mesh,
                     StageReport& report);

}  // namespace tetfront::stages
