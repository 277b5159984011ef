#include "coastal/georeference.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "coastal/detail/project_grid.hpp"

namespace tetfront::coastal {
namespace {

std::string file_name(const std::string& source) { return std::filesystem::path(source).filename().string(); }

std::string crs_text(const std::optional<Crs>& crs) { return crs ? crs->label() : "no CRS"; }

// Whether a CRS's unit is the deck's (a US survey foot passes for a foot: 2 parts in a million).
bool unit_matches(const Crs& crs, double metres_per_unit) {
  return std::fabs(crs.metres_per_unit - metres_per_unit) <= 1e-5 * metres_per_unit;
}

std::string unit_text(double metres) { return metres == 1.0 ? "metres" : fmt::format("units of {:.9g} m", metres); }

const char* kSetCrsHint =
    "set domain.coastal.crs to a projected CRS in the deck's units, e.g. `crs: utm` (the UTM zone of the domain's "
    "centre) or `crs: EPSG:32633`";

// The box of the outline's vertices.
Box2 outline_box(const Outline& outline) {
  Box2 box{{HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL}};
  for (const plan::Ring& ring : outline.rings)
    for (const plan::Vec2 p : ring.points) {
      box.lo.x = std::min(box.lo.x, p.x), box.lo.y = std::min(box.lo.y, p.y);
      box.hi.x = std::max(box.hi.x, p.x), box.hi.y = std::max(box.hi.y, p.y);
    }
  return box;
}

// The centre of the first georeferenced input, in longitude/latitude (for the UTM zone).
plan::Vec2 centre_lon_lat(const Crs& crs, plan::Vec2 centre, const CrsRequest& request) {
  if (crs.geographic) return centre;
  std::string error;
  const std::optional<Crs> wgs84 = crs_from_text("EPSG:4326", error);
  if (!wgs84) throw InternalError(fmt::format("PROJ does not know EPSG:4326: {}", error));
  std::vector<plan::Vec2> point{centre};
  if (transform_points(crs, *wgs84, point, error))
    throw InputError(request.target_where,
                     fmt::format("crs: utm needs the longitude of the domain's centre, but PROJ cannot transform "
                                 "({:.10g}, {:.10g}) from {} to longitude/latitude: {}", centre.x, centre.y, crs.label(), error),
                     "name the CRS, e.g. EPSG:32633");
  return point[0];
}

Crs utm_target(const Bathymetry& grid, const Outline* outline, const CrsRequest& request) {
  plan::Vec2 centre;
  const Crs* from = nullptr;
  if (grid.crs) {
    const Box2 box = grid.box();
    centre = {0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y)};
    from = &*grid.crs;
  } else if (outline && outline->crs) {
    const Box2 box = outline_box(*outline);
    centre = {0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y)};
    from = &*outline->crs;
  } else {
    throw InputError(request.target_where,
                     "crs: utm takes the UTM zone of the domain's centre, but neither the bathymetry nor the outline has "
                     "a CRS to place it",
                     "name the CRS (e.g. EPSG:32633), or give the files theirs (a .prj beside an .asc, a GeoTIFF's own)");
  }
  const plan::Vec2 lon_lat = centre_lon_lat(*from, centre, request);
  Crs utm = utm_crs(lon_lat.x, lon_lat.y);
  if (!unit_matches(utm, request.metres_per_unit))
    throw InputError(request.target_where,
                     fmt::format("{} is in metres but the deck's units are {}", utm.label(), request.units),
                     "set units: m, or name a projected CRS in the deck's units");
  return utm;
}

// `grid_crs` and `outline_crs`: what the message says of each file's CRS.
void check_overlap(const Bathymetry& grid, const Outline& outline, const std::string& grid_crs,
                   const std::string& outline_crs, const CrsRequest& request) {
  const Box2 a = grid.box(), b = outline_box(outline);
  // Half a cell around the centres: the grid's cells reach that far.
  const double mx = 0.5 * grid.dx, my = 0.5 * grid.dy;
  if (b.hi.x >= a.lo.x - mx && b.lo.x <= a.hi.x + mx && b.hi.y >= a.lo.y - my && b.lo.y <= a.hi.y + my) return;
  throw InputError(request.deck_where,
                   fmt::format("the outline {} (x {:.10g} to {:.10g}, y {:.10g} to {:.10g}; {}) does not overlap the "
                               "bathymetry {} (x {:.10g} to {:.10g}, y {:.10g} to {:.10g}; {})",
                               file_name(outline.source), b.lo.x, b.hi.x, b.lo.y, b.hi.y, outline_crs,
                               file_name(grid.source), a.lo.x, a.hi.x, a.lo.y, a.hi.y, grid_crs),
                   "the two files must be in one CRS: give a file without one its .prj (or its GeoJSON crs member), "
                   "or reproject it");
}

// Without a named CRS: the inputs as they are, if they agree and are in the deck's unit.
Georeferenced take_as_they_are(const Bathymetry& grid, const Outline* outline, const CrsRequest& request) {
  const auto refuse_degrees = [&](const char* what, const std::string& source, const std::optional<Crs>& crs) {
    if (!crs) return;
    if (crs->geographic)
      throw InputError(request.deck_where,
                       fmt::format("the {} {} is in longitude/latitude ({}): degrees taken as {} give a nonsense mesh",
                                   what, file_name(source), crs->label(), request.units),
                       kSetCrsHint);
    if (!unit_matches(*crs, request.metres_per_unit))
      throw InputError(request.deck_where,
                       fmt::format("the {} {} is in {}, whose coordinates are in {}, but the deck's units are {}", what,
                                   file_name(source), crs->label(), unit_text(crs->metres_per_unit), request.units),
                       "set the deck's units to the CRS's, or domain.coastal.crs to a CRS in the deck's units");
  };
  refuse_degrees("bathymetry", grid.source, grid.crs);
  if (outline) refuse_degrees("outline", outline->source, outline->crs);
  if (outline && grid.crs && outline->crs && !same_crs(*grid.crs, *outline->crs))
    throw InputError(request.deck_where,
                     fmt::format("the bathymetry {} is in {} but the outline {} in {}", file_name(grid.source),
                                 grid.crs->label(), file_name(outline->source), outline->crs->label()),
                     "set domain.coastal.crs to project both into one CRS (e.g. `crs: " +
                         (grid.crs->id.empty() ? std::string("utm") : grid.crs->id) + "`), or reproject one file");
  Georeferenced result;
  result.crs = grid.crs ? grid.crs : outline ? outline->crs : std::nullopt;
  if (result.crs)
    result.log.push_back(fmt::format("coordinates in {}, as the files hold them", result.crs->label()));
  else
    result.log.push_back("coordinates as the files hold them (no CRS in the files, none named by domain.coastal.crs)");
  return result;
}

}  // namespace

Crs named_target_crs(const CrsRequest& request) {
  std::string error;
  const std::optional<Crs> crs = crs_from_text(*request.target, error);
  if (!crs)
    throw InputError(request.target_where, fmt::format("domain.coastal.crs '{}' is no CRS PROJ knows: {}", *request.target, error),
                     "give an authority code such as EPSG:32633, or `utm`");
  if (crs->geographic)
    throw InputError(request.target_where,
                     fmt::format("domain.coastal.crs {} is geographic (longitude/latitude in degrees)", crs->label()),
                     "name a projected CRS in metres, e.g. `utm` or EPSG:32633");
  if (!unit_matches(*crs, request.metres_per_unit))
    throw InputError(request.target_where,
                     fmt::format("domain.coastal.crs {} has coordinates in {}, but the deck's units are {}", crs->label(),
                                 unit_text(crs->metres_per_unit), request.units),
                     "name a CRS in the deck's units, or set the deck's units to the CRS's");
  return *crs;
}

Georeferenced georeference(Bathymetry& grid, Outline* outline, const CrsRequest& request) {
  if (!request.target) {
    Georeferenced result = take_as_they_are(grid, outline, request);
    if (outline) check_overlap(grid, *outline, crs_text(grid.crs), crs_text(outline->crs), request);
    return result;
  }
  const Crs target = *request.target == "utm" ? utm_target(grid, outline, request) : named_target_crs(request);
  // What became of a file's CRS, for the overlap check's message.
  const auto placed = [&target](const std::optional<Crs>& own) {
    if (!own) return "no CRS, taken as in " + target.label();
    return same_crs(*own, target) ? own->label() : own->label() + ", projected to " + target.label();
  };
  const std::string grid_crs = placed(grid.crs);
  Georeferenced result;
  result.crs = target;
  result.log.push_back(fmt::format("coordinates in {} (domain.coastal.crs {}); the mesh is written in it", target.label(),
                                   *request.target));

  if (!grid.crs) {
    result.log.push_back(fmt::format("bathymetry {}: no CRS in the file, taken as in {}", file_name(grid.source), target.label()));
  } else if (same_crs(*grid.crs, target)) {
    result.log.push_back(fmt::format("bathymetry {}: already in {}", file_name(grid.source), target.label()));
  } else {
    Bathymetry projected = detail::project_grid(grid, target);
    result.log.push_back(fmt::format(
        "bathymetry {}: {} x {} cells of {:.6g} x {:.6g} in {}, resampled to {} x {} cells of {:.6g} x {:.6g} m "
        "(bilinear at each projected cell's centre)",
        file_name(grid.source), grid.nx, grid.ny, grid.dx, grid.dy, grid.crs->label(), projected.nx, projected.ny,
        projected.dx, projected.dy));
    grid = std::move(projected);
  }
  grid.crs = target;

  if (outline) {
    const std::string outline_crs = placed(outline->crs);
    if (!outline->crs) {
      result.log.push_back(fmt::format("outline {}: no CRS in the file, taken as in {}", file_name(outline->source),
                                       target.label()));
    } else if (same_crs(*outline->crs, target)) {
      result.log.push_back(fmt::format("outline {}: already in {}", file_name(outline->source), target.label()));
    } else {
      std::size_t vertices = 0;
      for (plan::Ring& ring : outline->rings) {
        const std::vector<plan::Vec2> before = ring.points;
        std::string error;
        if (const auto failed = transform_points(*outline->crs, target, ring.points, error))
          throw InputError(location_in(outline->source),
                           fmt::format("cannot transform the outline's vertex ({:.10g}, {:.10g}) from {} to {}: {}",
                                       before[*failed].x, before[*failed].y, outline->crs->label(), target.label(), error),
                           "name a CRS whose area of use holds the outline (domain.coastal.crs), or check the file's CRS");
        vertices += ring.points.size();
      }
      result.log.push_back(fmt::format("outline {}: {} vertices transformed from {}", file_name(outline->source), vertices,
                                       outline->crs->label()));
    }
    outline->crs = target;
    check_overlap(grid, *outline, grid_crs, outline_crs, request);
  }
  return result;
}

}  // namespace tetfront::coastal
