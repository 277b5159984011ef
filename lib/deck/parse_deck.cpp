// load_deck / parse_deck: YAML text -> validated Deck. The order of checks is chosen for the
// most useful first message: YAML syntax, then the format version (so a deck from a newer
// tetfront says so instead of listing its new keys as unknown), then unknown and duplicate keys,
// then each section in deck order, with cross-key rules where the second key is read.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "deck/detail/parse_sections.hpp"

namespace tetfront::deck {
namespace {

using detail::Entry;
using detail::Reader;
using detail::Section;

// Counts the documents' starts, to find where yaml-cpp 0.7's LoadAll would loop for ever: on a
// stray ',' (or the like) at block level every call starts a new empty document at the same
// place, allocating without end (found by fuzzing). Only the starts matter here.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> marks;
};

// Throws InputError where a document would start twice at one place (see DocumentStarts);
// yaml-cpp's own syntax errors pass through.
void check_documents_advance(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  while (parser.HandleNextDocument(starts)) {
    const std::size_t n = starts.marks.size();
    if (n < 2 || starts.marks[n - 1].pos != starts.marks[n - 2].pos) continue;
    const YAML::Mark& mark = starts.marks.back();
    InputLocation where = location_in(label);
    where.line = mark.line + 1;
    where.column = mark.column + 1;
    const auto at = static_cast<std::size_t>(std::max(mark.pos, 0));
    throw InputError(std::move(where),
                     at < text.size() ? fmt::format("YAML syntax error: unexpected '{}' here", text.substr(at, 1))
                                      : std::string("YAML syntax error: unexpected end of the deck"),
                     "a ',' separates items only inside [ ] or { }");
  }
}

// Loads exactly one YAML document; syntax errors become InputErrors at yaml-cpp's mark.
YAML::Node load_single_document(std::string_view text, const std::string& label) {
  std::vector<YAML::Node> documents;
  try {
    check_documents_advance(std::string(text), label);
    documents = YAML::LoadAll(std::string(text));
  } catch (const YAML::DeepRecursion& error) {
    // yaml-cpp's own message for this is "bad file".
    InputLocation where = location_in(label);
    if (error.mark.line >= 0) {
      where.line = error.mark.line + 1;
      where.column = error.mark.column + 1;
    }
    throw InputError(std::move(where), fmt::format("the YAML nests more than {} levels deep here", error.depth()),
                     "a deck nests a few levels: look for runaway brackets or indentation");
  } catch (const YAML::Exception& error) {
    InputLocation where = location_in(label);
    if (error.mark.line >= 0) {
      where.line = error.mark.line + 1;
      where.column = error.mark.column + 1;
    }
    throw InputError(std::move(where), "YAML syntax error: " + error.msg,
                     "check indentation (spaces, not tabs), brackets and colons");
  }
  if (documents.size() > 1) {
    const YAML::Mark second = documents[1].Mark();
    InputLocation where = location_in(label);
    if (second.line >= 0) {
      where.line = second.line + 1;
      where.column = second.column + 1;
    }
    throw InputError(std::move(where),
                     fmt::format("the deck holds {} YAML documents; it must hold one", documents.size()),
                     "remove the '---' separators, one deck per file");
  }
  return documents.empty() ? YAML::Node() : documents.front();
}

// The format version is checked before the keys, straight on the YAML map.
void check_format_version(const Reader& reader, const YAML::Node& document) {
  const std::string hint = "add `tetfront: 1` (the deck format version) as the deck's first line";
  if (!document.IsMap()) return;  // Reader::root() reports an empty or non-map deck
  for (auto it = document.begin(); it != document.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar() != "tetfront") continue;
    const YAML::Node value = it->second;
    const YAML::Mark mark = value.IsNull() ? it->first.Mark() : value.Mark();
    if (!value.IsScalar())
      reader.fail(mark, fmt::format("expected an integer for tetfront, got {}",
                                    detail::describe_value(value)), hint);
    if (value.Scalar() != std::to_string(kDeckFormatVersion))
      reader.fail(mark, fmt::format("unsupported deck format version '{}'", value.Scalar()),
                  fmt::format("this tetfront reads deck format {}", kDeckFormatVersion));
    return;
  }
  reader.fail(document.Mark(), "missing required key 'tetfront' in the deck", hint);
}

std::string parse_name(const Reader& reader, const Section& root, const std::filesystem::path& file) {
  const auto entry = root.find("name");
  if (!entry) return file.stem().string();
  std::string name = reader.string(*entry);
  if (name.find_first_of("/\\") != std::string::npos || name == "." || name == "..")
    reader.fail(*entry, fmt::format("name '{}' must not be a path", name),
                "the name is used for the default output file names");
  return name;
}

std::optional<std::filesystem::path> parse_report(const Reader& reader, const Section& root, const std::string& name,
                                                  const std::vector<OutputSpec>& outputs) {
  const auto entry = root.find("report");
  if (!entry) return std::filesystem::path(name + ".quality.json");
  bool flag = false;
  if (entry->value.IsScalar() && YAML::convert<bool>::decode(entry->value, flag)) {
    if (!flag) return std::nullopt;
    reader.fail(*entry, "report: true is not a file name", "give a file name, or false for no report");
  }
  std::filesystem::path file(reader.string(*entry));
  if (!file.has_filename() || file.filename() == "." || file.filename() == "..")
    reader.fail(*entry, fmt::format("report '{}' is not a file name", file.string()));
  detail::check_report_apart(reader, *entry, file, outputs);
  return file;
}

// A section that may be absent: absent and empty both mean "all defaults".
template <typename Options, typename Parse>
Options parse_optional_section(const Reader& reader, const Section& root, std::string_view key,
                               Parse parse) {
  const auto entry = root.find(key);
  if (!entry) return parse(reader, Section(reader, YAML::Node(), root.mark(), std::string(key), std::string(key)));
  return parse(reader, reader.section(*entry));
}

// Each override is parsed as a small YAML document of nested maps whose lines lie past the
// deck's last line (so that every mark in it is known to be the override's), then grafted onto
// the deck: existing maps are descended, the leaf's value replaced or its key added.
void apply_overrides(YAML::Node& document, const std::vector<DeckOverride>& overrides, std::string_view yaml_text,
                     const std::string& label, std::vector<Deck::OverrideLines>& lines) {
  std::int64_t next_line = static_cast<std::int64_t>(std::count(yaml_text.begin(), yaml_text.end(), '\n')) + 2;
  for (const DeckOverride& o : overrides) {
    std::vector<std::string> keys;
    for (std::size_t start = 0;;) {
      const std::size_t dot = o.path.find('.', start);
      keys.push_back(o.path.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    std::string text(static_cast<std::size_t>(next_line - 1), '\n');
    for (std::size_t k = 0; k < keys.size(); ++k)
      text += std::string(2 * k, ' ') + keys[k] + ":" + (k + 1 == keys.size() ? " " + o.value : "") + "\n";
    lines.push_back({next_line, next_line + static_cast<std::int64_t>(keys.size()) - 1, o.text()});
    next_line += static_cast<std::int64_t>(keys.size()) + 1;
    YAML::Node patch;
    try {
      patch = load_single_document(text, label);
    } catch (const InputError& e) {
      throw InputError(location_in(o.text()), e.message(), "quote a value that YAML would misread");
    }
    if (!document.IsMap()) return;  // the deck's own check says what is wrong with it
    // reset(), never operator=: yaml-cpp's assignment writes through to the node referred to.
    YAML::Node at;
    at.reset(document);
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const YAML::Node patch_value = patch[keys[k]];
      const bool last = k + 1 == keys.size();
      std::size_t index = 0;
      const bool numeric = !keys[k].empty() && keys[k].size() <= 9 &&
                           keys[k].find_first_not_of("0123456789") == std::string::npos;
      if (numeric) index = std::stoul(keys[k]);
      if (at.IsSequence()) {
        if (!numeric || index >= at.size())
          throw InputError(location_in(o.text()),
                           fmt::format("'{}' is a list of {} item(s): pick one by its number from 0", keys[k - 1],
                                       at.size()));
        if (last) {
          at[index] = patch_value;
          break;
        }
        const YAML::Node item = at[index];
        at.reset(item);
      } else if (at.IsMap()) {
        YAML::Node existing;
        bool found = false;
        for (auto it = at.begin(); it != at.end() && !found; ++it)
          if (it->first.IsScalar() && it->first.Scalar() == keys[k]) existing.reset(it->second), found = true;
        if (!found || last) {
          // A new key (its mark the override's, so that the deck's key checks name it), or the
          // leaf's value replaced.
          if (found) at.remove(keys[k]);
          YAML::Node key_node;
          for (auto it = patch.begin(); it != patch.end(); ++it) key_node = it->first;
          at.force_insert(key_node, patch_value);
          break;
        }
        at.reset(existing);
      } else {
        throw InputError(location_in(o.text()),
                         fmt::format("'{}' is a value, not a section: '{}' cannot be set inside it", keys[k - 1],
                                     keys[k]));
      }
      patch.reset(patch_value);
    }
  }
}

// The checks of parse_deck after the YAML is loaded (and the overrides grafted), into `deck`.
void parse_checked_document(const Reader& reader, const YAML::Node& document, Deck& deck);

}  // namespace

Deck parse_deck(std::string_view yaml_text, const std::filesystem::path& pretend_file,
                const std::vector<DeckOverride>& overrides) {
  const std::string label = pretend_file.string();
  Deck deck;
  deck.deck_file = std::filesystem::absolute(pretend_file).lexically_normal();
  deck.base_dir = deck.deck_file.parent_path();
  const Reader reader(label, deck.base_dir);

  YAML::Node document = load_single_document(yaml_text, label);
  apply_overrides(document, overrides, yaml_text, label, deck.override_lines);
  // An error at a mark of an override names the override instead of a line past the file.
  try {
    parse_checked_document(reader, document, deck);
  } catch (const InputError& e) {
    for (const Deck::OverrideLines& o : deck.override_lines)
      if (e.where().line && *e.where().line >= o.first_line && *e.where().line <= o.last_line)
        throw InputError(location_in(o.text), e.message(), e.hint());
    throw;
  }
  return deck;
}

namespace {

void parse_checked_document(const Reader& reader, const YAML::Node& document, Deck& deck) {
  const std::filesystem::path pretend_file = deck.deck_file;
  check_format_version(reader, document);
  const Section root = reader.root(document);  // unknown and duplicate top-level keys fail here
  deck.format_version = reader.integer(root.require("tetfront"));

  deck.name = parse_name(reader, root, pretend_file);
  if (auto e = root.find("units")) deck.units = reader.choice(*e);
  if (auto e = root.find("seed")) deck.seed = reader.unsigned64(*e);

  deck.domain = detail::parse_domain(reader, reader.section(root.require("domain")));
  const auto sizing_entry = root.find("sizing");
  const Section sizing = sizing_entry ? reader.section(*sizing_entry)
                                      : Section(reader, YAML::Node(), root.mark(), "sizing", "sizing");
  deck.sizing = detail::parse_sizing(reader, sizing, deck.domain, deck.units);
  detail::check_shapes_resolvable(reader, deck.domain, deck.sizing);
  deck.seeding = parse_optional_section<SeedingSection>(reader, root, "seeding", detail::parse_seeding);
  deck.front = parse_optional_section<FrontSection>(reader, root, "front", detail::parse_front);
  deck.repair = parse_optional_section<RepairOptions>(reader, root, "repair", detail::parse_repair);
  deck.smooth = parse_optional_section<SmoothOptions>(reader, root, "smooth", detail::parse_smooth);
  if (const auto entry = root.find("refine")) deck.refine = detail::parse_refine(reader, reader.section(*entry));
  if (const auto entry = root.find("regress")) deck.regress = detail::parse_regress(reader, reader.section(*entry));
  deck.output = detail::parse_output(reader, root.find("output"), deck.name);
  if (deck.regress && !deck.regress->mesh.empty()) {
    std::string names;
    bool found = false;
    for (const OutputSpec& spec : deck.output) {
      found = found || spec.file.string() == deck.regress->mesh;
      names += (names.empty() ? "" : ", ") + spec.file.string();
    }
    if (!found)
      throw InputError(deck.locate(deck.regress->where),
                       fmt::format("regress.mesh '{}' is not one of the outputs", deck.regress->mesh),
                       "the outputs are " + names);
  }
  deck.report = parse_report(reader, root, deck.name, deck.output);
  if (const auto entry = root.find("report")) deck.report_where = Reader::to_deck_mark(reader.mark_of(*entry));
}

}  // namespace

Deck load_deck(const std::filesystem::path& file, const std::vector<DeckOverride>& overrides) {
  const std::string label = file.string();
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  const std::string looked = std::filesystem::absolute(file, error).lexically_normal().string();
  if (!std::filesystem::exists(status))
    throw InputError(location_in(label), "deck file not found", "looked in " + looked);
  if (!std::filesystem::is_regular_file(status))
    throw InputError(location_in(label), "the deck is not a regular file", "looked in " + looked);
  std::ifstream stream(file, std::ios::binary);
  if (!stream.is_open())
    throw InputError(location_in(label), "cannot open the deck file", "check its permissions");
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad())
    throw InputError(location_in(label), "cannot read the deck file", "looked in " + looked);
  return parse_deck(text.str(), file, overrides);
}

}  // namespace tetfront::deck
