#include "quality/quality_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/tet_measures.hpp"

namespace tetfront {

std::vector<double> radius_ratios(const TetMesh& mesh) {
  std::vector<double> rho(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(static_cast<Index>(t));
    rho[t] = tet_radius_ratio(c[0], c[1], c[2], c[3]);
  }
  return rho;
}

QualityStats compute_quality(const TetMesh& mesh, const QualityOptions& options) {
  QualityStats stats;
  stats.options = options;
  stats.tet_count = mesh.tets.size();
  stats.point_count = mesh.points.size();
  stats.histogram.assign(static_cast<std::size_t>(std::max(1, options.histogram_bins)), 0);
  if (mesh.tets.empty()) return stats;

  const double sliver_lo = options.sliver_min_dihedral_deg;
  const double sliver_hi = 180.0 - options.sliver_min_dihedral_deg;
  std::vector<double> rho(mesh.tets.size());
  double rho_sum = 0.0, log_rho_sum = 0.0, edge_sum = 0.0;
  bool any_flat = false;
  stats.rho_min = std::numeric_limits<double>::infinity();
  stats.dihedral_min_deg = 180.0;
  stats.dihedral_max_deg = 0.0;
  stats.edge_min = std::numeric_limits<double>::infinity();
  stats.edge_max = 0.0;
  const std::size_t bins = stats.histogram.size();

  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(static_cast<Index>(t));
    const TetMeasures m = measure_tet(c[0], c[1], c[2], c[3]);
    rho[t] = m.radius_ratio;
    rho_sum += m.radius_ratio;
    if (m.radius_ratio > 0.0) {
      log_rho_sum += std::log(m.radius_ratio);
    } else {
      any_flat = true;
    }
    if (m.radius_ratio < stats.rho_min) {
      stats.rho_min = m.radius_ratio;
      stats.worst_tet = t;
    }
    stats.volume += m.volume;
    if (m.radius_ratio < options.poor_radius_ratio) ++stats.poor_count;
    bool sliver = false;
    for (double angle : m.dihedral_deg) {
      stats.dihedral_min_deg = std::min(stats.dihedral_min_deg, angle);
      stats.dihedral_max_deg = std::max(stats.dihedral_max_deg, angle);
      sliver = sliver || angle < sliver_lo || angle > sliver_hi;
    }
    if (sliver) ++stats.sliver_count;
    for (double length : m.edge_length) {
      stats.edge_min = std::min(stats.edge_min, length);
      stats.edge_max = std::max(stats.edge_max, length);
      edge_sum += length;
    }
    const double clamped = std::clamp(m.radius_ratio, 0.0, 1.0);
    const auto bin = std::min(bins - 1, static_cast<std::size_t>(clamped * static_cast<double>(bins)));
    ++stats.histogram[bin];
  }
  const double n = static_cast<double>(mesh.tets.size());
  stats.rho_mean = rho_sum / n;
  stats.rho_geometric_mean = any_flat ? 0.0 : std::exp(log_rho_sum / n);
  stats.edge_mean = edge_sum / (6.0 * n);
  // 1st percentile: the value below which 1% of the tets lie (nearest-rank definition).
  const auto rank = static_cast<std::size_t>(std::ceil(0.01 * n)) - 1;
  std::nth_element(rho.begin(), rho.begin() + static_cast<std::ptrdiff_t>(rank), rho.end());
  stats.rho_p1 = rho[rank];
  return stats;
}

}  // namespace tetfront
