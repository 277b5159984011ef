#include "pipeline/coastal_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "coastal/build_coastal.hpp"
#include "coastal/read_outline.hpp"
#include "coastal/shoreline.hpp"
#include "pipeline/seabed_remesh.hpp"
#include "pipeline/sizing_inputs.hpp"
#include "pipeline/stage_options.hpp"
#include "plan/arrange.hpp"
#include "plan/mesh_plan.hpp"
#include "plan/narrow_passages.hpp"

namespace tetfront::stages {
namespace {

const deck::CoastalOptions& coastal_options(const DomainInputs& inputs) {
  return std::get<deck::CoastalOptions>(inputs.domain.source);
}

SizingField plan_field(const DomainInputs& inputs, const MeshingSpace& space) {
  const double z = coastal_options(inputs).free_surface * space.scale;
  const coastal::Box2 grid = space.bathymetry->box();
  // The callers' decks have sizing.default.
  return spacing_without_surface(inputs.sizing.default_spacing.value_or(0.0),
                                 Box3{{grid.lo.x, grid.lo.y, z}, {grid.hi.x, grid.hi.y, z}}, space, inputs.sizing_options);
}

// The smallest angle of a right triangle strip of height `height` under edges `edge` long, as
// build_coastal layers it: max(1, round(height / edge)) layers.
double strip_min_angle_deg(double height, double edge) {
  const double layers = std::max(1.0, std::round(height / edge));
  const double layer = height / layers;
  return std::atan(std::min(layer, edge) / std::max(layer, edge)) * 180.0 / std::numbers::pi;
}

}  // namespace

CoastalSpacing::CoastalSpacing(const DomainInputs& inputs, const MeshingSpace& space)
    : bathymetry_(space.bathymetry.get()),
      field_(plan_field(inputs, space)),
      cap_(depth_spacing_cap(coastal_options(inputs), inputs.sizing, space)) {
  const double vertical_scale = space.scale;
  const deck::CoastalOptions& coastal = coastal_options(inputs);
  ratio_ = coastal.depth_spacing_ratio;
  scale_ = vertical_scale;
  floor_ = inputs.sizing.min_spacing.value_or(0.0);
  free_surface_ = coastal.free_surface;
  min_depth_ = coastal.min_depth;
  const double wall = coastal.min_depth * vertical_scale;  // the shore's wall, stretched
  if (ratio_ > 0.0 && ratio_ * wall < floor_) {
    spdlog::warn("surface: domain.coastal.depth_spacing_ratio {:g} x min_depth {:g} x domain.vertical_scale {:g} = "
                 "{:g} is below sizing.min {:g}: the spacing keeps sizing.min, and the shore's walls ({:g} high in "
                 "the meshing space) get triangles of about {:.1f} deg; lower sizing.min to {:g} or raise min_depth "
                 "or vertical_scale",
                 ratio_, coastal.min_depth, vertical_scale, ratio_ * wall, floor_, wall,
                 strip_min_angle_deg(wall, floor_), ratio_ * wall);
  }
}

double CoastalSpacing::depth_limit(double x, double y) const {
  if (cap_.empty()) return std::numeric_limits<double>::infinity();
  const double depth = coastal::seabed_depth(*bathymetry_, x, y, free_surface_, min_depth_);
  return std::min(cap_.at(x, y), ratio_ * depth * scale_);
}

double CoastalSpacing::at(const Vec3& p) const {
  double s = field_.spacing_at(p);
  if (!cap_.empty()) s = std::max(floor_, std::min(s, depth_limit(p.x, p.y)));
  return passages_.empty() ? s : passages_.at({p.x, p.y}, s);
}

double CoastalSpacing::minimum() const {
  double m = field_.minimum();
  if (!cap_.empty()) m = std::min(m, std::max(floor_, std::min(cap_.minimum(), ratio_ * min_depth_ * scale_)));
  return passages_.empty() ? m : std::min(m, passages_.minimum());
}

coastal::Bathymetry read_deck_bathymetry(const deck::CoastalOptions& coastal) {
  const auto sign = coastal.bathymetry_values == deck::BathymetryValues::Depth ? coastal::BathymetrySign::Depth
                                                                              : coastal::BathymetrySign::Elevation;
  return coastal::read_bathymetry(coastal.bathymetry_file, sign, coastal.soundings_cell_size);
}

coastal::CrsRequest crs_request(const deck::Deck& deck) {
  const auto& coastal = std::get<deck::CoastalOptions>(deck.domain.source);
  coastal::CrsRequest request;
  request.target = coastal.crs;
  request.target_where = deck.locate(coastal.crs_where);
  request.deck_where = deck.locate(coastal.where);
  request.units = deck.units;
  request.metres_per_unit = deck::metres_per_unit(deck.units);
  return request;
}

namespace {

// The steepest the bed may be in the meshing space before the run is warned: the reservoir deck
// meshes well at z x 32 (its bed's 95th percentile slope 0.108 becomes 3.5) and fails to close
// at z x 128 (13.8), where the bed's triangles and the tets along it are needles.
constexpr double kSteepestStretchedBed = 6.0;
constexpr double kSuggestedStretchedBed = 3.0;

// More wall strips under 25 deg than this and the plan is not made again near them: they are
// not at a few places but everywhere (a floor above the depth limit, sizing.min), and a local
// refinement is not the answer.
constexpr std::size_t kMaxWallStripsRefined = 256;

// A vertical scale that makes the seabed a cliff in the meshing space gets a warning that says
// which scale would not (issue 12: a real sea at z x 200 ran 21 minutes and failed).
void warn_if_bed_too_steep(const coastal::Bathymetry& bathymetry, const deck::CoastalOptions& coastal,
                           double vertical_scale, StageReport& report) {
  const double slope = coastal::bed_slope_quantile(bathymetry, coastal.free_surface, coastal.min_depth, 0.95);
  report.add("seabed_slope_p95", slope);
  if (!(slope * vertical_scale > kSteepestStretchedBed)) return;
  spdlog::warn("domain.vertical_scale (z x {}): the seabed of {} slopes by up to {:.3g} over 95 % of the water, {:.1f} "
               "in the meshing space: its triangles and the tets along it become needles there and the front may not "
               "close; a scale of at most {:.3g} keeps that slope under {} (docs/coastal.md, choosing the vertical "
               "scale)",
               vertical_scale, bathymetry.source, slope, slope * vertical_scale, kSuggestedStretchedBed / slope,
               kSuggestedStretchedBed);
}

}  // namespace

CoastalSurface coastal_surface(const DomainInputs& inputs, const MeshingSpace& space, StageReport& report) {
  const deck::CoastalOptions& coastal = coastal_options(inputs);
  const coastal::Bathymetry& bathymetry = *space.bathymetry;
  const double vertical_scale = space.scale;
  report.add("bathymetry_cells", static_cast<double>(bathymetry.nx * bathymetry.ny));
  report.add("bathymetry_nodata_cells", static_cast<double>(bathymetry.nodata_count()));
  warn_if_bed_too_steep(bathymetry, coastal, vertical_scale, report);
  // The plan's spacing: the deck's rules on the free surface (in the meshing space), depth-limited.
  const double z = coastal.free_surface * vertical_scale;
  CoastalSpacing sizing(inputs, space);
  if (sizing.depth_limited()) {
    report.add("depth_spacing_cap_min", sizing.cap().minimum());
    report.add("depth_spacing_cap_max", sizing.cap().maximum());
    report.add("depth_spacing_cap_cells", static_cast<double>(sizing.cap().values().size()));
  }

  coastal::Outline outline;
  if (coastal.outline_file) {
    outline = *space.outline;  // read, and put into the space's CRS, with the bathymetry
  } else {
    // Contour vertices within a tenth of the finest spacing of the simplified ring move no node
    // that the plan mesher would place.
    coastal::ShorelineReport shoreline;
    outline = coastal::shoreline_from_bathymetry(bathymetry, coastal.free_surface, coastal.min_island_area,
                                                 0.1 * sizing.minimum(), coastal.land_tag, coastal.open_tag,
                                                 &shoreline);
    report.add("shoreline_rings_traced", static_cast<double>(shoreline.rings_traced));
    report.add("shoreline_islands_dropped", static_cast<double>(shoreline.islands_dropped));
    report.add("shoreline_water_bodies_dropped", static_cast<double>(shoreline.water_bodies_dropped));
    report.add("shoreline_vertices_traced", static_cast<double>(shoreline.vertices_traced));
    report.add("shoreline_vertices_kept", static_cast<double>(shoreline.vertices_kept));
    if (shoreline.border_corners > 0) {
      report.add("shoreline_border_corners", static_cast<double>(shoreline.border_corners));
      report.add("shoreline_sharpest_border_corner_before_deg", shoreline.sharpest_border_corner_before_deg);
      report.add("shoreline_border_corners_cut", static_cast<double>(shoreline.border_corners_cut));
      report.add("shoreline_sharpest_border_corner_deg", shoreline.sharpest_border_corner_deg);
    }
    if (shoreline.border_corners_left_sharp > 0)
      report.note(fmt::format("shoreline: {} corner(s) between the shore and the grid border stay under 30 deg "
                              "(sharpest {:.1f} deg): cutting them would touch another ring",
                              shoreline.border_corners_left_sharp, shoreline.sharpest_border_corner_deg));
  }
  report.add("outline_rings", static_cast<double>(outline.rings.size()));
  const plan::PlanDomain domain = plan::arrange_rings(std::move(outline.rings), outline.tag_names, outline.source);
  std::size_t islands = 0;
  for (const plan::PlanRegion& region : domain.regions) islands += region.holes.size();
  report.add("water_bodies", static_cast<double>(domain.regions.size()));
  report.add("islands", static_cast<double>(islands));

  const plan::PlanSpacing plan_spacing = [&sizing, z](plan::Vec2 p) { return sizing.at({p.x, p.y, z}); };
  // Narrow passages get two elements across: the spacing (plan, walls and seabed alike) is
  // limited to half their width there, graded by sizing.growth.
  {
    const plan::NarrowPassages narrow = plan::find_narrow_passages(domain, plan_spacing);
    std::size_t floored = 0;
    double narrowest = std::numeric_limits<double>::infinity();
    for (const plan::NarrowPassage& p : narrow.passages) {
      floored += p.floored;
      narrowest = std::min(narrowest, p.width);
      const std::string line = fmt::format(
          "narrow passage in water body {} at ({:.0f}, {:.0f}): {:.0f} wide (to ({:.0f}, {:.0f})) over {:.0f}, under "
          "the spacing {:.0f}: the spacing is limited to {:.0f} there ({})",
          p.region, p.at.x, p.at.y, p.width, p.across.x, p.across.y, p.length, p.spacing, p.target,
          p.floored ? "the floor of 1/8 of the spacing: fewer than two elements across" : "two elements across");
      report.note(line);
    }
    report.add("plan_narrow_passages", static_cast<double>(narrow.passages.size()));
    if (!narrow.passages.empty()) {
      report.add("plan_narrow_passage_min_width", narrowest);
      report.add("plan_narrow_passages_floored", static_cast<double>(floored));
      sizing.limit_passages(plan::PassageLimit(narrow.samples, inputs.sizing.growth - 1.0));
    }
  }
  coastal::CoastalSurfaceOptions options;
  options.free_surface = coastal.free_surface;
  options.min_depth = coastal.min_depth;
  options.vertical_scale = vertical_scale;
  // The depth limit and the wall slope limit are the two halves of well-shaped walls: ratio 0
  // turns both off (the surface as before them).
  if (!sizing.depth_limited()) options.max_wall_slope = 0.0;
  options.top_tag = coastal.top_tag;
  options.bottom_tag = coastal.bottom_tag;
  const coastal::SpacingAt spacing = [&sizing](const Vec3& p) { return sizing.at(p); };
  // The plan at a spacing, its bed and its surface (the walls' layers keep the deck's spacing),
  // each attempt with its own figures.
  struct Attempt {
    plan::PlanMesh plan;
    CoastalSurface built;
    StageReport report;
    std::vector<plan::EdgeToRefine> poor_strips;
  };
  const auto attempt = [&](const plan::PlanSpacing& at) {
    Attempt a;
    a.plan = plan::mesh_plan(domain, at, plan::PlanMeshOptions{}, a.report);
    a.built.seabed = std::make_shared<const coastal::Seabed>(
        coastal::raise_bed_under_walls(a.plan, space.bathymetry, options));
    a.built.surface = coastal::build_coastal_surface(a.plan, *a.built.seabed, spacing, options, a.report, &a.poor_strips);
    return a;
  };
  Attempt chosen = attempt(plan_spacing);
  // A wall strip under 25 deg is often a plan edge too long for its wall: one layer of height h
  // over a plan edge L has atan(h / L), 25 deg needs L <= 2.14 h, and the plan's chains round
  // edges up to 1.5 x the spacing. So the plan is made again 30 % finer near those edges, and
  // kept when its walls are better and its own smallest angle (away from sharp corners) stays
  // at least min(25 deg, the first plan's).
  std::size_t strips_refined = 0;
  if (!chosen.poor_strips.empty() && chosen.poor_strips.size() <= kMaxWallStripsRefined) {
    Attempt second = attempt(plan::finer_near_edges(plan_spacing, chosen.poor_strips));
    const auto figure = [](const Attempt& a, const char* name) { return a.report.figure(name, 0.0); };
    const double plan_floor = std::min(25.0, figure(chosen, "min angle away from sharp corners deg"));
    if (figure(second, "wall min angle deg") > figure(chosen, "wall min angle deg") &&
        figure(second, "min angle away from sharp corners deg") >= plan_floor) {
      strips_refined = chosen.poor_strips.size();
      chosen = std::move(second);
    }
  }
  for (const auto& [name, value] : chosen.report.figures) report.add(name, value);
  for (const std::string& note : chosen.report.notes) report.note(note);
  report.add("wall_strips_refined", static_cast<double>(strips_refined));
  const plan::PlanMesh& plan = chosen.plan;
  CoastalSurface built = std::move(chosen.built);
  if (!coastal.remesh_seabed) return built;
  // The seabed is the build's second block of plan triangles (build_coastal.hpp), remeshed in
  // the meshing space at the plan's spacing, its nodes exactly on the bed.
  SeabedRemeshOptions seabed;
  seabed.vertical_scale = vertical_scale;
  built.surface = remesh_seabed(built.surface, plan.triangles.size(), plan.triangles.size(), coastal::kBottomTag,
                                *built.seabed, spacing, seabed, report);
  return built;
}

}  // namespace tetfront::stages
