#include "pipeline/batch.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "core/json_writer.hpp"
#include "io/atomic_file.hpp"
#include "pipeline/outputs.hpp"

namespace tetfront {
namespace {

bool has_extension(const std::filesystem::path& file, const char* extension) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == extension;
}

// The first line of an error message, for one table cell.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

DeckOutcome failed(std::string deck_file, std::string name, const ErrorVerdict& verdict) {
  DeckOutcome outcome;
  outcome.deck_file = std::move(deck_file);
  outcome.name = std::move(name);
  outcome.status = verdict.status;
  outcome.exit_code = static_cast<int>(verdict.code);
  outcome.message = verdict.message;
  return outcome;
}

}  // namespace

ErrorVerdict verdict_of(const std::exception_ptr& error) {
  ErrorVerdict v;
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    v = {ExitCode::BadInput, "bad input", e.what(), e.what()};
  } catch (const MeshingError& e) {
    v = {ExitCode::MeshingFailed, "meshing failed", e.what(), fmt::format("meshing failed: {}", e.what())};
  } catch (const NotImplementedError& e) {
    v = {ExitCode::NotImplemented, "not implemented", e.what(), e.what()};
  } catch (const std::exception& e) {
    v = {ExitCode::InternalError, "internal error", e.what(),
         fmt::format("internal error: {}. This is a bug in tetfront: please report it with the deck and this message.",
                     e.what())};
  }
  return v;
}

void check_summary_file(const std::filesystem::path& file) {
  if (file.empty() || has_extension(file, ".json") || has_extension(file, ".csv")) return;
  throw InputError(location_in(file.string()), "a summary file must end in .json or .csv",
                   "e.g. --summary batch.csv");
}

int run_batch(const std::vector<std::string>& deck_files, const RunOptions& run_options,
              const BatchOptions& batch_options) {
  check_summary_file(batch_options.summary_file);
  std::vector<DeckOutcome> outcomes(deck_files.size());
  std::vector<std::optional<deck::Deck>> decks(deck_files.size());
  int exit_code = 0;
  auto record_failure = [&](std::size_t k, const ErrorVerdict& verdict) {
    spdlog::error("{}", verdict.log_line);
    outcomes[k] = failed(deck_files[k], outcomes[k].name, verdict);
    if (exit_code == 0) exit_code = static_cast<int>(verdict.code);
  };
  auto finish = [&] {
    if (deck_files.size() > 1 || !batch_options.summary_file.empty())
      spdlog::info("summary of {} deck(s):\n{}", deck_files.size(), summary_table(outcomes));
    if (!batch_options.summary_file.empty()) {
      // Its folder is made as -o's is, also when no deck got as far as making that.
      std::error_code ignored;
      if (batch_options.summary_file.has_parent_path())
        std::filesystem::create_directories(batch_options.summary_file.parent_path(), ignored);
      write_file_atomically(batch_options.summary_file, has_extension(batch_options.summary_file, ".csv")
                                                            ? summary_csv(outcomes)
                                                            : summary_json(outcomes));
    }
    return exit_code;
  };

  // Every deck read and its outputs checked first.
  for (std::size_t k = 0; k < deck_files.size(); ++k) {
    outcomes[k].deck_file = deck_files[k];
    try {
      decks[k] = deck::load_deck(deck_files[k], batch_options.overrides);
      outcomes[k].name = decks[k]->name;
      check_output_targets(*decks[k], run_options.output_dir, true);
    } catch (...) {
      decks[k].reset();
      record_failure(k, verdict_of(std::current_exception()));
    }
  }
  if (exit_code != 0 && !batch_options.keep_going) return finish();

  for (std::size_t k = 0; k < deck_files.size(); ++k) {
    if (!decks[k]) continue;
    const auto start = std::chrono::steady_clock::now();
    try {
      const RunResult result = run_deck(*decks[k], run_options);
      outcomes[k].status = "ok";
      outcomes[k].quality = result.quality;
      outcomes[k].quality_stretched = result.quality_stretched;
      outcomes[k].slivers_left = result.slivers_left.size();
      outcomes[k].written = result.written;
    } catch (...) {
      record_failure(k, verdict_of(std::current_exception()));
    }
    outcomes[k].seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (exit_code != 0 && !batch_options.keep_going) break;
  }
  return finish();
}

std::string summary_table(const std::vector<DeckOutcome>& outcomes) {
  std::string table = fmt::format("  {:<28} {:<15} {:>10} {:>7} {:>7} {:>9} {:>8} {:>8}\n", "deck", "status", "tets",
                                  "mean ρ", "min ρ", "min dih.", "slivers", "time");
  bool stretched = false;
  for (const DeckOutcome& o : outcomes) {
    const std::string label = o.name.empty() ? o.deck_file : o.name;
    // A z-stretched deck's tets are shaped in the meshing space: its figures are given there.
    const std::optional<QualityStats>& q = o.quality_stretched ? o.quality_stretched : o.quality;
    stretched = stretched || o.quality_stretched.has_value();
    if (q) {
      table += fmt::format("  {:<28} {:<15} {:>10} {:>7.3f} {:>7.3f} {:>8.1f}° {:>8} {:>7.2f}s{}\n", label, o.status,
                           q->tet_count, q->rho_mean, q->rho_min, q->dihedral_min_deg, q->sliver_count, o.seconds,
                           o.quality_stretched ? " *" : "");
    } else {
      table += fmt::format("  {:<28} {:<15} {}\n", label, o.status, first_line(o.message));
    }
  }
  if (stretched) table += "  * quality in the meshing space (z x vertical_scale), where the tets were shaped\n";
  return table;
}

std::string summary_json(const std::vector<DeckOutcome>& outcomes) {
  JsonWriter json;
  json.begin_object();
  std::size_t ok = 0;
  for (const DeckOutcome& o : outcomes) ok += o.status == "ok" ? 1 : 0;
  json.field("decks", static_cast<std::uint64_t>(outcomes.size()));
  json.field("ok", static_cast<std::uint64_t>(ok));
  json.key("runs").begin_array();
  for (const DeckOutcome& o : outcomes) {
    json.begin_object();
    json.field("deck", o.deck_file);
    json.field("name", o.name);
    json.field("status", o.status);
    json.field("exit_code", o.exit_code);
    if (!o.message.empty()) json.field("message", o.message);
    json.field("seconds", o.seconds);
    if (o.quality) {
      json.field("tets", static_cast<std::uint64_t>(o.quality->tet_count));
      json.field("points", static_cast<std::uint64_t>(o.quality->point_count));
      json.field("mean_radius_ratio", o.quality->rho_mean);
      json.field("min_radius_ratio", o.quality->rho_min);
      json.field("min_dihedral_deg", o.quality->dihedral_min_deg);
      json.field("max_dihedral_deg", o.quality->dihedral_max_deg);
      json.field("slivers", static_cast<std::uint64_t>(o.quality->sliver_count));
      json.field("slivers_left_meshing_space", static_cast<std::uint64_t>(o.slivers_left));
    }
    if (o.quality_stretched) {
      json.field("mean_radius_ratio_meshing_space", o.quality_stretched->rho_mean);
      json.field("min_dihedral_deg_meshing_space", o.quality_stretched->dihedral_min_deg);
      json.field("slivers_meshing_space", static_cast<std::uint64_t>(o.quality_stretched->sliver_count));
    }
    json.key("written").begin_array();
    for (const std::filesystem::path& file : o.written) json.value(file.string());
    json.end_array();
    json.end_object();
  }
  json.end_array();
  json.end_object();
  return json.str();
}

std::string summary_csv(const std::vector<DeckOutcome>& outcomes) {
  std::string csv =
      "deck,name,status,exit_code,seconds,tets,points,mean_radius_ratio,min_radius_ratio,min_dihedral_deg,"
      "max_dihedral_deg,slivers,mean_radius_ratio_meshing_space,min_dihedral_deg_meshing_space,slivers_meshing_space,"
      "message\n";
  for (const DeckOutcome& o : outcomes) {
    csv += fmt::format("{},{},{},{},{:.3f},", csv_field(o.deck_file), csv_field(o.name), csv_field(o.status),
                       o.exit_code, o.seconds);
    if (o.quality) {
      csv += fmt::format("{},{},{:.6f},{:.6f},{:.4f},{:.4f},{},", o.quality->tet_count, o.quality->point_count,
                         o.quality->rho_mean, o.quality->rho_min, o.quality->dihedral_min_deg,
                         o.quality->dihedral_max_deg, o.quality->sliver_count);
    } else {
      csv += ",,,,,,,";
    }
    if (o.quality_stretched) {
      csv += fmt::format("{:.6f},{:.4f},{},", o.quality_stretched->rho_mean, o.quality_stretched->dihedral_min_deg,
                         o.quality_stretched->sliver_count);
    } else {
      csv += ",,,";
    }
    csv += csv_field(first_line(o.message)) + "\n";
  }
  return csv;
}

}  // namespace tetfront
