// build_coastal_surface: the lifted plan is a closed, manifold, outward surface (checked by the
// surface module's own checks and ordering, which would flip any facet built inward), its
// enclosed volume is the plan area times the water depth, and the walls are layered at the
// spacing in the stretched space.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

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
  // no data (centres x >= 65, so x = 90 lies 3.5 cells from the last valid one, beyond the
  // data-edge reach of 2): both take min_depth.
  for (std::size_t j = 0; j < grid.ny; ++j) {
    grid.z[j * grid.nx + 0] = -0.5;
    grid.z[j * grid.nx + 1] = -0.5;
    for (std::size_t i = 7; i < grid.nx; ++i) grid.z[j * grid.nx + i] = std::numeric_limits<double>::quiet_NaN();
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
  CHECK(figure(report, "seabed_nodes_at_data_edge") == 0);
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
    for (Index v : t) depth += coastal::seabed_depth(grid, plan.points[v].x, plan.points[v].y, 0.0, 1.0);
    expected += area * depth / 3.0;
  }
  CHECK(enclosed_volume(ordered) == Approx(expected).epsilon(1e-12));
  CHECK(surface.tag_names.at(4) == "island");
}

namespace {

// Smallest angle of a triangle in degrees (test's own, from the law of cosines).
double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  const auto opposite = [](double x, double y, double z) { return std::acos((y * y + z * z - x * x) / (2.0 * y * z)); };
  return std::min({opposite(la, lb, lc), opposite(lb, lc, la), opposite(lc, la, lb)}) * 180.0 / 3.14159265358979323846;
}

// The best smallest angle over every ladder triangulation of the strip between columns a and
// b (points top to bottom), by brute force over all monotone paths.
double best_ladder(const std::vector<Vec3>& a, const std::vector<Vec3>& b, std::size_t i = 0, std::size_t j = 0) {
  if (i + 1 == a.size() && j + 1 == b.size()) return 180.0;
  double best = -1.0;
  if (i + 1 < a.size()) best = std::max(best, std::min(smallest_angle_deg(a[i], a[i + 1], b[j]), best_ladder(a, b, i + 1, j)));
  if (j + 1 < b.size()) best = std::max(best, std::min(smallest_angle_deg(a[i], b[j + 1], b[j]), best_ladder(a, b, i, j + 1)));
  return best;
}

// The points of the column at plan position (x, y), top to bottom.
std::vector<Vec3> column_at(const SurfaceMesh& surface, double x, double y, double scale) {
  std::vector<Vec3> column;
  for (const Vec3& p : surface.points)
    if (p.x == x && p.y == y) column.push_back({p.x, p.y, p.z * scale});
  std::sort(column.begin(), column.end(), [](const Vec3& p, const Vec3& q) { return p.z > q.z; });
  return column;
}

}  // namespace

TEST_CASE("build_coastal_surface: walls zipped by the ladder with the largest smallest angle", "[coastal]") {
  // The seabed falls from 2 m at x = 0 to 9 m at x = 100: in the meshing space (x 8) the south
  // wall is one strip between a column 16 high at spacing 8 (2 layers) and one 72 high at
  // spacing 18 (4 layers), 15 ladders to choose from.
  coastal::Bathymetry grid = flat_grid(0.0);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) grid.z[j * grid.nx + i] = -(2.0 + 7.0 * grid.centre(i, j).x / 100.0);
  coastal::CoastalSurfaceOptions options;
  options.min_depth = 1.0;
  options.vertical_scale = 8.0;
  options.max_wall_slope = 0.0;  // the seabed as sampled: a steep strip in the meshing space
  StageReport report;
  const coastal::SpacingAt spacing = [](const Vec3& p) { return 8.0 + 0.1 * p.x; };
  const SurfaceMesh surface = build_coastal_surface(square_plan(), grid, spacing, options, report);
  checked(surface);
  const std::vector<Vec3> west = column_at(surface, 0.0, 0.0, 8.0), east = column_at(surface, 100.0, 0.0, 8.0);
  REQUIRE(west.size() == 3);
  REQUIRE(east.size() == 5);
  double strip = 180.0;
  for (Index t = 0; t < surface.size(); ++t) {
    if (surface.tags[t] != 4) continue;  // the open (south) wall: that one strip
    const auto c = surface.corners(t);
    strip = std::min(strip, smallest_angle_deg({c[0].x, c[0].y, 8 * c[0].z}, {c[1].x, c[1].y, 8 * c[1].z},
                                               {c[2].x, c[2].y, 8 * c[2].z}));
  }
  CHECK(strip == Approx(best_ladder(west, east)).epsilon(1e-9));
  CHECK(figure(report, "wall min angle deg") <= strip + 1e-9);
}

TEST_CASE("build_coastal_surface: the wall slope limit raises the boundary nodes, the bed is lifted around them", "[coastal]") {
  // A 10 x 10 plan grid of nodes over [0, 90]^2 (spacing 10), the seabed falling steeply
  // eastwards: 1 m at x = 0 to 19 m at x = 90, a slope of 0.2, 1.6 in the meshing space (x 8).
  plan::PlanMesh plan;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) plan.points.push_back({10.0 * i, 10.0 * j});
  const auto id = [](int i, int j) { return static_cast<Index>(j * 10 + i); };
  for (int j = 0; j < 9; ++j)
    for (int i = 0; i < 9; ++i) {
      plan.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      plan.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  plan.triangle_region.assign(plan.triangles.size(), 0);
  plan::BoundaryLoop loop;
  for (int i = 0; i < 9; ++i) loop.nodes.push_back(id(i, 0));
  for (int j = 0; j < 9; ++j) loop.nodes.push_back(id(9, j));
  for (int i = 9; i > 0; --i) loop.nodes.push_back(id(i, 9));
  for (int j = 9; j > 0; --j) loop.nodes.push_back(id(0, j));
  loop.segment_tags.assign(loop.nodes.size(), 1);
  plan.loops.push_back(loop);
  plan.tag_names = {{1, "land"}};
  coastal::Bathymetry grid = flat_grid(0.0);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 0; i < grid.nx; ++i) grid.z[j * grid.nx + i] = -(1.0 + 0.2 * grid.centre(i, j).x);
  const coastal::SpacingAt spacing = [](const Vec3&) { return 10.0; };
  coastal::CoastalSurfaceOptions options;
  options.min_depth = 1.0;
  options.vertical_scale = 8.0;

  options.max_wall_slope = 0.0;
  StageReport off_report;
  const SurfaceMesh off = build_coastal_surface(plan, grid, spacing, options, off_report);
  options.max_wall_slope = 1.0;
  StageReport on_report;
  const SurfaceMesh on = build_coastal_surface(plan, grid, spacing, options, on_report);
  checked(on);

  const std::size_t n = plan.points.size();
  std::vector<bool> boundary(n, false);
  for (Index v : loop.nodes) boundary[v] = true;
  std::size_t raised = 0, lifted = 0;
  std::vector<Index> feet;
  double largest = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    const double before = off.points[n + v].z, after = on.points[n + v].z;
    CHECK(after >= before);  // only raised
    if (boundary[v] && after > before) ++raised, feet.push_back(static_cast<Index>(v)), largest = std::max(largest, after - before);
  }
  // Around the raised feet the bed is lifted too, falling at bed_raise_slope (2) in the meshing
  // space: within reach of a foot by at most its raise less 2 / 8 per unit distance, beyond it not.
  const double taper = options.bed_raise_slope / options.vertical_scale;
  for (std::size_t v = 0; v < n; ++v) {
    if (boundary[v]) continue;
    double bound = 0.0;
    for (const Index f : feet) {
      const double d = std::hypot(plan.points[v].x - plan.points[f].x, plan.points[v].y - plan.points[f].y);
      bound = std::max(bound, on.points[n + f].z - off.points[n + f].z - taper * d);
    }
    const double lift = on.points[n + v].z - off.points[n + v].z;
    CHECK(lift <= bound + 1e-12);
    if (bound == 0.0) CHECK(lift == 0.0);
    lifted += lift > 0.0;
  }
  CHECK(lifted > 0);
  CHECK(largest > 1.0);
  CHECK(raised > 0);
  CHECK(figure(on_report, "wall_nodes_raised_by_slope_limit") <= static_cast<double>(raised));
  CHECK(figure(on_report, "wall_largest_raise") == Approx(largest));
  // Along the loop the bottom edges now rise at most 1 in the meshing space.
  for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
    const Index a = loop.nodes[k], b = loop.nodes[(k + 1) % loop.nodes.size()];
    const double run = std::hypot(plan.points[a].x - plan.points[b].x, plan.points[a].y - plan.points[b].y);
    CHECK(8.0 * std::fabs(on.points[n + a].z - on.points[n + b].z) <= run * (1.0 + 1e-12));
  }
  // The walls: better than without, and >= 25 deg. Without the limit they were under 25 deg
  // (24.3) until the columns aligned a node with a shorter neighbour's foot (the steep-foot
  // test below): a foot of slope 1.6 over a 1.6-layer drop takes one layer below the node.
  CHECK(figure(on_report, "wall min angle deg") > figure(off_report, "wall min angle deg"));
  CHECK(figure(on_report, "wall min angle deg") >= 25.0);
  CHECK(figure(off_report, "wall min angle deg") >= 25.0);
}

TEST_CASE("build_coastal_surface: a node just outside the data takes the nearest cell's depth", "[coastal]") {
  // No data at the centres x >= 85: the nodes at x = 90 lie 1.5 cells from the last valid ones
  // (x = 75), as an open boundary at a grid's edge does, and keep the sea's 10 m instead of
  // dropping to min_depth (a 1 m wall one element from 10 m of water).
  coastal::Bathymetry grid = flat_grid(-10.0);
  for (std::size_t j = 0; j < grid.ny; ++j)
    for (std::size_t i = 9; i < grid.nx; ++i) grid.z[j * grid.nx + i] = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(grid.elevation_at(90.0, 50.0)));
  CHECK(grid.elevation_near(90.0, 50.0, 2) == -10.0);
  CHECK(std::isnan(grid.elevation_near(200.0, 50.0, 2)));
  CHECK(coastal::seabed_depth(grid, 90.0, 50.0, 0.0, 1.0) == 10.0);
  CHECK(coastal::water_depth(grid, 90.0, 50.0, 0.0, 1.0) == 1.0);  // the sizing keeps the shore's rule
  coastal::CoastalSurfaceOptions options;
  options.min_depth = 1.0;
  StageReport report;
  const coastal::SpacingAt spacing = [](const Vec3&) { return 5.0; };
  const SurfaceMesh surface = build_coastal_surface(square_with_island(), grid, spacing, options, report);
  checked(surface);
  CHECK(figure(report, "seabed_nodes_at_data_edge") == 2);
  CHECK(figure(report, "seabed_nodes_without_data") == 0);
  for (const Vec3& p : surface.points)
    if (p.x == 90.0 && p.z < 0.0) CHECK(p.z >= -10.0);
  std::size_t at_sea_depth = 0;
  for (const Vec3& p : surface.points) at_sea_depth += (p.x == 90.0 && p.z == -10.0) ? 1 : 0;
  CHECK(at_sea_depth == 2);
}

namespace {

// The square [0, 240]^2 (two triangles, one loop, every side land) over a seabed that falls
// eastwards from 37.5 m at x = 240 to 67.5 m at x = 0: in the meshing space (x 8) the south
// and north walls are strips between a column 540 high and one 300 high 240 apart, a foot
// sloping at exactly the slope limit of 1. At spacing 150 the tall column gets 4 equal layers
// of 135 and the short one 2 of 150: the tall column's node at 270 lies 30 above the short
// one's foot (300) and the next 105 below it, the coarse-layer 45-degree foot (Oslofjord).
struct SteepFoot {
  plan::PlanMesh plan;
  coastal::Bathymetry grid;
};

SteepFoot steep_foot() {
  SteepFoot case_;
  case_.plan.points = {{0, 0}, {240, 0}, {240, 240}, {0, 240}};
  case_.plan.triangles = {{0, 1, 2}, {0, 2, 3}};
  case_.plan.triangle_region = {0, 0};
  plan::BoundaryLoop loop;
  loop.nodes = {0, 1, 2, 3};
  loop.segment_tags = {1, 1, 1, 1};
  case_.plan.loops.push_back(loop);
  case_.plan.tag_names = {{1, "land"}};
  case_.grid.x0 = case_.grid.y0 = -20.0;  // centres -20 .. 260: the plan inside, bilinear exact
  case_.grid.dx = case_.grid.dy = 20.0;
  case_.grid.nx = case_.grid.ny = 15;
  for (std::size_t j = 0; j < case_.grid.ny; ++j)
    for (std::size_t i = 0; i < case_.grid.nx; ++i) case_.grid.z.push_back(-(67.5 - case_.grid.centre(i, j).x / 8.0));
  case_.grid.source = "steep foot";
  return case_;
}

}  // namespace

TEST_CASE("build_coastal_surface: a coarse-layered column aligns a node with its shorter neighbour's foot", "[coastal]") {
  const SteepFoot steep = steep_foot();
  coastal::CoastalSurfaceOptions options;
  options.min_depth = 1.0;
  options.vertical_scale = 8.0;
  StageReport report;
  const coastal::SpacingAt spacing = [](const Vec3&) { return 150.0; };
  const SurfaceMesh surface = build_coastal_surface(steep.plan, steep.grid, spacing, options, report);
  checked(surface);
  const std::vector<Vec3> tall = column_at(surface, 0.0, 0.0, 8.0), short_ = column_at(surface, 240.0, 0.0, 8.0);
  REQUIRE(tall.back().z == Approx(-540.0));
  REQUIRE(short_.back().z == Approx(-300.0));
  // Equal layers leave 21.4 deg at the short column's foot, whatever the ladder.
  CHECK(best_ladder({{0, 0, 0}, {0, 0, -135}, {0, 0, -270}, {0, 0, -405}, {0, 0, -540}},
                    {{240, 0, 0}, {240, 0, -150}, {240, 0, -300}}) < 22.0);
  // The tall column has a node at the short one's foot, the drop below it one layer: a right
  // triangle 240 x 240 there, and every wall triangle >= 30 deg.
  CHECK(std::any_of(tall.begin(), tall.end(), [&](const Vec3& p) { return p.z == short_.back().z; }));
  CHECK(tall[tall.size() - 2].z == short_.back().z);
  CHECK(figure(report, "wall min angle deg") >= 30.0);
  CHECK(figure(report, "wall_strips_under_25_deg") == 0);
  CHECK(figure(report, "wall_columns_relayered") >= 1);
  CHECK(report.notes.empty());
}

TEST_CASE("build_coastal_surface: a wall strip no layering can make good is named in the report", "[coastal]") {
  // The square with its south-east corner cut by a segment 1.41 long: the strip there, between
  // two columns 80 high in the meshing space of one layer each (the spacing), has a triangle of
  // at most atan(1.41 / 80) ~ 1 deg, whatever the ladder (a segment far shorter than the
  // layers); the other strips, 99 and 100 long, are near squares.
  plan::PlanMesh plan;
  plan.points = {{0, 0}, {99, 0}, {100, 1}, {100, 100}, {0, 100}};
  plan.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  plan.triangle_region = {0, 0, 0};
  plan::BoundaryLoop loop;
  loop.nodes = {0, 1, 2, 3, 4};
  loop.segment_tags = {1, 1, 1, 1, 1};
  plan.loops.push_back(loop);
  plan.tag_names = {{1, "land"}};
  coastal::CoastalSurfaceOptions options;
  options.vertical_scale = 8.0;
  StageReport report;
  const coastal::SpacingAt spacing = [](const Vec3&) { return 80.0; };
  const SurfaceMesh surface = build_coastal_surface(plan, flat_grid(-10.0), spacing, options, report);
  checked(surface);
  CHECK(figure(report, "wall min angle deg") < 2.0);
  CHECK(figure(report, "wall_layers_max") == 1);
  CHECK(figure(report, "wall_strips_under_25_deg") == 1);
  REQUIRE(report.notes.size() == 1);
  CHECK(report.notes[0].find("wall strip from (99, 0) to (100, 1)") != std::string::npos);
}
