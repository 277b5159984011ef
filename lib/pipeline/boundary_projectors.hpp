// The true geometry of a deck's boundary tags, as the projectors the refine stage moves its new
// boundary points with (refine/snap.hpp). The mesh is in the meshing space (z x S); so are the
// projections returned.
//
//   domain.shapes     each shape's tag: the exact shape (surface/exact_shape.hpp), in true
//                     coordinates: the point is unstretched (z / S, exact), projected, stretched.
//                     Several shapes with one tag: the one nearest to the point. The pieces of
//                     the point's faces decide the projection: one piece (a box face, a cap, the
//                     side, the sphere) its closest point; two pieces sharing a curve (a box edge,
//                     a cylinder rim) the curve's closest point; else (a box corner) none.
//   domain.coastal    the seabed tag (domain.coastal.tags.bottom): the bed the surface stage puts
//                     its seabed nodes on, vertically: (x, y) kept, z = S x seabed.z(x, y)
//                     (coastal/seabed.hpp: the bathymetry's bed, at least min_depth below the
//                     free surface, lifted around the wall feet the wall slope limit raised).
//                     A point with a face that is not a bed face (outward normal within 0.06 deg
//                     of horizontal: a wall that carries the seabed's tag) is left.
//                     The free surface is flat and the walls vertical: no projector.
//   domain.remesh     every tag of the remeshed surface: the smooth geometry of the ordered surface
//                     before remeshing (surface/smooth_surface.hpp), the remesher's own projection;
//                     each face of the point finds its smooth region (the input facet nearest to
//                     its centroid); one region: that region's surface, two: the feature curve
//                     between them (a crease or tag boundary), else none. With domain.remesh.
//                     within, a face whose input facet was outside the box (kept as given) leaves
//                     the point where it is.
//   anything else     (triangulated surfaces kept as given): none; the facets are the geometry.
#pragma once

#include <memory>

#include "coastal/seabed.hpp"
#include "deck/deck.hpp"
#include "mesh/surface_mesh.hpp"
#include "pipeline/meshing_space.hpp"
#include "refine/snap.hpp"

namespace tetfront::stages {

// The projectors for a mesh whose boundary tags are named `mesh_tags` (tags are matched by
// name; a mesh without names is taken to number them as the deck's surface does). `space`: the
// run's meshing space (its scale). `before_remesh`: for domain.remesh, the ordered surface before
// remeshing (order_stage's before_remesh), in the meshing space; ignored otherwise (nullptr: no
// remesh projector). `seabed`: for domain.coastal, the surface stage's bed (DomainSurface::
// seabed); nullptr: no seabed projector.
refine::BoundaryProjectors boundary_projectors(const deck::Deck& deck, const MeshingSpace& space,
                                               const TagNames& mesh_tags, const SurfaceMesh* before_remesh,
                                               std::shared_ptr<const coastal::Seabed> seabed = nullptr);

// The same for `tetfront refine MESH --deck DECK`: the meshing space is built from the deck at
// `scale` (a coastal deck's bathymetry is read, and its surface stage run without the seabed
// remesh, for the bed), and for domain.remesh the deck's surfaces are read and ordered again as
// the run's order stage does before remeshing. A deck with neither
// shapes, coastal nor remesh gives none (and reads nothing).
refine::BoundaryProjectors boundary_projectors_from_deck(const deck::Deck& deck, double scale, const TagNames& mesh_tags);

}  // namespace tetfront::stages
