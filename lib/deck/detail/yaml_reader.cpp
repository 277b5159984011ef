#include "deck/detail/yaml_reader.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <system_error>

#include "deck/detail/suggest.hpp"

namespace tetfront::deck::detail {
namespace {

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

bool is_null_mark(const YAML::Mark& mark) { return mark.line < 0 || mark.column < 0; }

std::optional<double> parse_double(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

bool is_tag_name(std::string_view text) {
  auto head = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  auto tail = [&](char c) { return head(c) || (c >= '0' && c <= '9') || c == '.' || c == '-'; };
  if (text.empty() || !head(text.front())) return false;
  for (char c : text)
    if (!tail(c)) return false;
  return true;
}

std::vector<std::string_view> split_choices(std::string_view choices) {
  std::vector<std::string_view> words;
  while (!choices.empty()) {
    const auto bar = choices.find('|');
    words.push_back(choices.substr(0, bar));
    if (bar == std::string_view::npos) break;
    choices.remove_prefix(bar + 1);
  }
  return words;
}

std::string join(const std::vector<std::string_view>& words, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) text += separator;
    text += words[i];
  }
  return text;
}

// The hint for an unknown key: a near spelling here, else the section it belongs in, else the
// list of valid keys at this level.
std::string unknown_key_hint(std::string_view name, std::string_view schema_parent) {
  const std::vector<std::string_view> here = child_keys(schema_parent);
  if (auto near = nearest_word(name, here)) return fmt::format("did you mean '{}'?", *near);
  const std::vector<std::string_view> elsewhere = paths_ending_with(name);
  if (!elsewhere.empty())
    return fmt::format("'{}' belongs in {}", name, join(elsewhere, " or "));
  return fmt::format("valid keys here: {}", join(here, ", "));
}

}  // namespace

const KeyInfo& schema_entry(std::string_view path) {
  const KeyInfo* info = find_key(path);
  if (info == nullptr)
    throw InternalError(fmt::format("deck parser asked for key '{}', which the schema lacks", path));
  return *info;
}

std::string describe_value(const YAML::Node& value) {
  if (!value.IsDefined() || value.IsNull()) return "nothing";
  if (value.IsMap()) return "a map";
  if (value.IsSequence()) return "a list";
  return fmt::format("'{}'", value.Scalar());
}

// ---------------------------------------------------------------------------------------------

Section::Section(const Reader& reader, YAML::Node map, YAML::Mark mark, std::string schema_path,
                 std::string display_path)
    : reader_(&reader),
      mark_(mark),
      schema_path_(std::move(schema_path)),
      display_path_(std::move(display_path)) {
  if (!map.IsMap()) return;  // a null value is an empty section: every key takes its default
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar())
      reader_->fail(key.Mark(), fmt::format("expected a key name {}, got {}", where_text(),
                                            describe_value(key)));
    const std::string name = key.Scalar();
    if (find_key(join_path(schema_path_, name)) == nullptr)
      reader_->fail(key.Mark(), fmt::format("unknown key '{}' {}", name, where_text()),
                    unknown_key_hint(name, schema_path_));
    for (const Key& earlier : keys_) {
      if (earlier.name == name) {
        const YAML::Mark first = earlier.key.Mark();
        reader_->fail(key.Mark(), fmt::format("duplicate key '{}' {}", name, where_text()),
                      fmt::format("first given at line {}, column {}", first.line + 1,
                                  first.column + 1));
      }
    }
    keys_.push_back({name, key, it->second});
  }
}

std::string Section::where_text() const {
  return display_path_.empty() ? "in the deck" : "in " + display_path_;
}

DeckMark Section::deck_mark() const { return Reader::to_deck_mark(mark_); }

std::optional<Entry> Section::find(std::string_view key) const {
  const std::string schema_path = join_path(schema_path_, key);
  const KeyInfo& info = schema_entry(schema_path);
  for (const Key& k : keys_)
    if (k.name == key) return Entry{k.value, k.key.Mark(), schema_path, join_path(display_path_, key), &info};
  return std::nullopt;
}

Entry Section::require(std::string_view key) const {
  if (auto entry = find(key)) return *entry;
  const KeyInfo& info = schema_entry(join_path(schema_path_, key));
  reader_->fail(mark_, fmt::format("missing required key '{}' {}", key, where_text()),
                fmt::format("{}: {} ({})", key, info.meaning, type_name(info)));
}

std::string Section::exactly_one_of(std::initializer_list<std::string_view> keys) const {
  std::vector<std::string_view> present;
  const Key* second = nullptr;
  for (const Key& k : keys_) {
    for (std::string_view wanted : keys) {
      if (k.name == wanted) {
        present.push_back(wanted);
        if (present.size() == 2) second = &k;
      }
    }
  }
  const std::string options = join(std::vector<std::string_view>(keys), ", ");
  const std::string subject = display_path_.empty() ? std::string("the deck") : display_path_;
  if (present.empty())
    reader_->fail(mark_, fmt::format("{} needs exactly one of {}; found none", subject, options));
  if (present.size() > 1)
    reader_->fail(second->key.Mark(),
                  fmt::format("{} needs exactly one of {}; found {}", subject, options,
                              join(present, " and ")),
                  "keep one of them");
  return std::string(present.front());
}

// ---------------------------------------------------------------------------------------------

Reader::Reader(std::string file_label, std::filesystem::path base_dir)
    : file_label_(std::move(file_label)), base_dir_(std::move(base_dir)) {}

DeckMark Reader::to_deck_mark(const YAML::Mark& mark) {
  if (is_null_mark(mark)) return {};
  return {mark.line + 1, mark.column + 1};
}

void Reader::fail(const YAML::Mark& mark, std::string message, std::string hint) const {
  InputLocation where = location_in(file_label_);
  if (!is_null_mark(mark)) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  } else {
    where.line = 1;
    where.column = 1;
  }
  throw InputError(std::move(where), std::move(message), std::move(hint));
}

void Reader::fail(const Entry& entry, std::string message, std::string hint) const {
  fail(mark_of(entry), std::move(message), std::move(hint));
}

void Reader::fail(DeckMark mark, std::string message, std::string hint) const {
  YAML::Mark yaml_mark;
  yaml_mark.line = mark.line - 1;
  yaml_mark.column = mark.column - 1;
  fail(yaml_mark, std::move(message), std::move(hint));
}

YAML::Mark Reader::mark_of(const Entry& entry) const {
  if (entry.value.IsDefined() && !entry.value.IsNull() && !is_null_mark(entry.value.Mark()))
    return entry.value.Mark();
  return entry.key_mark;
}

Section Reader::root(const YAML::Node& document) const {
  const YAML::Mark start;  // line 0, column 0
  if (!document.IsDefined() || document.IsNull())
    fail(start, "the deck is empty", "a deck is a map with at least `tetfront: 1` and `domain:`");
  if (!document.IsMap())
    fail(document.Mark(),
         fmt::format("the deck must be a map of keys (tetfront, domain, ...), got {}",
                     describe_value(document)));
  return Section(*this, document, document.Mark(), "", "");
}

Section Reader::section(const Entry& entry) const {
  check_type(entry, KeyType::Map);
  if (!entry.value.IsNull() && !entry.value.IsMap())
    fail(entry, fmt::format("expected a map for {}, got {}", entry.display_path,
                            describe_value(entry.value)));
  return Section(*this, entry.value, mark_of(entry), entry.schema_path, entry.display_path);
}

Entry Reader::item(const Entry& list, std::size_t index, std::string_view schema_suffix) const {
  Entry element{list.value[index], list.key_mark, list.schema_path + std::string(schema_suffix),
                fmt::format("{}[{}]", list.display_path, index), nullptr};
  element.info = find_key(element.schema_path);
  if (!is_null_mark(element.value.Mark())) element.key_mark = element.value.Mark();
  return element;
}

std::vector<Section> Reader::list_of_maps(const Entry& entry) const {
  check_type(entry, KeyType::ListOfMaps);
  std::vector<Section> items;
  if (entry.value.IsNull()) return items;
  if (!entry.value.IsSequence())
    fail(entry, fmt::format("expected a list for {}, got {}", entry.display_path,
                            describe_value(entry.value)));
  for (std::size_t i = 0; i < entry.value.size(); ++i) {
    const Entry element = item(entry, i);
    if (!element.value.IsMap())
      fail(element, fmt::format("expected a map for {}, got {}", element.display_path,
                                describe_value(element.value)));
    items.emplace_back(*this, element.value, mark_of(element), entry.schema_path + "[]",
                       element.display_path);
  }
  return items;
}

void Reader::check_type(const Entry& entry, KeyType expected) const {
  if (entry.info == nullptr || entry.info->type != expected)
    throw InternalError(fmt::format("deck parser reads '{}' with the wrong type", entry.schema_path));
}

void Reader::check_range(const Entry& entry, double value) const {
  const NumericRange& range = entry.info->range;
  if (!range.contains(value))
    fail(entry, fmt::format("{} must be {}, got {}", entry.display_path, range_text(range),
                            entry.value.Scalar()));
}

double Reader::number(const Entry& entry) const {
  if (entry.info == nullptr ||
      (entry.info->type != KeyType::Number && entry.info->type != KeyType::SpacingOrWord))
    throw InternalError(fmt::format("deck parser reads '{}' as a number", entry.schema_path));
  const auto value = entry.value.IsScalar() ? parse_double(entry.value.Scalar()) : std::nullopt;
  if (!value)
    fail(entry, fmt::format("expected a number for {}, got {}", entry.display_path,
                            describe_value(entry.value)));
  if (!std::isfinite(*value))
    fail(entry, fmt::format("{} must be a finite number, got {}", entry.display_path,
                            entry.value.Scalar()));
  check_range(entry, *value);
  return *value;
}

int Reader::integer(const Entry& entry) const {
  check_type(entry, KeyType::Integer);
  const auto value = entry.value.IsScalar() ? parse_integer(entry.value.Scalar()) : std::nullopt;
  if (!value)
    fail(entry, fmt::format("expected an integer for {}, got {}", entry.display_path,
                            describe_value(entry.value)));
  check_range(entry, static_cast<double>(*value));
  return static_cast<int>(*value);  // every Integer key's range fits in int, except `seed`
}

std::uint64_t Reader::unsigned64(const Entry& entry) const {
  check_type(entry, KeyType::Integer);
  std::string_view text = entry.value.IsScalar() ? std::string_view(entry.value.Scalar()) : "";
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc{} && end == text.data() + text.size() && !text.empty()) return value;
  if (parse_integer(text))  // a negative whole number
    fail(entry, fmt::format("{} must be {}, got {}", entry.display_path,
                            range_text(entry.info->range), entry.value.Scalar()));
  if (error == std::errc::result_out_of_range)
    fail(entry, fmt::format("{} must be at most {}, got {}", entry.display_path,
                            std::numeric_limits<std::uint64_t>::max(), entry.value.Scalar()));
  fail(entry, fmt::format("expected an integer for {}, got {}", entry.display_path,
                          describe_value(entry.value)));
}

bool Reader::boolean(const Entry& entry) const {
  check_type(entry, KeyType::Boolean);
  bool value = false;
  if (!entry.value.IsScalar() || !YAML::convert<bool>::decode(entry.value, value))
    fail(entry, fmt::format("expected true or false for {}, got {}", entry.display_path,
                            describe_value(entry.value)));
  return value;
}

std::string Reader::string(const Entry& entry) const {
  if (!entry.value.IsScalar() || entry.value.Scalar().empty())
    fail(entry, fmt::format("expected a non-empty string for {}, got {}", entry.display_path,
                            describe_value(entry.value)));
  return entry.value.Scalar();
}

std::string Reader::tag(const Entry& entry) const {
  check_type(entry, KeyType::Tag);
  std::string text = string(entry);
  if (!is_tag_name(text))
    fail(entry, fmt::format("'{}' is not a valid tag name for {}", text, entry.display_path),
         "a tag starts with a letter or '_' and has only letters, digits, '_', '.' and '-'");
  return text;
}

std::string Reader::choice(const Entry& entry) const {
  check_type(entry, KeyType::Choice);
  const std::vector<std::string_view> words = split_choices(entry.info->choices);
  if (entry.value.IsScalar()) {
    for (std::string_view word : words)
      if (entry.value.Scalar() == word) return std::string(word);
  }
  std::string hint;
  if (entry.value.IsScalar())
    if (auto near = nearest_word(entry.value.Scalar(), words)) hint = fmt::format("did you mean '{}'?", *near);
  fail(entry, fmt::format("{} must be {}, got {}", entry.display_path, type_name(*entry.info),
                          describe_value(entry.value)),
       hint);
}

DeckPoint Reader::point(const Entry& entry) const {
  if (!entry.value.IsSequence() || entry.value.size() != 3) {
    const std::string got = entry.value.IsSequence()
                                ? fmt::format("a list of {}", entry.value.size())
                                : describe_value(entry.value);
    fail(entry, fmt::format("expected 3 coordinates [x, y, z] for {}, got {}", entry.display_path, got));
  }
  DeckPoint p{};
  for (std::size_t i = 0; i < 3; ++i) {
    const Entry coordinate = item(entry, i, "");
    const auto value =
        coordinate.value.IsScalar() ? parse_double(coordinate.value.Scalar()) : std::nullopt;
    if (!value || !std::isfinite(*value))
      fail(coordinate, fmt::format("expected a finite number for {}, got {}",
                                   coordinate.display_path, describe_value(coordinate.value)));
    p[i] = *value;
  }
  return p;
}

std::filesystem::path Reader::existing_file(const Entry& entry) const {
  check_type(entry, KeyType::File);
  const std::filesystem::path given = string(entry);
  const std::filesystem::path full =
      (given.is_absolute() ? given : base_dir_ / given).lexically_normal();
  std::error_code error;
  const auto status = std::filesystem::status(full, error);
  if (!std::filesystem::exists(status))
    fail(entry, fmt::format("file '{}' not found", given.string()),
         fmt::format("looked in {}", full.string()));
  if (!std::filesystem::is_regular_file(status))
    fail(entry, fmt::format("'{}' is not a regular file", given.string()),
         fmt::format("looked in {}", full.string()));
  return full;
}

}  // namespace tetfront::deck::detail
