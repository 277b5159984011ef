// Outputs: where a run's files go and how they are written: the deck's mesh files, the quality
// report, and the --dump-stages files. Every file goes through io's AtomicFile (temporary file,
// then rename), and every file written is logged with its size and content hash.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "core/stage_report.hpp"
#include "deck/deck.hpp"
#include "io/atomic_file.hpp"
#include "mesh/tet_mesh.hpp"
#include "pipeline/run.hpp"
#include "pipeline/stage.hpp"
#include "sizing/sizing_field.hpp"

namespace tetfront {

class Outputs {
 public:
  // Creates the output folder if needed; throws InputError if it cannot.
  Outputs(const deck::Deck& deck, const std::filesystem::path& output_dir);

  // --dump-stages files, in output_dir/stages/: NN-<stage>.vtu (surfaces also NN-<stage>.msh).
  std::filesystem::path dump_surface(Stage stage, const SurfaceMesh& surface) const;
  // Points in the stretched space; written in true coordinates, with the spacing at each.
  std::filesystem::path dump_points(Stage stage, const std::vector<Vec3>& points, const SizingField& sizing,
                                    double vertical_scale) const;
  std::filesystem::path dump_mesh(Stage stage, const TetMesh& mesh) const;

  // The deck's `output` files, in deck order (a TetGen output is its .node, .ele and .face),
  // with their sizes and hashes as written.
  std::vector<WrittenFile> write_meshes(const TetMesh& mesh, StageReport& report) const;

  // The JSON quality report (deck `report`), unless the deck turned it off. It holds the stages'
  // figures, the quality and the hashes of `meshes`, never timings: the same deck gives the
  // same bytes.
  std::optional<std::filesystem::path> write_report(const RunResult& result, const StageReport& write_stage,
                                                    const std::vector<WrittenFile>& meshes) const;

 private:
  std::filesystem::path dump_path(Stage stage) const;

  const deck::Deck& deck_;
  std::filesystem::path dir_;
};

}  // namespace tetfront
