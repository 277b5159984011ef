// Outputs: where a run's files go and how they are written: the deck's mesh files, the quality
// report, and the --dump-stages files. Every file goes through io's AtomicFile (temporary file,
// then rename), and every file written is logged with its size and content hash.
//
// Before any meshing, every file the deck will write is checked (check_output_targets): its
// folder exists and takes new files, its name fits the file system, no folder has its name. At
// the end the meshes and the report are all written to temporaries first and published (renamed)
// together only when all are complete: a run that fails, at any point, leaves the files of the
// previous run as they were and no new file under a final name.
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

// A file the deck writes (a mesh output, one of a TetGen output's three, or the report) and the
// place in the deck that asks for it (line 0: a default).
struct OutputTarget {
  std::filesystem::path file;  // as it will be written: output_dir / the deck's path
  deck::DeckMark where;
};

// The deck's output files, in the order they are written, the report last.
std::vector<OutputTarget> output_targets(const deck::Deck& deck, const std::filesystem::path& output_dir);

// Throws InputError (at the deck's line of the output) unless every target can be written:
// the folder exists (`output_dir` itself may be missing if `create_output_dir`: run creates
// it), is a folder, and lets a file be created in it (tried with a probe file, removed at once);
// the name is short enough for the file system, also as its temporary ".<name>.tmp.<pid>";
// no folder stands under the target's name. Writes nothing but the probe.
void check_output_targets(const deck::Deck& deck, const std::filesystem::path& output_dir, bool create_output_dir);

class Outputs {
 public:
  // Checks every output target (check_output_targets; InputError if one fails). The output
  // folder is created, if missing, when the first file is written into it.
  Outputs(const deck::Deck& deck, const std::filesystem::path& output_dir);

  // --dump-stages files, in output_dir/stages/: NN-<stage>.vtu (surfaces also NN-<stage>.msh).
  std::filesystem::path dump_surface(Stage stage, const SurfaceMesh& surface) const;
  // Points in the stretched space; written in true coordinates, with the spacing at each.
  std::filesystem::path dump_points(Stage stage, const std::vector<Vec3>& points, const SizingField& sizing,
                                    double vertical_scale) const;
  std::filesystem::path dump_mesh(Stage stage, const TetMesh& mesh) const;

  // The deck's `output` files, in deck order (a TetGen output is its .node, .ele and .face),
  // then the JSON quality report (deck `report`) unless the deck turned it off, with their
  // sizes and hashes as written. All are written to temporaries and published together when
  // all are complete; a failure publishes none. The report holds the stages' figures (those of
  // `result` and `write_stage`), the quality and the hashes of the meshes, never timings: the
  // same deck gives the same bytes.
  std::vector<WrittenFile> write_all(const TetMesh& mesh, const RunResult& result, StageReport& write_stage) const;

 private:
  std::filesystem::path dump_path(Stage stage) const;
  void create_output_dir() const;
  std::string report_json(const RunResult& result, const StageReport& write_stage,
                          const std::vector<WrittenFile>& meshes) const;

  const deck::Deck& deck_;
  std::filesystem::path dir_;
};

}  // namespace tetfront
