// CSV outline reader: "x,y[,tag]" vertex lines, rings separated by blank lines, "ring" lines or
// whole-line comments (the format is described at read_outline). One pass, O(lines).
#include <cctype>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "coastal/detail/outline_readers.hpp"
#include "coastal/detail/text_fields.hpp"
#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

bool equals_word(std::string_view text, std::string_view word) {
  if (text.size() != word.size()) return false;
  for (std::size_t k = 0; k < text.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(text[k])) != word[k]) return false;
  return true;
}

bool is_header(const std::vector<TextField>& fields) {
  return (fields.size() == 2 || fields.size() == 3) && equals_word(fields[0].text, "x") && equals_word(fields[1].text, "y") &&
         (fields.size() == 2 || equals_word(fields[2].text, "tag"));
}

}  // namespace

Outline read_csv_outline(const std::filesystem::path& file, std::string_view default_tag) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(location_in(name), "cannot open the outline file", "check the path and its permissions");
  Outline outline;
  outline.source = name;
  TagTable tags;
  Tag current_tag = 0;  // 0: no vertex yet, the first takes default_tag
  plan::Ring ring;
  std::int64_t ring_line = 0;  // line of the current ring's first vertex

  const auto finish_ring = [&]() {
    if (ring.points.empty()) return;
    drop_closing_vertex(ring);
    if (ring.points.size() < 3) {
      throw error_at(name, ring_line, 1, fmt::format("the ring starting here has {} distinct vertices", ring.points.size()),
                     "a ring needs at least 3; rings are separated by blank lines or 'ring' lines");
    }
    outline.rings.push_back(std::move(ring));
    ring = {};
  };

  std::string line;
  std::int64_t line_number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++line_number;
    bool comment_only = false;
    const std::vector<TextField> fields = split_fields(line, &comment_only);
    if (fields.empty() || (fields.size() == 1 && equals_word(fields[0].text, "ring"))) {
      finish_ring();
      continue;
    }
    if (header_allowed && is_header(fields)) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (fields.size() < 2 || fields.size() > 3) {
      throw error_at(name, line_number, fields.size() > 3 ? fields[3].column : fields[0].column,
                     fmt::format("expected x,y or x,y,tag, found {} fields", fields.size()),
                     "one vertex per line; separate rings by a blank line");
    }
    double xy[2];
    for (int k = 0; k < 2; ++k) {
      if (!parse_finite(fields[k].text, xy[k])) {
        throw error_at(name, line_number, fields[k].column, fmt::format("'{}' is not a finite number", fields[k].text),
                       "coordinates must be plain numbers");
      }
    }
    if (fields.size() == 3) {
      if (fields[2].text.empty()) {
        throw error_at(name, line_number, fields[2].column, "empty tag", "leave the tag out to repeat the previous one");
      }
      current_tag = tags.id_of(fields[2].text);
    } else if (current_tag == 0) {
      current_tag = tags.id_of(default_tag);
    }
    if (ring.points.empty()) ring_line = line_number;
    append_vertex(ring, {xy[0], xy[1]}, current_tag);
  }
  finish_ring();
  outline.tag_names = tags.names();
  return outline;
}

}  // namespace tetfront::coastal::detail
