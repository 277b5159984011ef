// The CLI's file commands (check, quality, convert) as library calls that return text, so the
// app only prints: library code never writes to stdout (style.md section 5).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <vector>

#include "deck/deck.hpp"
#include "mesh/tet_mesh.hpp"
#include "quality/compare.hpp"
#include <string>

namespace tetfront {

struct CheckOutcome {
  bool valid = false;
  std::string text;  // the report: counts, figures, the defects found
};

// `validate`: loads the deck (every key, range and file, deck/deck.hpp), reads its surface
// files (format, content, at least one facet) and checks every output it would write under
// `output_dir` (pipeline/outputs.hpp: folders, permissions, name lengths), as `run` does before
// any meshing. Writes nothing (but a probe file, removed at once). Returns the deck's
// description; throws InputError on the first problem.
std::string validate_deck_file(const std::filesystem::path& deck_file, const std::filesystem::path& output_dir,
                               const std::vector<deck::DeckOverride>& overrides = {});

// For the program: a signal (SIGINT, SIGTERM, SIGHUP, SIGQUIT) removes the temporary files of
// writes in progress before the process ends; SIGXFSZ becomes a write error
// (io/atomic_file.hpp).
void remove_temporaries_on_signals_for_program();

// Reads a tet mesh file (tags and names kept) for the commands that need tets (quality,
// convert, refine): a file of points or triangles only is an InputError for them (check reads
// it and calls it invalid instead).
TetMesh read_mesh_with_tets(const std::filesystem::path& mesh_file);

// `tetfront refine`: an existing mesh divided where the request says (refine/targets.hpp: the
// deck's refine block plus the command line's regions), then repaired and smoothed in the
// divided zone and one ring of tets around it (smooth/improve_within.hpp) unless `improve` is
// false, checked, and written. The deck (optional) gives the refine block, the vertical scale
// and the repair, smooth and sizing options; without one, their defaults.
struct RefineRequest {
  std::filesystem::path mesh_file, output_file;
  std::string format;                      // output format; empty: from the output's extension
  std::filesystem::path deck_file;         // optional
  std::vector<deck::DeckOverride> overrides;
  std::vector<std::array<double, 6>> boxes;    // xmin ymin zmin xmax ymax zmax
  std::vector<std::array<double, 4>> spheres;  // x y z radius
  std::vector<std::string> boundaries;     // boundary tag names
  std::filesystem::path elements_file;     // tet numbers, or values with `above`
  std::optional<double> above;
  int levels = 1;                          // of the command line's regions, boundaries, elements
  bool improve = true;
  std::optional<double> vertical_scale;    // overrides the deck's domain.vertical_scale
  std::filesystem::path report_file;       // JSON quality report of the result; empty: none
};
// Returns the text to print (what was divided, quality before and after, the file written).
std::string refine_mesh_file(const RefineRequest& request);

// Reads a tet mesh (and optionally the surface it must be bounded by) and validates it.
CheckOutcome check_mesh_file(const std::filesystem::path& mesh_file, const std::filesystem::path& surface_file,
                             bool check_overlaps, double match_tolerance_rel = 0.0);

// Quality statistics of a mesh file as a table; writes JSON and SVG where paths are given. With
// `before_file` (the same domain's mesh before repair and smoothing, say), its table follows and
// the SVG draws both histograms.
std::string quality_of_mesh_file(const std::filesystem::path& mesh_file, const std::filesystem::path& json_file,
                                 const std::filesystem::path& svg_file,
                                 const std::filesystem::path& before_file = {});

// A mesh against a golden one (quality/compare.hpp), or byte for byte with `exact`: the text
// to print and whether they are the same.
struct CompareOutcome {
  bool same = false;
  std::string text;
};
CompareOutcome compare_mesh_files(const std::filesystem::path& mesh_file, const std::filesystem::path& golden_file,
                                  const CompareTolerances& tolerances, bool exact);

// A cut through a mesh file by the plane "x=V", "y=V" or "z=V" written as SVG
// (quality/section.hpp); returns the line to print.
std::string section_of_mesh_file(const std::filesystem::path& mesh_file, const std::string& plane,
                                 const std::filesystem::path& svg_file, const std::string& colour, double stretch);

// The boundary of a mesh file seen from above, as SVG (quality/section.hpp plan_svg); faces of
// `hide_tag` (e.g. a coastal free surface) left out when it is >= 0.
std::string plan_of_mesh_file(const std::filesystem::path& mesh_file, const std::filesystem::path& svg_file,
                              long hide_tag);

// Converts between mesh formats; `format` empty = from the output's extension. Returns a line
// saying what was written.
std::string convert_mesh_file(const std::filesystem::path& in_file, const std::filesystem::path& out_file,
                              const std::string& format);

}  // namespace tetfront
