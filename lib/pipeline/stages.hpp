// The stages as functions of plain data, in pipeline order. Each calls its module with the
// module's own options (pipeline/stage_options.hpp maps the deck onto them) and the meshing
// space (pipeline/meshing_space.hpp: the deck's geometry with z stretched, built once by
// run_deck), and fills its StageReport; none of them writes files (run.cpp does, after checking)
// or keeps state between calls. None takes the deck: surface and order take DomainInputs
// (stage_options.hpp), the others their module's options.
#pragma once

#include <memory>
#include <vector>

#include "coastal/seabed.hpp"

#include "core/stage_report.hpp"
#include "deck/deck.hpp"
#include "front/front.hpp"
#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stage_options.hpp"
#include "refine/snap.hpp"
#include "refine/targets.hpp"
#include "seed/seed_interior.hpp"
#include "sizing/sizing_field.hpp"
#include "surface/orient.hpp"
#include "surface/shapes.hpp"

namespace tetfront::stages {

// The bounding surfaces as built, and what the later stages need from their source.
struct DomainSurface {
  SurfaceMesh surface;                            // true coordinates
  std::shared_ptr<const coastal::Seabed> seabed;  // coastal domains: the bed of the seabed facets
};

// surface: the deck's domain as triangulated bounding surfaces, each facet tagged with the
// deck's tag (tag ids 1, 2, ... in order of first appearance in the deck; coastal domains:
// coastal/build_coastal.hpp). The space's z stretch sizes the coastal walls and the shapes'
// facets; the surface itself is in true coordinates.
DomainSurface surface_stage(const DomainInputs& inputs, const MeshingSpace& space, StageReport& report);

// The deck's domain.shapes as the surface stage meshes them (true coordinates, tag ids 1, 2, ...
// in order of first appearance, tag names the deck's); empty for other domains. Throws
// InputError like the surface stage (a shape without spacing when sizing.default is
// from_surface).
std::vector<ShapeSpec> deck_shapes(const DomainInputs& inputs);

// order: welded, duplicate facets gone, checked (closed, manifold, no zero-area facet, no
// self-intersection), every shell oriented out of the material.
// With domain.remesh, the ordered surface is then remeshed at the deck's spacing
// (surface/remesh.hpp) and checked and ordered again. `surface` is in the meshing space.
// before_remesh (optional): set to the ordered surface as it was before remeshing (the one
// whose smooth geometry the remesher put its nodes on), or the result itself without remeshing.
OrderedSurface order_stage(const DomainInputs& inputs, const SurfaceMesh& surface, const MeshingSpace& space,
                           StageReport& report, SurfaceMesh* before_remesh = nullptr);

// size: the spacing field from the facet sizes and the space's clustering nodes and regions,
// in the meshing space.
SizingField size_stage(const SizingOptions& options, const SurfaceMesh& ordered, const MeshingSpace& space,
                       StageReport& report);

// seed: the interior nodes.
std::vector<Vec3> seed_stage(const SeedOptions& options, const SurfaceMesh& ordered, const SizingField& sizing,
                             StageReport& report);

// front: the tetrahedrization. Throws MeshingError naming the unclosed regions.
TetMesh front_stage(const FrontOptions& options, const SurfaceMesh& ordered, const std::vector<Vec3>& nodes,
                    const SizingField& sizing, StageReport& report);

}  // namespace tetfront::stages

namespace tetfront::stages {

// refine: the deck's refine block (which must be set) applied to `mesh` (in the meshing space;
// `inputs` says its vertical scale and, for refine.oversize, the sizing field) by octree-type
// division (refine/divide.hpp). It takes the deck, whose items its errors name. The boundary
// faces are split with their tets, tags kept. With `projectors` (pipeline/boundary_projectors.hpp:
// the geometry of the deck's shapes, seabed or remeshed surfaces), the new boundary points are
// then moved onto it (refine/snap.hpp, guarded by repair.target_quality; figures snap_*); without,
// they stay on the facets and the figures are the division's alone.
TetMesh refine_stage(const deck::Deck& deck, const TetMesh& mesh, refine::TargetInputs inputs, StageReport& report,
                     const refine::BoundaryProjectors& projectors = {});

// What `tetfront run` (and `validate`) refuse of the refine block before any meshing:
// refine.elements, which names the tets of an existing mesh (InputError at the item).
void check_refine_for_run(const deck::Deck& deck);

// repair: slivers and bad tets removed by flips, vertex moves and insertion (repair/repair.hpp),
// in the meshing space; the boundary is kept bit for bit.
TetMesh repair_stage(const deck::RepairOptions& options, TetMesh mesh, StageReport& report);

// smooth: vertex smoothing passes alternating with repair rounds (smooth/smooth.hpp), then the
// skew pass at the boundary faces OpenFOAM would find too skew with z divided by
// `vertical_scale` (the output's coordinates; repair/skew_pass.cpp).
TetMesh smooth_stage(const deck::SmoothOptions& options, const deck::RepairOptions& repair_options, TetMesh mesh,
                     double vertical_scale, StageReport& report);

}  // namespace tetfront::stages
