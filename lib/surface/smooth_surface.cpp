#include "surface/smooth_surface.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "surface/detail/bezier_patches.hpp"
#include "surface/detail/remesh_features.hpp"
#include "surface/detail/remesh_locator.hpp"

namespace tetfront {

struct SmoothSurface::State {
  SurfaceMesh mesh;
  detail::SurfaceFeatures features;
  detail::BezierSurface bezier;
  detail::RemeshLocator locator;
  // Per chain, the sorted region pairs its edges separate.
  std::vector<std::vector<std::pair<Index, Index>>> chain_sides;

  State(SurfaceMesh surface, const RemeshOptions& options)
      : mesh(std::move(surface)),
        features(detail::analyse_features(mesh, options.feature_angle_deg)),
        bezier(mesh, features, !options.smooth_geometry),
        locator(mesh, features) {
    chain_sides.resize(features.chain_count);
    for (Index e = 0; e < features.edges.size(); ++e) {
      const Index chain = features.edge_chain[e];
      if (chain == kNoIndex) continue;
      const Index h = features.edge_halfedge[e];
      const Index a = features.facet_region[h / 3], b = features.facet_region[features.opposite[h] / 3];
      const std::pair<Index, Index> side = std::minmax(a, b);
      auto& sides = chain_sides[chain];
      if (std::find(sides.begin(), sides.end(), side) == sides.end()) sides.push_back(side);
    }
  }
};

SmoothSurface::SmoothSurface(SurfaceMesh surface, const RemeshOptions& options)
    : state_(std::make_unique<State>(std::move(surface), options)) {}

SmoothSurface::~SmoothSurface() = default;

const SurfaceMesh& SmoothSurface::surface() const { return state_->mesh; }

SmoothSurface::FacetHit SmoothSurface::nearest_facet(const Vec3& q) {
  const detail::RemeshLocator::FacetHit hit = state_->locator.nearest_facet(q, kNoIndex);
  if (hit.facet == kNoTriangle) return {};
  return {hit.facet, state_->features.facet_region[hit.facet], hit.distance};
}

Vec3 SmoothSurface::onto_region(Index region, const Vec3& q) {
  // As RemeshContext::project_to_region without an exact callback.
  const detail::RemeshLocator::FacetHit hit = state_->locator.nearest_facet(q, region);
  if (hit.facet == kNoTriangle) return q;
  return state_->bezier.point_on_facet(hit.facet, hit.weights);
}

std::optional<Vec3> SmoothSurface::onto_curve_between(Index region_a, Index region_b, const Vec3& q) {
  const std::pair<Index, Index> side = std::minmax(region_a, region_b);
  detail::RemeshLocator::EdgeHit best;
  for (Index chain = 0; chain < state_->chain_sides.size(); ++chain) {
    const auto& sides = state_->chain_sides[chain];
    if (std::find(sides.begin(), sides.end(), side) == sides.end()) continue;
    const detail::RemeshLocator::EdgeHit hit = state_->locator.nearest_feature_edge(q, chain);
    if (hit.edge != kNoIndex && (hit.distance < best.distance || (hit.distance == best.distance && hit.edge < best.edge)))
      best = hit;
  }
  if (best.edge == kNoIndex) return std::nullopt;
  // As RemeshContext::project_to_chain without an exact callback.
  return state_->bezier.point_on_edge(best.edge, best.t);
}

}  // namespace tetfront
