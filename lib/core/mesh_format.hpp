// The tet mesh file formats tetfront writes and reads, and the names and extensions that pick
// them: one table shared by the deck (`output:`) and the writers (`convert`), so both accept
// exactly the same words.
//   Msh22   Gmsh MSH 2.2 ASCII: what `.msh` means (Fluidity, MFEM, gmshToFoam read only 2.2)
//   Msh41   Gmsh MSH 4.1 ASCII: by name only (msh4, msh41)
//   Vtu     VTK XML unstructured grid
//   Medit   Medit .mesh
//   TetGen  TetGen .node / .ele / .face
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace tetfront {

enum class MeshFormat { Msh22, Msh41, Vtu, Medit, TetGen };

// "msh22", "msh41", "vtu", "medit", "tetgen".
std::string_view format_name(MeshFormat format);

// The usual extension: ".msh", ".msh", ".vtu", ".mesh", ".node".
std::string_view format_extension(MeshFormat format);

// A format by name, case-insensitive: msh, msh2, msh22 -> Msh22; msh4, msh41 -> Msh41; vtu;
// medit, mesh -> Medit; tetgen. nullopt for anything else.
std::optional<MeshFormat> format_from_name(std::string_view name);

// A format by file extension, case-insensitive: .msh -> Msh22, .vtu, .mesh -> Medit,
// .node/.ele/.face -> TetGen. nullopt for anything else.
std::optional<MeshFormat> format_from_extension(const std::filesystem::path& file);

// For error hints.
inline constexpr std::string_view kKnownFormatNames = "msh (= msh22), msh2, msh22, msh4, msh41, vtu, medit, tetgen";
inline constexpr std::string_view kKnownMeshExtensions =
    ".msh (Gmsh 2.2; format msh41 for 4.1), .vtu, .mesh, .node/.ele/.face (TetGen)";

}  // namespace tetfront
