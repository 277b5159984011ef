#include "coastal/detail/project_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "core/error.hpp"

namespace tetfront::coastal::detail {
namespace {

void transform_or_throw(const Bathymetry& grid, const Crs& from, const Crs& to, std::vector<plan::Vec2>& points,
                        const char* what) {
  const std::vector<plan::Vec2> before = points;
  std::string error;
  if (const auto failed = transform_points(from, to, points, error)) {
    throw InputError(location_in(grid.source),
                     fmt::format("cannot transform {} ({:.10g}, {:.10g}) from {} to {}: {}", what, before[*failed].x,
                                 before[*failed].y, from.label(), to.label(), error),
                     "name a CRS whose area of use holds the grid (domain.coastal.crs), or check the file's CRS");
  }
}

}  // namespace

Bathymetry project_grid(const Bathymetry& grid, const Crs& to) {
  const Crs& from = *grid.crs;
  if (grid.nx < 2 || grid.ny < 2)
    throw InputError(location_in(grid.source), fmt::format("a grid of {} x {} cells cannot be projected", grid.nx, grid.ny),
                     "give a grid of at least 2 x 2 cells");
  // The border cell centres, side by side: west (j up), east, south (i east), north.
  std::vector<plan::Vec2> border;
  for (std::size_t j = 0; j < grid.ny; ++j) border.push_back(grid.centre(0, j));
  for (std::size_t j = 0; j < grid.ny; ++j) border.push_back(grid.centre(grid.nx - 1, j));
  for (std::size_t i = 0; i < grid.nx; ++i) border.push_back(grid.centre(i, 0));
  for (std::size_t i = 0; i < grid.nx; ++i) border.push_back(grid.centre(i, grid.ny - 1));
  // The centre cell and its east and north neighbours, for the native cell size.
  const std::size_t ic = std::min(grid.nx / 2, grid.nx - 2), jc = std::min(grid.ny / 2, grid.ny - 2);
  border.push_back(grid.centre(ic, jc));
  border.push_back(grid.centre(ic + 1, jc));
  border.push_back(grid.centre(ic, jc + 1));
  transform_or_throw(grid, from, to, border, "the grid's border point");

  const auto side = [&](std::size_t first, std::size_t count) {
    return std::span<const plan::Vec2>(border.data() + first, count);
  };
  double x_lo = -HUGE_VAL, x_hi = HUGE_VAL, y_lo = -HUGE_VAL, y_hi = HUGE_VAL;
  for (const plan::Vec2 p : side(0, grid.ny)) x_lo = std::max(x_lo, p.x);
  for (const plan::Vec2 p : side(grid.ny, grid.ny)) x_hi = std::min(x_hi, p.x);
  for (const plan::Vec2 p : side(2 * grid.ny, grid.nx)) y_lo = std::max(y_lo, p.y);
  for (const plan::Vec2 p : side(2 * grid.ny + grid.nx, grid.nx)) y_hi = std::min(y_hi, p.y);
  const plan::Vec2 c = border[border.size() - 3], east = border[border.size() - 2], north = border[border.size() - 1];
  const double dx = std::hypot(east.x - c.x, east.y - c.y), dy = std::hypot(north.x - c.x, north.y - c.y);
  if (!(dx > 0.0 && dy > 0.0 && x_hi - x_lo >= dx && y_hi - y_lo >= dy))
    throw InputError(location_in(grid.source),
                     fmt::format("projected to {}, the grid covers no box of 2 x 2 cells (x {:.6g} to {:.6g}, y {:.6g} to "
                                 "{:.6g}, cells {:.6g} x {:.6g})", to.label(), x_lo, x_hi, y_lo, y_hi, dx, dy),
                     "name a CRS in which the grid keeps its shape, e.g. crs: utm");

  Bathymetry out;
  out.source = grid.source;
  out.crs = to;
  out.dx = dx, out.dy = dy;
  out.nx = static_cast<std::size_t>(std::floor((x_hi - x_lo) / dx)) + 1;
  out.ny = static_cast<std::size_t>(std::floor((y_hi - y_lo) / dy)) + 1;
  // A projection that shrinks the cells by orders of magnitude somewhere is a mistake of CRS.
  const double cells = static_cast<double>(out.nx) * static_cast<double>(out.ny);
  if (cells > 16.0 * static_cast<double>(grid.nx * grid.ny) + 1e6)
    throw InputError(location_in(grid.source),
                     fmt::format("projected to {}, the grid's {} x {} cells would become {} x {}", to.label(), grid.nx,
                                 grid.ny, out.nx, out.ny),
                     "name a CRS in which the grid keeps its shape, e.g. crs: utm");
  // Centred in the box: the leftover (less than a cell) split between the two sides.
  out.x0 = x_lo + 0.5 * ((x_hi - x_lo) - static_cast<double>(out.nx - 1) * dx);
  out.y0 = y_lo + 0.5 * ((y_hi - y_lo) - static_cast<double>(out.ny - 1) * dy);

  std::vector<plan::Vec2> back;
  back.reserve(out.nx * out.ny);
  for (std::size_t j = 0; j < out.ny; ++j)
    for (std::size_t i = 0; i < out.nx; ++i) back.push_back(out.centre(i, j));
  transform_or_throw(grid, to, from, back, "the projected grid's cell centre");
  // A centre on the source's hull may come back a rounding error outside it: pull it in.
  const Box2 hull = grid.box();
  const double slack_x = 1e-9 * grid.dx, slack_y = 1e-9 * grid.dy;
  out.z.resize(back.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    plan::Vec2 p = back[k];
    if (p.x < hull.lo.x && p.x >= hull.lo.x - slack_x) p.x = hull.lo.x;
    if (p.x > hull.hi.x && p.x <= hull.hi.x + slack_x) p.x = hull.hi.x;
    if (p.y < hull.lo.y && p.y >= hull.lo.y - slack_y) p.y = hull.lo.y;
    if (p.y > hull.hi.y && p.y <= hull.hi.y + slack_y) p.y = hull.hi.y;
    out.z[k] = grid.elevation_at(p.x, p.y);
  }
  return out;
}

}  // namespace tetfront::coastal::detail
