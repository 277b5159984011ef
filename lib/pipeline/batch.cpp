#include "pipeline/batch.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <sstream>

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
  } catch (const DifferenceError& e) {
    v = {ExitCode::Different, "different", e.what(), fmt::format("regression: {}", e.what())};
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

namespace {

// One deck meshed: its outcome, the error (if any) logged as it happens.
DeckOutcome mesh_one(const deck::Deck& deck, DeckOutcome outcome, const RunOptions& run_options) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const RunResult result = run_deck(deck, run_options);
    outcome.status = "ok";
    outcome.quality = result.quality;
    outcome.quality_stretched = result.quality_stretched;
    outcome.slivers_left = result.slivers_left.size();
    outcome.written = result.written;
  } catch (...) {
    const ErrorVerdict verdict = verdict_of(std::current_exception());
    spdlog::error("{}", verdict.log_line);
    outcome = failed(outcome.deck_file, outcome.name, verdict);
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

// A child process's outcome goes back to the batch through a pipe, one field a line (the
// summary's fields only; line breaks in the message escaped).
std::string encode(const DeckOutcome& o) {
  std::string message;
  for (char c : o.message) message += c == '\n' ? std::string("\\n") : c == '\\' ? std::string("\\\\") : std::string(1, c);
  std::string text = fmt::format("{}\n{}\n{:.17g}\n{}\n{}\n", o.status, o.exit_code, o.seconds, message, o.slivers_left);
  for (const std::optional<QualityStats>* q : {&o.quality, &o.quality_stretched}) {
    if (!*q) {
      text += "-\n";
      continue;
    }
    const QualityStats& x = **q;
    text += fmt::format("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {}\n", x.tet_count, x.point_count, x.rho_mean, x.rho_min,
                        x.dihedral_min_deg, x.dihedral_max_deg, x.sliver_count);
  }
  for (const std::filesystem::path& file : o.written) text += file.string() + "\n";
  return text;
}

void decode(const std::string& text, DeckOutcome& o) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, o.status);
  std::getline(in, line), o.exit_code = std::stoi(line);
  std::getline(in, line), o.seconds = std::stod(line);
  std::getline(in, line);
  o.message.clear();
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size()) o.message += line[++i] == 'n' ? '\n' : line[i];
    else o.message += line[i];
  }
  std::getline(in, line), o.slivers_left = std::stoul(line);
  for (std::optional<QualityStats>* q : {&o.quality, &o.quality_stretched}) {
    std::getline(in, line);
    if (line == "-") continue;
    QualityStats x;
    std::istringstream fields(line);
    fields >> x.tet_count >> x.point_count >> x.rho_mean >> x.rho_min >> x.dihedral_min_deg >> x.dihedral_max_deg >>
        x.sliver_count;
    *q = x;
  }
  while (std::getline(in, line)) o.written.emplace_back(line);
}

// Runs the decks marked in `todo` in up to `jobs` child processes at once (fork: the program is
// single-threaded, each child meshes one deck and reports through a pipe). Without keep_going,
// no new deck starts after one failed; the running ones finish.
void mesh_in_processes(const std::vector<std::optional<deck::Deck>>& decks, std::vector<DeckOutcome>& outcomes,
                       RunOptions run_options, const BatchOptions& batch_options) {
  run_options.progress = nullptr;  // several children cannot share one progress line
  struct Child {
    pid_t pid;
    int fd;
    std::size_t deck;
  };
  std::vector<Child> running;
  std::size_t next = 0;
  bool stop = false;
  auto collect = [&](Child child) {
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = read(child.fd, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
    close(child.fd);
    int status = 0;
    waitpid(child.pid, &status, 0);
    DeckOutcome& o = outcomes[child.deck];
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !text.empty()) {
      decode(text, o);
    } else {
      o.status = "internal error";
      o.exit_code = static_cast<int>(ExitCode::InternalError);
      o.message = WIFSIGNALED(status) ? fmt::format("the process meshing it ended by signal {}", WTERMSIG(status))
                                      : "the process meshing it ended without a result";
      spdlog::error("{}: {}", o.deck_file, o.message);
    }
    if (o.exit_code != 0 && !batch_options.keep_going) stop = true;
  };
  for (;;) {
    while (!stop && running.size() < static_cast<std::size_t>(batch_options.jobs) && next < decks.size()) {
      const std::size_t k = next++;
      if (!decks[k]) continue;
      int fds[2];
      if (pipe(fds) != 0) throw InternalError("batch: pipe() failed");
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw InternalError("batch: fork() failed");
      if (pid == 0) {
        close(fds[0]);
        spdlog::set_pattern(fmt::format("%^[%l]%$ [{}] %v", outcomes[k].name));
        const std::string text = encode(mesh_one(*decks[k], outcomes[k], run_options));
        std::size_t done = 0;
        while (done < text.size()) {
          const ssize_t n = write(fds[1], text.data() + done, text.size() - done);
          if (n <= 0) _exit(1);
          done += static_cast<std::size_t>(n);
        }
        spdlog::default_logger()->flush();
        _exit(0);
      }
      close(fds[1]);
      running.push_back({pid, fds[0], k});
    }
    if (running.empty()) break;
    // The oldest first: outcomes are kept by deck, so the order only decides who waits.
    const Child child = running.front();
    running.erase(running.begin());
    collect(child);
  }
}

}  // namespace

int run_batch(const std::vector<std::string>& deck_files, const RunOptions& run_options,
              const BatchOptions& batch_options) {
  check_summary_file(batch_options.summary_file);
  std::vector<DeckOutcome> outcomes(deck_files.size());
  std::vector<std::optional<deck::Deck>> decks(deck_files.size());
  // The exit code is the first failed deck's, in the order given.
  const auto first_failure = [&] {
    for (const DeckOutcome& o : outcomes)
      if (o.exit_code != 0) return o.exit_code;
    return 0;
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
    return first_failure();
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
      const ErrorVerdict verdict = verdict_of(std::current_exception());
      spdlog::error("{}", verdict.log_line);
      outcomes[k] = failed(deck_files[k], outcomes[k].name, verdict);
    }
  }
  if (first_failure() != 0 && !batch_options.keep_going) return finish();

  if (batch_options.jobs > 1) {
    mesh_in_processes(decks, outcomes, run_options, batch_options);
    return finish();
  }
  for (std::size_t k = 0; k < deck_files.size(); ++k) {
    if (!decks[k]) continue;
    outcomes[k] = mesh_one(*decks[k], outcomes[k], run_options);
    if (outcomes[k].exit_code != 0 && !batch_options.keep_going) break;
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
