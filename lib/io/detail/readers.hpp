// The per-format readers behind read_surface() and read_tet_mesh(). Each takes the file's whole
// content (read once by the dispatcher) and the path for messages.
//
// The formats that can hold both surfaces and volumes (Medit, Gmsh, VTU, TetGen) are parsed
// into a TetMesh: `boundary` holds the file's triangles, `tets` its tetrahedra (possibly none).
// Points are returned in file order; orientation is kept as in the file (nothing is flipped).
// Tags are not yet normalised (0 = "none"); the dispatchers do that.
#pragma once

#include <filesystem>
#include <string_view>

#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront::io_detail {

SurfaceMesh read_stl(std::string_view content, const std::string& file);
SurfaceMesh read_obj(std::string_view content, const std::string& file);
SurfaceMesh read_off(std::string_view content, const std::string& file);
SurfaceMesh read_ply(std::string_view content, const std::string& file);

TetMesh read_medit(std::string_view content, const std::string& file);
TetMesh read_msh(std::string_view content, const std::string& file);
TetMesh read_vtu(std::string_view content, const std::string& file);
// TetGen: `base` without extension; reads base.node, base.ele, and base.face if present.
TetMesh read_tetgen(const std::filesystem::path& base);

// Names kept in comment lines "# tetfront <kind> <tag> <name>" (Medit, TetGen: formats without
// a place for names). `kind` is "boundary" or "region".
void scan_name_comments(std::string_view content, std::string_view kind, TagNames& names);

}  // namespace tetfront::io_detail
