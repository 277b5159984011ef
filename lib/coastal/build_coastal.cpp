#include "coastal/build_coastal.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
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

// The best ladder of a wall strip between columns a and b (their nodes top to bottom, in the
// meshing space): the steps top to bottom, each advancing one column (true: a), and the
// smallest angle of its triangles.
struct Ladder {
  double min_angle_deg = 180.0;
  std::vector<bool> advances_a;
};

// Every triangulation of the strip that uses only the columns' nodes is a monotone path from
// the top edge (a[0], b[0]) to the bottom edge (a[na], b[nb]), each step advancing one column;
// the path chosen maximises the smallest angle (dynamic programming over the (na + 1) x (nb +
// 1) states, O(na nb)). Between columns of very different heights (a steep seabed at the shore)
// the old rule - advance the column behind in relative height - made needles where a better
// diagonal exists. Ties: advance a.
Ladder best_ladder(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const std::size_t na = a.size() - 1, nb = b.size() - 1;
  const auto angle_a = [&](std::size_t i, std::size_t j) {  // triangle a[i], a[i+1], b[j]
    return triangle_min_angle_deg(a[i], a[i + 1], b[j]);
  };
  const auto angle_b = [&](std::size_t i, std::size_t j) {  // triangle a[i], b[j+1], b[j]
    return triangle_min_angle_deg(a[i], b[j + 1], b[j]);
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
  Ladder ladder;
  ladder.min_angle_deg = best.back();
  for (std::size_t i = na, j = nb; i > 0 || j > 0;) {
    const bool step_a = from_a[i * width + j];
    ladder.advances_a.push_back(step_a);
    (step_a ? i : j) -= 1;
  }
  std::reverse(ladder.advances_a.begin(), ladder.advances_a.end());  // top to bottom
  return ladder;
}

// The triangles of the wall strip between columns a and b along `ladder` (water on the left of
// a -> b in plan, so the wall faces right), as (first, second, third) ids in the surface's
// orientation, top to bottom.
std::vector<std::array<Index, 3>> strip_triangles(const Column& a, const Column& b, const Ladder& ladder) {
  std::vector<std::array<Index, 3>> triangles;
  std::size_t i = 0, j = 0;
  for (const bool step_a : ladder.advances_a) {
    if (step_a) {
      triangles.push_back({a.points[i], a.points[i + 1], b.points[j]});
      ++i;
    } else {
      triangles.push_back({a.points[i], b.points[j + 1], b.points[j]});
      ++j;
    }
  }
  return triangles;
}

// A column keeps the spacing's equal layers while its strips are at least this good, and a
// strip still under it is named in the report (one between a column and a neighbour a short
// plan segment away has no better ladder): issue 12's bound. Another layering costs edge
// lengths away from the spacing and changes the mesh; 30 deg was measured too: the Oslofjord's
// walls 30.1 deg instead of 26.0, but 13 of Chesapeake's columns relayered for no gain of its
// walls' minimum and its final min dihedral 17.7 deg instead of 19.8.
constexpr double kWallAngleGoal = 25.0;

// A wall column's layering: the true z of its nodes, top to bottom (the top first, the bottom
// last).
using Levels = std::vector<double>;

// `upper` equal layers from top down to anchor, then `lower` equal layers down to bottom
// (anchor = bottom and lower = 0: `upper` equal layers).
Levels layered(double top, double anchor, double bottom, std::size_t upper, std::size_t lower) {
  Levels z;
  for (std::size_t k = 0; k < upper; ++k)
    z.push_back(top - (top - anchor) * static_cast<double>(k) / static_cast<double>(upper));
  for (std::size_t k = 0; k < lower; ++k)
    z.push_back(anchor - (anchor - bottom) * static_cast<double>(k) / static_cast<double>(lower));
  z.push_back(bottom);
  return z;
}

// The spacing's number of layers for a height (true units) of the column at (x, y): the
// height in the meshing space over the spacing at the column's mid-height, rounded, >= 1.
struct LayerCount {
  double scale = 1.0, spacing = 1.0;
  LayerCount(const SpacingAt& spacing_at, const Vec3& top, const Vec3& bottom, double vertical_scale)
      : scale(vertical_scale), spacing(spacing_at({top.x, top.y, 0.5 * (top.z + bottom.z) * vertical_scale})) {}
  std::size_t operator()(double height) const {
    return static_cast<std::size_t>(std::max(1.0, std::round(height * scale / spacing)));
  }
  // The count rounded the other way (the layers still within a factor 2 of the spacing), or 0
  // when the height is a whole number of layers or under one.
  std::size_t rounded_otherwise(double height) const {
    const double wanted = height * scale / spacing;
    const double other = std::round(wanted) > wanted ? std::floor(wanted) : std::ceil(wanted);
    return other >= 1.0 && other != std::round(wanted) ? static_cast<std::size_t>(other) : 0;
  }
};

// The layerings a column may take, the default first. Where the seabed falls along the shore
// by d over a segment of length L (d <= L under the slope limit), the part of the strip below
// the shorter column's foot is a right triangle with legs L and d, fanned from that foot over
// the taller column's nodes: a node of the taller column a fraction of a layer below the foot
// leaves a corner of atan(d / L) - atan(rest / L) there (Oslofjord: 45 - 22.3 = 22.7 deg). So,
// besides the spacing's equal layers and their count rounded the other way, a column may put a
// node at the foot of each shorter neighbour (`feet`, true z strictly inside the column), the
// layers above it and below it each at the spacing rounded either way: the fan's best for d
// <= L is one layer below the foot (a corner of atan(d / L)), which the rounding allows where
// the drop is under 1.5 layers; the layers stay within a factor 2 of the spacing.
std::vector<Levels> candidate_layerings(double top, double bottom, const std::vector<double>& feet,
                                        const LayerCount& layers_for) {
  const std::size_t layers = layers_for(top - bottom);
  std::vector<Levels> candidates{layered(top, bottom, bottom, layers, 0)};
  if (const std::size_t other = layers_for.rounded_otherwise(top - bottom); other > 0)
    candidates.push_back(layered(top, bottom, bottom, other, 0));
  for (const double foot : feet) {
    if (!(foot < top && foot > bottom)) continue;
    for (const std::size_t upper : {layers_for(top - foot), layers_for.rounded_otherwise(top - foot)})
      for (const std::size_t lower : {layers_for(foot - bottom), layers_for.rounded_otherwise(foot - bottom)})
        if (upper > 0 && lower > 0) candidates.push_back(layered(top, foot, bottom, upper, lower));
  }
  return candidates;
}

// A column's nodes in the meshing space (z x scale).
std::vector<Vec3> stretched_column(const Vec3& top, const Levels& z, double scale) {
  std::vector<Vec3> column;
  column.reserve(z.size());
  for (const double level : z) column.push_back({top.x, top.y, level * scale});
  return column;
}

// The layering of every boundary column (indexed by plan node; empty off the boundary), from
// the top and bottom nodes in `points` (top v, bottom v + n). Every column starts at the
// spacing's equal layers; then, in order of increasing height (ties: node id), each keeps them
// while both its strips are >= kWallAngleGoal, else takes the candidate whose worse strip is
// best (ties: the earlier candidate, the default first). A strip to a neighbour already chosen
// is scored against its layering; one to a neighbour still to come, against that neighbour's
// best candidate, since it will adapt in turn: two equal columns whose layers are too thin for
// the segment between them (a corner under atan(layer / segment) at the far column) both drop
// a layer, which neither would do alone. A strip's shorter column is thus final when its taller
// one, whose layering decides the strip's foot, is chosen. Deterministic; O(boundary nodes x
// candidates^2 x strip cost).
class LayeringChooser {
 public:
  LayeringChooser(const plan::PlanMesh& plan, const std::vector<Vec3>& points, const SpacingAt& spacing, double scale)
      : points_(points), spacing_(spacing), scale_(scale), n_(plan.points.size()), before_(n_), after_(n_),
        current_(n_), chosen_(n_, false) {
    for (const plan::BoundaryLoop& loop : plan.loops)
      for (std::size_t k = 0, m = loop.nodes.size(); k < m; ++k) {
        const Index v = loop.nodes[k];
        before_[v] = loop.nodes[(k + m - 1) % m];
        after_[v] = loop.nodes[(k + 1) % m];
        boundary_.push_back(v);
      }
    for (const Index v : boundary_) current_[v] = candidates(v).front();
  }

  std::vector<Levels> choose(std::size_t& relayered) {
    std::vector<Index> order = boundary_;
    const auto height = [&](Index v) { return points_[v].z - points_[v + n_].z; };
    std::sort(order.begin(), order.end(),
              [&](Index u, Index v) { return std::make_pair(height(u), u) < std::make_pair(height(v), v); });
    relayered = 0;
    for (const Index v : order) {
      const std::vector<Levels> options = candidates(v);
      std::size_t pick = 0;
      const double kept = worse_strip(v, options[0]);
      double best = kept;
      for (std::size_t c = 1; c < options.size() && kept < kWallAngleGoal; ++c)
        if (const double worse = worse_strip(v, options[c]); worse > best) {
          best = worse;
          pick = c;
        }
      relayered += pick != 0;
      current_[v] = options[pick];
      chosen_[v] = true;
    }
    return current_;
  }

 private:
  // v's candidate layerings, with its neighbours' current feet (only a shorter one's lies
  // strictly inside the column).
  std::vector<Levels> candidates(Index v) const {
    const Vec3 top = points_[v], bottom = points_[v + n_];
    std::vector<double> feet;
    for (const Index u : {before_[v], after_[v]})
      if (!current_[u].empty()) feet.push_back(current_[u].back());
    return candidate_layerings(top.z, bottom.z, feet, LayerCount(spacing_, top, bottom, scale_));
  }

  // The smallest angle of the best ladder of the strip from column a to column b.
  double strip(Index a, const Levels& za, Index b, const Levels& zb) const {
    return best_ladder(stretched_column(points_[a], za, scale_), stretched_column(points_[b], zb, scale_)).min_angle_deg;
  }

  // The worse of v's two strips with layering z: against a neighbour's layering once chosen,
  // else against the best of its candidates (v's foot as z's).
  double worse_strip(Index v, const Levels& z) {
    const Levels kept = current_[v];
    current_[v] = z;  // the neighbours' candidates see this foot
    const auto against = [&](Index u, bool u_first) {
      if (chosen_[u]) return u_first ? strip(u, current_[u], v, z) : strip(v, z, u, current_[u]);
      double best = -1.0;
      for (const Levels& zu : candidates(u)) best = std::max(best, u_first ? strip(u, zu, v, z) : strip(v, z, u, zu));
      return best;
    };
    const double worse = std::min(against(before_[v], true), against(after_[v], false));
    current_[v] = kept;
    return worse;
  }

  const std::vector<Vec3>& points_;
  const SpacingAt& spacing_;
  double scale_;
  std::size_t n_;
  std::vector<Index> before_, after_, boundary_;  // before_[v] -> v -> after_[v] along v's loop
  std::vector<Levels> current_;                   // each boundary column's layering so far
  std::vector<bool> chosen_;
};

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

// The poor wall strips named in the report, at most.
constexpr std::size_t kStripsNamed = 10;

// A report line for a wall strip under kWallAngleGoal: where, how bad, and the columns'
// figures that explain it (the plan segment's length against the layers' heights).
std::string poor_strip_note(const SurfaceMesh& surface, const Column& a, const Column& b, const Ladder& ladder, double scale) {
  const Vec3 pa = surface.points[a.points.front()], pb = surface.points[b.points.front()];
  return fmt::format("wall strip from ({:.0f}, {:.0f}) to ({:.0f}, {:.0f}): smallest angle {:.1f} deg in the meshing space "
                     "(z x {:g}), the columns {:.1f} and {:.1f} high there with {} and {} layers, {:.1f} apart",
                     pa.x, pa.y, pb.x, pb.y, ladder.min_angle_deg, scale, a.height * scale, b.height * scale,
                     a.points.size() - 1, b.points.size() - 1, std::hypot(pa.x - pb.x, pa.y - pb.y));
}

}  // namespace

SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Bathymetry& bathymetry,
                                  const SpacingAt& spacing, const CoastalSurfaceOptions& options,
                                  StageReport& report) {
  // The seabed lives only through this call: it may borrow the grid.
  const std::shared_ptr<const Bathymetry> borrowed(&bathymetry, [](const Bathymetry*) {});
  return build_coastal_surface(plan, raise_bed_under_walls(plan, borrowed, options), spacing,
                               options, report);
}

SurfaceMesh build_coastal_surface(const plan::PlanMesh& plan, const Seabed& seabed, const SpacingAt& spacing,
                                  const CoastalSurfaceOptions& options, StageReport& report,
                                  std::vector<plan::EdgeToRefine>* strips_under_goal) {
  if (strips_under_goal) strips_under_goal->clear();
  require_option(options.bed_raise_slope > 0.0, "coastal", "bed_raise_slope", options.bed_raise_slope, "(0, inf)");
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
  const Bathymetry& bathymetry = seabed.bathymetry();
  for (Index v = 0; v < n; ++v) {
    const plan::Vec2 p = plan.points[v];
    const double bed = bathymetry.elevation_near(p.x, p.y, kDataEdgeReachCells);
    if (std::isnan(bed)) ++without_data;
    else if (bed > fs - options.min_depth) ++raised;
    if (!std::isnan(bed) && std::isnan(bathymetry.elevation_at(p.x, p.y))) ++at_data_edge;
    surface.points.push_back({p.x, p.y, seabed.node_z(v)});
  }
  const auto bottom_of = [n](Index v) { return static_cast<Index>(v + n); };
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
  std::size_t relayered = 0;
  const std::vector<Levels> layerings =
      LayeringChooser(plan, surface.points, spacing, options.vertical_scale).choose(relayered);
  std::vector<Column> columns(n);
  std::size_t min_layers = SIZE_MAX, max_layers = 0, wall_triangles = 0, strips_reported = 0;
  auto column_of = [&](Index v) -> const Column& {
    Column& column = columns[v];
    if (!column.points.empty()) return column;
    const Vec3 top = surface.points[v];
    const Levels& levels = layerings[v];
    column.height = top.z - levels.back();
    min_layers = std::min(min_layers, levels.size() - 1);
    max_layers = std::max(max_layers, levels.size() - 1);
    column.points.push_back(v);
    for (std::size_t k = 1; k + 1 < levels.size(); ++k) {
      column.points.push_back(static_cast<Index>(surface.points.size()));
      surface.points.push_back({top.x, top.y, levels[k]});
    }
    column.points.push_back(bottom_of(v));
    return column;
  };
  const auto stretched_points = [&](const Column& column) {
    std::vector<Vec3> nodes;
    for (const Index v : column.points) nodes.push_back(stretched(v));
    return nodes;
  };

  for (const plan::BoundaryLoop& loop : plan.loops) {
    const std::size_t m = loop.nodes.size();
    for (std::size_t k = 0; k < m; ++k) {
      // Water lies left of a -> b in plan (outer rings CCW, holes CW): the wall faces right.
      const Column& a = column_of(loop.nodes[k]);
      const Column& b = column_of(loop.nodes[(k + 1) % m]);
      const Tag tag = tags.wall(loop.segment_tags[k]);
      const Ladder ladder = best_ladder(stretched_points(a), stretched_points(b));
      if (ladder.min_angle_deg < kWallAngleGoal && strips_under_goal) {
        const plan::Vec2 pa = plan.points[loop.nodes[k]], pb = plan.points[loop.nodes[(k + 1) % m]];
        const plan::Vec2 d = pb - pa;
        strips_under_goal->push_back({0.5 * (pa + pb), std::sqrt(plan::dot(d, d))});
      }
      if (ladder.min_angle_deg < kWallAngleGoal && strips_reported++ < kStripsNamed)
        report.note(poor_strip_note(surface, a, b, ladder, options.vertical_scale));
      for (const std::array<Index, 3>& t : strip_triangles(a, b, ladder)) {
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
    report.add("wall_nodes_raised_by_slope_limit", static_cast<double>(seabed.raises().size()));
    report.add("wall_largest_raise", seabed.largest_raise());
  }
  if (max_layers > 0) {
    report.add("wall_columns_relayered", static_cast<double>(relayered));
    report.add("wall_strips_under_25_deg", static_cast<double>(strips_reported));
    if (strips_reported > kStripsNamed)
      report.note(fmt::format("{} more wall strip(s) under {:g} deg", strips_reported - kStripsNamed, kWallAngleGoal));
    report.add("wall_layers_min", static_cast<double>(min_layers));
    report.add("wall_layers_max", static_cast<double>(max_layers));
    const WallShape walls = measure_walls(surface, first_wall, spacing, options.vertical_scale);
    report.add("wall min angle deg", walls.min_angle_deg);
    report.add("wall edges within 1.5 of spacing", walls.edges_within_1_5);
  }
  if (at_data_edge > 0)
    report.note(fmt::format("{} seabed node(s) lie just outside the bathymetry's data (within {} cells of it, as a "
                            "shoreline contour or an open boundary at the grid's edge does): they take the depth of "
                            "the data extended over its edge", at_data_edge, kDataEdgeReachCells));
  if (without_data > 0)
    report.note(fmt::format("{} seabed node(s) lie where the bathymetry has no data; they are {} below the free "
                            "surface (min_depth)", without_data, options.min_depth));
  return surface;
}

}  // namespace tetfront::coastal
