#include "pipeline/meshing_space.hpp"

#include <spdlog/spdlog.h>

#include "coastal/build_coastal.hpp"
#include "coastal/georeference.hpp"
#include "core/error.hpp"
#include "pipeline/coastal_stage.hpp"
#include "pipeline/sizing_inputs.hpp"
#include "pipeline/vertical_scale.hpp"
#include "sizing/courant.hpp"

namespace tetfront::stages {
namespace {

// The clustering nodes with their spacing: given, or dl = sqrt(g h) dt / C with h from the
// node's `h`, else the still-water depth of the bathymetry under the node (coastal domains;
// free_surface and min_depth as the seabed uses them). Positions have z x vertical_scale.
// Throws InputError at the node's deck line when h is missing and there is no bathymetry.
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
        depth = coastal::seabed_depth(*bathymetry, node.at[0], node.at[1], coastal.free_surface, coastal.min_depth);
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

// The refinement regions, z x vertical_scale (a sphere stays a sphere in the stretched space).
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

}  // namespace

Vec3 MeshingSpace::stretched(const Vec3& p) const { return stretch_z(p, scale); }

MeshingSpace meshing_space(const deck::Deck& deck, double scale) {
  MeshingSpace space;
  space.scale = scale;
  if (deck.domain.is_coastal()) {
    const auto& coastal = std::get<deck::CoastalOptions>(deck.domain.source);
    coastal::Bathymetry grid = read_deck_bathymetry(coastal);
    std::optional<coastal::Outline> outline;
    if (coastal.outline_file) outline = coastal::read_outline(*coastal.outline_file, coastal.land_tag);
    const coastal::Georeferenced placed = coastal::georeference(grid, outline ? &*outline : nullptr, crs_request(deck));
    for (const std::string& line : placed.log) spdlog::info("{}", line);
    space.crs = placed.crs;
    space.bathymetry = std::make_shared<const coastal::Bathymetry>(std::move(grid));
    if (outline) space.outline = std::make_shared<const coastal::Outline>(std::move(*outline));
  }
  space.clustering = clustering_nodes(deck, space.bathymetry.get(), scale);
  space.regions = refinement_regions(deck, scale);
  if (deck.domain.remesh.within) {
    Box3 box;
    box.add(stretch_z(deck_point(deck.domain.remesh.within->min), scale));
    box.add(stretch_z(deck_point(deck.domain.remesh.within->max), scale));
    space.remesh_within = box;
  }
  return space;
}

}  // namespace tetfront::stages
