// The three kinds of failure a user can meet (style.md section 5) and the exit codes the CLI
// maps them to. Library code throws these; only app/ catches them, prints one line and exits.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tetfront {

// Process exit codes, documented in the README and in `tetfront --help`.
enum class ExitCode : int {
  Ok = 0,
  BadInput = 2,        // deck or mesh file malformed, missing, out of range
  MeshingFailed = 3,   // the algorithm could not produce a valid mesh (region named)
  InternalError = 4,   // a bug: an invariant broke; please send the deck
  NotImplemented = 5,  // the deck needs a stage this build does not have yet
  CheckFailed = 6,     // `check` found an invalid mesh
  Different = 7,       // `compare` found the mesh different from the golden one
};

// Where in an input file a problem sits. Every field is optional: a binary file has a byte
// offset instead of a line, a mesh error has an element id instead of a column.
struct InputLocation {
  std::string file;
  std::optional<std::int64_t> line;          // 1-based
  std::optional<std::int64_t> column;        // 1-based
  std::optional<std::int64_t> byte_offset;   // 0-based, for binary files
  std::optional<std::int64_t> element_id;    // 0-based id in the file's own numbering
};

// An InputLocation naming only a file (line and column unknown).
inline InputLocation location_in(std::string file) {
  InputLocation where;
  where.file = std::move(file);
  return where;
}

// Bad input: a deck or a mesh file the user has to fix. what() is the full one-line message
// "file:line:col: message (hint)".
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, std::string message, std::string hint = {});
  const InputLocation& where() const { return where_; }
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }

 private:
  InputLocation where_;
  std::string message_;
  std::string hint_;
};

// The algorithm could not produce a valid mesh; nothing was written.
class MeshingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The deck asks for a stage that is not built yet.
class NotImplementedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run's mesh differs from its golden one beyond the deck's `regress` tolerances (the files
// were written; exit code 7).
class DifferenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A broken invariant: a bug in tetfront, not the user's fault.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// `text` with its control bytes (but newline and tab) and DEL as \xNN: input quoted in a
// message cannot garble the terminal or the log. Every InputError's message and hint pass here.
std::string printable_text(std::string_view text);

// Throws InternalError unless `ok`: a stage option (or a value derived from checked input) is
// out of its range, which the deck's checks should have made impossible. The message names the
// stage, the option, its value and its range: "sizing: option power = 9 is out of [1, 8]".
void require_option(bool ok, const char* stage, const char* option, double value, const char* range);

// Formats "file:line:col" (as much of it as is known) for messages.
std::string format_location(const InputLocation& where);

}  // namespace tetfront
