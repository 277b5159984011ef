// seed_bench: seeding time and peak memory against the number of interior nodes.
//
// The domain is a unit sphere (icosphere, 20 480 facets, edge ~0.033); the spacing is uniform
// and decreases from row to row so that the node count grows from ~1e4 to ~1e6. Each row runs
// in a forked child so that its peak resident memory (getrusage of the child) is its own.
// A second table times SizingField::build (the coarse pass) on the same surface.
//
// Usage: seed_bench [max_nodes]   (default 1e6). Prints plain text tables to stdout.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "seed/seed_interior.hpp"
#include "sizing/sizing_field.hpp"
#include "test_surfaces.hpp"

using namespace tetfront;

namespace {

void seed_row(const SurfaceMesh& sphere, double spacing) {
  StageReport report;
  const auto start = std::chrono::steady_clock::now();
  const SeedResult r = seed_interior(sphere, SizingField::uniform(spacing), {}, report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%9.5f %12zu %12zu %9.2f %9.2f %9.2f %9.3f %9.3f %9.3f %9.3f", spacing, r.interrogation_points,
              r.nodes.size(), report.figure("inside test seconds"), report.figure("sweep seconds"),
              report.figure("statistics seconds"), seconds, seconds / (static_cast<double>(r.nodes.size()) / 1e5),
              r.ratio.median, r.ratio.min);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const double max_nodes = argc > 1 ? std::atof(argv[1]) : 1e6;
  const SurfaceMesh sphere = test::icosphere(1.0, 5);
  std::printf("seed: unit sphere, %zu facets, uniform spacing\n", sphere.size());
  std::printf("%9s %12s %12s %9s %9s %9s %9s %9s %9s %9s %9s\n", "spacing", "grid_pts", "nodes", "inside_s",
              "sweep_s", "stats_s", "total_s", "s/1e5nd", "nn_med", "nn_min", "peak_MB");
  // Nodes ~ 3.4e3 (0.1 / s)^3 in the unit sphere (measured): choose s for 1e4 .. max_nodes.
  for (double target = 1e4; target <= max_nodes * 1.001; target *= std::sqrt(10.0)) {
    const double spacing = 0.1 * std::cbrt(3.4e3 / target);
    std::fflush(stdout);  // the child must not inherit unwritten output
    const pid_t child = fork();
    if (child == 0) {
      seed_row(sphere, spacing);
      std::_Exit(0);
    }
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    std::printf(" %9.1f\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  }

  std::printf("\nsize: SizingField::build on icospheres (facet-size field, automatic coarse interval)\n");
  std::printf("%8s %10s %12s %10s %10s\n", "facets", "nodes", "lattice_pts", "fallbacks", "seconds");
  for (int level = 3; level <= 5; ++level) {
    const SurfaceMesh s = test::icosphere(1.0, level);
    StageReport report;
    const SizingField field = SizingField::build(s, {}, {}, {}, report);
    std::printf("%8zu %10zu %12zu %10zu %10.3f\n", s.size(), s.points.size(), field.stats().lattice_points,
                field.stats().fallbacks, field.stats().coarse_pass_seconds);
  }
  return 0;
}
