// The deck's sizing section as the sizing module's inputs, in the (possibly stretched) meshing
// space: one mapping for the meshing space (clustering nodes, regions), the size stage and the
// coastal stage's plan spacing, so that the plan, the walls and the volume are sized by the same
// rules.
#pragma once

#include <vector>

#include "coastal/bathymetry.hpp"
#include "deck/deck.hpp"
#include "pipeline/meshing_space.hpp"
#include "sizing/refinement_region.hpp"
#include "sizing/sizing_field.hpp"
#include "sizing/spacing_cap.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront::stages {

Vec3 deck_point(const deck::DeckPoint& p);

// The spacing where no surface sizes it yet (a coastal plan, shapes, a surface remeshed at a
// given default): the space's clustering nodes interpolated together with `default_spacing` at
// the corners of `box` (meshing space), then growth, the space's refinement regions and the
// clamps of `options`.
SizingField spacing_without_surface(double default_spacing, const Box3& box, const MeshingSpace& space,
                                    const SizingOptions& options);

// The depth limit of a coastal deck's spacing (domain.coastal.depth_spacing_ratio r > 0), in
// the meshing space: at the bathymetry's cell centres max(sizing.min, r x water_depth x
// vertical_scale) (water_depth as the seabed uses it: min_depth on NODATA and dry cells), then
// graded by sizing.growth - 1 (limit_gradation: the cap rises by at most that per unit length
// away from shallow water). A grid of more than max_cells cells is sampled in square blocks of
// cells, each block's smallest value at the block's centre. Empty when r = 0. Cost O(cells).
SpacingCap depth_spacing_cap(const deck::CoastalOptions& coastal, const deck::SizingSection& sizing,
                             const MeshingSpace& space, std::size_t max_cells = std::size_t{1} << 22);

}  // namespace tetfront::stages
