// The refine stage's new boundary points on the true geometry (refine/snap.hpp,
// pipeline/boundary_projectors.hpp): a sphere of domain.shapes, the seabed of the example river,
// and a plain triangulated surface, which the pass must leave exactly as the division made it.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "deck/deck.hpp"
#include "io/read_mesh.hpp"
#include "pipeline/boundary_projectors.hpp"
#include "pipeline/coastal_stage.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/run.hpp"
#include "pipeline/seabed_remesh.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/vertical_scale.hpp"
#include "quality/validate.hpp"

using namespace tetfront;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "tetfront_test_refine_geometry" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The front's mesh of `deck` (in the meshing space: the dump is in true coordinates, z / S).
TetMesh front_mesh(const deck::Deck& deck, const std::string& name) {
  const fs::path dir = fresh_dir(name);
  RunOptions options;
  options.output_dir = dir;
  options.dump_stages = true;
  options.until = Stage::Front;
  run_deck(deck, options);
  return stretch_z(read_tet_mesh(dir / "stages/05-front.vtu"), exact_vertical_scale(deck.domain.vertical_scale));
}

struct Refined {
  TetMesh mesh;
  StageReport report;
};

Refined refine_front(const deck::Deck& deck, const TetMesh& front, bool snap) {
  const double scale = exact_vertical_scale(deck.domain.vertical_scale);
  Refined out;
  refine::TargetInputs inputs;
  inputs.vertical_scale = scale;
  const refine::BoundaryProjectors projectors =
      snap ? stages::boundary_projectors(deck, stages::meshing_space(deck, scale), front.boundary_names, nullptr)
           : refine::BoundaryProjectors{};
  out.mesh = stages::refine_stage(deck, front, inputs, out.report, projectors);
  return out;
}

void require_valid(const TetMesh& mesh) {
  const SurfaceMesh boundary = boundary_surface(mesh);
  const ValidationReport report = validate_mesh(mesh, &boundary);
  INFO(report.summary());
  REQUIRE(report.valid());
}

// The new points on faces of tag `tag` only.
std::set<Index> new_points_of_tag_only(const TetMesh& mesh, std::size_t first_new, Tag tag) {
  std::map<Index, std::set<Tag>> tags;
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f)
    for (Index v : mesh.boundary[f]) tags[v].insert(mesh.boundary_tags[f]);
  std::set<Index> points;
  for (const auto& [v, t] : tags)
    if (v >= first_new && t.size() == 1 && *t.begin() == tag) points.insert(v);
  return points;
}

// A deck of one shape of tag `wall` (`shape`: its YAML map), its boundary refined `levels` times.
deck::Deck boundary_refined_deck(const std::string& name, const std::string& shape, double spacing, int levels) {
  return deck::parse_deck("tetfront: 1\nname: " + name + "\nseed: 1\ndomain:\n  shapes:\n    - {" + shape +
                              ", tag: wall}\nsizing:\n  default: " + std::to_string(spacing) +
                              "\nrefine:\n  boundaries: [{tag: wall, levels: " + std::to_string(levels) + "}]\n",
                          fs::path(TETFRONT_SOURCE_DIR) / ("decks/" + name + ".yaml"));
}

std::string figures(const StageReport& report) {
  std::string text;
  for (const auto& [name, value] : report.figures)
    if (name.rfind("snap_", 0) == 0) text += name + "=" + std::to_string(value) + " ";
  return text;
}

}  // namespace

TEST_CASE("refine geometry: a sphere's new boundary points on the sphere", "[pipeline][refine]") {
  const double radius = 1.0;
  for (const int levels : {1, 2}) {
    DYNAMIC_SECTION("levels " << levels) {
      const deck::Deck deck =
          boundary_refined_deck("refined-sphere", "sphere: {center: [0.25, -0.5, 0.125], radius: 1.0}", 0.3, levels);
      const TetMesh front = front_mesh(deck, "sphere" + std::to_string(levels));
      const Refined plain = refine_front(deck, front, false), snapped = refine_front(deck, front, true);
      INFO(figures(snapped.report));
      require_valid(snapped.mesh);
      REQUIRE(snapped.mesh.tets == plain.mesh.tets);
      REQUIRE(snapped.mesh.boundary == plain.mesh.boundary);
      const Vec3 centre{0.25, -0.5, 0.125};
      const std::set<Index> points = new_points_of_tag_only(snapped.mesh, front.points.size(), 1);
      REQUIRE(points.size() > 100);
      double worst_plain = 0.0, worst_snapped = 0.0;
      for (Index v : points) {
        worst_plain = std::max(worst_plain, std::abs(distance(plain.mesh.points[v], centre) - radius));
        worst_snapped = std::max(worst_snapped, std::abs(distance(snapped.mesh.points[v], centre) - radius));
      }
      INFO("largest distance of a new boundary point to the sphere: " << worst_plain << " at midpoints, " << worst_snapped
                                                                      << " snapped");
      CHECK(worst_plain > 1e-3);
      CHECK(worst_snapped <= 8 * std::numeric_limits<double>::epsilon() * radius);
      CHECK(snapped.report.figure("snap_candidates") == static_cast<double>(points.size()));
      CHECK(snapped.report.figure("snap_moved") == static_cast<double>(points.size()));
      CHECK(snapped.report.figure("snap_moved_partly") == 0.0);
      CHECK(snapped.report.figure("snap_left") == 0.0);
      // The volume: closer to the sphere's.
      const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
      const double volume_front = enclosed_volume(boundary_surface(front));
      const double volume_plain = enclosed_volume(boundary_surface(plain.mesh));
      const double volume_snapped = enclosed_volume(boundary_surface(snapped.mesh));
      INFO("volume error: front " << volume_front - exact << ", divided " << volume_plain - exact << ", snapped "
                                  << volume_snapped - exact);
      CHECK(volume_plain == Approx(volume_front).epsilon(1e-12));
      CHECK(std::abs(volume_snapped - exact) < 0.5 * std::abs(volume_plain - exact));
      CHECK(volume_snapped - volume_plain == Approx(snapped.report.figure("snap_volume_change")).epsilon(1e-9));
      WARN("levels " << levels << ": " << figures(snapped.report) << " volume error " << volume_plain - exact << " -> "
                     << volume_snapped - exact);
    }
  }
}

TEST_CASE("refine geometry: a cylinder's new rim points on its rim circles, side points on its side, cap points on "
          "their caps; a box's new edge points on its edges",
          "[pipeline][refine]") {
  // The shapes' creases (a rim between side and cap, a box edge) are inside one tag: the
  // projector places a point there on the crease curve itself (boundary_projectors.hpp).
  const double radius = 0.5, height = 1.0;
  const deck::Deck deck = boundary_refined_deck(
      "refined-cylinder", "cylinder: {base: [0.125, -0.25, 0.0], axis: [0, 0, 1.0], radius: 0.5}", 0.2, 1);
  const TetMesh front = front_mesh(deck, "cylinder");
  const Refined plain = refine_front(deck, front, false), snapped = refine_front(deck, front, true);
  INFO(figures(snapped.report));
  require_valid(snapped.mesh);
  const std::set<Index> points = new_points_of_tag_only(snapped.mesh, front.points.size(), 1);
  REQUIRE(points.size() > 50);
  const auto radial = [](const Vec3& p) { return std::hypot(p.x - 0.125, p.y + 0.25); };
  const double tolerance = 8 * std::numeric_limits<double>::epsilon();
  std::size_t rim = 0, side = 0, cap = 0;
  double worst_rim_before = 0.0;
  for (Index v : points) {
    const Vec3 before = plain.mesh.points[v], after = snapped.mesh.points[v];
    const bool on_cap_plane = before.z == 0.0 || before.z == height;  // a midpoint of two cap points
    const bool on_side = std::abs(radial(before) - radius) < 0.05 * radius;
    if (on_cap_plane && on_side) {  // a midpoint of a rim chord
      ++rim;
      worst_rim_before = std::max(worst_rim_before, radius - radial(before));
      CHECK(after.z == before.z);
      CHECK(std::abs(radial(after) - radius) <= tolerance);
    } else if (on_cap_plane) {
      ++cap;
      CHECK(after.z == before.z);
      CHECK(radial(after) < radius);
    } else {
      ++side;
      CHECK(std::abs(radial(after) - radius) <= tolerance);
      CHECK(after.z > 0.0);
      CHECK(after.z < height);
    }
  }
  INFO(rim << " rim, " << side << " side, " << cap << " cap points");
  CHECK(rim >= 16);
  CHECK(side > 0);
  CHECK(cap > 0);
  CHECK(worst_rim_before > 1e-3);  // the division's midpoints were inside the circle
  WARN("cylinder: " << rim << " rim, " << side << " side, " << cap << " cap points; rim midpoints up to "
                    << worst_rim_before << " inside the circle before");

  // A box: new points on its 12 edges stay exactly on them (two coordinates at the box's bounds).
  const deck::Deck box_deck =
      boundary_refined_deck("refined-box", "box: {min: [-0.5, -0.25, 0.0], max: [0.5, 0.25, 0.5]}", 0.2, 1);
  const TetMesh box_front = front_mesh(box_deck, "box");
  const Refined box = refine_front(box_deck, box_front, true);
  require_valid(box.mesh);
  const Vec3 lo{-0.5, -0.25, 0.0}, hi{0.5, 0.25, 0.5};
  std::size_t edge_points = 0;
  for (Index v : new_points_of_tag_only(box.mesh, box_front.points.size(), 1)) {
    const Vec3 p = box.mesh.points[v];
    int at_bounds = 0;
    for (int a = 0; a < 3; ++a) at_bounds += p[a] == lo[a] || p[a] == hi[a];
    CHECK(at_bounds >= 1);  // on a face of the box, exactly
    edge_points += at_bounds >= 2;
  }
  CHECK(edge_points >= 12);
  WARN("box: " << edge_points << " new points on its edges");
}

TEST_CASE("refine geometry: a plain triangulated surface has no projector; the mesh is the division's, bit for bit",
          "[pipeline][refine]") {
  const deck::Deck deck = deck::load_deck(fs::path(TETFRONT_SOURCE_DIR) / "decks/l-prism.yaml",
                                          {{"refine", "{boundaries: [{tag: wall, levels: 1}]}"}});
  const TetMesh front = front_mesh(deck, "l-prism");
  const stages::MeshingSpace space = stages::meshing_space(deck, 1.0);
  CHECK(stages::boundary_projectors(deck, space, front.boundary_names, nullptr).empty());
  CHECK(stages::boundary_projectors_from_deck(deck, 1.0, front.boundary_names).empty());
  const Refined plain = refine_front(deck, front, false), snapped = refine_front(deck, front, true);
  CHECK(snapped.mesh.points == plain.mesh.points);
  CHECK(snapped.mesh.tets == plain.mesh.tets);
  CHECK(snapped.mesh.boundary == plain.mesh.boundary);
  CHECK(snapped.report.figures == plain.report.figures);  // no snap_ figures either
  CHECK(snapped.report.figure("snap_candidates", -1.0) == -1.0);
}

TEST_CASE("refine geometry: a remeshed surface's new boundary points on its smooth geometry", "[pipeline][refine]") {
  const fs::path dir = fresh_dir("tank");
  const deck::Deck deck = deck::load_deck(fs::path(TETFRONT_SOURCE_DIR) / "decks/tank-remesh.yaml",
                                          {{"refine", "{boundaries: [{tag: wall, levels: 1}]}"}});
  RunOptions options;
  options.output_dir = dir;
  options.dump_stages = true;
  options.until = Stage::Refine;
  const RunResult result = run_deck(deck, options);
  const StageReport& stage = result.stages.back();
  REQUIRE(stage.stage == "refine");
  INFO(figures(stage));
  WARN("tank-remesh: " << figures(stage));
  const TetMesh front = read_tet_mesh(dir / "stages/05-front.vtu");
  const TetMesh refined = read_tet_mesh(dir / "stages/06-refine.vtu");
  require_valid(refined);
  CHECK(stage.figure("snap_candidates") > 100);
  CHECK(stage.figure("snap_moved") >= 0.9 * stage.figure("snap_candidates") - stage.figure("snap_left_no_target"));
  CHECK(stage.figure("snap_largest_move") > 0.0);
  // tetfront refine --deck builds the same kind of projector from the deck alone.
  refine::BoundaryProjectors projectors = stages::boundary_projectors_from_deck(deck, 1.0, refined.boundary_names);
  REQUIRE(!projectors.empty());
}
