// docs/deck.md and the schema agree: its reference tables have one row per schema key path, in
// any order, and each row's type, unit, default and range cells say what the schema says.
// Rows look like  | `sizing.min` | number | length | none (no lower clamp) | > 0 | meaning |
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "deck/schema.hpp"

namespace {

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else if (line[i] != '`') {
      cell += line[i];
    }
  }
  for (std::string& c : cells) {
    const auto first = c.find_first_not_of(' ');
    const auto last = c.find_last_not_of(' ');
    c = first == std::string::npos ? "" : c.substr(first, last - first + 1);
  }
  return cells;
}

// Key path -> cells, from the table rows after the "## Reference" heading whose first cell is a
// `code` span (the tables before it describe sections and formats, not keys).
std::map<std::string, std::vector<std::string>> documented_rows() {
  std::ifstream file(std::string(TETFRONT_SOURCE_DIR) + "/docs/deck.md");
  REQUIRE(file.good());
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  bool in_reference = false;
  while (std::getline(file, line)) {
    if (line.rfind("## ", 0) == 0) in_reference = line == "## Reference";
    if (!in_reference || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells = split_row(line);
    if (cells.empty() || cells[0].find(' ') != std::string::npos) continue;
    INFO(line);
    CHECK(rows.count(cells[0]) == 0);  // each key documented once
    rows[cells[0]] = cells;
  }
  return rows;
}

std::string expected_row(const tetfront::deck::KeyInfo& key) {
  std::ostringstream row;
  row << "| `" << key.path << "` | " << tetfront::deck::type_name(key) << " | " << key.unit << " | "
      << key.default_text << " | " << tetfront::deck::range_text(key.range) << " | " << key.meaning << " |";
  return row.str();
}

}  // namespace

TEST_CASE("docs/deck.md: documents exactly the schema's key paths, with its data", "[deck][docs]") {
  const auto rows = documented_rows();
  std::set<std::string> schema_paths;
  for (const auto& key : tetfront::deck::deck_schema()) {
    schema_paths.insert(std::string(key.path));
    INFO("schema key missing from docs/deck.md; expected row:\n" << expected_row(key));
    const auto row = rows.find(std::string(key.path));
    REQUIRE(row != rows.end());
    const std::vector<std::string>& cells = row->second;
    REQUIRE(cells.size() == 6);
    CHECK(cells[1] == tetfront::deck::type_name(key));
    CHECK(cells[2] == key.unit);
    CHECK(cells[3] == key.default_text);
    CHECK(cells[4] == tetfront::deck::range_text(key.range));
    CHECK(cells[5] == key.meaning);
  }
  for (const auto& [path, cells] : rows) {
    INFO("docs/deck.md documents '" << path << "', which the schema lacks");
    CHECK(schema_paths.count(path) == 1);
  }
}

TEST_CASE("schema: every key's parent is a map or a list of maps in the schema", "[deck]") {
  using tetfront::deck::KeyType;
  for (const auto& key : tetfront::deck::deck_schema()) {
    std::string path(key.path);
    const auto dot = path.rfind('.');
    if (dot == std::string::npos) continue;
    std::string parent = path.substr(0, dot);
    const bool item = parent.size() > 2 && parent.compare(parent.size() - 2, 2, "[]") == 0;
    if (item) parent.resize(parent.size() - 2);
    INFO(key.path);
    const auto* info = tetfront::deck::find_key(parent);
    REQUIRE(info != nullptr);
    if (item)
      CHECK((info->type == KeyType::ListOfMaps || info->type == KeyType::OutputList));
    else
      CHECK(info->type == KeyType::Map);
    CHECK_FALSE(key.meaning.empty());
  }
}
