// tetfront: the command line. Parses arguments (CLI11), sets up logging, calls the library,
// and turns exceptions into the documented exit codes. No meshing logic lives here.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <filesystem>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "pipeline/batch.hpp"
#include "pipeline/commands.hpp"
#include "pipeline/estimate.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/run.hpp"

namespace fs = std::filesystem;
using namespace tetfront;

namespace {

constexpr const char* kExamples = R"(
Examples:
  tetfront run decks/sphere.yaml -o out/sphere --check
  tetfront run decks/basin.yaml --until order --dump-stages -o out/basin
  tetfront validate decks/*.yaml
  tetfront check out/sphere/sphere.msh --surface decks/data/sphere.stl
  tetfront quality out/sphere/sphere.vtu --json q.json --svg q.svg
  tetfront convert out/sphere/sphere.msh out/sphere/sphere.mesh
  tetfront refine out/river/river.msh --box 0,0,-10,500,400,1 --levels 2 -o river-fine.msh
  tetfront compare out/sphere/sphere.msh golden/sphere.msh --tol-distance 1e-6
  tetfront section out/bay/bay.msh --plane y=450 --stretch 20 --svg bay-cut.svg

Exit codes: 0 success, 2 bad input (deck or file), 3 meshing failed (no file written),
4 internal error (a bug: please report it with the deck), 5 stage not implemented yet,
6 check found the mesh invalid, 7 compare found the meshes different.
)";

// Draws one progress line on a terminal, or logs every quarter when stderr is not one.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool enabled) : enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0) {}
  void update(Stage stage, double fraction) {
    if (!enabled_) return;
    if (terminal_) {
      const int width = 30;
      const int filled = static_cast<int>(fraction * width + 0.5);
      std::fprintf(stderr, "\r%-7s [%s%s] %3d%%", std::string(stage_name(stage)).c_str(),
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), ' ').c_str(),
                   static_cast<int>(fraction * 100 + 0.5));
      if (fraction >= 1.0) std::fprintf(stderr, "\r%*s\r", width + 16, "");
      std::fflush(stderr);
    } else {
      const int quarter = static_cast<int>(fraction * 4);
      if (stage != last_stage_) last_quarter_ = 0;
      last_stage_ = stage;
      if (quarter > last_quarter_ && quarter < 4) spdlog::info("{}: {}% done", stage_name(stage), quarter * 25);
      last_quarter_ = quarter;
    }
  }

 private:
  bool enabled_;
  bool terminal_;
  Stage last_stage_ = Stage::Surface;
  int last_quarter_ = 0;
};

// A command-line word as it may be printed: control bytes as \xNN.
std::string printable(const std::string& word) {
  std::string out;
  for (unsigned char c : word) {
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02x", c);
      out += code;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

void set_up_logging(bool quiet, int verbosity) {
  auto logger = spdlog::stderr_color_mt("tetfront");
  logger->set_pattern("%^[%l]%$ %v");
  spdlog::set_default_logger(logger);
  if (quiet) {
    spdlog::set_level(spdlog::level::warn);
  } else if (verbosity >= 2) {
    spdlog::set_level(spdlog::level::trace);
  } else if (verbosity == 1) {
    spdlog::set_level(spdlog::level::debug);
  } else {
    spdlog::set_level(spdlog::level::info);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tetfront: tetrahedral meshes for coastal and river hydrodynamics, by the advancing front method"};
  app.footer(kExamples);
  app.set_version_flag("--version", std::string("tetfront ") + TETFRONT_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // -q / -v work after the subcommand too: `tetfront run deck.yaml -q`
  bool quiet = false;
  int verbosity = 0;
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors");
  app.add_flag("-v,--verbose", verbosity, "More detail (-vv: trace)");

  std::vector<std::string> decks;
  RunOptions run_options;
  std::string output_dir = ".";
  std::string until;
  auto* run = app.add_subcommand("run", "Mesh one or more decks");
  run->add_option("deck", decks, "Deck files (YAML)")->required();
  run->add_option("-o,--output,--output-dir", output_dir, "Output folder (created if missing); default: current folder");
  std::vector<std::string> stage_names;
  for (Stage stage : kAllStages) stage_names.emplace_back(stage_name(stage));
  run->add_option("--until", until, "Stop after this stage: " + fmt::format("{}", fmt::join(stage_names, ", ")))
      ->check(CLI::IsMember(stage_names));
  run->add_flag("--dump-stages", run_options.dump_stages, "Write each stage's result into OUTDIR/stages/");
  run->add_flag("--check", run_options.check, "Run the full mesh validator after every mesh stage");
  BatchOptions batch_options;
  run->add_flag("-k,--keep-going", batch_options.keep_going,
                "With several decks: a deck that fails is reported and the others still run (the exit code is "
                "the first failure's)");
  run->add_option("-j,--jobs", batch_options.jobs,
                  "Mesh this many decks at once, each in its own process (default 1: in turn)")
      ->check(CLI::Range(1, 256));
  std::vector<std::string> settings;
  run->add_option("--set", settings,
                  "KEY.PATH=VALUE: set a deck value for this run (repeatable; checked as the deck is), e.g. "
                  "--set sizing.default=25 --set domain.vertical_scale=8");
  std::string summary_file;
  run->add_option("--summary", summary_file,
                  "Write a summary of every deck (status, tets, quality, time) to this .json or .csv file");
  const std::uint64_t machine_memory = default_memory_limit_bytes();
  double max_memory_gib = static_cast<double>(machine_memory) / (1024.0 * 1024.0 * 1024.0);
  run->add_option("--max-memory", max_memory_gib,
                  "Refuse a deck whose estimated memory exceeds this many GiB (0: no limit); default: this machine's")
      ->check(CLI::Range(0.0, 1e9))
      ->default_str(fmt::format("{:.3g}", max_memory_gib));
  run->add_option("--threads", run_options.threads, "Threads (the stages are serial in this version)")
      ->check(CLI::Range(1, 1024));
  run->footer("With several decks, each runs in turn; their output names come from their decks.");

  std::vector<std::string> validate_decks;
  auto* validate = app.add_subcommand(
      "validate", "Check decks as run does before meshing (keys, ranges, input files, output folders); write nothing");
  validate->add_option("deck", validate_decks, "Deck files (YAML)")->required();
  validate->add_option("--set", settings, "KEY.PATH=VALUE: set a deck value, as run --set does (repeatable)");
  validate->add_option("-o,--output,--output-dir", output_dir, "The output folder run would use; default: current folder");

  std::string mesh_file, surface_file;
  auto* check = app.add_subcommand("check", "Validate a tet mesh: orientation, conformity, boundary, volume, overlaps");
  check->add_option("mesh", mesh_file, "Mesh file (.msh, .vtu, .mesh, .node/.ele)")->required();
  check->add_option("--surface", surface_file, "The surface the mesh must be bounded by, exactly");
  double match_tolerance = 0.0;
  check->add_option("--tolerance", match_tolerance,
                    "Match surface points within this fraction of the bounding-box diagonal (default 0: bit-exact)")
      ->check(CLI::Range(0.0, 1e-3));
  bool skip_overlaps = false;
  check->add_flag("--no-overlaps", skip_overlaps, "Skip the pairwise overlap test (implied by the others)");

  std::string json_file, svg_file, before_file;
  auto* quality = app.add_subcommand("quality", "Quality statistics (radius ratio, dihedral angles) and a histogram");
  quality->add_option("mesh", mesh_file, "Mesh file")->required();
  quality->add_option("--json", json_file, "Write the statistics as JSON to this file");
  quality->add_option("--svg", svg_file, "Write the histogram of the radius ratio as SVG to this file");
  quality->add_option("--before", before_file,
                      "A mesh to compare with (e.g. OUTDIR/stages/ front mesh of --dump-stages): its table too, "
                      "and its histogram drawn in the SVG")
      ->check(CLI::ExistingFile);

  std::string in_file, out_file, format;
  std::string golden_file;
  bool exact = false;
  CompareTolerances tolerances;
  auto* compare = app.add_subcommand(
      "compare", "Compare a mesh with a golden one: counts, tags, quality, volume, node distances (exit 7 if different)");
  compare->add_option("mesh", mesh_file, "Mesh file")->required()->check(CLI::ExistingFile);
  compare->add_option("golden", golden_file, "Golden mesh file")->required()->check(CLI::ExistingFile);
  compare->add_flag("--exact", exact, "Byte for byte instead of measure by measure");
  compare->add_option("--tol-count", tolerances.count_rel, "Counts: relative tolerance")
      ->default_val(tolerances.count_rel)->check(CLI::NonNegativeNumber);
  compare->add_option("--tol-quality", tolerances.quality_abs, "Radius ratios: absolute tolerance")
      ->default_val(tolerances.quality_abs)->check(CLI::NonNegativeNumber);
  compare->add_option("--tol-angle", tolerances.angle_deg, "Dihedral angles: absolute tolerance, degrees")
      ->default_val(tolerances.angle_deg)->check(CLI::NonNegativeNumber);
  compare->add_option("--tol-volume", tolerances.volume_rel, "Enclosed volume: relative tolerance")
      ->default_val(tolerances.volume_rel)->check(CLI::NonNegativeNumber);
  compare->add_option("--tol-distance", tolerances.distance_rel,
                      "Node distances (each node to the other mesh's nearest): fraction of the golden diagonal")
      ->default_val(tolerances.distance_rel)->check(CLI::NonNegativeNumber);

  std::string plane, section_svg_file, colour = "quality";
  double stretch = 1.0;
  auto* section = app.add_subcommand("section", "Draw a cut through a tet mesh as SVG, coloured by quality or tag");
  section->add_option("mesh", mesh_file, "Mesh file")->required()->check(CLI::ExistingFile);
  section->add_option("--plane", plane, "The cut: x=VALUE, y=VALUE or z=VALUE")->required();
  section->add_option("--svg", section_svg_file, "SVG file to write")->required();
  section->add_option("--color,--colour", colour, "quality (radius ratio, the default) or tag (region)")
      ->check(CLI::IsMember({"quality", "tag"}));
  section->add_option("--stretch", stretch, "Multiply the picture's vertical axis (thin seas: e.g. 50)")
      ->check(CLI::PositiveNumber);

  long hide_tag = -1;
  auto* plan_view = app.add_subcommand("plan", "Draw a mesh's boundary seen from above as SVG, coloured by tag");
  plan_view->add_option("mesh", mesh_file, "Mesh file")->required()->check(CLI::ExistingFile);
  plan_view->add_option("--svg", section_svg_file, "SVG file to write")->required();
  plan_view->add_option("--hide-tag", hide_tag, "Leave out the faces of this tag (a coastal free surface: see the bed)")
      ->check(CLI::NonNegativeNumber);

  auto* convert = app.add_subcommand("convert", "Convert a tet mesh between formats, tags kept");
  convert->add_option("in", in_file, "Input mesh file")->required();
  convert->add_option("out", out_file, "Output mesh file; the format follows the extension")->required();
  convert->add_option("--format", format, "msh22 (default for .msh), msh41, vtu, medit, tetgen");

  RefineRequest refine_request;
  std::vector<std::string> refine_boxes, refine_spheres, refine_settings;
  std::string refine_deck, refine_elements, refine_report_file, refine_format;
  double refine_above = 0.0, refine_scale = 0.0;
  bool no_improve = false;
  auto* refine_cmd = app.add_subcommand(
      "refine", "Divide an existing mesh locally (1:8 splits with closure), then repair and smooth the divided zone");
  refine_cmd->add_option("mesh", refine_request.mesh_file, "Mesh file to refine (tags kept)")->required()->check(CLI::ExistingFile);
  refine_cmd->add_option("-o,--output", refine_request.output_file, "Mesh file to write; the format follows the extension")->required();
  refine_cmd->add_option("--deck", refine_deck, "Deck whose refine block (and repair, smooth, sizing, vertical_scale) applies")
      ->check(CLI::ExistingFile);
  refine_cmd->add_option("--set", refine_settings, "KEY.PATH=VALUE: override a deck value (repeatable)");
  refine_cmd->add_option("--box", refine_boxes, "Divide the tets whose centroid lies in xmin,ymin,zmin,xmax,ymax,zmax (repeatable)");
  refine_cmd->add_option("--sphere", refine_spheres, "Divide the tets whose centroid lies in the sphere x,y,z,radius (repeatable)");
  refine_cmd->add_option("--boundary", refine_request.boundaries, "Divide the tets touching this boundary tag (repeatable)");
  refine_cmd->add_option("--elements", refine_elements, "File of tet numbers (1 = first tet), or with --above of one value per tet")
      ->check(CLI::ExistingFile);
  auto* above_option = refine_cmd->add_option("--above", refine_above, "With --elements: divide the tets whose value exceeds this");
  refine_cmd->add_option("--levels", refine_request.levels, "Divisions for --box, --sphere, --boundary, --elements (default 1)")
      ->check(CLI::Range(1, 8));
  refine_cmd->add_flag("--no-improve", no_improve, "Write the divided mesh without repair and smoothing");
  auto* scale_option = refine_cmd->add_option("--vertical-scale", refine_scale,
                                              "z stretch for the division's repair and smoothing (default: the deck's domain.vertical_scale, or 1)")
      ->check(CLI::PositiveNumber);
  refine_cmd->add_option("--format", refine_format, "msh22 (default for .msh), msh41, vtu, medit, tetgen");
  refine_cmd->add_option("--report", refine_report_file, "JSON report: figures per level, quality before and after");

  // The first word that is not an option must name a command: say which word is unknown (CLI11
  // alone says only that a subcommand is required). The global flags (-q, -v) take no value.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    bool known = true;
    try {
      app.get_subcommand(word);
    } catch (const CLI::Error&) {
      known = false;
    }
    if (!known) {
      std::fprintf(stderr, "[error] unknown command '%s': the commands are run, validate, refine, check, quality, section, plan, compare, convert\n"
                           "Run with --help for more information.\n", printable(word).c_str());
      return static_cast<int>(ExitCode::BadInput);
    }
    break;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::BadInput);
  }
  set_up_logging(quiet, verbosity);
  remove_temporaries_on_signals_for_program();

  try {
    if (*run) {
      ProgressDisplay progress(!quiet);
      run_options.output_dir = output_dir;
      run_options.max_memory_bytes = static_cast<std::uint64_t>(max_memory_gib * 1024.0 * 1024.0 * 1024.0);
      if (!until.empty()) run_options.until = stage_from_name(until);
      run_options.progress = [&](Stage stage, double fraction) { progress.update(stage, fraction); };
      batch_options.summary_file = summary_file;
      for (const std::string& setting : settings) batch_options.overrides.push_back(deck::parse_override(setting));
      return run_batch(decks, run_options, batch_options);
    }
    if (*validate) {
      for (const std::string& deck_file : validate_decks) {
        std::vector<deck::DeckOverride> overrides;
        for (const std::string& setting : settings) overrides.push_back(deck::parse_override(setting));
        const std::string description = validate_deck_file(deck_file, output_dir, overrides);
        std::printf("%s: ok\n%s\n", deck_file.c_str(), description.c_str());
      }
      return 0;
    }
    if (*check) {
      const CheckOutcome outcome = check_mesh_file(mesh_file, surface_file, !skip_overlaps, match_tolerance);
      std::fputs(outcome.text.c_str(), stdout);
      return outcome.valid ? 0 : static_cast<int>(ExitCode::CheckFailed);
    }
    if (*quality) {
      std::fputs(quality_of_mesh_file(mesh_file, json_file, svg_file, before_file).c_str(), stdout);
      return 0;
    }
    if (*plan_view) {
      std::fputs(plan_of_mesh_file(mesh_file, section_svg_file, hide_tag).c_str(), stdout);
      return 0;
    }
    if (*section) {
      std::fputs(section_of_mesh_file(mesh_file, plane, section_svg_file, colour, stretch).c_str(), stdout);
      return 0;
    }
    if (*compare) {
      const CompareOutcome outcome = compare_mesh_files(mesh_file, golden_file, tolerances, exact);
      std::fputs(outcome.text.c_str(), stdout);
      return outcome.same ? 0 : static_cast<int>(ExitCode::Different);
    }
    if (*refine_cmd) {
      refine_request.deck_file = refine_deck;
      for (const std::string& setting : refine_settings) refine_request.overrides.push_back(deck::parse_override(setting));
      auto numbers = [](const std::string& option, const std::string& text, std::size_t count) {
        std::vector<double> values;
        std::size_t at = 0;
        while (at <= text.size()) {
          const std::size_t comma = std::min(text.find(',', at), text.size());
          try {
            std::size_t used = 0;
            const std::string word = text.substr(at, comma - at);
            values.push_back(std::stod(word, &used));
            if (used != word.size() || !std::isfinite(values.back())) throw std::invalid_argument(word);
          } catch (const std::exception&) {
            throw InputError(location_in(option), fmt::format("expected {} comma-separated numbers, got '{}'", count, text));
          }
          at = comma + 1;
        }
        if (values.size() != count)
          throw InputError(location_in(option), fmt::format("expected {} comma-separated numbers, got '{}'", count, text));
        return values;
      };
      for (const std::string& box : refine_boxes) {
        const auto v = numbers("--box", box, 6);
        refine_request.boxes.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
      }
      for (const std::string& sphere : refine_spheres) {
        const auto v = numbers("--sphere", sphere, 4);
        refine_request.spheres.push_back({v[0], v[1], v[2], v[3]});
      }
      refine_request.elements_file = refine_elements;
      if (*above_option) refine_request.above = refine_above;
      if (*scale_option) refine_request.vertical_scale = refine_scale;
      refine_request.improve = !no_improve;
      refine_request.format = refine_format;
      refine_request.report_file = refine_report_file;
      std::fputs(refine_mesh_file(refine_request).c_str(), stdout);
      return 0;
    }
    if (*convert) {
      std::fputs(convert_mesh_file(in_file, out_file, format).c_str(), stdout);
      return 0;
    }
  } catch (const std::exception&) {
    const ErrorVerdict verdict = verdict_of(std::current_exception());
    spdlog::error("{}", verdict.log_line);
    return static_cast<int>(verdict.code);
  }
  return 0;
}
