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

namespace {

std::vector<BedRaise> raised_nodes(const Seabed::PlanNodes& nodes) {
  std::vector<BedRaise> raises;
  for (std::size_t v = 0; v < nodes.raise.size(); ++v)
    if (nodes.raise[v] > 0.0) raises.push_back({nodes.at[v], nodes.raise[v], nodes.loop[v]});
  return raises;
}

}  // namespace

Seabed::Seabed(std::shared_ptr<const Bathymetry> bathymetry, double free_surface, double min_depth, PlanNodes nodes,
               double taper_per_length)
    : bathymetry_(std::move(bathymetry)),
      free_surface_(free_surface),
      min_depth_(min_depth),
      nodes_(std::move(nodes)),
      taper_(taper_per_length),
      raises_(raised_nodes(nodes_)),
      lifts_(plan::detail::grid_of_discs(raises_.size(), [this](std::size_t k) {
        return std::pair{raises_[k].at, raises_[k].raise / taper_};
      })) {}

double Seabed::node_z(Index v) const {
  const plan::Vec2 p = nodes_.at.at(v);
  return nodes_.loop[v] == kNoLoop ? z(p.x, p.y) : foot_z(p.x, p.y, nodes_.loop[v], nodes_.raise[v]);
}

double Seabed::bathymetry_z(double x, double y) const {
  return free_surface_ - seabed_depth(*bathymetry_, x, y, free_surface_, min_depth_);
}

double Seabed::lift_from(double x, double y, std::size_t loop) const {
  double lift = 0.0;
  if (raises_.empty()) return lift;
  lifts_.for_each({x, y}, {x, y}, [&](Index k) {
    const BedRaise& r = raises_[k];
    if (loop == kNoLoop || r.loop != loop) lift = std::max(lift, r.raise - taper_ * std::hypot(x - r.at.x, y - r.at.y));
  });
  return lift;
}

double Seabed::lift(double x, double y) const { return lift_from(x, y, kNoLoop); }

double Seabed::foot_z(double x, double y, std::size_t loop, double raise) const {
  return std::min(bathymetry_z(x, y) + std::max(raise, lift_from(x, y, loop)), free_surface_ - min_depth_);
}

double Seabed::z(double x, double y) const {
  return std::min(bathymetry_z(x, y) + lift(x, y), free_surface_ - min_depth_);
}

double Seabed::largest_raise() const {
  double largest = 0.0;
  for (const BedRaise& r : raises_) largest = std::max(largest, r.raise);
  return largest;
}

namespace {

// The wall slope limit along one loop: each height lowered to the min over the loop's nodes u of
// height(u) + per_length x path_length(u, v). Exact for a cycle by sweeping it twice in each
// direction (a shortest path runs at most once around). O(loop).
std::vector<double> limit_along_loop(const plan::PlanMesh& plan, const plan::BoundaryLoop& loop,
                                     std::vector<double> height, double per_length) {
  const std::size_t m = loop.nodes.size();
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
  return height;
}

}  // namespace

Seabed raise_bed_under_walls(const plan::PlanMesh& plan, std::shared_ptr<const Bathymetry> bathymetry,
                             const BedOptions& options) {
  const double fs = options.free_surface, taper = options.bed_raise_slope / options.vertical_scale;
  // Per plan node: how much its foot is raised (0: not).
  std::vector<double> raise(plan.points.size(), 0.0);
  std::vector<std::size_t> loop_of(plan.points.size(), Seabed::kNoLoop);
  for (std::size_t l = 0; l < plan.loops.size(); ++l)
    for (const Index v : plan.loops[l].nodes) loop_of[v] = l;
  const auto bed_with = [&]() { return Seabed(bathymetry, fs, options.min_depth, {plan.points, loop_of, raise}, taper); };
  Seabed bed = bed_with();
  if (!(options.max_wall_slope > 0.0)) return bed;
  const double per_length = options.max_wall_slope / options.vertical_scale;  // height per plan length
  // The lift around one loop's raised feet can raise another loop's feet near them (across a
  // channel, an island's) unevenly and break the limit there: the limit is applied again to the
  // feet so lifted, the feet it lowers raised further, until it holds (heights only fall, so
  // this ends; kMaxRounds bounds it, after which the feet keep the bed's heights).
  constexpr int kMaxRounds = 16;
  for (int round = 0; round < kMaxRounds; ++round) {
    bool raised = false;
    for (const plan::BoundaryLoop& loop : plan.loops) {
      if (loop.nodes.size() < 2) continue;
      std::vector<double> height;
      for (const Index v : loop.nodes)
        height.push_back(fs - bed.foot_z(plan.points[v].x, plan.points[v].y, loop_of[v], raise[v]));
      const std::vector<double> limited = limit_along_loop(plan, loop, height, per_length);
      for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
        if (!(limited[k] < height[k] - 1e-9 * height[k])) continue;
        const plan::Vec2 p = plan.points[loop.nodes[k]];
        raise[loop.nodes[k]] = seabed_depth(*bathymetry, p.x, p.y, fs, options.min_depth) - limited[k];
        raised = true;
      }
    }
    if (!raised) break;
    bed = bed_with();
  }
  return bed;
}

}  // namespace tetfront::coastal
