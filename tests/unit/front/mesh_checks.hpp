// The checks every front output gets in these tests: the independent validator of lib/quality
// (positive, conforming, boundary = the surface facets, volume, no overlaps) plus what the
// front promises on top: the boundary is the input facets in input order with their tags,
// every point is used, every region tag is in 1..regions.
#pragma once

#include <string>

#include "front/front.hpp"

namespace tetfront::test {

struct CheckedMesh {
  bool valid = false;
  std::string problems;  // empty when valid
  std::size_t regions = 0;
};

CheckedMesh check_front_output(const FrontResult& result, const SurfaceMesh& surface);

// Runs the front with a constant spacing and default options.
FrontResult run_simple(const SurfaceMesh& surface, const std::vector<Vec3>& nodes, double spacing,
                       StageReport* report = nullptr, const FrontOptions& options = {});

}  // namespace tetfront::test
