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
