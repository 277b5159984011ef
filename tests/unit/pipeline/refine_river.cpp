// Local refinement of the example river (decks/river.yaml) by two levels in a reach, through
// tetfront run's refine stage and through tetfront refine on the written mesh: inside the reach
// the mean edge is a quarter of the unrefined one, away from it every tet is the same, the mesh
// is valid with its boundary the same surface (area per tag, enclosed volume), and the quality
// after repair and smoothing keeps 80 % of the unrefined mesh's smallest dihedral angle.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "deck/deck.hpp"
#include "geom/vec3.hpp"
#include "io/read_mesh.hpp"
#include "pipeline/commands.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stages.hpp"
#include "pipeline/run.hpp"
#include "quality/quality_stats.hpp"
#include "quality/validate.hpp"

using namespace tetfront;
namespace fs = std::filesystem;

namespace {

// The reach: every x in [1000, 1600], all of the river's width and depth.
constexpr double kReachLo = 1000.0, kReachHi = 1600.0;
const std::string kReachBox = "[[1000, -400, -50], [1600, 400, 10]]";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "tetfront_test_refine_river" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

deck::Deck river_deck(bool refined) {
  std::vector<deck::DeckOverride> overrides;
  if (refined) overrides.push_back({"refine", "{regions: [{box: " + kReachBox + ", levels: 2}]}"});
  return deck::load_deck(fs::path(TETFRONT_SOURCE_DIR) / "decks/river.yaml", overrides);
}

Vec3 centroid(const TetMesh& mesh, std::size_t t) {
  const auto c = mesh.corners(static_cast<Index>(t));
  return 0.25 * (c[0] + c[1] + c[2] + c[3]);
}

// Mean edge of the tets whose centroid has x in [lo, hi].
double mean_edge_in(const TetMesh& mesh, double lo, double hi) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const double x = centroid(mesh, t).x;
    if (x < lo || x > hi) continue;
    const auto c = mesh.corners(static_cast<Index>(t));
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) sum += distance(c[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(j)]);
    count += 6;
  }
  REQUIRE(count > 0);
  return sum / static_cast<double>(count);
}

using Corners = std::array<std::array<double, 3>, 4>;
Corners sorted_corners(const TetMesh& mesh, std::size_t t) {
  Corners c;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3& p = mesh.points[mesh.tets[t][i]];
    c[i] = {p.x, p.y, p.z};
  }
  std::sort(c.begin(), c.end());
  return c;
}

// Every tet of `before` lying wholly at least `margin` away from the reach (in x) is a tet of
// `after`, corner for corner; returns how many were compared.
std::size_t check_unchanged_away_from_reach(const TetMesh& before, const TetMesh& after, double margin) {
  std::set<Corners> after_tets;
  for (std::size_t t = 0; t < after.tets.size(); ++t) after_tets.insert(sorted_corners(after, t));
  std::size_t compared = 0, missing = 0;
  for (std::size_t t = 0; t < before.tets.size(); ++t) {
    bool away = true;
    for (Index v : before.tets[t]) {
      const double x = before.points[v].x;
      away = away && (x < kReachLo - margin || x > kReachHi + margin);
    }
    if (!away) continue;
    ++compared;
    if (!after_tets.count(sorted_corners(before, t))) ++missing;
  }
  CHECK(missing == 0);
  return compared;
}

std::map<Tag, double> area_per_tag(const TetMesh& mesh) {
  std::map<Tag, double> area;
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f) {
    const auto& b = mesh.boundary[f];
    area[mesh.boundary_tags[f]] += 0.5 * norm(cross(mesh.points[b[1]] - mesh.points[b[0]], mesh.points[b[2]] - mesh.points[b[0]]));
  }
  return area;
}

// Valid (the independent validator, against the mesh's own boundary: a refined boundary is the
// input's facets subdivided, its new seabed points moved onto the bed), and bounding the same
// surface as `reference`: the same area per tag except the seabed's, which follows the bed
// (within 1e-3: the new points move by up to ~0.7 m on 2-8 m depths), and the volume within
// 1 % (the bed between the front's seabed nodes is not their chord).
void check_same_domain(const TetMesh& mesh, const TetMesh& reference) {
  const SurfaceMesh boundary = boundary_surface(mesh);
  const ValidationReport report = validate_mesh(mesh, &boundary);
  INFO(report.summary());
  REQUIRE(report.valid());
  const auto areas = area_per_tag(mesh), reference_areas = area_per_tag(reference);
  REQUIRE(areas.size() == reference_areas.size());
  for (const auto& [tag, area] : reference_areas) {
    INFO("tag " << tag << " (" << reference.boundary_names.at(tag) << ")");
    if (reference.boundary_names.at(tag) == "seabed") CHECK(areas.at(tag) == Approx(area).epsilon(1e-3));
    else CHECK(areas.at(tag) == Approx(area).epsilon(1e-11));
  }
  CHECK(report.tet_volume == Approx(validate_mesh(reference, nullptr).tet_volume).epsilon(1e-2));
  CHECK(mesh.boundary_names == reference.boundary_names);
}

// The new points of `mesh` (ids from first_new) on seabed faces only, and how many of them lie
// exactly on the bed the surface stage builds (its DomainSurface::seabed).
std::pair<std::size_t, std::size_t> new_seabed_points_on_bed(const TetMesh& mesh, std::size_t first_new) {
  const deck::Deck deck = river_deck(false);
  const auto& coastal = std::get<deck::CoastalOptions>(deck.domain.source);
  const stages::MeshingSpace space = stages::meshing_space(deck, 1.0);
  StageReport ignored;
  const std::shared_ptr<const coastal::Seabed> bed =
      stages::surface_stage(stages::domain_inputs(deck), space, ignored).seabed;
  REQUIRE(bed);
  Tag seabed = 0;
  for (const auto& [tag, name] : mesh.boundary_names)
    if (name == coastal.bottom_tag) seabed = tag;
  REQUIRE(seabed != 0);
  std::map<Index, std::set<Tag>> tags;
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f)
    for (Index v : mesh.boundary[f]) tags[v].insert(mesh.boundary_tags[f]);
  std::size_t points = 0, on_bed = 0;
  for (const auto& [v, t] : tags) {
    if (v < first_new || t.size() != 1 || *t.begin() != seabed) continue;
    ++points;
    const Vec3& p = mesh.points[v];
    on_bed += p.z == bed->z(p.x, p.y);
  }
  return {points, on_bed};
}

}  // namespace

TEST_CASE("refine stage: a reach of the river divided twice, the rest of the front's mesh untouched", "[pipeline][refine]") {
  const fs::path dir = fresh_dir("stage");
  RunOptions options;
  options.output_dir = dir;
  options.dump_stages = true;
  options.until = Stage::Refine;
  const RunResult result = run_deck(river_deck(true), options);
  CHECK(result.last_stage == Stage::Refine);
  const TetMesh front = read_tet_mesh(dir / "stages/05-front.vtu");
  const TetMesh refined = read_tet_mesh(dir / "stages/06-refine.vtu");
  check_same_domain(refined, front);

  const StageReport& stage = result.stages.back();
  REQUIRE(stage.stage == "refine");
  CHECK(stage.figure("steps") >= 2);
  CHECK(stage.figure("step1_split_1to8") > 0);
  CHECK(stage.figure("step2_split_1to8") > stage.figure("step1_split_1to8"));
  // The new seabed points on the bed (true coordinates: the dump divides z by S = 4, exactly),
  // all but the few whose move the quality guard halved.
  const auto [seabed_points, on_bed] = new_seabed_points_on_bed(refined, front.points.size());
  INFO("new seabed points " << seabed_points << ", on the bed " << on_bed << "; snap_moved "
                            << stage.figure("snap_moved") << ", partly " << stage.figure("snap_moved_partly"));
  CHECK(seabed_points > 1000);
  CHECK(stage.figure("snap_candidates") == static_cast<double>(seabed_points));
  CHECK(static_cast<double>(on_bed) == stage.figure("snap_moved"));
  CHECK(stage.figure("snap_moved") >= 0.99 * static_cast<double>(seabed_points));

  // Inside (a margin in from the reach's ends, past the closure): edges a quarter as long.
  const double ratio = mean_edge_in(refined, kReachLo + 100, kReachHi - 100) / mean_edge_in(front, kReachLo + 100, kReachHi - 100);
  INFO("mean edge ratio " << ratio);
  CHECK(ratio == Approx(0.25).epsilon(0.10));
  // Away from it: tet for tet the front's.
  CHECK(check_unchanged_away_from_reach(front, refined, 100.0) > 1000);
}

TEST_CASE("refine: tetfront run with a refine block and tetfront refine of the written mesh", "[pipeline][refine]") {
  const fs::path plain_dir = fresh_dir("plain"), run_dir = fresh_dir("run");
  RunOptions options;
  options.output_dir = plain_dir;
  run_deck(river_deck(false), options);
  const TetMesh plain = read_tet_mesh(plain_dir / "river.msh");
  const QualityStats plain_quality = compute_quality(plain);

  options.output_dir = run_dir;
  run_deck(river_deck(true), options);
  const TetMesh refined_run = read_tet_mesh(run_dir / "river.msh");
  check_same_domain(refined_run, plain);
  const double run_ratio = mean_edge_in(refined_run, kReachLo + 100, kReachHi - 100) / mean_edge_in(plain, kReachLo + 100, kReachHi - 100);
  INFO("run: mean edge ratio " << run_ratio);
  CHECK(run_ratio == Approx(0.25).epsilon(0.10));
  const QualityStats run_quality = compute_quality(refined_run);
  INFO("min dihedral: unrefined " << plain_quality.dihedral_min_deg << ", refined by the run " << run_quality.dihedral_min_deg);
  CHECK(run_quality.dihedral_min_deg >= 0.8 * plain_quality.dihedral_min_deg);

  RefineRequest request;
  request.mesh_file = plain_dir / "river.msh";
  request.output_file = run_dir / "river-refined.msh";
  request.deck_file = fs::path(TETFRONT_SOURCE_DIR) / "decks/river.yaml";
  request.boxes.push_back({kReachLo, -400, -50, kReachHi, 400, 10});
  request.levels = 2;
  const std::string text = refine_mesh_file(request);
  INFO(text);
  const TetMesh refined_file = read_tet_mesh(request.output_file);
  check_same_domain(refined_file, plain);
  const double file_ratio = mean_edge_in(refined_file, kReachLo + 100, kReachHi - 100) / mean_edge_in(plain, kReachLo + 100, kReachHi - 100);
  INFO("tetfront refine: mean edge ratio " << file_ratio);
  CHECK(file_ratio == Approx(0.25).epsilon(0.10));
  // Repair and smoothing stayed in the divided zone and one ring around it.
  CHECK(check_unchanged_away_from_reach(plain, refined_file, 150.0) > 1000);
  const QualityStats file_quality = compute_quality(refined_file);
  INFO("min dihedral: unrefined " << plain_quality.dihedral_min_deg << ", tetfront refine " << file_quality.dihedral_min_deg);
  CHECK(file_quality.dihedral_min_deg >= 0.8 * plain_quality.dihedral_min_deg);
  // The same request gives the same file.
  request.output_file = run_dir / "river-refined-again.msh";
  refine_mesh_file(request);
  CHECK(read_file_content(run_dir / "river-refined.msh") == read_file_content(request.output_file));
}
