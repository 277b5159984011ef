#include <catch2/catch.hpp>
#include <iostream>
#include "remesh_support.hpp"
using namespace tetfront;
using namespace tetfront::remesh_test;
TEST_CASE("debug graded", "[.debug]") {
  const SurfaceMesh in = icosphere_320();
  const auto spacing = [](const Vec3& p) { return 0.05 + 0.15 * std::abs(p.x); };
  for (int it = 1; it <= 10; ++it) for (int fr : {0, 5}) {
    RemeshOptions o; o.iterations = it; o.final_rounds = fr;
    RemeshReport report;
    const SurfaceMesh out = remesh_surface(in, spacing, o, std::nullopt, report);
    std::cout << it << " " << fr << " facets " << out.size() << " pairs " << find_intersecting_pairs(out).size()
              << " splits " << report.splits << " coll " << report.collapses << " flips " << report.flips
              << " rej " << report.rejected_splits << "/" << report.rejected_collapses << "/" << report.rejected_flips << "/" << report.rejected_moves
              << " minang " << report.min_angle_deg << std::endl;
  }
}
