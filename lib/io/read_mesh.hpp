// read_tet_mesh: a tetrahedral mesh file -> TetMesh (tags and names kept).
//
// Format by extension (case-insensitive):
//   .msh    Gmsh 2.2 ASCII, 4.1 ASCII or binary (also gmsh's own files: nodes in many blocks,
//           sparse tags; binary 2.2 is refused with a hint to re-save).
//           Tets (type 4) with their physical tag as region, triangles (type 2) as boundary
//           with theirs; $PhysicalNames of dim 3 / 2 -> region_names / boundary_names. A mesh
//           saved by gmsh without triangles gives an empty boundary (the caller derives it).
//   .vtu    VTK XML UnstructuredGrid, ascii or raw appended data: tetra cells (10) and triangle
//           cells (5); CellData "tag"; names from FieldData (tag, dim) pairs (see write_mesh.hpp).
//   .mesh   Medit ASCII: Vertices, Triangles, Tetrahedra, refs as tags.
//   .node / .ele / .face or no extension: TetGen, from base.node, base.ele and base.face (if
//           present); 0- or 1-based (the first point's number decides).
// Points are kept in file order; nothing is reoriented or validated beyond the file's own
// consistency (indices in range, counts, finite coordinates); the quality module validates.
// Tags: every tag >= 1; untagged (0) and non-positive tags are mapped to new ids above the
// largest tag, as in read_surface.hpp. Errors: InputError with file and line (text) or byte
// offset (binary), element_id where an element is at fault. Cost: O(file size), about a second
// per million tets in the text formats.
#pragma once

#include <filesystem>
#include <string>

#include "core/error.hpp"

#include "mesh/tet_mesh.hpp"

namespace tetfront {

TetMesh read_tet_mesh(const std::filesystem::path& path);

// The whole content of a file, as every reader takes it in. Throws InputError naming the file
// when it is missing, a folder, unreadable or empty.
std::string read_file_content(const std::filesystem::path& path);

}  // namespace tetfront
