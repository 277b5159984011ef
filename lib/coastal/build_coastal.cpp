#include "coastal/build_coastal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace tetfront::coastal {
namespace {

// Tag ids of the output: top, bottom, then every plan segment tag by name.
struct SurfaceTags {
  Tag top = 1, bottom = 2;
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

}  // namespace

double water_depth(const Bathymetry& bathymetry, double x, double y, double free_surface, double min_depth) {
  const double seabed = bathymetry.elevation_at(x, y);
  if (std::isnan(seabed)) return min_depth;
  return std::max(free_surface - seabed, min_depth);
}

SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Bathymetry& bathymetry,
                                  const SpacingAt& spacing, const CoastalSurfaceOptions& options,
                                  StageReport& report) {
  if (!(options.min_depth > 0.0) || !(options.vertical_scale > 0.0))
    throw std::invalid_argument("build_coastal_surface: min_depth and vertical_scale must be > 0");
  SurfaceMesh surface;
  SurfaceTags tags(plan.tag_names, options);
  const std::size_t n = plan.points.size();
  const double fs = options.free_surface;

  // Top nodes are 0..n-1, bottom nodes n..2n-1, wall layer nodes after them.
  std::size_t without_data = 0, raised = 0;
  surface.points.reserve(2 * n);
  for (const plan::Vec2& p : plan.points) surface.points.push_back({p.x, p.y, fs});
  for (const plan::Vec2& p : plan.points) {
    const double seabed = bathymetry.elevation_at(p.x, p.y);
    if (std::isnan(seabed)) ++without_data;
    else if (seabed > fs - options.min_depth) ++raised;
    surface.points.push_back({p.x, p.y, fs - water_depth(bathymetry, p.x, p.y, fs, options.min_depth)});
  }
  for (const auto& t : plan.triangles) {
    surface.triangles.push_back({t[0], t[1], t[2]});
    surface.tags.push_back(tags.top);
  }
  const auto bottom_of = [n](Index v) { return static_cast<Index>(v + n); };
  for (const auto& t : plan.triangles) {
    surface.triangles.push_back({bottom_of(t[0]), bottom_of(t[2]), bottom_of(t[1])});
    surface.tags.push_back(tags.bottom);
  }

  // One column per boundary node (a node is on one loop only: the rings do not touch).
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
      const std::size_t na = a.points.size() - 1, nb = b.points.size() - 1;
      std::size_t i = 0, j = 0;
      while (i < na || j < nb) {
        // Advance the column that is behind in relative depth; on a tie the shorter diagonal.
        bool advance_a;
        if (i == na) advance_a = false;
        else if (j == nb) advance_a = true;
        else {
          const double fa = static_cast<double>(i + 1) / static_cast<double>(na);
          const double fb = static_cast<double>(j + 1) / static_cast<double>(nb);
          if (fa != fb) advance_a = fa < fb;
          else {
            const double diagonal_a = squared_distance(surface.points[a.points[i + 1]], surface.points[b.points[j]]);
            const double diagonal_b = squared_distance(surface.points[a.points[i]], surface.points[b.points[j + 1]]);
            advance_a = diagonal_a <= diagonal_b;
          }
        }
        if (advance_a) {
          surface.triangles.push_back({a.points[i], a.points[i + 1], b.points[j]});
          ++i;
        } else {
          surface.triangles.push_back({a.points[i], b.points[j + 1], b.points[j]});
          ++j;
        }
        surface.tags.push_back(tag);
        ++wall_triangles;
      }
    }
  }
  surface.tag_names = tags.names;

  report.add("seabed_nodes", static_cast<double>(n));
  report.add("seabed_nodes_without_data", static_cast<double>(without_data));
  report.add("seabed_nodes_raised_to_min_depth", static_cast<double>(raised));
  report.add("wall_triangles", static_cast<double>(wall_triangles));
  if (max_layers > 0) {
    report.add("wall_layers_min", static_cast<double>(min_layers));
    report.add("wall_layers_max", static_cast<double>(max_layers));
  }
  if (without_data > 0)
    report.note(fmt::format("{} seabed node(s) lie where the bathymetry has no data; they are {} below the free "
                            "surface (min_depth)", without_data, options.min_depth));
  return surface;
}

}  // namespace tetfront::coastal
