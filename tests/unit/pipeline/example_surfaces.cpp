// The multi-piece STL deck: seven files, six open patches and a closed block, weld into one
// outer shell and one cavity with the analytic volume, every facet keeping its file's tag.
// Shape decks: the surface stage meshes `shapes:` at the deck's sizing field (clustering nodes,
// a shape's own spacing as a bound) with every node on the exact surface.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "deck/deck.hpp"
#include "core/error.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stages.hpp"

using namespace tetfront;

TEST_CASE("deck flume: patches in several files weld into one shell with a cavity", "[pipeline]") {
  const deck::Deck deck = deck::load_deck(TETFRONT_SOURCE_DIR "/decks/flume.yaml");
  StageReport surface_report, order_report;
  const stages::DomainSurface domain = stages::surface_stage(stages::domain_inputs(deck), stages::meshing_space(deck, 1.0), surface_report);
  const OrderedSurface ordered = stages::order_stage(stages::domain_inputs(deck), domain.surface, stages::meshing_space(deck, 1.0), order_report);
  REQUIRE(ordered.shells.size() == 2);
  CHECK(ordered.shells[0].kind == ShellKind::Outer);
  CHECK(ordered.shells[1].kind == ShellKind::Inner);
  // 10 x 4 x 2 m less the 1 m^3 block; lattice coordinates, so exact up to rounding.
  CHECK(enclosed_volume(ordered) == Approx(79.0).epsilon(1e-12));
  std::map<std::string, std::size_t> facets;
  for (Tag tag : ordered.mesh.tags) ++facets[tag_name(ordered.mesh.tag_names, tag)];
  const std::map<std::string, std::size_t> expected{{"bed", 1280},     {"free_surface", 1280}, {"wall", 1280},
                                                    {"inflow", 256},   {"outflow", 256},       {"obstacle", 192}};
  CHECK(facets == expected);
}

namespace {

deck::Deck shapes_deck(const std::string& name, const std::string& body) {
  const auto dir = std::filesystem::temp_directory_path() / "tetfront_test_shapes";
  std::filesystem::create_directories(dir);
  const auto deck_file = dir / (name + ".yaml");
  std::ofstream(deck_file) << "tetfront: 1\n" << body;
  return deck::load_deck(deck_file);
}

// Mean length of the edges whose midpoint is within (near) / beyond (!near) `radius` of c.
double mean_edge(const SurfaceMesh& m, const Vec3& c, double radius, bool near) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const TriangleIds& f : m.triangles)
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = m.points[f[i]], b = m.points[f[(i + 1) % 3]];
      if ((distance(0.5 * (a + b), c) < radius) != near) continue;
      sum += distance(a, b);
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

TEST_CASE("shapes deck: the sphere follows a clustering node, nodes on the exact sphere", "[pipeline][shapes]") {
  const deck::Deck deck = shapes_deck("clustered", R"(domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 1.0}, tag: wall}
sizing:
  default: 0.2
  growth: 1.3
  clustering:
    - {at: [1.0, 0.0, 0.0], spacing: 0.05}
)");
  StageReport report;
  const stages::DomainSurface domain = stages::surface_stage(stages::domain_inputs(deck), stages::meshing_space(deck, 1.0), report);
  const SurfaceMesh& m = domain.surface;
  for (const Vec3& p : m.points) REQUIRE(std::abs(norm(p) - 1.0) <= 1e-12);
  const double near = mean_edge(m, {1, 0, 0}, 0.15, true), far = mean_edge(m, {1, 0, 0}, 1.2, false);
  INFO("mean edge near the node " << near << ", far from it " << far);
  CHECK(near < 0.09);
  CHECK(far > 0.15);
  CHECK(report.figure("shapes_min_angle_deg", 0.0) >= 25.0);
  CHECK(report.figure("shapes_edges_within_1.5", 0.0) >= 0.95);
  CHECK(report.figure("shapes_max_distance_to_surface", 1.0) <= 1e-12);
  CHECK(report.figure("facets", 0.0) == static_cast<double>(m.size()));
  StageReport order_report;
  const OrderedSurface ordered = stages::order_stage(stages::domain_inputs(deck), m, stages::meshing_space(deck, 1.0), order_report);
  CHECK(ordered.shells.size() == 1);
  CHECK(ordered.facets_flipped == 0);
}

TEST_CASE("shapes deck: own spacings bound the field, also without sizing.default", "[pipeline][shapes]") {
  const std::string shapes = R"(domain:
  shapes:
    - {box: {min: [-1, -1, -1], max: [1, 1, 1]}, tag: walls, spacing: 0.25}
    - {sphere: {center: [0, 0, 0], radius: 0.4}, tag: obstacle, spacing: 0.08}
)";
  for (const std::string& sizing : {std::string("sizing: {default: 0.3}\n"), std::string("")}) {
    INFO("sizing block '" << sizing << "'");
    StageReport report;
    const deck::Deck bounded = shapes_deck("bounded", shapes + sizing);
    const SurfaceMesh m = stages::surface_stage(stages::domain_inputs(bounded), stages::meshing_space(bounded, 1.0), report).surface;
    const double sphere_edge = mean_edge(m, {0, 0, 0}, 0.5, true), box_edge = mean_edge(m, {0, 0, 0}, 0.9, false);
    INFO("mean edge on the sphere " << sphere_edge << ", on the box " << box_edge);
    CHECK(sphere_edge > 0.08 / 1.3);
    CHECK(sphere_edge < 0.08 * 1.3);
    CHECK(box_edge > 0.25 / 1.3);
    CHECK(box_edge < 0.25 * 1.3);
    StageReport order_report;
    const OrderedSurface ordered = stages::order_stage(stages::domain_inputs(deck::Deck{}), m, stages::MeshingSpace{}, order_report);
    CHECK(ordered.shells.size() == 2);
  }
  StageReport report;
  const auto unsized = [&] {
    const deck::Deck deck = shapes_deck("unsized", R"(domain:
  shapes:
    - {sphere: {center: [0, 0, 0], radius: 0.4}, tag: obstacle}
)");
    return stages::surface_stage(stages::domain_inputs(deck), stages::meshing_space(deck, 1.0), report);
  };
  CHECK_THROWS_AS(unsized(), InputError);
}
