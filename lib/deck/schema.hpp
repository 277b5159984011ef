// The deck schema: ONE table that lists every key a deck may contain, with its type, unit,
// default, range and a one-line meaning. It is the single source for
//   - unknown-key rejection: a map at path P accepts exactly the keys whose path is P.<name>,
//     and a typo gets the nearest valid key as a suggestion ("did you mean ...");
//   - range checks: the reader checks every number against the range stored here;
//   - the reference: docs/deck.md lists every key path with this data, and a unit test keeps the
//     two in step (every schema key documented, every documented key in the schema).
//
// Key paths are dotted, with "[]" for the items of a list: "sizing.clustering[].courant.C".
// The table is static constant data (no state); lookups are linear scans over ~90 entries,
// which is negligible next to reading a YAML file.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tetfront::deck {

// What a key's value must look like. The reader checks it; the docs print type_name().
enum class KeyType {
  Map,           // a YAML map of further keys (a section)
  ListOfMaps,    // a YAML sequence whose items are maps of the keys "<path>[].<name>"
  Integer,       // a whole number
  Number,        // a finite real number
  Boolean,       // true or false (yes/no, on/off are accepted too)
  String,        // free text
  Tag,           // a boundary tag name: [A-Za-z_][A-Za-z0-9_.-]*
  File,          // a path to an existing file, relative to the deck's directory
  Point,         // [x, y, z]
  Box,           // [[xmin, ymin, zmin], [xmax, ymax, zmax]]
  Choice,        // one of the words in KeyInfo::choices
  SpacingOrWord, // a number > 0, or the word `from_surface`
  OutputList,    // a sequence of file names or {file, format} maps
  ReportPath,    // a file name, or `false` for no report
};

// A closed, open or half-open interval of allowed numbers; infinite ends mean "no bound".
struct NumericRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_inclusive = true;
  bool high_inclusive = true;

  bool contains(double value) const;
  bool is_unbounded() const;
};

struct KeyInfo {
  std::string_view path;          // "sizing.clustering[].courant.C"
  KeyType type;
  std::string_view unit;          // "length" (the deck's units), "s", "deg", "-" for none...
  std::string_view default_text;  // "1.3", "required", "none", or a rule ("8 × seeding.interval")
  NumericRange range;             // for Integer and Number keys; unbounded otherwise
  std::string_view choices;       // for Choice keys: "depth|elevation"
  std::string_view meaning;       // one line
};

// The whole table, in document order (sections in deck order, keys in a sensible order).
std::span<const KeyInfo> deck_schema();

// The entry for a key path, or nullptr.
const KeyInfo* find_key(std::string_view path);

// The names (last path component) of the keys allowed directly inside the map at `parent`
// ("" for the top level, "sizing.clustering[]" for a clustering item), in table order.
std::vector<std::string_view> child_keys(std::string_view parent);

// Every key path whose last component is `name`, e.g. "interval" -> {"seeding.interval"}:
// used to tell a user that a key sits in the wrong section.
std::vector<std::string_view> paths_ending_with(std::string_view name);

// "number", "[x, y, z]", "one of: depth, elevation", ... for docs and messages.
std::string type_name(const KeyInfo& key);

// "> 0", "[0, 0.001]", "(1, 10]", "≥ 1", or "" when unbounded.
std::string range_text(const NumericRange& range);

}  // namespace tetfront::deck
