// --set KEY.PATH=VALUE: a value set from the command line is checked as if the deck said it, and
// every error in it names the override, not a line of the file.
#include <catch2/catch.hpp>

#include "deck_test_support.hpp"

using namespace tetfront;
using tetfront::test::inline_deck_path;
using tetfront::test::kSphereDomain;

namespace {

const std::string kDeck = std::string(kSphereDomain) + "sizing:\n  default: 0.2\nsmooth: {iterations: 4}\n";

deck::Deck with(std::initializer_list<const char*> settings) {
  std::vector<deck::DeckOverride> overrides;
  for (const char* s : settings) overrides.push_back(deck::parse_override(s));
  return deck::parse_deck(kDeck, inline_deck_path(), overrides);
}

InputError error_with(const char* setting) {
  try {
    with({setting});
  } catch (const InputError& error) {
    return error;
  }
  throw std::logic_error(std::string("the deck parsed with ") + setting);
}

}  // namespace

TEST_CASE("deck overrides (--set) replace a value, add a key or a whole section, pick list items", "[deck]") {
  CHECK(*with({}).sizing.default_spacing == 0.2);
  const deck::Deck d = with({"sizing.default=0.5", "smooth.iterations=2", "repair.target_quality=0.5",
                             "domain.shapes.0.tag=hull", "output=[a.msh, b.vtu]"});
  CHECK(*d.sizing.default_spacing == 0.5);
  CHECK(d.smooth.iterations == 2);
  CHECK(d.repair.target_quality == 0.5);  // no repair section in the file: added
  const auto& shapes = std::get<std::vector<deck::ShapeItem>>(d.domain.source);
  REQUIRE(shapes.size() == 1);
  CHECK(shapes[0].tag == "hull");
  REQUIRE(d.output.size() == 2);
  CHECK(d.output[1].file == "b.vtu");
  // The last of two settings of one key wins.
  CHECK(with({"smooth.iterations=2", "smooth.iterations=3"}).smooth.iterations == 3);
}

TEST_CASE("deck overrides (--set): errors name the override with the schema's own message", "[deck]") {
  const InputError unknown = error_with("sizing.defualt=0.3");
  CHECK(std::string(unknown.what()) == "--set sizing.defualt=0.3: unknown key 'defualt' in sizing (did you mean 'default'?)");
  const InputError range = error_with("smooth.iterations=-2");
  CHECK(unknown.where().file == "--set sizing.defualt=0.3");
  CHECK(range.where().file == "--set smooth.iterations=-2");
  CHECK(range.message().find("smooth.iterations must be") != std::string::npos);
  CHECK(error_with("smooth=3").where().file == "--set smooth=3");
  CHECK(std::string(error_with("sizing.default.x=1").what()).find("'default' is a value, not a section") !=
        std::string::npos);
  CHECK(std::string(error_with("domain.shapes.4.tag=x").what()).find("'shapes' is a list of 1 item(s)") !=
        std::string::npos);
  CHECK(std::string(error_with("domain.shapes.99999999999999999999.tag=x").what()).find("is a list") !=
        std::string::npos);
  CHECK(error_with("smooth.method=[a").where().file == "--set smooth.method=[a");
  // Errors elsewhere in the deck keep their file:line:column.
  const deck::Deck d = with({"smooth.iterations=2"});
  CHECK(d.locate({6, 3}).file == inline_deck_path().string());
}

TEST_CASE("parse_override: KEY.PATH=VALUE or a clear error", "[deck]") {
  const deck::DeckOverride o = deck::parse_override("domain.vertical_scale=8");
  CHECK(o.path == "domain.vertical_scale");
  CHECK(o.value == "8");
  CHECK(deck::parse_override("output=[a=b.msh]").value == "[a=b.msh]");
  for (const char* bad : {"sizing.default", "=3", ".a=1", "a.=1", "a..b=1", "bad key=1", "a=1\n2"}) {
    INFO(bad);
    CHECK_THROWS_AS(deck::parse_override(bad), InputError);
  }
}
