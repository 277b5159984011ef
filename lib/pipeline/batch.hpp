// Several decks in one `tetfront run`: the batch a modeller's script starts. Every deck is
// loaded and its outputs checked before the first is meshed (a bad deck is found at once, not
// after hours); then the decks run in turn. By default the first failure stops the batch and
// nothing of the failed deck is written; with keep_going a deck that fails (bad input, meshing
// failure, even an internal error) is reported and the others still run. At the end a summary
// table (deck, status, tets, quality, time) is logged when there was more than one deck, and
// written to summary_file (.json or .csv) when one is named, listing every deck given, those
// not run too.
#pragma once

#include <cstddef>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "pipeline/run.hpp"
#include "quality/quality_stats.hpp"

namespace tetfront {

// What an error means to the user: the exit code, a one-word status and the line to log.
struct ErrorVerdict {
  ExitCode code = ExitCode::InternalError;
  std::string status;   // "bad input", "meshing failed", "different", "not implemented", "internal error"
  std::string message;  // the error's own text
  std::string log_line; // what the program prints for it
};
// The one mapping from exceptions to exit codes, for the batch and for every other command.
ErrorVerdict verdict_of(const std::exception_ptr& error);

struct DeckOutcome {
  std::string deck_file;  // as given on the command line
  std::string name;       // the deck's name, when it was read
  std::string status = "not run";  // "ok", "not run", or an ErrorVerdict status
  int exit_code = 0;
  std::string message;  // the error, when one stopped the deck
  double seconds = 0.0;
  std::optional<QualityStats> quality;            // of the written mesh
  std::optional<QualityStats> quality_stretched;  // of it in the meshing space (vertical_scale != 1)
  std::size_t slivers_left = 0;
  std::vector<std::filesystem::path> written;
};

struct BatchOptions {
  bool keep_going = false;
  // Decks meshed at once, each in a process of its own (their logs interleave, each line
  // prefixed with the deck's name); 1 = in this process, in turn. The outputs are the same.
  int jobs = 1;
  std::vector<deck::DeckOverride> overrides;  // --set, applied to every deck
  std::filesystem::path summary_file;  // empty: none; else .json or .csv
};

// Checks that a summary file name ends in .json or .csv (InputError naming it otherwise).
void check_summary_file(const std::filesystem::path& file);

// Runs the decks as described above. Returns the process exit code: 0 when every deck was
// meshed, else the code of the first deck that failed. Logs each failure as it happens.
int run_batch(const std::vector<std::string>& deck_files, const RunOptions& run_options,
              const BatchOptions& batch_options);

// The summary as a text table (one row per deck) and as the file formats.
std::string summary_table(const std::vector<DeckOutcome>& outcomes);
std::string summary_json(const std::vector<DeckOutcome>& outcomes);
std::string summary_csv(const std::vector<DeckOutcome>& outcomes);

}  // namespace tetfront
