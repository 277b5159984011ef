#include "coastal/detail/text_fields.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace tetfront::coastal::detail {

std::vector<TextField> split_fields(std::string_view line, bool* comment_only) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const std::size_t hash = line.find('#');
  const bool has_comment = hash != std::string_view::npos;
  if (has_comment) line = line.substr(0, hash);
  std::vector<TextField> fields;
  const auto is_blank = [](char c) { return c == ' ' || c == '\t'; };
  const auto is_separator = [](char c) { return c == ',' || c == ';'; };
  std::size_t pos = 0;
  bool after_separator = false;  // an empty field between two commas is still a field
  while (pos < line.size()) {
    while (pos < line.size() && is_blank(line[pos])) ++pos;
    if (pos >= line.size()) break;
    if (is_separator(line[pos])) {
      if (after_separator || fields.empty()) fields.push_back({line.substr(pos, 0), static_cast<std::int64_t>(pos) + 1});
      after_separator = true;
      ++pos;
      continue;
    }
    const std::size_t start = pos;
    while (pos < line.size() && !is_blank(line[pos]) && !is_separator(line[pos])) ++pos;
    fields.push_back({line.substr(start, pos - start), static_cast<std::int64_t>(start) + 1});
    after_separator = false;
  }
  if (comment_only) *comment_only = has_comment && fields.empty();
  return fields;
}

bool parse_finite(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars rejects '+'
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

bool looks_numeric(std::string_view text) {
  if (text.empty()) return false;
  const unsigned char c = static_cast<unsigned char>(text.front());
  if (std::isdigit(c) || c == '-' || c == '+' || c == '.') return true;
  const auto lower = [&](std::size_t k) { return static_cast<char>(std::tolower(static_cast<unsigned char>(text[k]))); };
  return text.size() >= 3 && ((lower(0) == 'n' && lower(1) == 'a' && lower(2) == 'n') ||
                              (lower(0) == 'i' && lower(1) == 'n' && lower(2) == 'f'));
}

InputError error_at(const std::string& file, std::int64_t line, std::int64_t column, std::string message,
                    std::string hint) {
  InputLocation where = location_in(file);
  where.line = line;
  where.column = column;
  return InputError(std::move(where), std::move(message), std::move(hint));
}

}  // namespace tetfront::coastal::detail
