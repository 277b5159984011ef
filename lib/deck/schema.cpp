// The deck schema table (see schema.hpp). Edit this table and docs/deck.md together: the test
// tests/unit/deck/docs_in_step.cpp fails when they disagree on the set of key paths.
#include "deck/schema.hpp"

#include <cmath>
#include <fmt/format.h>

namespace tetfront::deck {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr NumericRange any() { return {}; }
constexpr NumericRange positive() { return {0.0, kInf, false, true}; }
constexpr NumericRange at_least(double low) { return {low, kInf, true, true}; }
constexpr NumericRange closed(double low, double high) { return {low, high, true, true}; }
constexpr NumericRange open_closed(double low, double high) { return {low, high, false, true}; }


using enum KeyType;

// clang-format off
const KeyInfo kSchema[] = {
  {"tetfront", Integer, "-", "required", closed(1, 1), "",
   "deck format version; this tetfront reads format 1"},
  {"name", String, "-", "the deck file's name without extension", any(), "",
   "name of the case; the default output files are <name>.msh, <name>.vtu and <name>.quality.json"},
  {"units", Choice, "-", "m", any(), "m|km|cm|mm|ft",
   "length unit of every coordinate and spacing in the deck (it sets the default of g)"},
  {"seed", Integer, "-", "1", at_least(0), "",
   "seed of the one random number generator (gap-repair perturbations); same deck, same mesh"},

  {"domain", Map, "-", "required", any(), "",
   "the volume to mesh: exactly one of shapes, surfaces or coastal"},
  {"domain.shapes", ListOfMaps, "-", "none", any(), "",
   "analytic closed shapes; a shape inside another one is a cavity (a hole in the volume)"},
  {"domain.shapes[].box", Map, "-", "none", any(), "",
   "an axis-aligned box (each item has exactly one of box, sphere, cylinder)"},
  {"domain.shapes[].box.min", Point, "length", "required", any(), "",
   "lowest corner [x, y, z]"},
  {"domain.shapes[].box.max", Point, "length", "required", any(), "",
   "highest corner [x, y, z]; every coordinate greater than min's"},
  {"domain.shapes[].sphere", Map, "-", "none", any(), "", "a sphere"},
  {"domain.shapes[].sphere.center", Point, "length", "required", any(), "", "centre [x, y, z]"},
  {"domain.shapes[].sphere.radius", Number, "length", "required", positive(), "", "radius"},
  {"domain.shapes[].cylinder", Map, "-", "none", any(), "", "a circular cylinder with flat caps"},
  {"domain.shapes[].cylinder.base", Point, "length", "required", any(), "",
   "centre of the bottom cap [x, y, z]"},
  {"domain.shapes[].cylinder.axis", Point, "length", "required", any(), "",
   "vector from the bottom cap's centre to the top cap's centre (direction and length)"},
  {"domain.shapes[].cylinder.radius", Number, "length", "required", positive(), "", "radius"},
  {"domain.shapes[].tag", Tag, "-", "required", any(), "",
   "boundary tag of the shape's faces in the output"},
  {"domain.shapes[].spacing", Number, "length", "sizing.default", positive(), "",
   "largest edge length on this shape's surface (the deck's sizing field, which may be finer, applies under it)"},
  {"domain.surfaces", ListOfMaps, "-", "none", any(), "",
   "closed triangulated surfaces (STL, OBJ, OFF, PLY, .mesh, .msh); inner shells are cavities"},
  {"domain.surfaces[].file", File, "-", "required", any(), "",
   "surface file, relative to the deck's directory"},
  {"domain.surfaces[].tag", Tag, "-", "required", any(), "",
   "boundary tag of this surface's faces in the output"},
  {"domain.coastal", Map, "-", "none", any(), "",
   "a sea volume between a free surface and a seabed from bathymetry, inside a shoreline outline"},
  {"domain.coastal.bathymetry", Map, "-", "required", any(), "", "the seabed"},
  {"domain.coastal.bathymetry.file", File, "-", "required", any(), "",
   "any raster GDAL reads (ESRI ASCII .asc, GeoTIFF, NetCDF) or x y z soundings (.xyz, .txt, .csv), relative to the deck's directory"},
  {"domain.coastal.bathymetry.values", Choice, "-", "required", any(), "depth|elevation",
   "sign convention of the file: depth is positive down, elevation positive up"},
  {"domain.coastal.bathymetry.cell_size", Number, "length", "from the soundings' density", positive(), "",
   "x y z soundings only: the cell of the grid they are interpolated onto"},
  {"domain.coastal.outline", Map, "-", "required", any(), "",
   "the shoreline in plan: exactly one of file, shoreline"},
  {"domain.coastal.outline.file", File, "-", "none", any(), "",
   "closed polygons: CSV x,y,tag a vertex a line (the tag names the segment starting there; a blank line ends a ring), or GeoJSON / shapefile polygons with a tag attribute"},
  {"domain.coastal.outline.shoreline", Map, "-", "none", any(), "",
   "derive the outline from the bathymetry: its contour at the free surface, islands included"},
  {"domain.coastal.outline.shoreline.min_island_area", Number, "length^2", "0", at_least(0), "",
   "islands (and water bodies) of smaller area are dropped"},
  {"domain.coastal.outline.shoreline.open_tag", Tag, "-", "open_sea", any(), "",
   "tag of the boundary where the water reaches the edge of the grid"},
  {"domain.coastal.outline.tag", Tag, "-", "land", any(), "",
   "tag of outline segments that name none (all of the shoreline contour)"},
  {"domain.coastal.free_surface", Number, "length", "0", any(), "", "z of the still water level"},
  {"domain.coastal.min_depth", Number, "length", "required", positive(), "",
   "the seabed lies at least this far below the free surface, so the shore is a wall"},
  {"domain.coastal.depth_spacing_ratio", Number, "-", "1.5", closed(0, 100), "",
   "the spacing is at most this x the water depth x vertical_scale, graded by sizing.growth (walls and shallow water get well-shaped triangles); 0 = no depth limit"},
  {"domain.coastal.remesh_seabed", Boolean, "-", "true", any(), "",
   "remesh the seabed in the meshing space (z x vertical_scale) at the plan's spacing, nodes exactly on the bed, so that a steep bed keeps well-shaped triangles; false = the plan triangles lifted onto the bed"},
  {"domain.coastal.crs", String, "-", "none (the files' coordinates as they are)", any(), "",
   "projected CRS the bathymetry and outline are transformed to and the mesh is written in: utm (WGS 84 / UTM zone of the domain's centre) or an authority code such as EPSG:32633, in the deck's units; required when an input is in longitude/latitude"},
  {"domain.coastal.tags", Map, "-", "see top, bottom", any(), "",
   "tags of the horizontal faces; lateral faces take their outline segment's tag"},
  {"domain.coastal.tags.top", Tag, "-", "free_surface", any(), "", "tag of the free-surface faces"},
  {"domain.coastal.tags.bottom", Tag, "-", "seabed", any(), "", "tag of the seabed faces"},
  {"domain.weld_tolerance", Number, "fraction of the bounding-box diagonal", "1e-9",
   closed(0, 1e-3), "", "surface vertices closer than this are merged into one"},
  {"domain.vertical_scale", Number, "-", "1", open_closed(0, 1000), "",
   "z is multiplied by this while meshing thin domains (every stage works stretched), divided again on output"},
  {"domain.remesh", Map, "-", "the surfaces are kept as given", any(), "",
   "remesh the ordered surface at the sizing's spacing on its smooth (Bezier) geometry, keeping creases, tag boundaries and corners"},
  {"domain.remesh.within", Box, "length", "everywhere", any(), "",
   "remesh only the facets whose centroid lies in this box [[xmin, ymin, zmin], [xmax, ymax, zmax]]; the others are kept"},
  {"domain.remesh.feature_angle", Number, "deg", "30", closed(0, 180), "",
   "an edge whose facets turn by more than this is a crease the remeshing keeps"},
  {"domain.repair", Map, "-", "nothing repaired", any(), "",
   "opt-in fixes of easy surface defects, each one reported in the log"},
  {"domain.repair.drop_zero_area_facets", Boolean, "-", "false", any(), "",
   "remove zero-area facets; the facet across the longest edge is split so the surface stays closed"},
  {"domain.repair.max_hole_edges", Integer, "-", "0", closed(0, 1000), "",
   "close holes bounded by at most this many edges by a fan of new facets; 0 = never"},

  {"sizing", Map, "-", "all defaults", any(), "", "the spacing (target edge length) field"},
  {"sizing.default", SpacingOrWord, "length", "from_surface", positive(), "",
   "spacing where nothing else applies; from_surface interpolates the bounding facets' sizes"},
  {"sizing.min", Number, "length", "none (no lower clamp)", positive(), "",
   "the spacing is never below this"},
  {"sizing.max", Number, "length", "none (no upper clamp)", positive(), "",
   "the spacing is never above this; at least sizing.min"},
  {"sizing.growth", Number, "-", "1.3", open_closed(1, 10), "",
   "largest ratio between the spacings at two neighbouring points (grading limit)"},
  {"sizing.clustering", ListOfMaps, "-", "none", any(), "",
   "phantom nodes that set the spacing around them; they never appear in the mesh"},
  {"sizing.clustering[].at", Point, "length", "required", any(), "", "position [x, y, z]"},
  {"sizing.clustering[].spacing", Number, "length", "none", positive(), "",
   "spacing at the node (each item has exactly one of spacing, courant)"},
  {"sizing.clustering[].courant", Map, "-", "none", any(), "",
   "spacing from the Courant condition: spacing = sqrt(g h) dt / C"},
  {"sizing.clustering[].courant.C", Number, "-", "required", positive(), "", "Courant number"},
  {"sizing.clustering[].courant.dt", Number, "s", "required", positive(), "", "time step"},
  {"sizing.clustering[].courant.g", Number, "length/s^2", "9.81 m/s^2 in the deck's units",
   positive(), "", "gravitational acceleration"},
  {"sizing.clustering[].courant.h", Number, "length", "depth from the bathymetry", positive(), "",
   "still-water depth at the node; required unless the domain is coastal"},
  {"sizing.interpolation", Map, "-", "see power, points", any(), "",
   "inverse-power interpolation of spacing between spacing nodes"},
  {"sizing.interpolation.power", Integer, "-", "2", closed(1, 8), "",
   "m: weights fall as distance^-m; larger m gives sharper transitions"},
  {"sizing.interpolation.points", Integer, "-", "4", closed(1, 64), "",
   "n: the number of spacing nodes each interpolation uses"},
  {"sizing.refine", ListOfMaps, "-", "none", any(), "",
   "regions inside which the spacing is at most the given value"},
  {"sizing.refine[].box", Box, "length", "none", any(), "",
   "[[xmin, ymin, zmin], [xmax, ymax, zmax]] (each item has exactly one of box, sphere)"},
  {"sizing.refine[].sphere", Map, "-", "none", any(), "", "a spherical region"},
  {"sizing.refine[].sphere.center", Point, "length", "required", any(), "", "centre [x, y, z]"},
  {"sizing.refine[].sphere.radius", Number, "length", "required", positive(), "", "radius"},
  {"sizing.refine[].spacing", Number, "length", "required", positive(), "",
   "spacing cap inside the region"},

  {"seeding", Map, "-", "all defaults", any(), "",
   "interior nodes placed on the interrogation grid (paper section 3)"},
  {"seeding.interval", Number, "length", "1/3 of the smallest spacing (set by the seed stage)",
   positive(), "", "interrogation interval: finest grid step of the fine pass (2^L times it where the spacing allows)"},
  {"seeding.coarse_interval", Number, "length", "automatic (set by the size stage)", positive(), "",
   "grid step of the first (coarse) spacing pass; at least seeding.interval"},
  {"seeding.boundary_clearance", Number, "fraction of the local spacing", "0.5", closed(0, 2), "",
   "interior nodes stay at least this fraction of the local spacing away from the boundary"},

  {"front", Map, "-", "all defaults", any(), "", "the advancing-front tetrahedrization"},
  {"front.max_candidates", Integer, "-", "64", closed(4, 1024), "",
   "candidate nodes given the exact validity test per front face, best Delaunay choice first"},
  {"front.max_deferrals", Integer, "-", "3", closed(0, 50), "",
   "times a face whose best candidate is below defer_below_quality is put back in the queue"},
  {"front.defer_below_quality", Number, "-", "0.2", closed(0, 1), "",
   "quality gamma = rho0 rho1 rho2 rho3 under which a face is deferred"},
  {"front.regeneration_attempts", Integer, "-", "3", closed(0, 20), "",
   "tries to dig out and remesh an unclosed gap, each with a larger cavity"},
  {"front.allow_steiner", Boolean, "-", "true", any(), "",
   "as a last resort, insert new nodes to close a gap (counted in the report)"},

  {"repair", Map, "-", "all defaults", any(), "",
   "sliver removal after tetrahedrization: flips, vertex moves, vertex insertion; the boundary is never changed"},
  {"repair.enabled", Boolean, "-", "true", any(), "", "run the repair stage"},
  {"repair.min_dihedral_deg", Number, "deg", "10", closed(0, 60), "",
   "a tet with a dihedral angle below this, or above 180 minus this, is a sliver (counted and listed in the report)"},
  {"repair.target_quality", Number, "-", "0.45", open_closed(0, 1), "",
   "tets whose quality min(rho, sin of the smallest dihedral / sin 70.53 deg) is below this are improved; 0.45 is about 25 deg"},
  {"repair.max_rounds", Integer, "-", "6", closed(1, 100), "",
   "at most this many rounds of flips, vertex moves and insertions; stops early when a round gains nothing"},
  {"repair.insert_vertices", Boolean, "-", "true", any(), "",
   "insert new interior vertices where flips and moves cannot lift a tet (counted in the report)"},

  {"smooth", Map, "-", "all defaults", any(), "",
   "vertex smoothing of the free vertices, each move kept only where no tet inverts and its star's worst quality does not drop"},
  {"smooth.method", Choice, "-", "optimize", any(), "optimize|laplacian",
   "optimize: ODT point or centroid, then ascent on the star's worst quality; laplacian: the paper's centre of the surrounding polyhedron"},
  {"smooth.iterations", Integer, "-", "6", closed(0, 1000), "",
   "at most this many passes, each followed by a repair round (0 = off)"},
  {"smooth.tolerance", Number, "-", "0.002", closed(0, 1), "",
   "passes stop when the geometric mean radius ratio rises by less than this fraction"},
  {"smooth.flip_below_quality", Number, "-", "0.7", closed(0, 1), "",
   "after each pass, edge and face removal at every tet below this quality (0 = none): the moves open flips that raise the mean; passes after the second move only these tets' vertices"},

  {"refine", Map, "-", "none (no division)", any(), "",
   "local division after the front: each flagged tet split 1:8 at its mid-edge nodes, its neighbours closed 1:2, 1:4 or by a centroid node, level after level; repair and smooth follow"},
  {"refine.regions", ListOfMaps, "-", "none", any(), "",
   "shapes whose tets (by centroid) are divided; each item has exactly one of box, sphere, cylinder"},
  {"refine.regions[].box", Box, "length", "none", any(), "",
   "[[xmin, ymin, zmin], [xmax, ymax, zmax]]"},
  {"refine.regions[].sphere", Map, "-", "none", any(), "", "a spherical region"},
  {"refine.regions[].sphere.center", Point, "length", "required", any(), "", "centre [x, y, z]"},
  {"refine.regions[].sphere.radius", Number, "length", "required", positive(), "", "radius"},
  {"refine.regions[].cylinder", Map, "-", "none", any(), "", "a circular cylinder with flat caps"},
  {"refine.regions[].cylinder.base", Point, "length", "required", any(), "", "centre of the bottom cap [x, y, z]"},
  {"refine.regions[].cylinder.axis", Point, "length", "required", any(), "",
   "vector from the bottom cap's centre to the top cap's centre"},
  {"refine.regions[].cylinder.radius", Number, "length", "required", positive(), "", "radius"},
  {"refine.regions[].levels", Integer, "-", "1", closed(1, 8), "",
   "divisions inside the region: each halves the edges"},
  {"refine.boundaries", ListOfMaps, "-", "none", any(), "",
   "boundary tags whose adjacent tets (a vertex on a face of the tag) are divided"},
  {"refine.boundaries[].tag", Tag, "-", "required", any(), "", "the boundary tag"},
  {"refine.boundaries[].levels", Integer, "-", "1", closed(1, 8), "", "divisions of those tets"},
  {"refine.oversize", Map, "-", "none", any(), "",
   "divide the tets whose mean edge exceeds the sizing field's spacing at their centroid by a factor"},
  {"refine.oversize.factor", Number, "-", "1.5", closed(1, 100), "",
   "a tet is divided while its mean edge is above factor x spacing"},
  {"refine.oversize.levels", Integer, "-", "1", closed(1, 8), "", "at most this many divisions"},
  {"refine.elements", Map, "-", "none", any(), "",
   "tetfront refine only: tets of the mesh being refined chosen by a file"},
  {"refine.elements.file", File, "-", "required", any(), "",
   "whitespace-separated numbers, # comments: tet numbers (1 = the file's first tetrahedron), or with above one value per tet in order"},
  {"refine.elements.above", Number, "-", "none (the file lists tet numbers)", any(), "",
   "the file holds one indicator value per tet; tets whose value exceeds this are divided"},
  {"refine.elements.levels", Integer, "-", "1", closed(1, 8), "", "divisions of those tets"},
  {"refine.max_levels", Integer, "-", "6", closed(1, 8), "",
   "no tet is divided more often than this, whatever flags it"},

  {"regress", Map, "-", "none (no comparison)", any(), "",
   "after writing, compare the mesh with a golden one (tetfront compare); a difference beyond the tolerances is exit 7"},
  {"regress.golden", File, "-", "required", any(), "", "the golden mesh, relative to the deck's folder"},
  {"regress.mesh", String, "-", "the first output", any(), "", "which output file to compare (its name as in output)"},
  {"regress.exact", Boolean, "-", "false", any(), "", "byte for byte instead of measure by measure"},
  {"regress.count_rel", Number, "-", "0", closed(0, 1), "", "counts (points, tets, faces per tag, slivers): relative tolerance"},
  {"regress.quality_abs", Number, "-", "1e-9", closed(0, 1), "", "mean and min radius ratio: absolute tolerance"},
  {"regress.angle_deg", Number, "deg", "1e-6", closed(0, 180), "", "min and max dihedral angle: absolute tolerance"},
  {"regress.volume_rel", Number, "-", "1e-9", closed(0, 1), "", "enclosed volume: relative tolerance"},
  {"regress.distance_rel", Number, "-", "1e-9", closed(0, 1), "",
   "node distances (each node to the other mesh's nearest): fraction of the golden mesh's diagonal"},

  {"output", OutputList, "-", "<name>.msh and <name>.vtu", any(), "",
   "mesh files to write, relative to the output directory given on the command line"},
  {"output[].file", String, "-", "required", any(), "",
   "file name, relative to the output directory"},
  {"output[].format", Choice, "-", "from the file's extension", any(),
   "msh2|msh22|msh4|msh41|vtu|medit|tetgen", "file format (msh2 = msh22, msh4 = msh41)"},
  {"report", ReportPath, "-", "<name>.quality.json", any(), "",
   "JSON quality report, relative to the output directory; false writes none"},
};
// clang-format on

std::string_view last_component(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

std::string_view parent_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : path.substr(0, dot);
}

std::string number_text(double value) { return fmt::format("{:g}", value); }

}  // namespace

bool NumericRange::contains(double value) const {
  const bool above = low_inclusive ? value >= low : value > low;
  const bool below = high_inclusive ? value <= high : value < high;
  return above && below;
}

bool NumericRange::is_unbounded() const { return std::isinf(low) && std::isinf(high); }

std::span<const KeyInfo> deck_schema() { return kSchema; }

const KeyInfo* find_key(std::string_view path) {
  for (const KeyInfo& key : kSchema)
    if (key.path == path) return &key;
  return nullptr;
}

std::vector<std::string_view> child_keys(std::string_view parent) {
  std::vector<std::string_view> names;
  for (const KeyInfo& key : kSchema)
    if (parent_of(key.path) == parent) names.push_back(last_component(key.path));
  return names;
}

std::vector<std::string_view> paths_ending_with(std::string_view name) {
  std::vector<std::string_view> paths;
  for (const KeyInfo& key : kSchema)
    if (last_component(key.path) == name) paths.push_back(key.path);
  return paths;
}

std::string type_name(const KeyInfo& key) {
  switch (key.type) {
    case KeyType::Map: return "map";
    case KeyType::ListOfMaps: return "list of maps";
    case KeyType::Integer: return "integer";
    case KeyType::Number: return "number";
    case KeyType::Boolean: return "boolean";
    case KeyType::String: return "string";
    case KeyType::Tag: return "tag name";
    case KeyType::File: return "file path";
    case KeyType::Point: return "[x, y, z]";
    case KeyType::Box: return "[[x, y, z], [x, y, z]]";
    case KeyType::Choice: {
      std::string words(key.choices);
      for (std::size_t bar = words.find('|'); bar != std::string::npos; bar = words.find('|'))
        words.replace(bar, 1, ", ");
      return "one of: " + words;
    }
    case KeyType::SpacingOrWord: return "number or from_surface";
    case KeyType::OutputList: return "list of file names or {file, format} maps";
    case KeyType::ReportPath: return "file name or false";
  }
  return "?";
}

std::string range_text(const NumericRange& range) {
  if (range.is_unbounded()) return {};
  if (std::isinf(range.high))
    return fmt::format("{} {}", range.low_inclusive ? ">=" : ">", number_text(range.low));
  if (std::isinf(range.low))
    return fmt::format("{} {}", range.high_inclusive ? "<=" : "<", number_text(range.high));
  if (range.low == range.high) return fmt::format("= {}", number_text(range.low));
  return fmt::format("{}{}, {}{}", range.low_inclusive ? '[' : '(', number_text(range.low),
                     number_text(range.high), range.high_inclusive ? ']' : ')');
}

}  // namespace tetfront::deck
