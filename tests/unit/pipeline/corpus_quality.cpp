// The corpus surfaces through the whole run with nothing but the surface given (sizing from the
// surface, every repair and smooth default): what a user gets from `tetfront run`. Each mesh is
// checked by the independent validator against the input surface (positive tets, conforming
// faces, boundary = the input facets, volume), then held to the quality the repair and smooth
// stages reach (docs/quality.md), so a regression in either stage fails here.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "deck/deck.hpp"
#include "io/read_surface.hpp"
#include "io/read_mesh.hpp"
#include "pipeline/run.hpp"
#include "quality/quality_stats.hpp"
#include "quality/validate.hpp"

using namespace tetfront;

namespace {

struct Expected {
  const char* surface;
  double min_dihedral_deg;  // at least
  double mean_rho;          // at least
  double min_rho;           // at least
};

}  // namespace

TEST_CASE("corpus through tetfront run: valid, surface kept, no slivers, quality past the anchors", "[pipeline][slow]") {
  // What the stages reach (docs/quality.md), a little under: sphere 28.8 deg / 0.886 / 0.51,
  // torus 25.9 / 0.880 / 0.48, boxcav 20.6 / 0.880 / 0.41, basin 11.3 / 0.8005 / 0.22 (its
  // shallow rim, where every tet has four surface points, sets its minimum).
  const Expected expected = GENERATE(Expected{"sphere", 25.0, 0.88, 0.45}, Expected{"torus", 25.0, 0.875, 0.45},
                                     Expected{"boxcav", 20.0, 0.875, 0.40}, Expected{"basin", 11.0, 0.80, 0.20});
  INFO(expected.surface);
  const auto dir = std::filesystem::temp_directory_path() / "tetfront_test_corpus" / expected.surface;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string surface_file = std::string(TETFRONT_TEST_DATA) + "/corpus/" + expected.surface + ".stl";
  std::ofstream(dir / "deck.yaml") << "tetfront: 1\nname: " << expected.surface << "\ndomain:\n  surfaces:\n    - {file: "
                                   << surface_file << ", tag: wall}\noutput: [mesh.msh]\nreport: false\n";
  const deck::Deck deck = deck::load_deck(dir / "deck.yaml");
  RunOptions options;
  options.output_dir = dir;
  const RunResult result = run_deck(deck, options);
  REQUIRE(result.quality);

  const TetMesh mesh = read_tet_mesh(dir / "mesh.msh");
  const SurfaceMesh surface = read_surface(surface_file);
  const ValidationReport report = validate_mesh(mesh, &surface);
  INFO(report.summary());
  REQUIRE(report.valid());

  const QualityStats stats = compute_quality(mesh);
  CHECK(stats.sliver_count == 0);
  CHECK(stats.dihedral_min_deg >= expected.min_dihedral_deg);
  CHECK(stats.rho_mean >= expected.mean_rho);
  CHECK(stats.rho_min >= expected.min_rho);
  // The front's own mesh is worse on every count: the stages did the work.
  REQUIRE(result.quality_front);
  CHECK(result.quality_front->dihedral_min_deg < stats.dihedral_min_deg);
  CHECK(result.quality_front->sliver_count > stats.sliver_count);
}
