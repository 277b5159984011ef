// Small pure functions of deck.hpp: length units, the
// Courant spacing rule, and deck locations for stage errors.
#include "deck/deck.hpp"

#include <cctype>
#include <cmath>
#include <fmt/format.h>

namespace tetfront::deck {

double metres_per_unit(std::string_view units) {
  if (units == "m") return 1.0;
  if (units == "km") return 1000.0;
  if (units == "cm") return 0.01;
  if (units == "mm") return 0.001;
  if (units == "ft") return 0.3048;
  throw InternalError(fmt::format("unknown length unit '{}'", units));
}

double courant_spacing(const CourantSpec& courant, double depth) {
  return std::sqrt(courant.gravity * depth) * courant.time_step_s / courant.courant_number;
}

InputLocation locate_in(const std::filesystem::path& deck_file, DeckMark mark) {
  InputLocation where = location_in(deck_file.string());
  if (mark.line > 0) {
    where.line = mark.line;
    where.column = mark.column;
  }
  return where;
}

std::vector<std::string> deck_warnings(const Deck& deck) {
  std::vector<std::string> warnings;
  if (deck.domain.is_surfaces() && !deck.domain.remesh.enabled && deck.sizing.default_spacing)
    warnings.push_back(fmt::format(
        "sizing.default {} does not set the spacing here: the surfaces are not remeshed, so the spacing comes from "
        "their facets' sizes (with clustering, refine, min and max); set domain.remesh: true to mesh the surface and "
        "the volume at sizing.default",
        *deck.sizing.default_spacing));
  if (deck.refine && deck.refine->empty())
    warnings.push_back("refine names nothing to divide (no regions, boundaries, oversize or elements): no tet is divided");
  return warnings;
}

DeckOverride parse_override(std::string_view argument) {
  const std::size_t equals = argument.find('=');
  const std::string_view path = argument.substr(0, equals);
  const auto is_key_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  bool well_formed = equals != std::string_view::npos && !path.empty() && path.front() != '.' && path.back() != '.' &&
                     path.find("..") == std::string_view::npos &&
                     argument.find('\n', equals) == std::string_view::npos;
  for (char c : path) well_formed = well_formed && (is_key_char(c) || c == '.');
  if (!well_formed)
    throw InputError(location_in("--set " + std::string(argument)), "expected KEY.PATH=VALUE on one line",
                     "e.g. --set sizing.default=25 or --set domain.vertical_scale=8");
  return {std::string(path), std::string(argument.substr(equals + 1))};
}

InputLocation Deck::locate(DeckMark mark) const {
  for (const OverrideLines& o : override_lines)
    if (mark.line >= o.first_line && mark.line <= o.last_line) return location_in(o.text);
  return locate_in(deck_file, mark);
}

}  // namespace tetfront::deck
