// run_front: the driver of the stage (see front.hpp for the algorithm). It checks the options,
// runs the front until its queue is empty (or its work budget is spent), hands the remaining
// faces to closure, assembles the mesh and fills the stage report:
//   tets, faces_tried, candidates_per_tet, rejected_wrong_side, rejected_node_inside,
//   rejected_intersection, rejected_quality, deferrals, parked_faces, gap_regenerations,
//   regeneration_tets_removed, largest_regeneration, steiner_points, steiner_fan_tets,
//   star_fans_rejected, grown_fans_rejected,
//   closure_seconds (gap closure alone), front_stopped_at_budget (1 when the ordinary front
//   spent FrontOptions::front_work_factor's budget), unclosed_regions,
//   interior_nodes_used, interior_nodes_dropped, tets_per_second, bytes_per_tet,
//   mean_radius_ratio, min_radius_ratio, tets_below_0.3 (quality before repair), seconds.
#include "front/front.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/assert.hpp"
#include "core/error.hpp"
#include "front/detail/advance.hpp"
#include "front/detail/assemble.hpp"
#include "front/detail/closure.hpp"
#include "front/detail/shape.hpp"

namespace tetfront {

namespace {

void check_options(const FrontOptions& o) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw InternalError(fmt::format("front: option out of range: {}", what));
  };
  require(o.search_radius_factor >= 0.5 && o.search_radius_factor <= 10.0, "search_radius_factor in [0.5, 10]");
  require(o.search_radius_growths >= 0 && o.search_radius_growths <= 6, "search_radius_growths in [0, 6]");
  require(o.max_candidates_checked >= 1 && o.max_candidates_checked <= 4096, "max_candidates_checked in [1, 4096]");
  require(o.defer_gamma >= 0.0 && o.defer_gamma <= 1.0, "defer_gamma in [0, 1]");
  require(o.max_deferrals >= 0 && o.max_deferrals <= 50, "max_deferrals in [0, 50]");
  require(o.gap_regeneration_attempts >= 0 && o.gap_regeneration_attempts <= 20, "gap_regeneration_attempts in [0, 20]");
  require(o.cavity_growth_factor > 1.0 && o.cavity_growth_factor <= 4.0, "cavity_growth_factor in (1, 4]");
  require(o.steiner_attempts >= 0 && o.steiner_attempts <= 30, "steiner_attempts in [0, 30]");
  require(o.max_cavity_radius_factor >= 1.0 && o.max_cavity_radius_factor <= 64.0, "max_cavity_radius_factor in [1, 64]");
  require(o.regeneration_budget >= 0.0 && o.regeneration_budget <= 10.0, "regeneration_budget in [0, 10]");
  require(o.closure_work_factor >= 0.0 && o.closure_work_factor <= 100.0, "closure_work_factor in [0, 100]");
  require(o.front_work_factor >= 1.0 && o.front_work_factor <= 1000.0, "front_work_factor in [1, 1000]");
}

// How often a long front says where it is at the default log level.
constexpr std::chrono::seconds kHeartbeat{10};

// The ordinary front: take faces from the queue until it is empty, or until its work budget
// is spent (expected_tets > 0: the first call; closure's re-advances pass 0 and are bounded by
// closure's own budget), when every face left is parked and the front marked out of work.
void advance_queue(front_detail::FrontState& s, front_detail::Advancer& advancer, const StageReport& report,
                   std::size_t expected_tets) {
  const FrontOptions& o = s.options;
  front_detail::FrontCounters& c = s.counters;
  auto last_heartbeat = std::chrono::steady_clock::now();
  const auto per_tet = [&] {
    return static_cast<double>(c.candidates_examined) / static_cast<double>(std::max<std::size_t>(1, s.tets.size()));
  };
  std::size_t pops = 0;
  Index face;
  while (s.pop(face)) {
    if ((++pops & 0xff) == 0) {
      const std::size_t limit =
          expected_tets == 0
              ? std::numeric_limits<std::size_t>::max()
              : std::max(o.front_min_work, static_cast<std::size_t>(o.front_work_factor *
                                                                    static_cast<double>(std::max(expected_tets, s.tets.size()))));
      if (c.candidates_examined > limit) {
        spdlog::warn("front: stopped after giving {} candidates the exact checks ({:.0f} per tet made), past its "
                     "budget of {} ({:g} per expected tet, at least {}): its faces are too stretched or too thin "
                     "to fill (in a coastal deck: a smaller domain.vertical_scale); the faces left are reported "
                     "as unclosed",
                     c.candidates_examined, per_tet(), limit, o.front_work_factor, o.front_min_work);
        c.front_out_of_work = true;
        s.park(face);
        while (s.pop(face)) s.park(face);
        return;
      }
      // Also in closure's re-advances, which can run long between closure's own progress lines.
      const auto now = std::chrono::steady_clock::now();
      if (now - last_heartbeat >= kHeartbeat) {
        last_heartbeat = now;
        spdlog::info("front: {} tets, {} faces on the front, {} candidates checked ({:.1f} per tet)", s.tets.size(),
                     s.live_faces(), c.candidates_examined, per_tet());
      }
    }
    const front_detail::Choice choice = advancer.best_candidate(face);
    const int deferrals = s.face(face).deferrals;
    const bool last_chance = deferrals >= o.max_deferrals;
    // The quality asked for halves with each deferral: the front around the face has moved,
    // and what is left there is what it will get.
    const double required = std::ldexp(o.defer_gamma, -deferrals);
    if (choice.node != kNoIndex && (choice.gamma >= required || last_chance)) {
      const TriangleIds v = s.face(face).v;
      s.insert_tet({v[0], v[2], v[1], choice.node}, s.face(face).label);
      if ((s.tets.size() & 0x3fff) == 0 && expected_tets > 0)
        report.report_progress(std::min(0.99, static_cast<double>(s.tets.size()) / expected_tets));
      continue;
    }
    if (!last_chance) {
      if (choice.node != kNoIndex) ++s.counters.rejected_quality;
      ++s.counters.deferrals;
      s.defer(face);
      continue;
    }
    s.park(face);
  }
}

}  // namespace

FrontResult run_front(const SurfaceMesh& surface, const std::vector<Vec3>& interior_nodes, const SpacingFn& spacing,
                      const FrontOptions& options, StageReport& report) {
  check_options(options);
  const auto start = std::chrono::steady_clock::now();
  report.stage = "front";
  FrontResult result;

  front_detail::FrontState state(surface, interior_nodes, spacing, options);
  front_detail::Advancer advancer(state);
  const std::size_t expected_tets = 6 * interior_nodes.size() + surface.size();
  advance_queue(state, advancer, report, expected_tets);
  TETFRONT_PARANOID_ASSERT("front", (state.check_invariants(), true), "");
  const std::size_t peak_bytes_main = state.memory_bytes();
  front_detail::Closer closer(state, advancer, [&] { advance_queue(state, advancer, report, 0); });
  const auto closure_start = std::chrono::steady_clock::now();
  closer.close_all(result.unclosed);
  TETFRONT_PARANOID_ASSERT("front", (state.check_invariants(), true), "");
  // Every face left on the front belongs to a region reported unclosed.
  TETFRONT_ASSERT("front", !result.unclosed.empty() || state.live_faces() == 0,
                  fmt::format("{} faces left on the front and no region reported unclosed", state.live_faces()));
  const double closure_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - closure_start).count();
  const std::size_t peak_bytes = std::max(peak_bytes_main, state.memory_bytes());

  front_detail::AssembledMesh assembled = front_detail::assemble_mesh(state, surface);
  result.mesh = std::move(assembled.mesh);
  result.steiner_points = assembled.steiner_points;
  result.gap_regenerations = state.counters.regenerations;
  result.status = result.unclosed.empty() ? FrontStatus::Closed : FrontStatus::Unclosed;

  // Quality straight out of the front.
  double sum = 0.0, lowest = result.mesh.tets.empty() ? 0.0 : 1.0;
  std::size_t poor = 0;
  for (Index t = 0; t < result.mesh.tets.size(); ++t) {
    const auto c = result.mesh.corners(t);
    const double rho = front_detail::radius_ratio_fast(c[0], c[1], c[2], c[3]);
    sum += rho;
    lowest = std::min(lowest, rho);
    poor += rho < 0.3;
  }
  const std::size_t tets = result.mesh.tets.size();
  result.mean_radius_ratio = tets ? sum / static_cast<double>(tets) : 0.0;
  result.min_radius_ratio = lowest;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const front_detail::FrontCounters& c = state.counters;
  report.add("tets", static_cast<double>(tets));
  report.add("faces_tried", static_cast<double>(c.faces_tried));
  report.add("candidates_per_tet", tets ? static_cast<double>(c.candidates_examined) / tets : 0.0);
  report.add("rejected_wrong_side", static_cast<double>(c.rejected_wrong_side));
  report.add("rejected_node_inside", static_cast<double>(c.rejected_node_inside));
  report.add("rejected_intersection", static_cast<double>(c.rejected_intersection));
  report.add("rejected_quality", static_cast<double>(c.rejected_quality));
  report.add("deferrals", static_cast<double>(c.deferrals));
  report.add("parked_faces", static_cast<double>(c.parked));
  report.add("gap_regenerations", static_cast<double>(c.regenerations));
  report.add("regeneration_tets_removed", static_cast<double>(c.regeneration_tets_removed));
  report.add("largest_regeneration", static_cast<double>(c.largest_regeneration));
  report.add("steiner_points", static_cast<double>(result.steiner_points));
  report.add("steiner_fan_tets", static_cast<double>(c.steiner_fan_tets));
  report.add("star_fans_rejected", static_cast<double>(c.star_fans_rejected));
  report.add("grown_fans_rejected", static_cast<double>(c.grown_fans_rejected));
  report.add("closure_seconds", closure_seconds);
  report.add("front_stopped_at_budget", c.front_out_of_work ? 1.0 : 0.0);
  report.add("unclosed_regions", static_cast<double>(result.unclosed.size()));
  report.add("interior_nodes_used", static_cast<double>(assembled.interior_nodes_used));
  report.add("interior_nodes_dropped", static_cast<double>(interior_nodes.size() - assembled.interior_nodes_used));
  report.add("tets_per_second", seconds > 0.0 ? static_cast<double>(tets) / seconds : 0.0);
  report.add("bytes_per_tet", tets ? static_cast<double>(peak_bytes) / tets : 0.0);
  report.add("mean_radius_ratio", result.mean_radius_ratio);
  report.add("min_radius_ratio", result.min_radius_ratio);
  report.add("tets_below_0.3", static_cast<double>(poor));
  report.add("seconds", seconds);
  if (c.steiner_points > 0)
    report.note(fmt::format("{} Steiner point(s) inserted to close gaps ({} fan tets)", c.steiner_points,
                            c.steiner_fan_tets));
  for (const UnclosedRegion& r : result.unclosed)
    report.note(fmt::format("unclosed region: {} faces left around ({:.6g}, {:.6g}, {:.6g}), radius {:.6g}",
                            r.faces_left, r.centre.x, r.centre.y, r.centre.z, r.radius));
  report.report_progress(1.0);
  return result;
}

}  // namespace tetfront
