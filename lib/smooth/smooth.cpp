#include "smooth/smooth.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "geom/tet_measures.hpp"
#include "repair/repair.hpp"

namespace tetfront::smooth {

double geometric_mean_radius_ratio(const TetMesh& mesh) {
  double log_sum = 0.0;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const auto c = mesh.corners(t);
    const double rho = tet_radius_ratio(c[0], c[1], c[2], c[3]);
    if (!(rho > 0.0)) return 0.0;
    log_sum += std::log(rho);
  }
  return mesh.tets.empty() ? 0.0 : std::exp(log_sum / static_cast<double>(mesh.tets.size()));
}

namespace {

// Which vertices pass `pass` visits: Improver::smooth_pass's threshold (above 1: every free
// vertex). The first kFullPasses passes visit every free vertex, which lifts the mean; later ones
// only the vertices of the tets below smooth.flip_below_quality, where moves and flips still
// gain. On the corpus the later full passes moved about a third of the vertices each for a
// gain in the geometric mean of 0.002 and 0.0007 (sphere), at the cost of a whole pass each.
constexpr int kFullPasses = 2;
double pass_bar(const deck::SmoothOptions& options, int pass) {
  return pass < kFullPasses || !(options.flip_below_quality > 0.0) ? 2.0 : options.flip_below_quality;
}

}  // namespace

TetMesh smooth_mesh(TetMesh mesh, const deck::SmoothOptions& options, const deck::RepairOptions& repair_options,
                    SmoothReport& report, const std::function<void(double)>& progress,
                    const std::optional<SkewOptions>& skew) {
  repair::Improver improver(std::move(mesh), repair_options.target_quality);
  double measure = improver.geometric_mean_rho();
  report.geometric_mean_rho_before = measure;
  const repair::MoveRule rule =
      options.method == deck::SmoothMethod::Laplacian ? repair::MoveRule::Laplacian : repair::MoveRule::Optimize;
  deck::RepairOptions one_round = repair_options;
  one_round.max_rounds = 1;
  for (int pass = 0; pass < options.iterations; ++pass) {
    SmoothPass record;
    auto clock = std::chrono::steady_clock::now();
    auto lap = [&clock] {
      const auto now = std::chrono::steady_clock::now();
      const double seconds = std::chrono::duration<double>(now - clock).count();
      clock = now;
      return seconds;
    };
    record.vertices_moved = improver.smooth_pass(rule, pass_bar(options, pass)).vertex_moves;
    record.move_seconds = lap();
    if (options.flip_below_quality > 0.0) record.repair.operations += improver.flip_pass(options.flip_below_quality);
    record.flip_seconds = lap();
    if (repair_options.enabled) repair::repair_rounds(improver, one_round, record.repair);
    record.repair_seconds = lap();
    record.geometric_mean_rho = improver.geometric_mean_rho();
    record.worst_quality = improver.worst().first;
    const double gain = record.geometric_mean_rho - measure;
    measure = record.geometric_mean_rho;
    report.passes.push_back(record);
    if (progress) progress(static_cast<double>(pass + 1) / options.iterations);
    if (record.vertices_moved == 0 || gain < options.tolerance * measure) break;
  }
  if (skew) {
    const double floor = std::min(repair_options.target_quality, std::max(improver.worst().first, skew->min_quality));
    report.skew = improver.skew_pass(skew->vertical_scale, skew->bound, floor);
  }
  return std::move(improver).finish();
}

}  // namespace tetfront::smooth
