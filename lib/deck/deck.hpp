// Deck: the typed, validated content of a tetfront YAML deck, one section struct per stage.
// load_deck() reads and checks a file; every problem is an InputError naming the deck file, the
// 1-based line and column, and a hint. After a successful load, every value is in range, every
// referenced file exists (paths are absolute), and cross-key rules hold (min <= max, exactly
// one of shapes/surfaces/coastal, ...): the stages can use the values without re-checking.
//
// What the deck does NOT know: geometry. It does not read surface files, so it cannot tell
// whether a clustering node lies inside the domain or whether a shape nests inside another;
// those checks belong to the stages, which can point back at the deck with Deck::locate().
//
// Defaults: a key that a stage's own options struct also has (front.*, seeding.boundary_clearance,
// domain.weld_tolerance, ...) is a std::optional here, empty when the deck does not give it; the
// pipeline starts from the stage's struct (FrontOptions{}, SeedOptions{}, ...) and overrides only
// the keys given (pipeline/stage_options.hpp), so such a default lives in the stage's header
// alone. Keys only the deck has keep their default below. Types, units, defaults and ranges of
// every key: the schema table (deck/schema.cpp) and docs/deck.md, kept in step by tests.
// Lengths are in the deck's `units` ("length" below).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "core/mesh_format.hpp"

namespace tetfront::deck {

using DeckPoint = std::array<double, 3>;  // x, y, z in the deck's length unit

// Where a deck item sits in the deck file (1-based; 0 = unknown, e.g. a Deck built in code).
struct DeckMark {
  int line = 0;
  int column = 0;
};


// ---------------------------------------------------------------------------------------------
// domain: the volume to mesh

struct BoxShape {
  DeckPoint min{};  // lowest corner
  DeckPoint max{};  // highest corner; max[i] > min[i] for every i
};
struct SphereShape {
  DeckPoint center{};
  double radius = 1.0;  // length, > 0
};
struct CylinderShape {
  DeckPoint base{};  // centre of the bottom cap
  DeckPoint axis{};  // base -> top cap centre (direction and length); non-zero
  double radius = 1.0;  // length, > 0
};

// One analytic closed shape. A shape lying inside another shape is a cavity (a hole in the
// volume); the surface stage decides nesting from the geometry, not from the list order.
struct ShapeItem {
  std::variant<BoxShape, SphereShape, CylinderShape> geometry;
  std::string tag;                // boundary tag of its faces; required
  std::optional<double> spacing;  // length > 0; largest edge on its surface; default sizing.default
  DeckMark where;
};

// One closed triangulated surface file. Inner shells are cavities.
struct SurfaceSpec {
  std::filesystem::path file;  // absolute (resolved against the deck's directory), exists
  std::string tag;             // boundary tag of its faces; required
  DeckMark where;
};

enum class BathymetryValues { Depth, Elevation };  // depth: positive down; elevation: positive up

// A sea between a free surface and a seabed, inside a shoreline outline. Parsed and checked
// here; built by the coastal part of the surface stage (lib/coastal).
struct CoastalOptions {
  std::filesystem::path bathymetry_file;  // absolute, exists: any GDAL raster (ESRI ASCII grid,
                                          //   GeoTIFF, NetCDF) or x y z soundings (.xyz/.txt/.csv)
  BathymetryValues bathymetry_values = BathymetryValues::Depth;  // required in the deck
  std::optional<double> soundings_cell_size;  // length > 0; grid cell for x y z soundings;
                                              //   nullopt = from their density
  // The outline: a file (CSV x,y,tag; GeoJSON, shapefile), or empty = the shoreline contour of
  // the bathymetry at the free surface.
  std::optional<std::filesystem::path> outline_file;
  double min_island_area = 0.0;          // length^2 >= 0; shoreline only: smaller islands dropped
  std::string land_tag = "land";         // tag of outline segments that name none
  std::string open_tag = "open_sea";     // shoreline only: where the water meets the grid border
  double free_surface = 0.0;    // length; z of the still water level
  double min_depth = 1.0;       // length > 0; required in the deck: seabed at least this deep
  // The plan spacing is at most this x the water depth x vertical_scale (graded by
  // sizing.growth away from shallow water), so that the shore's walls and the shallow water get
  // triangles and tets of sane shape; 0 = no depth limit. Dimensionless, [0, 100].
  double depth_spacing_ratio = 1.5;
  // The seabed remeshed in the meshing space (z x vertical_scale) at the plan's spacing, its
  // nodes exactly on the bed, so that a steep bed keeps well-shaped triangles; false = the plan
  // triangles lifted onto the bed as they are (pipeline/seabed_remesh.hpp).
  bool remesh_seabed = true;
  std::string top_tag = "free_surface";  // tag of the free-surface faces
  std::string bottom_tag = "seabed";     // tag of the seabed faces
  // The CRS the inputs are projected to and the mesh is written in: "utm" (the UTM zone of the
  // domain's centre) or an AUTHORITY:CODE such as "EPSG:32633" (checked for form here, resolved
  // by PROJ in coastal/georeference.hpp); nullopt = the files' coordinates as they are.
  std::optional<std::string> crs;
  DeckMark crs_where;
  DeckMark where;
};

struct RefineBox {
  DeckPoint min{};
  DeckPoint max{};  // max[i] > min[i]
};

// domain.remesh: the ordered surface is remeshed at the deck's spacing on its smooth geometry
// (surface/remesh.hpp), keeping creases, tag boundaries and corners.
struct SurfaceRemeshOptions {
  bool enabled = false;             // the block is present
  std::optional<RefineBox> within;  // only facets whose centroid lies in this box; nullopt = all
  std::optional<double> feature_angle_deg;  // a dihedral turning more than this is a crease
};

struct DomainOptions {
  // Exactly one source of boundary surfaces.
  std::variant<std::vector<ShapeItem>, std::vector<SurfaceSpec>, CoastalOptions> source;
  std::optional<double> weld_tolerance_rel;  // fraction of the bbox diagonal; vertex merging
  // domain.repair: opt-in fixes of the surfaces, each reported (surface/check.hpp).
  std::optional<bool> drop_zero_area_facets;
  std::optional<int> max_hole_edges;  // 0 = never close a hole
  // z is multiplied by this while meshing (every stage works in the stretched space: thin seas
  // get tets that are flat in true coordinates) and divided by it again on output.
  double vertical_scale = 1.0;
  SurfaceRemeshOptions remesh;

  bool is_shapes() const { return source.index() == 0; }
  bool is_surfaces() const { return source.index() == 1; }
  bool is_coastal() const { return source.index() == 2; }
};

// ---------------------------------------------------------------------------------------------
// sizing: the spacing (target edge length) field

// Spacing from the shallow-water Courant condition C = sqrt(g h) dt / dl, so
// dl = sqrt(g h) dt / C. (The paper prints dl = dt / (C sqrt(g h)), which is dimensionally wrong.)
struct CourantSpec {
  double courant_number = 1.0;  // C, > 0
  double time_step_s = 1.0;     // dt in seconds, > 0
  double gravity = 9.81;        // g in length/s^2, > 0; default 9.81 m/s^2 in the deck's units
  std::optional<double> depth;  // h in length, > 0; absent: from the bathymetry (coastal only)
};

// dl = sqrt(g h) dt / C. Preconditions: all arguments > 0.
double courant_spacing(const CourantSpec& courant, double depth);

// A phantom node: sets the spacing around it, never appears in the mesh.
struct ClusterNode {
  DeckPoint at{};
  std::variant<double, CourantSpec> control;  // a spacing (length, > 0) or a Courant rule
  DeckMark where;
};

struct InterpolationOptions {
  std::optional<int> power;   // m in weights d^-m
  std::optional<int> points;  // n spacing nodes per interpolation
};

struct RefineRegion {
  std::variant<RefineBox, SphereShape> region;
  double spacing = 1.0;  // length > 0; the spacing inside is at most this
  DeckMark where;
};

struct SizingSection {
  std::optional<double> default_spacing;  // length > 0; nullopt = from_surface (the default)
  std::optional<double> min_spacing;      // length > 0; nullopt = no lower clamp
  std::optional<double> max_spacing;      // length > 0, >= min; nullopt = no upper clamp
  double growth = 1.3;                    // max ratio of neighbouring spacings
  std::vector<ClusterNode> clustering;
  InterpolationOptions interpolation;
  std::vector<RefineRegion> refine;

  bool from_surface() const { return !default_spacing.has_value(); }
};

// ---------------------------------------------------------------------------------------------
// seeding, front, repair, smooth

struct SeedingSection {
  // Interrogation interval delta (length > 0). nullopt: the seed stage derives it as a third
  // of the smallest spacing of the sizing field (seed/seed_interior.hpp), and logs it.
  std::optional<double> interval;
  // Coarse-pass interval (length > 0, >= interval). nullopt: chosen by the size stage
  // (sizing/lattice_layout.hpp: from the median surface spacing and the bounding box).
  std::optional<double> coarse_interval;
  std::optional<double> boundary_clearance;  // fraction of the local spacing
};

// front/front.hpp's FrontOptions: max_candidates_checked, max_deferrals, defer_gamma,
// gap_regeneration_attempts, allow_steiner.
struct FrontSection {
  std::optional<int> max_candidates;
  std::optional<int> max_deferrals;
  std::optional<double> defer_below_quality;
  std::optional<int> regeneration_attempts;
  std::optional<bool> allow_steiner;
};

// The repair and smooth stages' options (lib/repair, lib/smooth read these structs as they are:
// the defaults here are the only ones). "Quality" is q = min(rho, sin(min dihedral) / sin 70.53
// deg) (repair/tet_quality.hpp): 1 for the regular tet, 0 for a flat one.
struct RepairOptions {
  bool enabled = true;
  double min_dihedral_deg = 10.0;  // [0, 60]; sliver: a dihedral < this or > 180 - this (reported)
  // Tets below this quality are worked on; 0.45 is a smallest dihedral of about 25 deg. (0, 1].
  double target_quality = 0.45;
  int max_rounds = 6;              // [1, 100]; rounds of flips, moves and insertions
  bool insert_vertices = true;     // insert new interior vertices where flips and moves fail
};

enum class SmoothMethod {
  Optimize,   // each free vertex to the ODT point or the centroid, then ascent on its star's worst
  Laplacian,  // the paper's: each free vertex to the centre of its surrounding polyhedron
};

struct SmoothOptions {
  SmoothMethod method = SmoothMethod::Optimize;
  int iterations = 6;        // [0, 1000]; at most this many passes; 0 = off
  // Passes stop when the geometric mean of rho rises by less than this fraction. [0, 1].
  double tolerance = 2e-3;
  // After each pass, edge and face removal at every tet below this quality (0 = none). [0, 1].
  double flip_below_quality = 0.7;
};

// ---------------------------------------------------------------------------------------------
// refine: local division of the mesh after the front (lib/refine): each flagged tet split 1:8,
// the neighbours closed 1:2, 1:4 or by a centroid node, level after level. What flags a tet:

// A tet whose centroid lies in the shape, divided `levels` times.
struct RefineShapeRegion {
  std::variant<RefineBox, SphereShape, CylinderShape> region;
  int levels = 1;  // [1, 8]
  DeckMark where;
};

// The tets (of the mesh being divided) with a vertex on a face of boundary tag `tag`, divided `levels`
// times (their children are divided with them, so the band is as thick as the first layer).
struct RefineBoundary {
  std::string tag;
  int levels = 1;  // [1, 8]
  DeckMark where;
};

// A tet whose mean edge is longer than `factor` times the sizing field's spacing at its
// centroid, divided until it is not (at most `levels` times).
struct RefineOversize {
  double factor = 1.5;  // [1, 100]
  int levels = 1;       // [1, 8]
  DeckMark where;
};

// Tets of an existing mesh chosen by a file (tetfront refine only: the ids and values refer to
// the tets of the mesh being refined, in the file's order). Without `above`: the file lists tet
// numbers (1 = the first tetrahedron of the mesh file); with it: one value per tet, in order,
// and the tets whose value exceeds `above` are flagged (a model's error indicator).
struct RefineElements {
  std::filesystem::path file;  // absolute (resolved against the deck's folder)
  std::optional<double> above;
  int levels = 1;              // [1, 8]
  DeckMark where;
};

struct RefineSection {
  std::vector<RefineShapeRegion> regions;
  std::vector<RefineBoundary> boundaries;
  std::optional<RefineOversize> oversize;
  std::optional<RefineElements> elements;
  int max_levels = 6;  // [1, 8]: no tet is divided more often, whatever flags it
  DeckMark where;

  bool empty() const { return regions.empty() && boundaries.empty() && !oversize && !elements; }
};

// ---------------------------------------------------------------------------------------------
// regress: the run's mesh compared with a golden one after it is written (quality/compare.hpp)

struct RegressOptions {
  std::filesystem::path golden;  // required; absolute (resolved against the deck's folder)
  std::string mesh;              // which output to compare: its file name; default the first
  bool exact = false;            // byte for byte
  double count_rel = 0.0, quality_abs = 1e-9, angle_deg = 1e-6, volume_rel = 1e-9, distance_rel = 1e-9;
  DeckMark where;
};

// ---------------------------------------------------------------------------------------------
// output

using tetfront::MeshFormat;  // core/mesh_format.hpp: one table for the deck and the writers

struct OutputSpec {
  // Relative to the output directory chosen on the command line (absolute paths are used as
  // they are). For TetGen, the name's stem is the base of the .node/.ele/.face files.
  std::filesystem::path file;
  MeshFormat format = MeshFormat::Msh22;
  DeckMark where;
};


// ---------------------------------------------------------------------------------------------

// A value set from the command line (`tetfront run --set sizing.default=25`): `path` is the
// dotted key path (a number picks an item of a list: domain.surfaces.0.tag), `value` any YAML
// value on one line. It replaces or adds that key before the deck is checked, by the same rules.
struct DeckOverride {
  std::string path;
  std::string value;
  std::string text() const { return "--set " + path + "=" + value; }
};
// Parses "KEY.PATH=VALUE" (InputError naming the argument when it is not of that form).
DeckOverride parse_override(std::string_view argument);

struct Deck {
  int format_version = 1;  // key `tetfront`, required; this build reads 1
  std::string name;        // default: the deck file's stem
  std::string units = "m"; // m, km, cm, mm or ft
  std::filesystem::path deck_file;  // absolute
  std::filesystem::path base_dir;   // deck_file's directory: relative deck paths start here
  // Where each --set value sits in the marks: lines [first_line, last_line] past the file's
  // end, so that a mark there locates to the override, not to a line of the file.
  struct OverrideLines {
    std::int64_t first_line = 0, last_line = 0;
    std::string text;  // "--set path=value"
  };
  std::vector<OverrideLines> override_lines;
  DomainOptions domain;
  SizingSection sizing;
  SeedingSection seeding;
  FrontSection front;
  RepairOptions repair;
  SmoothOptions smooth;
  std::optional<RefineSection> refine;  // the `refine` block; nullopt: no division
  std::optional<RegressOptions> regress;
  std::vector<OutputSpec> output;  // default: <name>.msh (msh22) and <name>.vtu
  std::optional<std::filesystem::path> report;  // default <name>.quality.json; `false` = none
  DeckMark report_where;           // where `report` is given (line 0: the default)
  std::uint64_t seed = 1;          // the RNG seed

  // An InputLocation in the deck file, for stages that find a problem with a deck item.
  InputLocation locate(DeckMark mark) const;
};

// An InputLocation at `mark` in `deck_file` (what Deck::locate gives).
InputLocation locate_in(const std::filesystem::path& deck_file, DeckMark mark);

inline constexpr int kDeckFormatVersion = 1;

// Metres per deck length unit ("m" -> 1, "ft" -> 0.3048); throws InternalError for other units.
double metres_per_unit(std::string_view units);

// Reads and validates a deck file. Throws InputError (file, line, column, hint) for any problem,
// including a missing or unreadable file.
Deck load_deck(const std::filesystem::path& file, const std::vector<DeckOverride>& overrides = {});

// The same from text; `pretend_file` names the deck in messages and anchors relative paths.
Deck parse_deck(std::string_view yaml_text, const std::filesystem::path& pretend_file,
                const std::vector<DeckOverride>& overrides = {});

// A short multi-line summary of the deck for the log (no trailing newline).
std::string describe_deck(const Deck& deck);

// Settings the deck gives that will not act as written, one sentence each (validate and run
// log them as warnings): sizing.default on unremeshed surfaces, where the spacing comes from
// the facets.
std::vector<std::string> deck_warnings(const Deck& deck);

}  // namespace tetfront::deck
