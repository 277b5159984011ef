// Mesh writers: tet meshes (the pipeline's output) and surfaces / point sets (--dump-stages).
//
// Formats:
//   Msh22   Gmsh 2.2 ASCII (.msh by default: Fluidity, MFEM and gmshToFoam read only 2.2)
//   Msh41   Gmsh 4.1 ASCII ("msh4"/"msh41" explicitly): one surface entity per boundary tag, one
//           volume entity per region (with bounding boxes); all nodes in one block on the first
//           volume entity (the first surface entity if there are no tets).
//           Both Gmsh formats: $PhysicalNames always (dim 2 = boundary tags, dim 3 = regions;
//           a tag without a name is called "tag<N>" / "region<N>"), every boundary triangle
//           (type 2) and every tet (type 4) with physical = elementary tag = its tag; element
//           numbers 1..B for the triangles, B+1..B+E for the tets, in array order.
//   Vtu     VTK XML UnstructuredGrid, raw appended little-endian data, header_type UInt64:
//           Points Float64; cells = the tets (type 10), then the boundary triangles (type 5);
//           connectivity and offsets Int64, types UInt8; CellData "tag" (Int32: region of a
//           tet, boundary tag of a triangle), "quality" (Float64: radius ratio 3 r_in/R_circ
//           of a tet, and 2 r_in/R_circ of a triangle, both 1 when regular), "dim" (UInt8, 3
//           or 2, to tell them apart). Names in FieldData: one Int32 array per name, called
//           by the name, holding (tag, dim) like meshio's gmsh field_data.
//   Medit   .mesh ASCII (MeshVersionFormatted 2): Vertices (ref 0), Triangles (boundary tag
//           as ref), Tetrahedra (region as ref), End; names as "# tetfront boundary|region
//           <tag> <name>" comment lines (Medit has no names; readers skip comments).
//   TetGen  base.node, base.ele (region attribute) and base.face (boundary marker; faces listed
//           with normals into the mesh as tetgen writes them, reversed back by the reader), 1-based
//           like tetgen; names as "# tetfront ..." comments at the top of .ele and .face.
// Coordinates are printed with "{:.17g}" in the text formats, so reading back is bit-exact.
// Every file goes through AtomicFile: an error leaves the target as it was (TetGen: the three
// files are committed together). Errors writing: WriteError (an InputError naming the file).
// Preconditions (checked, InternalError if broken: a bug upstream): every tag >= 1, every
// index in range, tags arrays as long as their cell arrays. Output is deterministic.
// Cost: O(size of the mesh); about 1 s per million tets for the text formats.
#pragma once

#include <filesystem>
#include <memory>

#include "core/error.hpp"
#include "core/mesh_format.hpp"
#include "io/atomic_file.hpp"
#include <string>
#include <string_view>
#include <vector>

#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

namespace tetfront {


// The format for an output path: `explicit_format` if given ("msh", "msh2", "msh22", "msh4",
// "msh41", "vtu", "medit", "mesh", "tetgen"), else the extension (.msh -> Msh22, .vtu, .mesh,
// .node/.ele/.face -> TetGen). Unknown -> InputError listing the known extensions / names.
MeshFormat format_from_path(const std::filesystem::path& path, std::string_view explicit_format = {});


// Returns the files published (one; three for TetGen: .node, .ele, .face), each with its size
// and the FNV-1a 64 hash of its content computed while writing (io/atomic_file.hpp).
std::vector<WrittenFile> write_tet_mesh(const TetMesh& mesh, const std::filesystem::path& path, MeshFormat format);

// Files written to their temporaries and finished (flushed and closed, where a full disk shows),
// not yet published. Several outputs that must appear together (a run's meshes and report) are
// collected and published at once with publish_all(); dropped unpublished, their temporaries
// are removed and the targets stay as they were.
using PendingFiles = std::vector<std::unique_ptr<AtomicFile>>;

// write_tet_mesh without the publishing: the files (one, or three for TetGen) as pending.
PendingFiles write_tet_mesh_pending(const TetMesh& mesh, const std::filesystem::path& path, MeshFormat format);

// Publishes every file (commit_all: all renamed only after all are finished) and returns their
// records, in order.
std::vector<WrittenFile> publish_all(const PendingFiles& files);

// A surface as triangles only (Msh22, Msh41, Vtu, Medit; TetGen -> InputError: TetGen files
// describe tet meshes). Tags and names as for a tet mesh's boundary.
std::vector<WrittenFile> write_surface_mesh(const SurfaceMesh& surface, const std::filesystem::path& path,
                                            MeshFormat format);

// A point set as VTK_VERTEX cells, with one Float64 PointData scalar `scalar_name` (skipped if
// `point_scalar` is empty; otherwise it must have one value per point: InternalError if not).
WrittenFile write_points_vtu(const std::vector<Vec3>& points, const std::vector<double>& point_scalar,
                             std::string scalar_name, const std::filesystem::path& path);

}  // namespace tetfront
