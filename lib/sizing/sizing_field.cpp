#include "sizing/sizing_field.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "sizing/growth_cap.hpp"

namespace tetfront {

namespace {

void check_positive(double value, const char* what) {
  require_option(std::isfinite(value) && value > 0.0, "sizing", what, value, "(0, inf)");
}

double median_spacing(const std::vector<SpacingNode>& nodes) {
  if (nodes.empty()) throw std::invalid_argument("sizing: no spacing nodes (an empty surface reached the size stage)");
  std::vector<double> values;
  values.reserve(nodes.size());
  for (const SpacingNode& n : nodes) values.push_back(n.spacing);
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// How the coarse pass evaluates one lattice point.
struct PointRule {
  bool nearest_only = false;        // the uniform-field shortcut
  std::size_t search_budget = 64;   // else: the section 3.2 selection with this budget
};

// Fills every point of `lattice` by `rule` (then the growth cap), counting outcomes.
// Bottom plane first; reports progress from `progress_from` to `progress_to`.
// `cap`: the clustering_growth bound, or null when off.
template <class Progress>
void fill_lattice(SpacingLattice& lattice, const InversePowerInterpolator& interpolator, const PointRule& rule,
                  GrowthCap* cap, SizingStats& stats, PointKdTree::SearchCounters& searches, Progress&& progress) {
  const auto& counts = lattice.counts();
  for (std::size_t k = 0; k < counts[2]; ++k) {
    for (std::size_t j = 0; j < counts[1]; ++j)
      for (std::size_t i = 0; i < counts[0]; ++i) {
        const Vec3 p = lattice.point(i, j, k);
        double value = 0.0;
        if (rule.nearest_only) {
          value = interpolator.evaluate_nearest(p);
          ++stats.fallbacks;
          ++stats.nearest_only;
        } else {
          SelectionOutcome outcome{};
          value = interpolator.evaluate(p, rule.search_budget, &outcome, &searches);
          if (outcome == SelectionOutcome::Fallback) ++stats.fallbacks;
          if (outcome == SelectionOutcome::EnclosingCoplanar) ++stats.coplanar;
        }
        if (cap) value = cap->apply(p, value);
        lattice.set(i, j, k, value);
      }
    progress(static_cast<double>(k + 1) / static_cast<double>(counts[2]));
  }
}

Box3 bounds_of(std::span<const SpacingNode> nodes) {
  Box3 box;
  for (const SpacingNode& n : nodes) box.add(n.position);
  return box;
}

// Smallest and largest value of the lattice's points within one interval of `domain` (the
// points a query inside the domain interpolates between).
void add_bounds_within(const SpacingLattice& lattice, const Box3& domain, double& minimum, double& maximum) {
  const auto& counts = lattice.counts();
  const Vec3 pad = lattice.intervals();
  for (std::size_t k = 0; k < counts[2]; ++k)
    for (std::size_t j = 0; j < counts[1]; ++j)
      for (std::size_t i = 0; i < counts[0]; ++i) {
        const Vec3 p = lattice.point(i, j, k);
        if (p.x < domain.lo.x - pad.x || p.x > domain.hi.x + pad.x || p.y < domain.lo.y - pad.y ||
            p.y > domain.hi.y + pad.y || p.z < domain.lo.z - pad.z || p.z > domain.hi.z + pad.z)
          continue;
        const double v = lattice.value(i, j, k);
        minimum = std::min(minimum, v);
        maximum = std::max(maximum, v);
      }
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
  const SpacingLattice* finer = clusters_.empty() ? nullptr : clusters_.finest_containing(p);
  double s = finer ? finer->interpolate(p) : lattice_.interpolate(p);
  for (const RefinementRegion& region : regions_)
    if (region.contains(p)) s = std::min(s, region.spacing);
  return clamp(s);
}

double SizingField::minimum_over(const Box3& box) const {
  if (lattice_.size() == 0) return constant_;
  double s = std::min(lattice_.minimum_over(box), clusters_.minimum_over(box));
  for (const RefinementRegion& region : regions_)
    if (region.touches(box)) s = std::min(s, region.spacing);
  return clamp(s);
}

SizingField SizingField::build(const SurfaceMesh& surface, std::span<const SpacingNode> clustering,
                               std::span<const RefinementRegion> regions, const SizingOptions& options,
                               StageReport& report) {
  std::vector<SpacingNode> nodes = surface_spacing_nodes(surface);
  const std::size_t surface_count = nodes.size();
  for (const SpacingNode& c : clustering) check_positive(c.spacing, "clustering node spacing");
  const std::vector<SpacingNode> kept = clustering_in_reach(nodes, clustering, options, report);
  const Box3 domain = bounds_of(nodes);
  nodes.insert(nodes.end(), kept.begin(), kept.end());
  SizingField field = make(std::move(nodes), kept, regions, domain, options, report);
  field.stats_.surface_nodes = surface_count;
  field.stats_.clustering_nodes = kept.size();
  report.add("surface nodes", static_cast<double>(surface_count));
  report.add("clustering nodes", static_cast<double>(kept.size()));
  return field;
}

std::vector<SpacingNode> clustering_in_reach(std::span<const SpacingNode> surface_nodes,
                                             std::span<const SpacingNode> clustering, const SizingOptions& options,
                                             StageReport& report) {
  const std::size_t needed = static_cast<std::size_t>(
      std::max(options.interpolation.points, options.interpolation.search_budget));
  if (clustering.empty() || surface_nodes.size() < needed) return {clustering.begin(), clustering.end()};
  Box3 box;
  double largest = 0.0;
  for (const SpacingNode& n : surface_nodes) {
    box.add(n.position);
    largest = std::max(largest, n.spacing);
  }
  for (const SpacingNode& c : clustering) largest = std::max(largest, c.spacing);
  if (options.max_spacing > 0.0) largest = std::min(largest, options.max_spacing);
  const double diagonal = box.diagonal();
  std::vector<SpacingNode> kept;
  std::size_t dropped = 0;
  const SpacingNode* first = nullptr;
  double first_distance = 0.0;
  for (const SpacingNode& c : clustering) {
    const Vec3& p = c.position;
    const double dx = std::max({box.lo.x - p.x, 0.0, p.x - box.hi.x});
    const double dy = std::max({box.lo.y - p.y, 0.0, p.y - box.hi.y});
    const double dz = std::max({box.lo.z - p.z, 0.0, p.z - box.hi.z});
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    // Out of reach: farther from every point of the box than all surface nodes (so never among
    // the nodes an interpolation there uses, with a lattice cell to spare), and its growth cap
    // s + g d above every spacing the field can take there.
    const bool beyond_interpolation = distance > 2.0 * diagonal;
    const bool beyond_growth = options.clustering_growth > 0.0 && c.spacing + options.clustering_growth * distance > largest;
    if (beyond_interpolation && beyond_growth) {
      if (dropped++ == 0) {
        first = &c;
        first_distance = distance;
      }
      continue;
    }
    kept.push_back(c);
  }
  if (dropped > 0) {
    report.add("clustering nodes dropped", static_cast<double>(dropped));
    const std::string note = fmt::format(
        "size: {} clustering node(s) dropped: their influence cannot reach the domain (first: at ({:.6g}, {:.6g}, "
        "{:.6g}), spacing {:.3g}, {:.6g} from the surface's box, beyond twice its diagonal {:.6g} and where growth "
        "has brought it above the largest spacing {:.3g})",
        dropped, first->position.x, first->position.y, first->position.z, first->spacing, first_distance, diagonal,
        largest);
    report.note(note);
    spdlog::warn("{}", note);
  }
  return kept;
}

SizingField SizingField::from_nodes(std::vector<SpacingNode> nodes, std::span<const RefinementRegion> regions,
                                    const SizingOptions& options, StageReport& report,
                                    std::span<const SpacingNode> clustering) {
  const Box3 domain = bounds_of(nodes);
  for (const SpacingNode& c : clustering) {
    check_positive(c.spacing, "clustering node spacing");
    nodes.push_back(c);
  }
  return make(std::move(nodes), clustering, regions, domain, options, report);
}

SizingField SizingField::make(std::vector<SpacingNode> nodes, std::span<const SpacingNode> growth_sources,
                              std::span<const RefinementRegion> regions, const Box3& domain,
                              const SizingOptions& options, StageReport& report) {
  require_option(options.min_spacing >= 0.0, "sizing", "min_spacing", options.min_spacing, "[0, max_spacing]");
  require_option(options.max_spacing >= 0.0 && (options.max_spacing == 0.0 || options.min_spacing <= options.max_spacing),
                 "sizing", "max_spacing", options.max_spacing, "0 (none) or [min_spacing, inf)");
  require_option(options.coarse_interval >= 0.0 && std::isfinite(options.coarse_interval), "sizing", "coarse_interval",
                 options.coarse_interval, "[0, inf)");
  require_option(options.max_lattice_points >= 8, "sizing", "max_lattice_points",
                 static_cast<double>(options.max_lattice_points), "[8, inf)");
  require_option(options.clustering_growth >= 0.0 && options.clustering_growth <= 10.0, "sizing", "clustering_growth",
                 options.clustering_growth, "[0, 10]");
  const double growth = options.clustering_growth;
  for (const RefinementRegion& r : regions) {
    check_positive(r.spacing, "refinement region spacing");
    if (r.shape == RefinementRegion::Shape::Sphere) check_positive(r.radius, "refinement sphere radius");
  }
  require_option(options.lattice_search_budget >= 16 && options.lattice_search_budget <= (1 << 30), "sizing",
                 "lattice_search_budget", options.lattice_search_budget, "[16, 2^30]");
  require_option(options.uniform_ratio >= 1.0, "sizing", "uniform_ratio", options.uniform_ratio, "[1, inf)");
  require_option(options.cluster_half_cells >= 1 && options.cluster_half_cells <= 32, "sizing", "cluster_half_cells",
                 options.cluster_half_cells, "[1, 32]");
  const auto start = std::chrono::steady_clock::now();
  const double median = median_spacing(nodes);
  const InversePowerInterpolator interpolator(std::move(nodes), options.interpolation);

  SizingField field;
  field.regions_.assign(regions.begin(), regions.end());
  field.min_clamp_ = options.min_spacing;
  field.max_clamp_ = options.max_spacing;

  const LatticeLayout layout =
      global_lattice_layout(interpolator.bounds(), options.coarse_interval, median, options.max_lattice_points);
  if (layout.enlarged && options.coarse_interval > 0.0)
    report.note(fmt::format("size: coarse interval enlarged to {:.6g} m to keep the lattice under {} points; "
                            "spacing features smaller than that are smoothed",
                            std::max(layout.intervals.x, std::max(layout.intervals.y, layout.intervals.z)),
                            options.max_lattice_points));
  field.lattice_ = SpacingLattice(layout.origin, layout.counts, layout.intervals);
  // The largest spacing the field can take: beyond the distance where a node's growth cap
  // exceeds it, the node's lattices would change nothing (lattice_layout.hpp, "Reach").
  double largest = interpolator.max_spacing();
  if (options.max_spacing > 0.0) largest = std::min(largest, options.max_spacing);
  field.clusters_ = ClusterLattices(growth_sources, layout, static_cast<std::size_t>(options.cluster_half_cells),
                                    growth, largest);

  // The coarse pass: the global lattice, then the clustering nodes' lattices.
  SizingStats& stats = field.stats_;
  PointRule global_rule;
  global_rule.search_budget = static_cast<std::size_t>(options.lattice_search_budget);
  global_rule.nearest_only = growth_sources.empty() && regions.empty() &&
                             interpolator.max_spacing() <= options.uniform_ratio * interpolator.min_spacing();
  stats.uniform_shortcut = global_rule.nearest_only;
  PointRule cluster_rule;
  cluster_rule.search_budget = static_cast<std::size_t>(options.interpolation.search_budget);
  const double total = static_cast<double>(field.lattice_.size() + field.clusters_.points());
  double done = 0.0;
  auto progress_over = [&](std::size_t points) {
    const double from = done;
    done += static_cast<double>(points);
    return [&report, from, points, total](double fraction) {
      report.report_progress((from + fraction * static_cast<double>(points)) / total);
    };
  };
  std::optional<GrowthCap> cap;
  if (growth > 0.0 && !growth_sources.empty()) cap.emplace(growth_sources, growth);
  GrowthCap* const cap_or_null = cap ? &*cap : nullptr;
  fill_lattice(field.lattice_, interpolator, global_rule, cap_or_null, stats, stats.global_searches,
               progress_over(field.lattice_.size()));
  for (std::size_t l = 0; l < field.clusters_.level_count(); ++l) {
    SpacingLattice& level = field.clusters_.level(l);
    fill_lattice(level, interpolator, cluster_rule, cap_or_null, stats, stats.cluster_searches,
                 progress_over(level.size()));
  }
  spdlog::debug("size: selection searches: global lattice {} ({} steps, {} out of budget), clustering lattices {} "
                "({} steps, {} out of budget)",
                stats.global_searches.searches, stats.global_searches.steps, stats.global_searches.exhausted,
                stats.cluster_searches.searches, stats.cluster_searches.steps, stats.cluster_searches.exhausted);
  stats.growth_terms = cap ? cap->terms() : 0;
  // The bounds over the domain (the spacing nodes' box without the clustering nodes): a
  // clustering node far outside it (its own lattice holds its spacing at its position) must not
  // set the smallest spacing, from which the seed stage takes its interrogation interval.
  double minimum = HUGE_VAL, maximum = 0.0;
  const Box3 everywhere{{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, {HUGE_VAL, HUGE_VAL, HUGE_VAL}};
  const Box3& within = domain.empty() ? everywhere : domain;  // a field of clustering nodes alone
  add_bounds_within(field.lattice_, within, minimum, maximum);
  for (std::size_t l = 0; l < field.clusters_.level_count(); ++l)
    add_bounds_within(field.clusters_.level(l), within, minimum, maximum);
  for (const RefinementRegion& r : regions)
    if (r.touches(within)) minimum = std::min(minimum, r.spacing);
  field.minimum_ = field.clamp(minimum);
  field.maximum_ = field.clamp(maximum);

  stats.lattice_points = field.lattice_.size();
  stats.lattice_counts = layout.counts;
  stats.lattice_intervals = layout.intervals;
  stats.coarse_interval = field.lattice_.interval();
  stats.cluster_lattices = field.clusters_.level_count();
  stats.cluster_lattice_points = field.clusters_.points();
  stats.coarse_pass_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.add("spacing nodes", static_cast<double>(interpolator.size()));
  report.add("coarse interval", stats.coarse_interval);
  report.add("lattice points", static_cast<double>(stats.lattice_points));
  report.add("cluster lattice points", static_cast<double>(stats.cluster_lattice_points));
  report.add("interpolation fallbacks", static_cast<double>(stats.fallbacks));
  report.add("interpolation coplanar", static_cast<double>(stats.coplanar));
  report.add("growth terms", static_cast<double>(stats.growth_terms));
  report.add("spacing min", field.minimum_);
  report.add("spacing max", field.maximum_);
  report.add("coarse pass seconds", stats.coarse_pass_seconds);
  const std::size_t evaluated = stats.lattice_points + stats.cluster_lattice_points;
  if (stats.uniform_shortcut)
    report.note(fmt::format("size: node spacings within a factor {:.3g} and no clustering nodes or regions: the "
                            "{} global lattice points used the {} nearest nodes without the enclosing selection",
                            interpolator.max_spacing() / interpolator.min_spacing(), stats.lattice_points,
                            options.interpolation.points));
  if (stats.fallbacks > stats.nearest_only)
    report.note(fmt::format("size: {} of {} lattice points found no enclosing spacing nodes within the search "
                            "budget and used the {} nearest",
                            stats.fallbacks - stats.nearest_only, evaluated, options.interpolation.points));
  return field;
}

}  // namespace tetfront
