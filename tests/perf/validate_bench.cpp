// validate_bench [N]: times the validator on the Kuhn mesh of an N^3 box (6 N^3 tets; N = 55
// gives about 1M), with and without the pairwise overlap test. Not a test: a figure for notes.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "box_mesh.hpp"
#include "quality/validate.hpp"

int main(int argc, char** argv) {
  using namespace tetfront;
  const int n = argc > 1 ? std::atoi(argv[1]) : 55;
  const auto start = std::chrono::steady_clock::now();
  const TetMesh mesh = test::box_mesh(n);
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SurfaceMesh surface = boundary_surface(mesh);
  std::printf("box mesh n=%d: %zu tets, %zu points (built in %.2f s)\n", n, mesh.tets.size(), mesh.points.size(), build);
  for (bool overlaps : {false, true}) {
    ValidateOptions options;
    options.check_overlaps = overlaps;
    const ValidationReport r = validate_mesh(mesh, &surface, options);
    std::printf("  %-24s %s in %.2f s (%zu overlap pairs tested)\n", overlaps ? "all checks:" : "without overlap test:",
                r.valid() ? "valid" : "INVALID", r.seconds, r.overlap_pairs_tested);
  }
  return 0;
}
