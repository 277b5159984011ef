#include "io/detail/text_cursor.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

namespace tetfront::io_detail {

namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_space(char c) { return is_blank(c) || c == '\n'; }
}  // namespace

std::string read_whole_file(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(location_in(path.string()), "is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(path, error);
    throw InputError(location_in(path.string()), exists ? "cannot open the file for reading" : "file not found");
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(location_in(path.string()), "cannot read the file");
  if (size == 0) throw InputError(location_in(path.string()), "the file is empty (0 bytes)");
  in.seekg(0, std::ios::beg);
  std::string content(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(content.data(), size))
    throw InputError(location_in(path.string()), "cannot read the file");
  return content;
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void TextCursor::skip_blank_in_line() {
  while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
  if (comment_ != '\0' && pos_ < text_.size() && text_[pos_] == comment_)
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
}

void TextCursor::skip_blank_and_lines() {
  for (;;) {
    skip_blank_in_line();
    if (pos_ < text_.size() && text_[pos_] == '\n') {
      ++pos_;
      ++line_;
      line_start_ = pos_;
      continue;
    }
    return;
  }
}

bool TextCursor::at_end() {
  skip_blank_and_lines();
  return pos_ >= text_.size();
}

bool TextCursor::line_has_token() {
  skip_blank_in_line();
  return pos_ < text_.size() && text_[pos_] != '\n';
}

void TextCursor::mark_token_start() {
  token_line_ = line_;
  token_column_ = static_cast<std::int64_t>(pos_ - line_start_) + 1;
}

std::string_view TextCursor::take_token() {
  mark_token_start();
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

std::string_view TextCursor::token() {
  skip_blank_and_lines();
  if (pos_ >= text_.size()) {
    mark_token_start();
    return {};
  }
  return take_token();
}

std::string_view TextCursor::token_or_fail(std::string_view what) {
  const std::string_view t = token();
  if (t.empty()) fail(fmt::format("unexpected end of file: expected {}", what));
  return t;
}

std::string_view TextCursor::token_on_line(std::string_view what) {
  if (!line_has_token()) {
    mark_token_start();
    fail(fmt::format("expected {} (the line ends)", what));
  }
  return take_token();
}

void TextCursor::next_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }
}

std::string_view TextCursor::rest_of_line() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view rest = text_.substr(start, pos_ - start);
  if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
  next_line();
  return rest;
}

void TextCursor::skip_bytes(std::size_t count) {
  const std::size_t target = std::min(text_.size(), pos_ + count);
  while (pos_ < target) {
    if (text_[pos_] == '\n') {
      ++line_;
      line_start_ = pos_ + 1;
    }
    ++pos_;
  }
}

void TextCursor::check_count(std::uint64_t count, std::size_t min_bytes, std::string_view what) const {
  // The last record may lack its newline: one byte fewer than min_bytes.
  const std::size_t remaining = text_.size() - pos_ + 1;
  if (count > remaining / std::max<std::size_t>(min_bytes, 1))
    fail(fmt::format("the file declares {} {} but is too short to hold them (truncated?)", count, what));
}

InputLocation TextCursor::location() const {
  InputLocation where = location_in(file_);
  where.line = token_line_;
  where.column = token_column_;
  return where;
}

void TextCursor::fail(std::string message, std::optional<std::int64_t> element_id) const {
  InputLocation where = location();
  where.element_id = element_id;
  throw InputError(std::move(where), std::move(message));
}

std::string TextCursor::fmt_expected(std::string_view what, std::string_view token, std::string_view kind) {
  constexpr std::size_t kShown = 40;
  const std::string shown(token.substr(0, kShown));
  return fmt::format("expected {} ({}), got '{}{}'", what, kind, shown, token.size() > kShown ? "..." : "");
}

double TextCursor::parse_double(std::string_view token, std::string_view what) const {
  double value = 0.0;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range) {
    // Subnormal values come back out of range from from_chars; strtod rounds them correctly
    // (and returns +-HUGE_VAL for overflow, rejected below).
    const std::string copy(first, last);
    value = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(value) || std::fabs(value) >= HUGE_VAL) fail(fmt_expected(what, token, "a finite number"));
    return value;
  }
  if (error != std::errc() || end != last) fail(fmt_expected(what, token, "a number"));
  if (!std::isfinite(value)) fail(fmt_expected(what, token, "a finite number"));
  return value;
}

void BinaryCursor::require(std::size_t bytes, std::string_view what) const {
  if (bytes > data_.size() - pos_)
    fail(fmt::format("file truncated: expected {} ({} bytes) but only {} bytes remain", what, bytes, data_.size() - pos_));
}

void BinaryCursor::fail(std::string message, std::optional<std::int64_t> element_id) const {
  InputLocation where = byte_location(file_, static_cast<std::int64_t>(pos_), element_id);
  throw InputError(std::move(where), std::move(message));
}

}  // namespace tetfront::io_detail
