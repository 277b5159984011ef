// build_coastal_surface: the lifted plan is a closed, manifold, outward surface (checked by the
// surface module's own checks and ordering, which would flip any facet built inward), its
// enclosed volume is the plan area times the water depth, and the walls are layered at the
// spacing in the stretched space.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "coastal/build_coastal.hpp"
#include "surface/check.hpp"
#include "surface/orient.hpp"

namespace {

using namespace tetfront;
using tetfront::plan::Vec2;

// A flat grid of `depth` over [0, 100]^2 (cells of 10 centred from 5 to 95: box [5, 95]^2).
coastal::Bathymetry flat_grid(double elevation) {
  coastal::Bathymetry grid;
  grid.x0 = -5.0;
  grid.y0 = -5.0;
  grid.dx = grid.dy = 10.0;
  grid.nx = grid.ny = 12;
  grid.z.assign(grid.nx * grid.ny, elevation);
  grid.source = "flat";
  return grid;
}

// The unit square [0, 100]^2 as two CCW triangles with one loop; tags 1 (land), 2 (open) on
// the south side.
plan::PlanMesh square_plan() {
  plan::PlanMesh plan;
  plan.points = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  plan.triangles = {{0, 1, 2}, {0, 2, 3}};
  plan.triangle_region = {0, 0};
  plan::BoundaryLoop loop;
  loop.nodes = {0, 1, 2, 3};
  loop.segment_tags = {2, 1, 1, 1};
  plan.loops.push_back(loop);
  plan.tag_names = {{1, "land"}, {2, "open_sea"}};
  return plan;
}

// [0, 90]^2 with the island [30, 60]^2: 8 nodes, 8 triangles; the hole loop runs clockwise.
plan::PlanMesh square_with_island() {
  plan::PlanMesh plan;
  plan.points = {{0, 0}, {90, 0}, {90, 90}, {0, 90}, {30, 30}, {60, 30}, {60, 60}, {30, 60}};
  plan.triangles = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  plan.triangle_region.assign(8, 0);
  plan::BoundaryLoop outer;
  outer.nodes = {0, 1, 2, 3};
  outer.segment_tags = {1, 1, 1, 1};
  plan::BoundaryLoop hole;
  hole.nodes = {4, 7, 6, 5};
  hole.segment_tags = {3, 3, 3, 3};
  hole.outer = false;
  hole.ring = 1;
  plan.loops = {outer, hole};
  plan.tag_names = {{1, "land"}, {3, "island"}};
  return plan;
}

double figure(const StageReport& report, const std::string& name) {
  for (const auto& [key, value] : report.figures)
    if (key == name) return value;
  return std::numeric_limits<double>::quiet_NaN();
}

// Closed, manifold, no crossing; ordering flips nothing when every facet was built outward.
OrderedSurface checked(const SurfaceMesh& surface) {
  check_surface(surface);
  OrderedSurface ordered = order_surface(surface);
  CHECK(ordered.facets_flipped == 0);
  REQUIRE(ordered.shells.size() == 1);
  return ordered;
}

}  // namespace

TEST_CASE("build_coastal_surface: a square sea of constant depth", "[coastal]") {
  coastal::CoastalSurfaceOptions options;
  options.free_surface = 1.0;
  options.min_depth = 2.0;
  StageReport report;
  const coastal::SpacingAt spacing = [](const Vec3&) { return 4.0; };
  const SurfaceMesh surface = build_coastal_surface(square_plan(), flat_grid(-19.0), spacing, options, report);
  const OrderedSurface ordered = checked(surface);
  CHECK(enclosed_volume(ordered) == Approx(100.0 * 100.0 * 20.0).epsilon(1e-12));
  // 20 m of wall at spacing 4: 5 layers on every column.
  CHECK(figure(report, "wall_layers_min") == 5);
  CHECK(figure(report, "wall_layers_max") == 5);
  CHECK(figure(report, "seabed_nodes_without_data") == 0);
  // Tags: top, bottom, then the walls by name; the south wall alone is open sea.
  CHECK(surface.tag_names.at(1) == "free_surface");
  CHECK(surface.tag_names.at(2) == "seabed");
  CHECK(surface.tag_names.at(3) == "land");
  CHECK(surface.tag_names.at(4) == "open_sea");
  std::size_t open = 0, top = 0;
  for (Index t = 0; t < surface.size(); ++t) {
    const auto c = surface.corners(t);
    if (surface.tags[t] == 4) {
      ++open;
      for (const Vec3& p : c) CHECK(p.y == 0.0);
    }
    if (surface.tags[t] == 1) {
      ++top;
      for (const Vec3& p : c) CHECK(p.z == 1.0);
    }
  }
  CHECK(open == 10);  // two columns of 5 layers: 10 triangles
  CHECK(top == 2);
}

TEST_CASE("build_coastal_surface: the vertical scale sizes the wall layers", "[coastal]") {
  coastal::CoastalSurfaceOptions options;
  options.vertical_scale = 4.0;
  StageReport report;
  // The spacing is asked in the stretched space; 10 m of water is 40 there: 10 layers of 4.
  const coastal::SpacingAt spacing = [](const Vec3&) { return 4.0; };
  const SurfaceMesh surface = build_coastal_surface(square_plan(), flat_grid(-10.0), spacing, options, report);
  checked(surface);
  CHECK(figure(report, "wall_layers_max") == 10);
}

TEST_CASE("build_coastal_surface: an island, a shallow shore raised to min_depth, and no data", "[coastal]") {
  coastal::Bathymetry grid = flat_grid(-10.0);
  // The west columns of cells are 0.5 m deep (shallower than min_depth) and the east ones have
  // no data: both take min_depth.
  for (std::size_t j = 0; j < grid.ny; ++j) {
    grid.z[j * grid.nx + 0] = -0.5;
    grid.z[j * grid.nx + 1] = -0.5;
    for (std::size_t i = 9; i < grid.nx; ++i) grid.z[j * grid.nx + i] = std::numeric_limits<double>::quiet_NaN();
  }
  coastal::CoastalSurfaceOptions options;
  options.min_depth = 1.0;
  StageReport report;
  // Walls of different heights and a spacing that varies along x: columns of different layer
  // counts have to be zipped together.
  const coastal::SpacingAt spacing = [](const Vec3& p) { return 1.0 + p.x / 30.0; };
  const SurfaceMesh surface = build_coastal_surface(square_with_island(), grid, spacing, options, report);
  const OrderedSurface ordered = checked(surface);
  CHECK(figure(report, "seabed_nodes_raised_to_min_depth") == 2);  // x = 0
  CHECK(figure(report, "seabed_nodes_without_data") == 2);         // x = 90
  CHECK(figure(report, "wall_layers_min") == 1);
  CHECK(figure(report, "wall_layers_max") == 5);  // the island's west side: 10 / (1 + 30 / 30)
  // The volume of the lifted triangles, summed independently of the surface: each prism of a
  // plan triangle with corner depths h0, h1, h2 holds area x (h0 + h1 + h2) / 3.
  const plan::PlanMesh plan = square_with_island();
  double expected = 0.0;
  for (const auto& t : plan.triangles) {
    const Vec2 a = plan.points[t[0]], b = plan.points[t[1]], c = plan.points[t[2]];
    const double area = 0.5 * plan::cross(b - a, c - a);
    double depth = 0.0;
    for (Index v : t) depth += coastal::water_depth(grid, plan.points[v].x, plan.points[v].y, 0.0, 1.0);
    expected += area * depth / 3.0;
  }
  CHECK(enclosed_volume(ordered) == Approx(expected).epsilon(1e-12));
  CHECK(surface.tag_names.at(4) == "island");
}
