// refine_bench [N]: times refine::divide on the Kuhn mesh of an N^3 box (6 N^3 tets; N = 55
// gives about 1M): one level with every tet flagged, then one level inside a ball (closure
// around it). Not a test: a figure for notes.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "box_mesh.hpp"
#include "refine/divide.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void run(const char* name, const tetfront::TetMesh& mesh, const tetfront::refine::TargetDepth& target) {
  using namespace tetfront;
  refine::DivideReport report;
  const auto start = std::chrono::steady_clock::now();
  const TetMesh out = refine::divide(mesh, target, refine::DivideOptions{}, report);
  const double elapsed = seconds_since(start);
  std::printf("%-14s %zu -> %zu tets, %zu -> %zu points, %zu -> %zu boundary faces in %.3f s (%.1f M output tets/s)\n",
              name, report.tets_before, report.tets_after, report.points_before, report.points_after,
              report.boundary_before, report.boundary_after, elapsed, 1e-6 * static_cast<double>(out.tets.size()) / elapsed);
  for (const auto& s : report.steps)
    std::printf("  step: flagged %zu regular %zu upgraded %zu halves %zu quarters %zu centroidal %zu -> %zu tets\n",
                s.flagged, s.regular, s.upgraded, s.halves, s.quarters, s.centroidal, s.tets_after);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tetfront;
  const int n = argc > 1 ? std::atoi(argv[1]) : 55;
  const auto start = std::chrono::steady_clock::now();
  const TetMesh mesh = test::box_mesh(n);
  std::printf("box mesh n=%d: %zu tets, %zu points (built in %.2f s)\n", n, mesh.tets.size(), mesh.points.size(),
              seconds_since(start));
  run("all flagged:", mesh, [](const refine::LeafView&) { return 1; });
  const double half = 0.5 * n;
  run("ball, depth 2:", mesh, [half](const refine::LeafView& leaf) {
    const Vec3 c = 0.25 * ((leaf.corners[0] + leaf.corners[1]) + (leaf.corners[2] + leaf.corners[3]));
    const Vec3 d = c - Vec3{half, half, half};
    return dot(d, d) < 0.1 * half * half ? 2 : 0;
  });
  return 0;
}
