// Small pure functions of deck.hpp: output format names and extensions, length units, the
// Courant spacing rule, and deck locations for stage errors.
#include "deck/deck.hpp"

#include <cmath>
#include <fmt/format.h>

namespace tetfront::deck {

std::string_view format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Msh22: return "msh22";
    case MeshFormat::Msh41: return "msh41";
    case MeshFormat::Vtu: return "vtu";
    case MeshFormat::Medit: return "medit";
    case MeshFormat::TetGen: return "tetgen";
  }
  return "?";
}

std::optional<MeshFormat> format_from_name(std::string_view name) {
  if (name == "msh2" || name == "msh22") return MeshFormat::Msh22;
  if (name == "msh4" || name == "msh41") return MeshFormat::Msh41;
  if (name == "vtu") return MeshFormat::Vtu;
  if (name == "medit") return MeshFormat::Medit;
  if (name == "tetgen") return MeshFormat::TetGen;
  return std::nullopt;
}

std::optional<MeshFormat> format_from_extension(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  // .msh alone means MSH 2.2 ASCII: Fluidity, MFEM and OpenFOAM's gmshToFoam read only that.
  if (extension == ".msh") return MeshFormat::Msh22;
  if (extension == ".vtu") return MeshFormat::Vtu;
  if (extension == ".mesh") return MeshFormat::Medit;
  if (extension == ".node" || extension == ".ele") return MeshFormat::TetGen;
  return std::nullopt;
}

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

InputLocation Deck::locate(DeckMark mark) const {
  InputLocation where = location_in(deck_file.string());
  if (mark.line > 0) {
    where.line = mark.line;
    where.column = mark.column;
  }
  return where;
}

}  // namespace tetfront::deck
