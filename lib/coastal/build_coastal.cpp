#include "coastal/build_coastal.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <utility>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "geom/tet_measures.hpp"

namespace tetfront::coastal {
namespace {

// Tag ids of the output: top, bottom, then every plan segment tag by name.
struct SurfaceTags {
  Tag top = kTopTag, bottom = kBottomTag;
  std::map<Tag, Tag> of_plan;  // plan tag -> surface tag
  TagNames names;

  SurfaceTags(const std::map<Tag, std::string>& plan_names, const CoastalSurfaceOptions& options) {
    names[top] = options.top_tag;
    names[bottom] = options.bottom_tag;
    for (const auto& [plan_tag, name] : plan_names) of_plan[plan_tag] = id_of(name);
  }
  Tag wall(Tag plan_tag) {
    const auto found = of_plan.find(plan_tag);
    if (found != of_plan.end()) return found->second;
    return of_plan[plan_tag] = id_of(fmt::format("boundary_{}", plan_tag));
  }

 private:
  Tag id_of(const std::string& name) {
    for (const auto& [tag, known] : names)
      if (known == name) return tag;
    const Tag tag = names.rbegin()->first + 1;
    names[tag] = name;
    return tag;
  }
};

// The points of one wall column, top to bottom: the top node, layer nodes, the bottom node.
struct Column {
  std::vector<Index> points;
  double height = 0.0;
};


// The triangles of the wall strip between columns a and b (water on the left of a -> b in plan,
// so the wall faces right), as (first, second, third) ids in the surface's orientation.
// Every triangulation of the strip that uses only the columns' nodes is a monotone path from
// the top edge (a[0], b[0]) to the bottom edge (a[na], b[nb]), each step advancing one column;
// the path chosen maximises the smallest angle in the meshing space (dynamic programming over
// the (na + 1) x (nb + 1) states, O(na nb)). Between columns of very different heights (a
// steep seabed at the shore) the old rule - advance the column behind in relative height -
// made needles where a better diagonal exists. Ties: advance a.
template <class Stretched>
std::vector<std::array<Index, 3>> zip_strip(const Column& a, const Column& b, const Stretched& stretched) {
  const std::size_t na = a.points.size() - 1, nb = b.points.size() - 1;
  const auto angle_a = [&](std::size_t i, std::size_t j) {  // triangle a[i], a[i+1], b[j]
    return triangle_min_angle_deg(stretched(a.points[i]), stretched(a.points[i + 1]), stretched(b.points[j]));
  };
  const auto angle_b = [&](std::size_t i, std::size_t j) {  // triangle a[i], b[j+1], b[j]
    return triangle_min_angle_deg(stretched(a.points[i]), stretched(b.points[j + 1]), stretched(b.points[j]));
  };
  // best[i][j]: the largest smallest angle of a path from (0, 0) to (i, j); from_a: its last
  // step advanced a.
  const std::size_t width = nb + 1;
  std::vector<double> best((na + 1) * width, -1.0);
  std::vector<char> from_a((na + 1) * width, 0);
  best[0] = 180.0;
  for (std::size_t i = 0; i <= na; ++i)
    for (std::size_t j = 0; j <= nb; ++j) {
      if (i == 0 && j == 0) continue;
      double via_a = -1.0, via_b = -1.0;
      if (i > 0) via_a = std::min(best[(i - 1) * width + j], angle_a(i - 1, j));
      if (j > 0) via_b = std::min(best[i * width + j - 1], angle_b(i, j - 1));
      from_a[i * width + j] = via_a >= via_b;
      best[i * width + j] = std::max(via_a, via_b);
    }
  std::vector<std::array<Index, 3>> triangles;
  for (std::size_t i = na, j = nb; i > 0 || j > 0;) {
    if (from_a[i * width + j]) {
      --i;
      triangles.push_back({a.points[i], a.points[i + 1], b.points[j]});
    } else {
      --j;
      triangles.push_back({a.points[i], b.points[j + 1], b.points[j]});
    }
  }
  std::reverse(triangles.begin(), triangles.end());  // top to bottom
  return triangles;
}

// The wall slope limit (CoastalSurfaceOptions::max_wall_slope): along every boundary loop, the
// wall height H (true units) is lowered to min over the loop's nodes u of H(u) + slope x
// path_length(u, v) / vertical_scale, i.e. the seabed at the boundary nodes is raised where
// it falls along the shore faster than the slope in the meshing space. Exact for a cycle by
// sweeping it twice in each direction (a shortest path runs at most once around). O(loop).
struct SlopeLimit {
  std::size_t nodes_raised = 0;
  double largest_raise = 0.0;  // true units
};

SlopeLimit limit_wall_slopes(const plan::PlanMesh& plan, const CoastalSurfaceOptions& options,
                             std::vector<Vec3>& points, std::size_t n) {
  SlopeLimit result;
  if (!(options.max_wall_slope > 0.0)) return result;
  const double fs = options.free_surface;
  const double per_length = options.max_wall_slope / options.vertical_scale;  // height per plan length
  for (const plan::BoundaryLoop& loop : plan.loops) {
    const std::size_t m = loop.nodes.size();
    if (m < 2) continue;
    std::vector<double> height(m);
    for (std::size_t k = 0; k < m; ++k) height[k] = fs - points[loop.nodes[k] + n].z;
    const std::vector<double> original = height;
    const auto length = [&](std::size_t k, std::size_t next) {
      const plan::Vec2 d = plan.points[loop.nodes[next]] - plan.points[loop.nodes[k]];
      return std::sqrt(plan::dot(d, d));
    };
    for (std::size_t step = 1; step < 2 * m; ++step) {  // forward, twice around
      const std::size_t k = step % m, before = (step - 1) % m;
      height[k] = std::min(height[k], height[before] + per_length * length(before, k));
    }
    for (std::size_t step = 2 * m - 1; step-- > 0;) {  // backward, twice around
      const std::size_t k = step % m, after = (step + 1) % m;
      height[k] = std::min(height[k], height[after] + per_length * length(k, after));
    }
    for (std::size_t k = 0; k < m; ++k) {
      if (height[k] >= original[k]) continue;
      points[loop.nodes[k] + n].z = fs - height[k];
      ++result.nodes_raised;
      result.largest_raise = std::max(result.largest_raise, original[k] - height[k]);
    }
  }
  return result;
}

// Shape of the walls in the meshing space (z x vertical_scale), where their triangles are
// meant to be near the target: the smallest angle, and the fraction of the walls' distinct
// edges within [1/1.5, 1.5] x the spacing at their midpoint. O(W log W).
struct WallShape {
  double min_angle_deg = 180.0;
  double edges_within_1_5 = 1.0;
};

WallShape measure_walls(const SurfaceMesh& surface, std::size_t first_wall, const SpacingAt& spacing, double scale) {
  WallShape shape;
  const auto stretched = [&](Index v) {
    const Vec3& p = surface.points[v];
    return Vec3{p.x, p.y, p.z * scale};
  };
  std::vector<std::pair<Index, Index>> edges;
  for (std::size_t t = first_wall; t < surface.triangles.size(); ++t) {
    const auto& f = surface.triangles[t];
    shape.min_angle_deg =
        std::min(shape.min_angle_deg, triangle_min_angle_deg(stretched(f[0]), stretched(f[1]), stretched(f[2])));
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(f[k], f[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::size_t within = 0;
  for (const auto& [a, b] : edges) {
    const Vec3 p = stretched(a), q = stretched(b);
    const double ratio = norm(q - p) / spacing(0.5 * (p + q));
    within += ratio >= 1.0 / 1.5 && ratio <= 1.5;
  }
  if (!edges.empty()) shape.edges_within_1_5 = static_cast<double>(within) / static_cast<double>(edges.size());
  return shape;
}

}  // namespace

double water_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth) {
  const double seabed = bathymetry.elevation_at(x, y);
  if (std::isnan(seabed)) return min_depth;
  return std::max(free_surface - seabed, min_depth);
}

double seabed_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth) {
  const double seabed = bathymetry.elevation_near(x, y, kDataEdgeReachCells);
  if (std::isnan(seabed)) return min_depth;
  return std::max(free_surface - seabed, min_depth);
}

SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Bathymetry& bathymetry,
                                  const SpacingAt& spacing, const CoastalSurfaceOptions& options,
                                  StageReport& report) {
  require_option(options.min_depth > 0.0, "coastal", "min_depth", options.min_depth, "(0, inf)");
  require_option(options.vertical_scale > 0.0, "coastal", "vertical_scale", options.vertical_scale, "(0, inf)");
  SurfaceMesh surface;
  SurfaceTags tags(plan.tag_names, options);
  const std::size_t n = plan.points.size();
  const double fs = options.free_surface;

  // Top nodes are 0..n-1, bottom nodes n..2n-1, wall layer nodes after them.
  std::size_t without_data = 0, at_data_edge = 0, raised = 0;
  surface.points.reserve(2 * n);
  for (const plan::Vec2& p : plan.points) surface.points.push_back({p.x, p.y, fs});
  for (const plan::Vec2& p : plan.points) {
    const double seabed = bathymetry.elevation_near(p.x, p.y, kDataEdgeReachCells);
    if (std::isnan(seabed)) ++without_data;
    else if (seabed > fs - options.min_depth) ++raised;
    if (!std::isnan(seabed) && std::isnan(bathymetry.elevation_at(p.x, p.y))) ++at_data_edge;
    surface.points.push_back({p.x, p.y, fs - seabed_depth(bathymetry, p.x, p.y, fs, options.min_depth)});
  }
  const auto bottom_of = [n](Index v) { return static_cast<Index>(v + n); };
  const SlopeLimit limited = limit_wall_slopes(plan, options, surface.points, n);
  for (const auto& t : plan.triangles) {
    surface.triangles.push_back({t[0], t[1], t[2]});
    surface.tags.push_back(tags.top);
  }
  for (const auto& t : plan.triangles) {
    surface.triangles.push_back({bottom_of(t[0]), bottom_of(t[2]), bottom_of(t[1])});
    surface.tags.push_back(tags.bottom);
  }

  // One column per boundary node (a node is on one loop only: the rings do not touch).
  const std::size_t first_wall = surface.triangles.size();
  const auto stretched = [&surface, &options](Index v) {
    const Vec3& p = surface.points[v];
    return Vec3{p.x, p.y, p.z * options.vertical_scale};
  };
  std::vector<Column> columns(n);
  std::size_t min_layers = SIZE_MAX, max_layers = 0, wall_triangles = 0;
  auto column_of = [&](Index v) -> const Column& {
    Column& column = columns[v];
    if (!column.points.empty()) return column;
    const Vec3 top = surface.points[v], bottom = surface.points[bottom_of(v)];
    column.height = top.z - bottom.z;
    const Vec3 middle{top.x, top.y, 0.5 * (top.z + bottom.z) * options.vertical_scale};
    const double layers_wanted = column.height * options.vertical_scale / spacing(middle);
    const auto layers = static_cast<std::size_t>(std::max(1.0, std::round(layers_wanted)));
    min_layers = std::min(min_layers, layers);
    max_layers = std::max(max_layers, layers);
    column.points.push_back(v);
    for (std::size_t k = 1; k < layers; ++k) {
      column.points.push_back(static_cast<Index>(surface.points.size()));
      const double z = top.z - column.height * static_cast<double>(k) / static_cast<double>(layers);
      surface.points.push_back({top.x, top.y, z});
    }
    column.points.push_back(bottom_of(v));
    return column;
  };

  for (const plan::BoundaryLoop& loop : plan.loops) {
    const std::size_t m = loop.nodes.size();
    for (std::size_t k = 0; k < m; ++k) {
      // Water lies left of a -> b in plan (outer rings CCW, holes CW): the wall faces right.
      const Column& a = column_of(loop.nodes[k]);
      const Column& b = column_of(loop.nodes[(k + 1) % m]);
      const Tag tag = tags.wall(loop.segment_tags[k]);
      for (const std::array<Index, 3>& t : zip_strip(a, b, stretched)) {
        surface.triangles.push_back({t[0], t[1], t[2]});
        surface.tags.push_back(tag);
        ++wall_triangles;
      }
    }
  }
  surface.tag_names = tags.names;

  report.add("seabed_nodes", static_cast<double>(n));
  report.add("seabed_nodes_without_data", static_cast<double>(without_data));
  report.add("seabed_nodes_at_data_edge", static_cast<double>(at_data_edge));
  report.add("seabed_nodes_raised_to_min_depth", static_cast<double>(raised));
  report.add("wall_triangles", static_cast<double>(wall_triangles));
  if (options.max_wall_slope > 0.0) {
    report.add("wall_nodes_raised_by_slope_limit", static_cast<double>(limited.nodes_raised));
    report.add("wall_largest_raise", limited.largest_raise);
  }
  if (max_layers > 0) {
    report.add("wall_layers_min", static_cast<double>(min_layers));
    report.add("wall_layers_max", static_cast<double>(max_layers));
    const WallShape walls = measure_walls(surface, first_wall, spacing, options.vertical_scale);
    report.add("wall min angle deg", walls.min_angle_deg);
    report.add("wall edges within 1.5 of spacing", walls.edges_within_1_5);
  }
  if (at_data_edge > 0)
    report.note(fmt::format("{} seabed node(s) lie just outside the bathymetry's data (within {} cells of it, as a "
                            "shoreline contour or an open boundary at the grid's edge does): they take the depth of "
                            "the nearest cell with data", at_data_edge, kDataEdgeReachCells));
  if (without_data > 0)
    report.note(fmt::format("{} seabed node(s) lie where the bathymetry has no data; they are {} below the free "
                            "surface (min_depth)", without_data, options.min_depth));
  return surface;
}

}  // namespace tetfront::coastal
