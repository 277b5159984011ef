// The deck's sizing section as the sizing module's inputs, in the (possibly stretched) meshing
// space: one mapping for the size stage and for the coastal stage's plan spacing, so that the
// plan, the walls and the volume are sized by the same rules.
#pragma once

#include <vector>

#include "coastal/bathymetry.hpp"
#include "deck/deck.hpp"
#include "sizing/refinement_region.hpp"
#include "sizing/sizing_field.hpp"
#include "sizing/spacing_cap.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront::stages {

// The clustering nodes with their spacing: given, or dl = sqrt(g h) dt / C with h from the
// node's `h`, else the still-water depth of the bathymetry under the node (coastal domains;
// free_surface and min_depth as the seabed uses them). Positions have z x vertical_scale.
// Throws InputError at the node's deck line when h is missing and there is no bathymetry.
std::vector<SpacingNode> clustering_nodes(const deck::Deck& deck, const coastal::Bathymetry* bathymetry,
                                          double vertical_scale);

// The refinement regions, z x vertical_scale (a sphere stays a sphere in the stretched space).
std::vector<RefinementRegion> refinement_regions(const deck::Deck& deck, double vertical_scale);

Vec3 deck_point(const deck::DeckPoint& p);

// The deck's spacing where no surface sizes it yet (a coastal plan, a surface remeshed at a
// given default): the clustering nodes interpolated together with sizing.default at the
// corners of `box` (meshing space), then growth, the refinement regions and the clamps.
SizingField spacing_without_surface(const deck::Deck& deck, const Box3& box, const coastal::Bathymetry* bathymetry,
                                    double vertical_scale);

// The depth limit of a coastal deck's spacing (domain.coastal.depth_spacing_ratio r > 0), in
// the meshing space: at the bathymetry's cell centres max(sizing.min, r x water_depth x
// vertical_scale) (water_depth as the seabed uses it: min_depth on NODATA and dry cells), then
// graded by sizing.growth - 1 (limit_gradation: the cap rises by at most that per unit length
// away from shallow water). A grid of more than max_cells cells is sampled in square blocks of
// cells, each block's smallest value at the block's centre. Empty when r = 0. Cost O(cells).
SpacingCap depth_spacing_cap(const deck::Deck& deck, const coastal::Bathymetry& bathymetry, double vertical_scale,
                             std::size_t max_cells = std::size_t{1} << 22);

}  // namespace tetfront::stages
