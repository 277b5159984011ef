// front_bench: the advancing front alone (run_front), its speed, memory and quality, against
// the number of tets.
//
// Input: a closed surface (the corpus sphere, 12 180 facets, edges 0.05, or an icosphere) and
// the interior nodes of seed_interior with a uniform spacing; only run_front is timed. Each
// row runs in a forked child, so that its peak resident memory (getrusage of the child, the
// whole process: surface, nodes, front, output mesh) is its own.
//
// Usage:
//   front_bench                      the corpus sphere at 0.05 (the decks/sphere.yaml case),
//                                    icospheres of 5120 and 20480 facets (9e4, 7e5 tets),
//                                    the corpus sphere at 0.025 (1.6e6 tets)
//   front_bench sphere <spacing>     one row: the corpus sphere, interior spacing <spacing>
//   front_bench ico <level> [spacing] one row: icosphere of 4^level x 20 facets, spacing
//                                    (default: its edge length)
//   front_bench ... --once           the row in this process, no fork (for perf / callgrind)
// Prints one plain text row per case to stdout; tets/cpu is tets per CPU second of run_front
// (steadier than wall time on a shared machine).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "front/front.hpp"
#include "seed/seed_interior.hpp"
#include "sizing/sizing_field.hpp"
#include "test_surfaces.hpp"

using namespace tetfront;

namespace {

struct Case {
  std::string surface;  // "sphere" or "ico"
  int level = 0;
  double spacing = 0.0;
};

// CPU time of this process: steadier than wall time on a shared machine.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double signed_volume(const SurfaceMesh& s) {
  double v = 0.0;
  for (const TriangleIds& t : s.triangles) v += dot(s.points[t[0]], cross(s.points[t[1]], s.points[t[2]]));
  return v / 6.0;
}

void run_case(const Case& c) {
  SurfaceMesh surface = c.surface == "sphere" ? test::read_corpus_stl("sphere") : test::icosphere(1.0, c.level);
  if (signed_volume(surface) < 0.0)
    for (TriangleIds& t : surface.triangles) std::swap(t[1], t[2]);
  const double spacing = c.spacing > 0.0 ? c.spacing : 1.05 / std::ldexp(1.0, c.level);
  const SizingField field = SizingField::uniform(spacing);
  StageReport seed_report;
  SeedOptions seed_options;
  seed_options.random_seed = 1;
  const std::vector<Vec3> nodes = seed_interior(surface, field, seed_options, seed_report).nodes;

  StageReport report;
  const SpacingFn spacing_fn = [&field](const Vec3& p) { return field.spacing_at(p); };
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const FrontResult result = run_front(surface, nodes, spacing_fn, FrontOptions{}, report);
  const double cpu = cpu_seconds() - cpu_start;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double tets = static_cast<double>(result.mesh.tets.size());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peak_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;
  std::printf("%-6s %2d %7.4f %8zu %9.0f %8.3f %8.3f %9.0f %8.1f %8.1f %7.4f %8.0f %6.0f %5.0f %6.2f %s\n", c.surface.c_str(),
              c.level, spacing, surface.size(), tets, seconds, cpu, tets / cpu, report.figure("bytes_per_tet"),
              peak_bytes / tets, result.mean_radius_ratio, report.figure("tets_below_0.3"),
              report.figure("gap_regenerations"), report.figure("steiner_points"),
              report.figure("candidates_per_tet"), result.status == FrontStatus::Closed ? "closed" : "UNCLOSED");
  std::fflush(stdout);
}

void run_forked(const Case& c) {
  std::fflush(stdout);  // the child must not inherit unwritten output
  const pid_t child = fork();
  if (child == 0) {
    run_case(c);
    std::_Exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool once = false;
  for (auto it = args.begin(); it != args.end();)
    if (*it == "--once") {
      once = true;
      it = args.erase(it);
    } else {
      ++it;
    }
  std::printf("%-6s %2s %7s %8s %9s %8s %8s %9s %8s %8s %7s %8s %6s %5s %6s\n", "surf", "lv", "spacing", "facets", "tets",
              "front_s", "cpu_s", "tets/cpu", "B/tet", "rss_B/t", "mean_rho", "rho<0.3", "regen", "stein", "cand/t");
  std::vector<Case> cases;
  if (args.empty()) {
    cases.push_back({"sphere", 0, 0.05});
    cases.push_back({"ico", 4, 0.0});
    cases.push_back({"ico", 5, 0.0});
    cases.push_back({"sphere", 0, 0.025});
  } else if (args[0] == "sphere" && args.size() >= 2) {
    cases.push_back({"sphere", 0, std::atof(args[1].c_str())});
  } else if (args[0] == "ico" && args.size() >= 2) {
    cases.push_back({"ico", std::atoi(args[1].c_str()), args.size() >= 3 ? std::atof(args[2].c_str()) : 0.0});
  } else {
    std::fprintf(stderr, "usage: front_bench [sphere <spacing> | ico <level> [spacing]] [--once]\n");
    return 2;
  }
  for (const Case& c : cases) {
    if (once) run_case(c);
    else run_forked(c);
  }
  return 0;
}
