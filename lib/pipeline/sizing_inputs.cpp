#include "pipeline/sizing_inputs.hpp"

#include "pipeline/stage_options.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "coastal/build_coastal.hpp"
#include "core/error.hpp"
#include "pipeline/vertical_scale.hpp"
#include "sizing/courant.hpp"

namespace tetfront::stages {

Vec3 deck_point(const deck::DeckPoint& p) { return {p[0], p[1], p[2]}; }

std::vector<SpacingNode> clustering_nodes(const deck::Deck& deck, const coastal::Bathymetry* bathymetry,
                                          double vertical_scale) {
  std::vector<SpacingNode> nodes;
  for (const deck::ClusterNode& node : deck.sizing.clustering) {
    double spacing = 0.0;
    if (const auto* given = std::get_if<double>(&node.control)) {
      spacing = *given;
    } else {
      const auto& courant = std::get<deck::CourantSpec>(node.control);
      double depth = 0.0;
      if (courant.depth) {
        depth = *courant.depth;
      } else if (bathymetry) {
        const auto& coastal = std::get<deck::CoastalOptions>(deck.domain.source);
        depth = coastal::water_depth(*bathymetry, node.at[0], node.at[1], coastal.free_surface, coastal.min_depth);
      } else {
        throw InputError(deck.locate(node.where), "this Courant clustering node needs its depth h",
                         "give courant.h: only a coastal domain has a bathymetry to take it from");
      }
      spacing = courant_spacing(courant.courant_number, courant.gravity, depth, courant.time_step_s);
      spdlog::debug("size: Courant node at ({}, {}, {}): h = {:.6g}{}, dl = sqrt(g h) dt / C = {:.6g}", node.at[0],
                    node.at[1], node.at[2], depth, courant.depth ? "" : " from the bathymetry", spacing);
    }
    nodes.push_back({stretch_z(deck_point(node.at), vertical_scale), spacing});
  }
  return nodes;
}

std::vector<RefinementRegion> refinement_regions(const deck::Deck& deck, double vertical_scale) {
  std::vector<RefinementRegion> regions;
  for (const deck::RefineRegion& refine : deck.sizing.refine) {
    if (const auto* box = std::get_if<deck::RefineBox>(&refine.region)) {
      regions.push_back(RefinementRegion::box(stretch_z(deck_point(box->min), vertical_scale),
                                              stretch_z(deck_point(box->max), vertical_scale), refine.spacing));
    } else {
      const auto& sphere = std::get<deck::SphereShape>(refine.region);
      regions.push_back(RefinementRegion::sphere(stretch_z(deck_point(sphere.center), vertical_scale),
                                                 sphere.radius, refine.spacing));
    }
  }
  return regions;
}

SizingField spacing_without_surface(const deck::Deck& deck, const Box3& box, const coastal::Bathymetry* bathymetry,
                                    double vertical_scale) {
  const std::vector<SpacingNode> clustering = clustering_nodes(deck, bathymetry, vertical_scale);
  const double spacing = deck.sizing.default_spacing.value_or(0.0);  // the callers' decks have one
  std::vector<SpacingNode> corners;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{(k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y, (k & 4) ? box.hi.z : box.lo.z};
    const bool repeated = std::any_of(corners.begin(), corners.end(), [&](const SpacingNode& n) { return n.position == corner; });
    if (!repeated) corners.push_back({corner, spacing});  // a flat box has 4 corners
  }
  StageReport ignored;  // the size stage reports the volume's field
  return SizingField::from_nodes(std::move(corners), refinement_regions(deck, vertical_scale), sizing_options(deck),
                                 ignored, clustering);
}

SpacingCap depth_spacing_cap(const deck::Deck& deck, const coastal::Bathymetry& bathymetry, double vertical_scale,
                             std::size_t max_cells) {
  const auto& coastal = std::get<deck::CoastalOptions>(deck.domain.source);
  const double ratio = coastal.depth_spacing_ratio;
  if (ratio <= 0.0 || bathymetry.nx == 0 || bathymetry.ny == 0) return {};
  const double floor = deck.sizing.min_spacing.value_or(0.0);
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
  cap.limit_gradation(deck.sizing.growth - 1.0);
  return cap;
}

}  // namespace tetfront::stages
