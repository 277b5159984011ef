// Putting a coastal deck's bathymetry and outline into one CRS in the deck's length unit, the
// CRS the mesh is written in (deck: domain.coastal.crs; docs/coastal.md, "Coordinates").
//
// Without a named CRS the files are taken as they hold them, and
//   - an input in longitude/latitude is an error (degrees are not lengths: set the key);
//   - two inputs in different CRSs are an error naming both;
//   - an input in a projected CRS whose unit is not the deck's is an error.
// With a named CRS (an AUTHORITY:CODE, or `utm`: WGS 84 / UTM of the zone holding the centre
// of the georeferenced input, the grid's first), every input with a CRS is transformed to it:
// the grid resampled (detail/project_grid.hpp), the outline vertex by vertex. An input without
// a CRS is taken as already in the named CRS. The named CRS must be projected and in the
// deck's unit.
// In both cases an outline that does not overlap the grid at all is an error naming both files
// and their CRSs (the usual sign of an unreferenced file in another CRS).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coastal/bathymetry.hpp"
#include "coastal/crs.hpp"
#include "coastal/read_outline.hpp"
#include "core/error.hpp"

namespace tetfront::coastal {

struct CrsRequest {
  std::optional<std::string> target;  // domain.coastal.crs as written ("utm", "EPSG:32633"); none: nullopt
  InputLocation target_where;         // the key, for errors about it
  InputLocation deck_where;           // domain.coastal, for errors about the inputs together
  std::string units = "m";            // the deck's length unit, named in messages
  double metres_per_unit = 1.0;       // of the deck's length unit
};

struct Georeferenced {
  std::optional<Crs> crs;         // the coordinates' CRS after projection; nullopt: unreferenced
  std::vector<std::string> log;   // one line per input: its CRS and what was done to it
};

// The named CRS (request.target, not `utm`), checked: known to PROJ, projected, in the deck's
// unit. Throws InputError at request.target_where. Used by `tetfront validate` as well.
Crs named_target_crs(const CrsRequest& request);

// Projects `grid` and `outline` (may be null: the outline is the grid's shoreline) in place.
// Throws InputError as the header says.
Georeferenced georeference(Bathymetry& grid, Outline* outline, const CrsRequest& request);

}  // namespace tetfront::coastal
