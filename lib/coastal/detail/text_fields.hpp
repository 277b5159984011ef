// Splitting the lines of the small text formats (XYZ soundings, CSV outlines) into fields with
// their 1-based columns, for line:column errors. A field ends at a comma, a semicolon, a tab
// or a space (runs of blanks count once; blanks around a comma are ignored); '#' starts a
// comment that runs to the end of the line; a trailing '\r' (Windows line ends) is dropped.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace tetfront::coastal::detail {

// An InputError at line:column (1-based) of a text file.
InputError error_at(const std::string& file, std::int64_t line, std::int64_t column, std::string message,
                    std::string hint);

struct TextField {
  std::string_view text;
  std::int64_t column = 1;  // 1-based column of the field's first character
};

// The fields of one line (empty for a blank or comment-only line). `comment_only` tells whether
// the line held a '#' comment and nothing else.
std::vector<TextField> split_fields(std::string_view line, bool* comment_only = nullptr);

// The field as a finite double, or false (not a number, trailing junk, NaN or infinite).
bool parse_finite(std::string_view text, double& value);

// True when the field starts like a number (digit, sign, '.', or "nan"/"inf"): used to tell a
// header word from a mistyped number.
bool looks_numeric(std::string_view text);

}  // namespace tetfront::coastal::detail
