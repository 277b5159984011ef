// XYZ soundings: parsing and inverse-distance gridding (see the header for the contract).
// Inverse-distance weighting reproduces constants exactly (up to rounding) but not planes: on
// z = a x + b y + c its error is bounded by |grad z| times the search radius, and is smallest
// where the soundings surround the cell centre evenly.
#include "coastal/detail/xyz_soundings.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "coastal/detail/text_fields.hpp"
#include "core/error.hpp"

namespace tetfront::coastal::detail {

std::vector<Sounding> read_soundings(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(location_in(name), "cannot open the soundings file", "check the path in the deck");
  std::vector<Sounding> soundings;
  std::string line;
  std::int64_t line_number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<TextField> fields = split_fields(line);
    if (fields.empty()) continue;
    if (header_allowed && std::none_of(fields.begin(), fields.end(), [](const TextField& f) { return looks_numeric(f.text); })) {
      header_allowed = false;  // a header such as "x,y,z" or "easting northing depth"
      continue;
    }
    header_allowed = false;
    if (fields.size() != 3) {
      const std::int64_t column = fields.size() > 3 ? fields[3].column : fields.back().column;
      throw error_at(name, line_number, column, fmt::format("expected 3 numbers x y z, found {} fields", fields.size()),
               "one sounding per line: x y z or x,y,z");
    }
    double value[3];
    for (int k = 0; k < 3; ++k) {
      if (!parse_finite(fields[k].text, value[k])) {
        throw error_at(name, line_number, fields[k].column, fmt::format("'{}' is not a finite number", fields[k].text),
                 "soundings must be plain finite numbers; mark missing data by leaving the sounding out");
      }
    }
    soundings.push_back({value[0], value[1], value[2]});
  }
  return soundings;
}

Bathymetry grid_soundings(const std::vector<Sounding>& soundings, std::optional<double> cell_size, const std::string& source) {
  if (soundings.size() < 3) {
    throw InputError(location_in(source), fmt::format("{} soundings, at least 3 are needed", soundings.size()),
                     "give the soundings as x y z lines");
  }
  double x_lo = HUGE_VAL, y_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_hi = -HUGE_VAL;
  for (const Sounding& s : soundings) {
    x_lo = std::min(x_lo, s.x), x_hi = std::max(x_hi, s.x);
    y_lo = std::min(y_lo, s.y), y_hi = std::max(y_hi, s.y);
  }
  const double width = x_hi - x_lo, height = y_hi - y_lo;
  if (width <= 0.0 && height <= 0.0) {
    throw InputError(location_in(source), "every sounding lies at the same point", "the soundings must cover an area");
  }
  const double count = static_cast<double>(soundings.size());
  double cell = 0.0;
  if (cell_size) {
    cell = *cell_size;
    if (!(cell > 0.0) || !std::isfinite(cell)) {
      throw InputError(location_in(source), fmt::format("XYZ cell size {} is not positive", cell), "give a cell size > 0 or none");
    }
  } else {
    cell = width > 0.0 && height > 0.0 ? std::sqrt(width * height / count) : std::max(width, height) / count;
  }
  const double cols = std::ceil(width / cell - 1e-9) + 1.0;
  const double rows = std::ceil(height / cell - 1e-9) + 1.0;
  if (cols * rows > kMaxGridCells) {
    throw InputError(location_in(source),
                     fmt::format("gridding the soundings at cell size {} gives {:.0f} x {:.0f} cells", cell, cols, rows),
                     fmt::format("give a larger XYZ cell size (at most {:.0f} cells)", kMaxGridCells));
  }

  Bathymetry grid;
  grid.source = source;
  grid.x0 = x_lo, grid.y0 = y_lo;
  grid.dx = grid.dy = cell;
  grid.nx = static_cast<std::size_t>(cols), grid.ny = static_cast<std::size_t>(rows);
  grid.z.assign(grid.nx * grid.ny, std::nan(""));

  // Buckets of one cell side over the grid: sounding ids sorted by bucket (a counting sort, so
  // ids stay in input order within each bucket).
  const auto bucket_of = [&](double v, double lo, std::size_t n) {
    const double k = std::floor((v - lo) / cell + 0.5);  // the nearest cell centre's index
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(n - 1)));
  };
  std::vector<std::size_t> start(grid.nx * grid.ny + 1, 0);
  std::vector<std::size_t> bucket(soundings.size());
  for (std::size_t s = 0; s < soundings.size(); ++s) {
    bucket[s] = bucket_of(soundings[s].y, y_lo, grid.ny) * grid.nx + bucket_of(soundings[s].x, x_lo, grid.nx);
    ++start[bucket[s] + 1];
  }
  for (std::size_t b = 0; b < grid.nx * grid.ny; ++b) start[b + 1] += start[b];
  std::vector<std::size_t> order(soundings.size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t s = 0; s < soundings.size(); ++s) order[fill[bucket[s]]++] = s;
  }

  const double radius = kGriddingRadiusCells * cell;
  const double coincident = 1e-12 * cell;
  struct Candidate {
    double d2;
    std::size_t id;
  };
  std::vector<Candidate> near;
  const auto r = static_cast<std::ptrdiff_t>(kGriddingRadiusCells);
  for (std::size_t j = 0; j < grid.ny; ++j) {
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const plan::Vec2 c = grid.centre(i, j);
      near.clear();
      const auto si = static_cast<std::ptrdiff_t>(i), sj = static_cast<std::ptrdiff_t>(j);
      for (std::ptrdiff_t bj = std::max<std::ptrdiff_t>(sj - r, 0); bj <= std::min<std::ptrdiff_t>(sj + r, grid.ny - 1); ++bj) {
        for (std::ptrdiff_t bi = std::max<std::ptrdiff_t>(si - r, 0); bi <= std::min<std::ptrdiff_t>(si + r, grid.nx - 1); ++bi) {
          const std::size_t b = static_cast<std::size_t>(bj) * grid.nx + static_cast<std::size_t>(bi);
          for (std::size_t k = start[b]; k < start[b + 1]; ++k) {
            const Sounding& s = soundings[order[k]];
            const double d2 = (s.x - c.x) * (s.x - c.x) + (s.y - c.y) * (s.y - c.y);
            if (d2 <= radius * radius) near.push_back({d2, order[k]});
          }
        }
      }
      if (near.empty()) continue;
      const auto closer = [](const Candidate& a, const Candidate& b) { return a.d2 < b.d2 || (a.d2 == b.d2 && a.id < b.id); };
      const std::size_t keep = std::min<std::size_t>(near.size(), kGriddingNeighbours);
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end(), closer);
      if (near.front().d2 <= coincident * coincident) {
        grid.z[j * grid.nx + i] = soundings[near.front().id].z;
        continue;
      }
      double weight_sum = 0.0, value_sum = 0.0;
      for (std::size_t k = 0; k < keep; ++k) {
        const double w = 1.0 / near[k].d2;
        weight_sum += w;
        value_sum += w * soundings[near[k].id].z;
      }
      grid.z[j * grid.nx + i] = value_sum / weight_sum;
    }
  }
  return grid;
}

}  // namespace tetfront::coastal::detail
