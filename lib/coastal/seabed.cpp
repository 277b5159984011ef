// The seabed as one function of (x, y); see seabed.hpp.
#include "coastal/seabed.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tetfront::coastal {

double water_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth) {
  const double seabed = bathymetry.elevation_at(x, y);
  if (std::isnan(seabed)) return min_depth;
  return std::max(free_surface - seabed, min_depth);
}

double seabed_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth) {
  const double seabed = bathymetry.elevation_near(x, y, kDataEdgeReachCells);
  if (std::isnan(seabed)) return min_depth;
  return std::max(free_surface - seabed, min_depth);
}

Seabed::Seabed(std::shared_ptr<const Bathymetry> bathymetry, double free_surface, double min_depth,
               std::vector<BedRaise> raises, double taper_per_length)
    : bathymetry_(std::move(bathymetry)),
      free_surface_(free_surface),
      min_depth_(min_depth),
      raises_(std::move(raises)),
      taper_(taper_per_length),
      lifts_(plan::detail::grid_of_discs(raises_.size(), [this](std::size_t k) {
        return std::pair{raises_[k].at, raises_[k].raise / taper_};
      })) {}

double Seabed::lift(double x, double y) const {
  double lift = 0.0;
  if (raises_.empty()) return lift;
  lifts_.for_each({x, y}, {x, y}, [&](Index k) {
    const BedRaise& r = raises_[k];
    lift = std::max(lift, r.raise - taper_ * std::hypot(x - r.at.x, y - r.at.y));
  });
  return lift;
}

double Seabed::z(double x, double y) const {
  const double bed = free_surface_ - seabed_depth(*bathymetry_, x, y, free_surface_, min_depth_);
  return std::min(bed + lift(x, y), free_surface_ - min_depth_);
}

double Seabed::largest_raise() const {
  double largest = 0.0;
  for (const BedRaise& r : raises_) largest = std::max(largest, r.raise);
  return largest;
}

Seabed raise_bed_under_walls(const plan::PlanMesh& plan, std::shared_ptr<const Bathymetry> bathymetry,
                             const WallSlopeLimit& limit) {
  const double fs = limit.free_surface;
  std::vector<BedRaise> raises;
  if (limit.max_wall_slope > 0.0) {
    const double per_length = limit.max_wall_slope / limit.vertical_scale;  // height per plan length
    for (const plan::BoundaryLoop& loop : plan.loops) {
      const std::size_t m = loop.nodes.size();
      if (m < 2) continue;
      std::vector<double> height(m);
      for (std::size_t k = 0; k < m; ++k) {
        const plan::Vec2 p = plan.points[loop.nodes[k]];
        height[k] = seabed_depth(*bathymetry, p.x, p.y, fs, limit.min_depth);
      }
      const std::vector<double> original = height;
      const auto length = [&](std::size_t k, std::size_t next) {
        const plan::Vec2 d = plan.points[loop.nodes[next]] - plan.points[loop.nodes[k]];
        return std::sqrt(plan::dot(d, d));
      };
      for (std::size_t step = 1; step < 2 * m; ++step) {  // forward, twice around
        const std::size_t k = step % m, before = (step - 1) % m;
        height[k] = std::min(height[k], height[before] + per_length * length(before, k));
      }
      for (std::size_t step = 2 * m - 1; step-- > 0;) {  // backward, twice around
        const std::size_t k = step % m, after = (step + 1) % m;
        height[k] = std::min(height[k], height[after] + per_length * length(k, after));
      }
      for (std::size_t k = 0; k < m; ++k)
        if (height[k] < original[k]) raises.push_back({plan.points[loop.nodes[k]], original[k] - height[k]});
    }
  }
  return Seabed(std::move(bathymetry), fs, limit.min_depth, std::move(raises),
                limit.bed_raise_slope / limit.vertical_scale);
}

}  // namespace tetfront::coastal
