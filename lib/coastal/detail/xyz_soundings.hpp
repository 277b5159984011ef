// Scattered soundings (x, y, z) and their gridding onto a regular Bathymetry grid.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coastal/bathymetry.hpp"

namespace tetfront::coastal::detail {

struct Sounding {
  double x = 0.0, y = 0.0, z = 0.0;
};

// Parses "x y z" / "x,y,z" lines ('#' comments, blank lines, one optional header line of words).
// Throws InputError with line:column for a bad or non-finite number or a wrong field count.
std::vector<Sounding> read_soundings(const std::filesystem::path& file);

// Grids soundings by inverse-distance weighting (weights 1/d^2) of the kGriddingNeighbours
// nearest soundings within kGriddingRadiusCells cells of each cell centre; a cell centre that
// coincides with a sounding takes its value; cells with no sounding in reach are NaN. The grid
// covers the soundings' bounding box with cell centres from its low corner; cell side
// `cell_size`, or sqrt(box area / count) (a box of zero area: its length / count). Soundings
// are bucketed on a uniform grid of the cell size, so the cost is O(cells + soundings) times
// the (bounded) number of soundings per search window; ties in distance are broken by input
// order, so the result is deterministic.
// Throws InputError (naming `source`): fewer than 3 soundings, all at one point, a cell size
// that is not positive, or more than kMaxGridCells cells.
Bathymetry grid_soundings(const std::vector<Sounding>& soundings, std::optional<double> cell_size, const std::string& source);

inline constexpr int kGriddingNeighbours = 8;
inline constexpr int kGriddingRadiusCells = 3;
inline constexpr double kMaxGridCells = 5.0e7;

}  // namespace tetfront::coastal::detail
