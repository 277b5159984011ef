#include "sizing/sizing_field.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace tetfront {

namespace {

void check_positive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(fmt::format("sizing: {} must be finite and > 0, got {}", what, value));
}

// Lattice points per axis for a box extent and an interval: enough to reach the far side.
std::array<std::size_t, 3> lattice_counts(const Vec3& extent, double interval) {
  std::array<std::size_t, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = static_cast<std::size_t>(std::ceil(extent[a] / interval)) + 1;
  return n;
}

}  // namespace

SizingField SizingField::uniform(double spacing) {
  check_positive(spacing, "uniform spacing");
  SizingField field;
  field.constant_ = spacing;
  field.minimum_ = field.maximum_ = spacing;
  return field;
}

double SizingField::clamp(double s) const {
  if (min_clamp_ > 0.0) s = std::max(s, min_clamp_);
  if (max_clamp_ > 0.0) s = std::min(s, max_clamp_);
  return s;
}

double SizingField::spacing_at(const Vec3& p) const {
  if (lattice_.size() == 0) return constant_;
  double s = lattice_.interpolate(p);
  for (const RefinementRegion& region : regions_)
    if (region.contains(p)) s = std::min(s, region.spacing);
  return clamp(s);
}

SizingField SizingField::build(const SurfaceMesh& surface, std::span<const SpacingNode> clustering,
                               std::span<const RefinementRegion> regions, const SizingOptions& options,
                               StageReport& report) {
  std::vector<SpacingNode> nodes = surface_spacing_nodes(surface);
  const std::size_t surface_count = nodes.size();
  for (const SpacingNode& c : clustering) {
    check_positive(c.spacing, "clustering node spacing");
    nodes.push_back(c);
  }
  SizingField field = make(std::move(nodes), clustering, regions, options, report);
  field.stats_.surface_nodes = surface_count;
  field.stats_.clustering_nodes = clustering.size();
  report.add("surface nodes", static_cast<double>(surface_count));
  report.add("clustering nodes", static_cast<double>(clustering.size()));
  return field;
}

SizingField SizingField::from_nodes(std::vector<SpacingNode> nodes, std::span<const RefinementRegion> regions,
                                    const SizingOptions& options, StageReport& report) {
  return make(std::move(nodes), {}, regions, options, report);
}

SizingField SizingField::make(std::vector<SpacingNode> nodes, std::span<const SpacingNode> growth_sources,
                              std::span<const RefinementRegion> regions, const SizingOptions& options,
                              StageReport& report) {
  if (options.min_spacing < 0.0 || options.max_spacing < 0.0 ||
      (options.max_spacing > 0.0 && options.min_spacing > options.max_spacing))
    throw std::invalid_argument("sizing: clamps must satisfy 0 <= min_spacing <= max_spacing");
  if (options.coarse_interval < 0.0 || !std::isfinite(options.coarse_interval))
    throw std::invalid_argument("sizing: coarse_interval must be >= 0");
  if (options.max_lattice_points < 8) throw std::invalid_argument("sizing: max_lattice_points must be >= 8");
  if (!(options.clustering_growth >= 0.0 && options.clustering_growth <= 10.0))
    throw std::invalid_argument("sizing: clustering_growth must be in [0, 10]");
  const double growth = options.clustering_growth;
  for (const RefinementRegion& r : regions) {
    check_positive(r.spacing, "refinement region spacing");
    if (r.shape == RefinementRegion::Shape::Sphere) check_positive(r.radius, "refinement sphere radius");
  }
  const auto start = std::chrono::steady_clock::now();
  const InversePowerInterpolator interpolator(std::move(nodes), options.interpolation);

  SizingField field;
  field.regions_.assign(regions.begin(), regions.end());
  field.min_clamp_ = options.min_spacing;
  field.max_clamp_ = options.max_spacing;

  const Box3& box = interpolator.bounds();
  const Vec3 extent = box.hi - box.lo;
  double interval = options.coarse_interval > 0.0 ? options.coarse_interval : interpolator.min_spacing();
  auto counts = lattice_counts(extent, interval);
  bool enlarged = false;
  while (counts[0] * counts[1] * counts[2] > options.max_lattice_points) {
    interval *= 1.1;
    counts = lattice_counts(extent, interval);
    enlarged = true;
  }
  if (enlarged && options.coarse_interval > 0.0)
    report.note(fmt::format("size: coarse interval enlarged to {:.6g} m to keep the lattice under {} points; "
                            "spacing features smaller than that are smoothed",
                            interval, options.max_lattice_points));
  field.lattice_ = SpacingLattice(box.lo, counts, interval);

  // The coarse pass: one interpolation per lattice point, bottom plane first.
  SizingStats& stats = field.stats_;
  const std::size_t progress_every = std::max<std::size_t>(1, counts[2] / 100);
  for (std::size_t k = 0; k < counts[2]; ++k) {
    for (std::size_t j = 0; j < counts[1]; ++j)
      for (std::size_t i = 0; i < counts[0]; ++i) {
        SelectionOutcome outcome{};
        const Vec3 p = field.lattice_.point(i, j, k);
        double value = interpolator.evaluate(p, &outcome);
        if (growth > 0.0)
          for (const SpacingNode& c : growth_sources) value = std::min(value, c.spacing + growth * distance(p, c.position));
        field.lattice_.set(i, j, k, value);
        if (outcome == SelectionOutcome::Fallback) ++stats.fallbacks;
        if (outcome == SelectionOutcome::EnclosingCoplanar) ++stats.coplanar;
      }
    if (k % progress_every == 0) report.report_progress(static_cast<double>(k + 1) / counts[2]);
  }
  const auto& values = field.lattice_.values();
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  double minimum = *lo;
  for (const RefinementRegion& r : regions) minimum = std::min(minimum, r.spacing);
  field.minimum_ = field.clamp(minimum);
  field.maximum_ = field.clamp(*hi);

  stats.lattice_points = field.lattice_.size();
  stats.coarse_interval = interval;
  stats.coarse_pass_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.add("spacing nodes", static_cast<double>(interpolator.size()));
  report.add("coarse interval", interval);
  report.add("lattice points", static_cast<double>(stats.lattice_points));
  report.add("interpolation fallbacks", static_cast<double>(stats.fallbacks));
  report.add("interpolation coplanar", static_cast<double>(stats.coplanar));
  report.add("spacing min", field.minimum_);
  report.add("spacing max", field.maximum_);
  report.add("coarse pass seconds", stats.coarse_pass_seconds);
  if (stats.fallbacks > 0)
    report.note(fmt::format("size: {} of {} lattice points had no enclosing spacing nodes and used the {} nearest",
                            stats.fallbacks, stats.lattice_points, options.interpolation.points));
  return field;
}

}  // namespace tetfront
