// The cylinder mesher of shapes.hpp (in shapes_cylinder.cpp: its caps need more code).
#pragma once

#include "surface/shapes.hpp"

namespace tetfront::detail {

// Closed outward cylinder at spacing h > 0; spec already validated (radius > 0, axis != 0).
SurfaceMesh mesh_cylinder(const ShapeSpec& spec, double h);

}  // namespace tetfront::detail
