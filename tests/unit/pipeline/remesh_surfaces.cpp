// domain.remesh through the order stage: the tank given as 96 slivers comes out at the deck's
// spacing, closer to the true cylinder than its facets; with `within`, only the facets in the
// box change.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "deck/deck.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stages.hpp"
#include "surface/stats.hpp"

using namespace tetfront;

namespace {

OrderedSurface ordered_tank(const std::string& remesh_block) {
  const auto dir = std::filesystem::temp_directory_path() / "tetfront_test_remesh";
  std::filesystem::create_directories(dir);
  const auto deck_file = dir / "tank.yaml";
  std::ofstream(deck_file) << "tetfront: 1\ndomain:\n  surfaces:\n    - {file: " TETFRONT_SOURCE_DIR
                              "/decks/data/tank.stl, tag: wall}\n"
                           << remesh_block << "sizing: {default: 0.1}\n";
  const deck::Deck deck = deck::load_deck(deck_file);
  StageReport surface_report, order_report;
  const stages::DomainSurface domain = stages::surface_stage(stages::domain_inputs(deck), stages::meshing_space(deck, 1.0), surface_report);
  return stages::order_stage(stages::domain_inputs(deck), domain.surface, stages::meshing_space(deck, 1.0), order_report);
}

}  // namespace

TEST_CASE("order stage with domain.remesh: the tank on its smooth geometry", "[pipeline]") {
  const OrderedSurface given = ordered_tank("");
  const OrderedSurface remeshed = ordered_tank("  remesh: {feature_angle: 30}\n");
  CHECK(given.mesh.size() == 96);
  CHECK(remeshed.mesh.size() > 3000);
  const double cylinder = M_PI * 1.5;  // radius 1, height 1.5
  // The facets lose 1.1 % of the volume; the remeshed surface, on the Bezier patches, < 0.3 %.
  CHECK(std::abs(enclosed_volume(given) - cylinder) > 0.01 * cylinder);
  CHECK(std::abs(enclosed_volume(remeshed) - cylinder) < 0.003 * cylinder);
  // Side nodes on the round cylinder within a small fraction of the spacing; caps stay flat.
  for (const Vec3& p : remeshed.mesh.points) {
    const double r = std::hypot(p.x, p.y);
    if (p.z > 1e-9 && p.z < 1.5 - 1e-9) CHECK(std::abs(r - 1.0) < 0.01);
    CHECK(r < 1.0 + 0.01);
    CHECK((p.z >= -1e-12 && p.z <= 1.5 + 1e-12));
  }
}

TEST_CASE("order stage with domain.remesh.within: only the facets in the box change", "[pipeline]") {
  const OrderedSurface given = ordered_tank("");
  // The box holds the centroids of the top cap's facets only (z = 1.5).
  const OrderedSurface local = ordered_tank("  remesh: {within: [[-2, -2, 1.4], [2, 2, 1.6]]}\n");
  std::set<std::array<double, 9>> given_facets, local_facets;
  auto corners = [](const SurfaceMesh& m, Index t) {
    const auto c = m.corners(t);
    return std::array<double, 9>{c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z};
  };
  for (Index t = 0; t < given.mesh.size(); ++t) given_facets.insert(corners(given.mesh, t));
  std::size_t kept = 0, top = 0;
  for (Index t = 0; t < local.mesh.size(); ++t) {
    const auto c = local.mesh.corners(t);
    if (given_facets.count(corners(local.mesh, t))) ++kept;
    else {
      ++top;
      for (const Vec3& p : c) CHECK(p.z == Approx(1.5).margin(1e-12));  // new facets only on the top cap
    }
  }
  CHECK(kept == 96 - 24);  // the sides and the bottom cap, bit for bit
  CHECK(top > 24);
}
