#include "core/error.hpp"

#include "core/assert.hpp"

#include <fmt/format.h>

namespace tetfront {

std::string format_location(const InputLocation& where) {
  std::string text = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line) {
    text += fmt::format(":{}", *where.line);
    if (where.column) text += fmt::format(":{}", *where.column);
  } else if (where.byte_offset) {
    text += fmt::format(": byte {}", *where.byte_offset);
  }
  if (where.element_id) text += fmt::format(": element {}", *where.element_id);
  return text;
}

std::string printable_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += ch;
    }
  }
  return out;
}

namespace {
std::string compose(const InputLocation& where, const std::string& message, const std::string& hint) {
  std::string text = printable_text(format_location(where)) + ": " + message;
  if (!hint.empty()) text += " (" + hint + ")";
  return text;
}
}  // namespace

// Input text quoted in a message (a key, a token, a file name) may hold any byte: escaped, so
// that the message stays one printable line.
InputError::InputError(InputLocation where, std::string message, std::string hint)
    : std::runtime_error(compose(where, printable_text(message), printable_text(hint))),
      where_(std::move(where)),
      message_(printable_text(message)),
      hint_(printable_text(hint)) {
  where_.file = printable_text(where_.file);
}

void require_option(bool ok, const char* stage, const char* option, double value, const char* range) {
  if (ok) return;
  throw InternalError(fmt::format("{}: option {} = {} is out of {}; the deck checks every option it sets, so this is a "
                                  "bug in tetfront: please send the deck",
                                  stage, option, value, range));
}

void assertion_failed(const char* stage, const char* condition, const char* file, int line, const std::string& ids) {
  throw InternalError(fmt::format("{}: internal error: invariant `{}` broken ({}:{}){}{}; this is a bug in tetfront, "
                                  "please send the deck and its input files",
                                  stage, condition, file, line, ids.empty() ? "" : ": ", ids));
}

}  // namespace tetfront
