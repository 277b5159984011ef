#include "core/mesh_format.hpp"

#include <cctype>
#include <string>

namespace tetfront {
namespace {
std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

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

std::string_view format_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::Msh22:
    case MeshFormat::Msh41: return ".msh";
    case MeshFormat::Vtu: return ".vtu";
    case MeshFormat::Medit: return ".mesh";
    case MeshFormat::TetGen: return ".node";
  }
  return "";
}

std::optional<MeshFormat> format_from_name(std::string_view name) {
  const std::string word = lower(name);
  if (word == "msh" || word == "msh2" || word == "msh22") return MeshFormat::Msh22;
  if (word == "msh4" || word == "msh41") return MeshFormat::Msh41;
  if (word == "vtu") return MeshFormat::Vtu;
  if (word == "medit" || word == "mesh") return MeshFormat::Medit;
  if (word == "tetgen") return MeshFormat::TetGen;
  return std::nullopt;
}

std::optional<MeshFormat> format_from_extension(const std::filesystem::path& file) {
  const std::string extension = lower(file.extension().string());
  if (extension == ".msh") return MeshFormat::Msh22;
  if (extension == ".vtu") return MeshFormat::Vtu;
  if (extension == ".mesh") return MeshFormat::Medit;
  if (extension == ".node" || extension == ".ele" || extension == ".face") return MeshFormat::TetGen;
  return std::nullopt;
}

}  // namespace tetfront
