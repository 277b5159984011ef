// The checked reading of YAML nodes against the schema: every accessor knows the key's schema
// path (for its type and range) and its display path (for messages, with list indices), and
// every failure throws InputError at the offending node's line:column (1-based).
//
// A Section is a YAML map whose keys have all been checked on construction: unknown keys fail
// with a suggestion, duplicate keys fail naming the first occurrence. Lookups then cannot meet
// a key the schema does not have; asking for one is a bug (InternalError).
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "deck/deck.hpp"
#include "deck/schema.hpp"

namespace tetfront::deck::detail {

class Reader;

// One key's value, with where it is and what it is called.
struct Entry {
  YAML::Node value;
  YAML::Mark key_mark;       // where the key is; used when the value itself has no position
  std::string schema_path;   // "sizing.clustering[].spacing"
  std::string display_path;  // "sizing.clustering[2].spacing"
  const KeyInfo* info = nullptr;
};

class Section {
 public:
  Section(const Reader& reader, YAML::Node map, YAML::Mark mark, std::string schema_path,
          std::string display_path);

  std::optional<Entry> find(std::string_view key) const;
  bool has(std::string_view key) const { return find(key).has_value(); }
  // The key's entry; a missing key fails at the map's position.
  Entry require(std::string_view key) const;
  // Exactly one of `keys` is present: returns it; none or several fail with a message listing them.
  std::string exactly_one_of(std::initializer_list<std::string_view> keys) const;

  YAML::Mark mark() const { return mark_; }
  DeckMark deck_mark() const;
  const std::string& display_path() const { return display_path_; }
  // "in the deck" at the top level, "in sizing.clustering[2]" below.
  std::string where_text() const;

 private:
  struct Key {
    std::string name;
    YAML::Node key;
    YAML::Node value;
  };
  const Reader* reader_;
  YAML::Mark mark_;
  std::string schema_path_;
  std::string display_path_;
  std::vector<Key> keys_;  // in file order
};

class Reader {
 public:
  // `file_label` names the deck in messages; `base_dir` anchors relative file paths.
  Reader(std::string file_label, std::filesystem::path base_dir);

  [[noreturn]] void fail(const YAML::Mark& mark, std::string message, std::string hint = {}) const;
  [[noreturn]] void fail(const Entry& entry, std::string message, std::string hint = {}) const;
  [[noreturn]] void fail(DeckMark mark, std::string message, std::string hint = {}) const;

  // The value's position, or the key's when the value is empty.
  YAML::Mark mark_of(const Entry& entry) const;

  // The top-level map of a document.
  Section root(const YAML::Node& document) const;
  // A value that must be a map of the schema's keys at entry.schema_path.
  Section section(const Entry& entry) const;
  // A value that must be a sequence of maps ("<path>[].<key>"); may be empty.
  std::vector<Section> list_of_maps(const Entry& entry) const;

  double number(const Entry& entry) const;  // finite, in the schema's range
  int integer(const Entry& entry) const;    // whole, in the schema's range
  std::uint64_t unsigned64(const Entry& entry) const;
  bool boolean(const Entry& entry) const;
  std::string string(const Entry& entry) const;       // any non-empty scalar
  std::string tag(const Entry& entry) const;          // [A-Za-z_][A-Za-z0-9_.-]*
  std::string choice(const Entry& entry) const;       // one of the schema's choices
  DeckPoint point(const Entry& entry) const;          // [x, y, z]
  std::filesystem::path existing_file(const Entry& entry) const;  // absolute, a regular file

  // Element `index` of a sequence value, named "<display>[index]" for messages.
  Entry item(const Entry& list, std::size_t index, std::string_view schema_suffix = "[]") const;

  const std::string& file_label() const { return file_label_; }
  static DeckMark to_deck_mark(const YAML::Mark& mark);

 private:
  void check_range(const Entry& entry, double value) const;
  void check_type(const Entry& entry, KeyType expected) const;

  std::string file_label_;
  std::filesystem::path base_dir_;
};

// The key's info, or InternalError when the parser asks for a path the schema lacks.
const KeyInfo& schema_entry(std::string_view path);

// "got 'abc'", "got a map", "got a list", "got nothing": what a wrong value was.
std::string describe_value(const YAML::Node& value);

}  // namespace tetfront::deck::detail
