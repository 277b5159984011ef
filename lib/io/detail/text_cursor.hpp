// Input helpers shared by the readers: a whole-file read, a text cursor and a binary cursor.
//
// Readers read the whole file into memory once and parse it with std::from_chars (no
// iostreams): a 1M-tet file parses in about a second. The text cursor knows the line and column
// of the token it last read, so every error names "file:line:col"; the binary cursor knows its
// byte offset. Neither ever reads past the end of the buffer: a truncated file is an InputError.
#pragma once

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/error.hpp"

namespace tetfront::io_detail {

// InputLocation builders (designated initializers that skip members warn under -Wextra).
inline InputLocation byte_location(std::string file, std::int64_t offset, std::optional<std::int64_t> element_id = {}) {
  InputLocation where;
  where.file = std::move(file);
  where.byte_offset = offset;
  where.element_id = element_id;
  return where;
}
inline InputLocation element_location(std::string file, std::int64_t element_id) {
  InputLocation where;
  where.file = std::move(file);
  where.element_id = element_id;
  return where;
}

// The whole content of a file. Throws InputError if it is missing or unreadable.
std::string read_whole_file(const std::filesystem::path& path);

// Lower-case extension with the dot (".stl"), "" when there is none.
std::string lower_extension(const std::filesystem::path& path);

class TextCursor {
 public:
  // `comment` starts a comment that runs to the end of the line ('\0': no comments).
  TextCursor(std::string_view text, std::string file, char comment = '\0')
      : text_(text), file_(std::move(file)), comment_(comment) {}

  // True when only whitespace and comments remain.
  bool at_end();
  // Skips whitespace, newlines and comments; then true if the current line still has a token.
  bool line_has_token();

  // Next token, across line ends; empty at the end of the text.
  std::string_view token();
  // Next token on the current line; fails with "expected <what>" if the line has no more.
  std::string_view token_on_line(std::string_view what);

  // Numbers. next_*: the first field of a record (blank lines and comments skipped before it);
  // *_on_line: a further field on the same line. `what` names the field for the message
  // ("expected 3 coordinates after vertex id"). Doubles must be finite.
  template <class Int> Int next_int(std::string_view what) { return parse_int<Int>(token_or_fail(what), what); }
  template <class Int> Int int_on_line(std::string_view what) { return parse_int<Int>(token_on_line(what), what); }
  double next_double(std::string_view what) { return parse_double(token_or_fail(what), what); }
  double double_on_line(std::string_view what) { return parse_double(token_on_line(what), what); }

  // Fails unless `count` records of at least `min_bytes` each fit in the rest of the text:
  // a count read from a damaged file must not make a reader allocate gigabytes.
  void check_count(std::uint64_t count, std::size_t min_bytes, std::string_view what) const;

  // Skips the rest of the current line (extra fields are ignored) and the newline.
  void next_line();
  // The rest of the current line, without the newline; the cursor moves past it.
  std::string_view rest_of_line();

  // Throws InputError at the last token read (or the current position if none yet).
  [[noreturn]] void fail(std::string message, std::optional<std::int64_t> element_id = {}) const;
  InputLocation location() const;
  const std::string& file() const { return file_; }
  std::size_t position() const { return pos_; }
  std::string_view text() const { return text_; }
  // Moves to an absolute position (must be at a line start or inside the current line).
  void skip_bytes(std::size_t count);

 private:
  void skip_blank_in_line();
  void skip_blank_and_lines();
  std::string_view take_token();
  std::string_view token_or_fail(std::string_view what);
  void mark_token_start();

  template <class Int>
  Int parse_int(std::string_view token, std::string_view what) const {
    std::int64_t value = 0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last)
      fail(fmt_expected(what, token, "an integer"));
    if (value < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
        (std::is_unsigned_v<Int> ? static_cast<std::uint64_t>(value) > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())
                                 : value > static_cast<std::int64_t>(std::numeric_limits<Int>::max())))
      fail(fmt_expected(what, token, "an integer in range"));
    return static_cast<Int>(value);
  }
  double parse_double(std::string_view token, std::string_view what) const;
  static std::string fmt_expected(std::string_view what, std::string_view token, std::string_view kind);

  std::string_view text_;
  std::string file_;
  char comment_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;
  std::size_t line_start_ = 0;
  std::int64_t token_line_ = 1;
  std::int64_t token_column_ = 1;
};

// Little-endian binary reads with bounds checks; errors carry the byte offset.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view data, std::string file, std::size_t pos = 0)
      : data_(data), file_(std::move(file)), pos_(pos) {}

  template <class T>
  T read(std::string_view what) {
    static_assert(std::is_arithmetic_v<T>);
    require(sizeof(T), what);
    T value;
    std::memcpy(&value, data_.data() + pos_, sizeof(T));
    if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) value = byte_swapped(value);
    pos_ += sizeof(T);
    return value;
  }
  template <class T>
  T read_swapped(std::string_view what, bool big_endian) {
    T value = read<T>(what);
    return big_endian ? byte_swapped(value) : value;
  }
  // Fails with "file truncated: expected <what>" unless `bytes` more bytes are there.
  void require(std::size_t bytes, std::string_view what) const;
  [[noreturn]] void fail(std::string message, std::optional<std::int64_t> element_id = {}) const;
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }

  template <class T>
  static T byte_swapped(T value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

 private:
  std::string_view data_;
  std::string file_;
  std::size_t pos_;
};

}  // namespace tetfront::io_detail
