// The surface stage of a coastal domain (deck: domain.coastal): bathymetry -> outline (a file,
// or the shoreline contour of the bathymetry) -> rings arranged into water bodies with islands
// -> plan triangulation at the deck's spacing (2D advancing front) -> free surface, seabed and
// walls (coastal/build_coastal.hpp), in true coordinates.
#pragma once

#include "coastal/bathymetry.hpp"
#include "core/stage_report.hpp"
#include "deck/deck.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront::stages {

// The deck's bathymetry, read with its sign convention.
coastal::Bathymetry read_deck_bathymetry(const deck::Deck& deck);

// The closed surface of the sea. The plan is sized by the deck's spacing rules evaluated on the
// free surface in the meshing space (z x vertical_scale): the clustering nodes (Courant ones
// take h from the bathymetry) interpolated by inverse powers together with the default spacing
// at the four corners of the bathymetry grid, then the refinement regions and the clamps.
SurfaceMesh coastal_surface(const deck::Deck& deck, const coastal::Bathymetry& bathymetry, double vertical_scale,
                            StageReport& report);

}  // namespace tetfront::stages
