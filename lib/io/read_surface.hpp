// read_surface: a triangulated surface file -> SurfaceMesh, the input of the surface stage.
//
// Format by extension (case-insensitive):
//   .stl   ASCII or binary, told apart by content, not by the "solid" keyword (binary files
//          may start with "solid"): binary if its size is 84 + 50 n for the n facets it
//          declares; otherwise ASCII if the file starts with "solid" and its first 512 bytes
//          are text; otherwise, from 84 bytes, binary of the wrong size (an error saying so);
//          otherwise ASCII if it starts with "solid". STL has no tags: every triangle gets tag 1. The
//          points are NOT welded: the result is a triangle soup of 3 points per facet (facet
//          i uses points 3i, 3i+1, 3i+2); welding is the surface stage's job.
//   .obj   "v x y z [w]" and "f" with polygon faces (fan-triangulated from their first corner),
//          1-based or negative (relative) indices, "i", "i/t", "i//n", "i/t/n" forms; every
//          other statement (vt, vn, g, o, usemtl, s, l, ...) is ignored. All tags 1.
//   .off   OFF (also COFF/NOFF headers), polygon faces fan-triangulated; colours ignored. Tags 1.
//   .ply   ascii, binary_little_endian and binary_big_endian; vertex x y z as any scalar type
//          (float or double, ...), face list "vertex_indices"/"vertex_index" with any count
//          and index types; other elements and properties skipped. Tags 1.
//   .mesh  Medit ASCII: Vertices, Triangles (their refs are the tags); other keywords skipped.
//   .msh   Gmsh 2.2 ASCII, 4.1 ASCII or 4.1 binary: triangles (type 2), physical tag -> tag,
//          $PhysicalNames of dimension 2 -> tag_names. Binary 2.2 is refused with a hint.
// Every format but STL returns the points indexed as in the file (unused points kept).
// Tags: every tag is >= 1. A triangle without a tag in the file (physical group 0, Medit ref
// 0, or a format without tags) gets tag 0 first, and every tag <= 0 is then mapped to a new
// positive id above the file's largest tag (so an untagged file comes out all 1).
// Errors: InputError with file and line:column (text) or byte offset (binary) saying what was
// expected; truncated files, non-finite coordinates, counts that do not match and indices out
// of range are errors (element_id = the triangle's number in the file, 0-based unless the
// format numbers its elements). Cost: one read of the file, O(size).
#pragma once

#include <filesystem>

#include "core/error.hpp"

#include "mesh/surface_mesh.hpp"

namespace tetfront {

SurfaceMesh read_surface(const std::filesystem::path& path);

}  // namespace tetfront
