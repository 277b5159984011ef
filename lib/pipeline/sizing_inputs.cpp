#include "pipeline/sizing_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coastal/build_coastal.hpp"

namespace tetfront::stages {

Vec3 deck_point(const deck::DeckPoint& p) { return {p[0], p[1], p[2]}; }

SizingField spacing_without_surface(double default_spacing, const Box3& box, const MeshingSpace& space,
                                    const SizingOptions& options) {
  std::vector<SpacingNode> corners;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{(k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y, (k & 4) ? box.hi.z : box.lo.z};
    const bool repeated = std::any_of(corners.begin(), corners.end(), [&](const SpacingNode& n) { return n.position == corner; });
    if (!repeated) corners.push_back({corner, default_spacing});  // a flat box has 4 corners
  }
  StageReport ignored;  // the size stage reports the volume's field
  return SizingField::from_nodes(std::move(corners), space.regions, options, ignored, space.clustering);
}

SpacingCap depth_spacing_cap(const deck::CoastalOptions& coastal, const deck::SizingSection& sizing,
                             const MeshingSpace& space, std::size_t max_cells) {
  const coastal::Bathymetry& bathymetry = *space.bathymetry;
  const double vertical_scale = space.scale;
  const double ratio = coastal.depth_spacing_ratio;
  if (ratio <= 0.0 || bathymetry.nx == 0 || bathymetry.ny == 0) return {};
  const double floor = sizing.min_spacing.value_or(0.0);
  // Square blocks of `block` x `block` cells keep the raster under max_cells (1 for every
  // example grid: a block of cells keeps its shallowest cell, so the cap stays a cap).
  const double cells = static_cast<double>(bathymetry.nx) * static_cast<double>(bathymetry.ny);
  const auto block = static_cast<std::size_t>(
      std::max(1.0, std::ceil(std::sqrt(cells / static_cast<double>(std::max<std::size_t>(max_cells, 1))))));
  const std::size_t nx = (bathymetry.nx + block - 1) / block, ny = (bathymetry.ny + block - 1) / block;
  std::vector<double> values(nx * ny, std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < bathymetry.ny; ++j)
    for (std::size_t i = 0; i < bathymetry.nx; ++i) {
      const double z = bathymetry.at(i, j);
      const double depth = std::isnan(z) ? coastal.min_depth : std::max(coastal.free_surface - z, coastal.min_depth);
      double& v = values[(j / block) * nx + i / block];
      v = std::min(v, std::max(floor, ratio * depth * vertical_scale));
    }
  // Block centres: the mean of the block's cell centres (a last, partial block is narrower).
  const double step = static_cast<double>(block);
  const double x0 = bathymetry.x0 + 0.5 * (std::min(step, static_cast<double>(bathymetry.nx)) - 1.0) * bathymetry.dx;
  const double y0 = bathymetry.y0 + 0.5 * (std::min(step, static_cast<double>(bathymetry.ny)) - 1.0) * bathymetry.dy;
  SpacingCap cap(x0, y0, step * bathymetry.dx, step * bathymetry.dy, nx, ny, std::move(values));
  cap.limit_gradation(sizing.growth - 1.0);
  return cap;
}

}  // namespace tetfront::stages
