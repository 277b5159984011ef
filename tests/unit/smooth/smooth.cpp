#include <catch2/catch.hpp>

#include "../repair/perturbed_box.hpp"
#include "quality/quality_stats.hpp"
#include "quality/validate.hpp"
#include "smooth/smooth.hpp"

using namespace tetfront;

using test::require_same_boundary;
using test::require_valid;

TEST_CASE("smooth_mesh: both methods raise the geometric mean, keep the boundary and stay valid", "[smooth]") {
  const TetMesh input = test::perturbed_box_mesh(6, 0.4, 5);
  const SurfaceMesh surface = boundary_surface(input);
  const double before = smooth::geometric_mean_radius_ratio(input);
  for (deck::SmoothMethod method : {deck::SmoothMethod::Optimize, deck::SmoothMethod::Laplacian}) {
    deck::SmoothOptions options;
    options.method = method;
    smooth::SmoothReport report;
    const TetMesh output = smooth::smooth_mesh(input, options, deck::RepairOptions{}, report);
    require_valid(output, surface);
    require_same_boundary(output, input);
    const double after = smooth::geometric_mean_radius_ratio(output);
    INFO("method " << static_cast<int>(method) << ": geometric mean rho " << before << " -> " << after << " in "
                   << report.passes.size() << " passes");
    CHECK(report.geometric_mean_rho_before == Approx(before));
    REQUIRE_FALSE(report.passes.empty());
    CHECK(report.passes.back().geometric_mean_rho == Approx(after));
    CHECK(after > before + 0.02);
    CHECK(report.passes.size() <= static_cast<std::size_t>(options.iterations));
  }
}

TEST_CASE("smooth_mesh: iterations bound the passes; the Kuhn box is a fixed point", "[smooth]") {
  const TetMesh box = test::box_mesh(4);
  deck::SmoothOptions options;
  smooth::SmoothReport report;
  const TetMesh output = smooth::smooth_mesh(box, options, deck::RepairOptions{}, report);
  CHECK(output.points == box.points);
  CHECK(output.tets == box.tets);

  const TetMesh input = test::perturbed_box_mesh(5, 0.4, 9);
  options.iterations = 1;
  options.tolerance = 0.0;
  smooth::SmoothReport one;
  smooth::smooth_mesh(input, options, deck::RepairOptions{}, one);
  CHECK(one.passes.size() == 1);
}

TEST_CASE("smooth_mesh: passes after the second visit only the vertices of the tets below flip_below_quality",
          "[smooth]") {
  const TetMesh input = test::perturbed_box_mesh(6, 0.4, 5);
  deck::SmoothOptions options;
  options.tolerance = 0.0;  // only the schedule ends the passes
  // A bar no tet is below after two passes: the third pass has no vertex to visit, moves
  // nothing, and ends the smoothing.
  options.flip_below_quality = 0.05;
  smooth::SmoothReport low;
  smooth::smooth_mesh(input, options, deck::RepairOptions{}, low);
  REQUIRE(low.passes.size() == 3);
  CHECK(low.passes[1].worst_quality > options.flip_below_quality);
  CHECK(low.passes[0].vertices_moved > 0);
  CHECK(low.passes[2].vertices_moved == 0);

  // Flips off (0): every pass visits every free vertex, and the third still moves some.
  options.flip_below_quality = 0.0;
  smooth::SmoothReport all;
  smooth::smooth_mesh(input, options, deck::RepairOptions{}, all);
  REQUIRE(all.passes.size() >= 3);
  CHECK(all.passes[2].vertices_moved > 0);
}
