// Defaults: a minimal deck takes every default the schema states. Ranges: every bounded number
// at the top levels is accepted on an inclusive bound and rejected just outside, with the
// schema's range in the message.
#include <catch2/catch.hpp>

#include <charconv>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <yaml-cpp/yaml.h>

#include "deck/schema.hpp"
#include "deck_test_support.hpp"

using namespace tetfront;
using namespace tetfront::deck;
using tetfront::test::kSphereDomain;
using tetfront::test::parse_text;

namespace {

const std::string kMinimal = std::string(kSphereDomain) + "sizing: {default: 0.1}\n";
const std::string kMinimalCoastal =
    "tetfront: 1\n"
    "domain:\n"
    "  coastal:\n"
    "    bathymetry: {file: files/depth.asc, values: depth}\n"
    "    outline: {file: files/outline.csv}\n"
    "    min_depth: 2\n"
    "sizing: {default: 10}\n";

std::string text(double value) { return fmt::format("{}", value); }
std::string text(int value) { return fmt::format("{}", value); }
std::string text(bool value) { return value ? "true" : "false"; }

// A key whose default the stage's options struct holds (pipeline/stage_options.hpp): the deck
// leaves it unset, and tests/unit/pipeline/stage_options.cpp checks the stage's value.
template <class T>
std::string stage_default(const std::optional<T>& value) {
  return value ? "given: " + text(*value) : "stage default";
}

// The value each key with a literal default takes in a minimal deck, as text.
std::map<std::string, std::function<std::string(const Deck&, const Deck&)>> default_getters() {
  return {
      {"units", [](const Deck& d, const Deck&) { return d.units; }},
      {"seed", [](const Deck& d, const Deck&) { return fmt::format("{}", d.seed); }},
      {"domain.weld_tolerance", [](const Deck& d, const Deck&) { return stage_default(d.domain.weld_tolerance_rel); }},
      {"domain.repair.drop_zero_area_facets", [](const Deck& d, const Deck&) { return stage_default(d.domain.drop_zero_area_facets); }},
      {"domain.repair.max_hole_edges", [](const Deck& d, const Deck&) { return stage_default(d.domain.max_hole_edges); }},
      {"domain.coastal.free_surface",
       [](const Deck&, const Deck& c) { return text(std::get<CoastalOptions>(c.domain.source).free_surface); }},
      {"domain.coastal.depth_spacing_ratio",
       [](const Deck&, const Deck& c) { return text(std::get<CoastalOptions>(c.domain.source).depth_spacing_ratio); }},
      {"domain.coastal.remesh_seabed",
       [](const Deck&, const Deck& c) { return text(std::get<CoastalOptions>(c.domain.source).remesh_seabed); }},
      {"domain.vertical_scale", [](const Deck& d, const Deck&) { return text(d.domain.vertical_scale); }},
      {"domain.remesh.feature_angle", [](const Deck& d, const Deck&) { return stage_default(d.domain.remesh.feature_angle_deg); }},
      {"domain.coastal.outline.tag",
       [](const Deck&, const Deck& c) { return std::get<CoastalOptions>(c.domain.source).land_tag; }},
      {"domain.coastal.outline.shoreline.min_island_area",
       [](const Deck&, const Deck& c) { return text(std::get<CoastalOptions>(c.domain.source).min_island_area); }},
      {"domain.coastal.outline.shoreline.open_tag",
       [](const Deck&, const Deck& c) { return std::get<CoastalOptions>(c.domain.source).open_tag; }},
      {"domain.coastal.tags.top",
       [](const Deck&, const Deck& c) { return std::get<CoastalOptions>(c.domain.source).top_tag; }},
      {"domain.coastal.tags.bottom",
       [](const Deck&, const Deck& c) { return std::get<CoastalOptions>(c.domain.source).bottom_tag; }},
      {"sizing.growth", [](const Deck& d, const Deck&) { return text(d.sizing.growth); }},
      {"sizing.interpolation.power", [](const Deck& d, const Deck&) { return stage_default(d.sizing.interpolation.power); }},
      {"sizing.interpolation.points", [](const Deck& d, const Deck&) { return stage_default(d.sizing.interpolation.points); }},
      {"seeding.boundary_clearance", [](const Deck& d, const Deck&) { return stage_default(d.seeding.boundary_clearance); }},
      {"front.max_candidates", [](const Deck& d, const Deck&) { return stage_default(d.front.max_candidates); }},
      {"front.max_deferrals", [](const Deck& d, const Deck&) { return stage_default(d.front.max_deferrals); }},
      {"front.defer_below_quality", [](const Deck& d, const Deck&) { return stage_default(d.front.defer_below_quality); }},
      {"front.regeneration_attempts", [](const Deck& d, const Deck&) { return stage_default(d.front.regeneration_attempts); }},
      {"front.allow_steiner", [](const Deck& d, const Deck&) { return stage_default(d.front.allow_steiner); }},
      {"repair.enabled", [](const Deck& d, const Deck&) { return text(d.repair.enabled); }},
      {"repair.min_dihedral_deg", [](const Deck& d, const Deck&) { return text(d.repair.min_dihedral_deg); }},
      {"repair.target_quality", [](const Deck& d, const Deck&) { return text(d.repair.target_quality); }},
      {"repair.max_rounds", [](const Deck& d, const Deck&) { return text(d.repair.max_rounds); }},
      {"repair.insert_vertices", [](const Deck& d, const Deck&) { return text(d.repair.insert_vertices); }},
      {"smooth.method",
       [](const Deck& d, const Deck&) {
         return std::string(d.smooth.method == deck::SmoothMethod::Laplacian ? "laplacian" : "optimize");
       }},
      {"smooth.iterations", [](const Deck& d, const Deck&) { return text(d.smooth.iterations); }},
      {"smooth.tolerance", [](const Deck& d, const Deck&) { return text(d.smooth.tolerance); }},
      {"smooth.flip_below_quality", [](const Deck& d, const Deck&) { return text(d.smooth.flip_below_quality); }},
      // refine is optional: its defaults are its structs' own.
      {"refine.regions[].levels", [](const Deck&, const Deck&) { return text(deck::RefineShapeRegion{}.levels); }},
      {"refine.boundaries[].levels", [](const Deck&, const Deck&) { return text(deck::RefineBoundary{}.levels); }},
      {"refine.oversize.factor", [](const Deck&, const Deck&) { return text(deck::RefineOversize{}.factor); }},
      {"refine.oversize.levels", [](const Deck&, const Deck&) { return text(deck::RefineOversize{}.levels); }},
      {"refine.elements.levels", [](const Deck&, const Deck&) { return text(deck::RefineElements{}.levels); }},
      {"refine.max_levels", [](const Deck&, const Deck&) { return text(deck::RefineSection{}.max_levels); }},
      // regress is optional: its defaults are RegressOptions' own.
      {"regress.exact", [](const Deck&, const Deck&) { return text(deck::RegressOptions{}.exact); }},
      {"regress.count_rel", [](const Deck&, const Deck&) { return text(deck::RegressOptions{}.count_rel); }},
      {"regress.quality_abs", [](const Deck&, const Deck&) { return text(deck::RegressOptions{}.quality_abs); }},
      {"regress.angle_deg", [](const Deck&, const Deck&) { return text(deck::RegressOptions{}.angle_deg); }},
      {"regress.volume_rel", [](const Deck&, const Deck&) { return text(deck::RegressOptions{}.volume_rel); }},
      {"regress.distance_rel", [](const Deck&, const Deck&) { return text(deck::RegressOptions{}.distance_rel); }},
  };
}

std::optional<double> as_number(std::string_view s) {
  double value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (error != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// A literal default is a number, a boolean, or a single word for a Choice or Tag key.
bool has_literal_default(const deck::KeyInfo& key) {
  const std::string_view d = key.default_text;
  if (as_number(d) || d == "true" || d == "false") return true;
  return (key.type == deck::KeyType::Choice || key.type == deck::KeyType::Tag) && d != "required" &&
         d.find(' ') == std::string_view::npos;
}

}  // namespace

TEST_CASE("parse_deck: a minimal deck takes every literal default of the schema, or leaves it to the stage", "[deck]") {
  const Deck deck = parse_text(kMinimal);
  const Deck coastal = parse_text(kMinimalCoastal);
  const auto getters = default_getters();
  int checked = 0;
  for (const deck::KeyInfo& key : deck::deck_schema()) {
    if (!has_literal_default(key)) continue;
    INFO(key.path);
    const auto getter = getters.find(std::string(key.path));
    REQUIRE(getter != getters.end());  // a new key with a default needs a line in default_getters()
    const std::string actual = getter->second(deck, coastal);
    if (actual == "stage default") {
      ++checked;
      continue;
    }
    if (const auto expected = as_number(key.default_text))
      CHECK(as_number(actual) == expected);
    else
      CHECK(actual == key.default_text);
    ++checked;
  }
  CHECK(checked == static_cast<int>(getters.size()));
}

TEST_CASE("parse_deck: defaults that are rules, not numbers", "[deck]") {
  const Deck deck = parse_text(kMinimal);
  CHECK(deck.name == "inline");  // the deck file's stem
  CHECK(deck.format_version == 1);
  CHECK(deck.sizing.default_spacing == 0.1);
  CHECK_FALSE(deck.sizing.min_spacing.has_value());
  CHECK_FALSE(deck.sizing.max_spacing.has_value());
  CHECK(deck.sizing.clustering.empty());
  CHECK(deck.sizing.refine.empty());
  CHECK_FALSE(deck.seeding.interval.has_value());        // derived by the seed stage
  CHECK_FALSE(deck.seeding.coarse_interval.has_value());  // 8 x interval
  REQUIRE(deck.output.size() == 2);
  CHECK(deck.output[0].file == "inline.msh");
  CHECK(deck.output[0].format == MeshFormat::Msh22);
  CHECK(deck.output[1].file == "inline.vtu");
  CHECK(deck.output[1].format == MeshFormat::Vtu);
  CHECK(deck.report == std::filesystem::path("inline.quality.json"));

  const Deck named = parse_text(kMinimal + "name: harbour\n");
  CHECK(named.output[0].file == "harbour.msh");
  CHECK(named.report == std::filesystem::path("harbour.quality.json"));

  const Deck surfaces = parse_text("tetfront: 1\ndomain:\n  surfaces:\n    - {file: files/box.stl, tag: w}\n");
  CHECK(surfaces.sizing.from_surface());
}

TEST_CASE("parse_deck: the default g follows the deck's units", "[deck]") {
  const std::string node = "  clustering:\n    - {at: [0, 0, 0], courant: {C: 1, dt: 1, h: 1}}\n";
  const Deck metres = parse_text(std::string(kSphereDomain) + "sizing:\n  default: 1\n" + node);
  CHECK(std::get<CourantSpec>(metres.sizing.clustering[0].control).gravity == 9.81);
  const Deck feet = parse_text(std::string(kSphereDomain) + "units: ft\nsizing:\n  default: 1\n" + node);
  CHECK(std::get<CourantSpec>(feet.sizing.clustering[0].control).gravity == Approx(9.81 / 0.3048));
}

TEST_CASE("parse_deck: every bounded number is checked against the schema's range", "[deck]") {
  int probes = 0;
  for (const deck::KeyInfo& key : deck::deck_schema()) {
    const bool numeric = key.type == deck::KeyType::Number || key.type == deck::KeyType::Integer ||
                         key.type == deck::KeyType::SpacingOrWord;
    const std::string path(key.path);
    // List items, the coastal keys, regress and refine.elements (they need a file) need their own
    // decks; the version has its own message.
    if (!numeric || key.range.is_unbounded() || path.find("[]") != std::string::npos ||
        path.rfind("domain.coastal", 0) == 0 || path.rfind("regress", 0) == 0 ||
        path.rfind("refine.elements", 0) == 0 || path == "tetfront")
      continue;
    const bool integer = key.type == deck::KeyType::Integer;
    auto value_text = [&](double v) { return integer ? fmt::format("{}", static_cast<long long>(v)) : fmt::format("{}", v); };
    auto deck_with = [&](double v) {
      YAML::Node root = YAML::Load(kMinimal);
      YAML::Node node = root;
      std::string_view rest = key.path;
      while (true) {
        const auto dot = rest.find('.');
        YAML::Node child = node[std::string(rest.substr(0, dot))];
        node.reset(child);
        if (dot == std::string_view::npos) break;
        rest.remove_prefix(dot + 1);
      }
      node = value_text(v);
      YAML::Emitter out;
      out << root;
      return std::string(out.c_str());
    };
    auto expect = [&](double v, bool accepted) {
      INFO(key.path << " = " << value_text(v));
      const std::string yaml = deck_with(v);
      INFO(yaml);
      if (accepted) {
        CHECK_NOTHROW(parse_text(yaml));
      } else {
        const InputError error = tetfront::test::parse_error(yaml);
        CHECK(error.message() == fmt::format("{} must be {}, got {}", key.path, deck::range_text(key.range), value_text(v)));
      }
      ++probes;
    };
    const double step = integer ? 1.0 : 0.5;
    if (std::isfinite(key.range.low)) {
      expect(key.range.low, key.range.low_inclusive);
      expect(key.range.low - step * std::max(1.0, std::abs(key.range.low)), false);
    }
    if (std::isfinite(key.range.high)) {
      expect(key.range.high, key.range.high_inclusive);
      expect(key.range.high + step * std::max(1.0, std::abs(key.range.high)), false);
    }
  }
  CHECK(probes >= 40);
}

TEST_CASE("parse_deck: domain.coastal.depth_spacing_ratio, its default, 0 = off and its range", "[deck]") {
  const auto with_ratio = [](const std::string& value) {
    std::string yaml = kMinimalCoastal;
    const std::string key = "    min_depth: 2\n";
    return yaml.replace(yaml.find(key), key.size(), key + "    depth_spacing_ratio: " + value + "\n");
  };
  CHECK(std::get<CoastalOptions>(parse_text(kMinimalCoastal).domain.source).depth_spacing_ratio == 1.5);
  CHECK(std::get<CoastalOptions>(parse_text(with_ratio("1.25")).domain.source).depth_spacing_ratio == 1.25);
  CHECK(std::get<CoastalOptions>(parse_text(with_ratio("0")).domain.source).depth_spacing_ratio == 0.0);
  CHECK(std::get<CoastalOptions>(parse_text(with_ratio("100")).domain.source).depth_spacing_ratio == 100.0);
  const InputError negative = tetfront::test::parse_error(with_ratio("-0.5"));
  CHECK(negative.message() == "domain.coastal.depth_spacing_ratio must be [0, 100], got -0.5");
  CHECK(negative.where().line == 7);
  CHECK(tetfront::test::parse_error(with_ratio("101")).message() ==
        "domain.coastal.depth_spacing_ratio must be [0, 100], got 101");
  CHECK(tetfront::test::parse_error(with_ratio("two")).message() ==
        "expected a number for domain.coastal.depth_spacing_ratio, got 'two'");
  // A misspelling is caught by the schema, with the key suggested.
  std::string misspelt = kMinimalCoastal;
  misspelt.insert(misspelt.find("    min_depth"), "    depth_spacing_raito: 1\n");
  const InputError unknown = tetfront::test::parse_error(misspelt);
  CHECK(unknown.message().find("depth_spacing_raito") != std::string::npos);
  CHECK(unknown.hint().find("depth_spacing_ratio") != std::string::npos);
}

TEST_CASE("parse_deck: domain.coastal.remesh_seabed, its default, a boolean, misspellings", "[deck]") {
  const auto with = [](const std::string& line) {
    std::string yaml = kMinimalCoastal;
    const std::string key = "    min_depth: 2\n";
    return yaml.replace(yaml.find(key), key.size(), key + line);
  };
  CHECK(std::get<CoastalOptions>(parse_text(kMinimalCoastal).domain.source).remesh_seabed);
  CHECK_FALSE(std::get<CoastalOptions>(parse_text(with("    remesh_seabed: false\n")).domain.source).remesh_seabed);
  CHECK(std::get<CoastalOptions>(parse_text(with("    remesh_seabed: true\n")).domain.source).remesh_seabed);
  const InputError not_boolean = tetfront::test::parse_error(with("    remesh_seabed: sometimes\n"));
  CHECK(not_boolean.message().find("domain.coastal.remesh_seabed") != std::string::npos);
  CHECK(not_boolean.where().line == 7);
  const InputError unknown = tetfront::test::parse_error(with("    remesh_seabd: false\n"));
  CHECK(unknown.message().find("remesh_seabd") != std::string::npos);
  CHECK(unknown.hint().find("remesh_seabed") != std::string::npos);
}

TEST_CASE("parse_deck: ranges inside list items", "[deck]") {
  const std::string sizing = std::string(kSphereDomain) + "sizing:\n  default: 1\n";
  CHECK(tetfront::test::parse_error(sizing + "  clustering:\n    - {at: [0, 0, 0], courant: {C: 0, dt: 1, h: 1}}\n").message() ==
        "sizing.clustering[0].courant.C must be > 0, got 0");
  CHECK(tetfront::test::parse_error(sizing + "  clustering:\n    - {at: [0, 0, 0], courant: {C: 1, dt: -1, h: 1}}\n").message() ==
        "sizing.clustering[0].courant.dt must be > 0, got -1");
  CHECK(tetfront::test::parse_error(sizing + "  refine:\n    - {box: [[0, 0, 0], [1, 1, 1]], spacing: 0}\n").message() ==
        "sizing.refine[0].spacing must be > 0, got 0");
  CHECK(tetfront::test::parse_error("tetfront: 1\nseed: 18446744073709551616\n").message() ==
        "seed must be at most 18446744073709551615, got 18446744073709551616");
}
