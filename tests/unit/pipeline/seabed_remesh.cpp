// domain.coastal.remesh_seabed on a synthetic bay with a cliff: the seabed remeshed in the
// meshing space keeps >= 25 deg where the lifted plan does not, its nodes exactly on the bed,
// the walls and the free surface untouched, the surface closed and oriented, the same every run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "coastal/build_coastal.hpp"
#include "deck/deck.hpp"
#include "pipeline/seabed_remesh.hpp"
#include "pipeline/meshing_space.hpp"
#include "pipeline/stages.hpp"
#include "depth_profile_grid.hpp"

using namespace tetfront;

namespace {

constexpr double kScale = 8.0;

// 1 km x 750 m of 25 m cells, depths positive down: land (NODATA) west of x = 150, a 3 m shelf
// to x = 500, a cliff to 20 m within one cell, deep water to the east, open to the sea on the
// other three sides. Meshed with min_depth 2 and z x 8: the cliff falls 136 over 25 in the
// meshing space (a slope of 5.4).
std::filesystem::path cliff_deck(const std::string& name, const std::string& option_line) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tetfront_seabed_" + name);
  std::filesystem::create_directories(dir);
  pipeline_test::write_depth_profile_grid(dir / "cliff.asc", 40, 30, 25.0,
                                          [](double x) { return x < 150.0 ? -9999.0 : x < 500.0 ? 3.0 : 20.0; });
  std::ofstream(dir / "cliff.yaml") << "tetfront: 1\n"
                                       "domain:\n"
                                       "  coastal:\n"
                                       "    bathymetry: {file: cliff.asc, values: depth}\n"
                                       "    outline: {shoreline: {open_tag: open_sea}}\n"
                                       "    min_depth: 2.0\n"
                                    << option_line
                                    << "  vertical_scale: 8\n"
                                       "sizing: {default: 80.0}\n";
  return dir / "cliff.yaml";
}

struct Built {
  deck::Deck deck;
  stages::DomainSurface domain;
  StageReport report;
};

Built build(const std::string& name, const std::string& option_line) {
  Built b{deck::load_deck(cliff_deck(name, option_line)), {}, {}};
  b.domain = stages::surface_stage(stages::domain_inputs(b.deck), stages::meshing_space(b.deck, kScale), b.report);
  return b;
}

double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(norm(cross(u, v)), dot(u, v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / 3.14159265358979323846;
}

// Smallest angle of the seabed facets in the meshing space.
double seabed_min_angle_deg(const SurfaceMesh& surface) {
  double smallest = 180.0;
  for (Index t = 0; t < surface.size(); ++t) {
    if (surface.tags[t] != coastal::kBottomTag) continue;
    auto c = surface.corners(t);
    for (Vec3& p : c) p.z *= kScale;
    smallest = std::min(smallest, smallest_angle_deg(c[0], c[1], c[2]));
  }
  return smallest;
}

// The facets that are not seabed, as corner coordinates, in their order in the surface.
std::vector<std::array<Vec3, 3>> kept_facets(const SurfaceMesh& surface) {
  std::vector<std::array<Vec3, 3>> kept;
  for (Index t = 0; t < surface.size(); ++t)
    if (surface.tags[t] != coastal::kBottomTag) kept.push_back(surface.corners(t));
  return kept;
}

bool same(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  for (int k = 0; k < 3; ++k)
    if (a[k].x != b[k].x || a[k].y != b[k].y || a[k].z != b[k].z) return false;
  return true;
}

}  // namespace

TEST_CASE("remesh_seabed: a cliff keeps >= 25 deg in the meshing space; the lifted plan does not",
          "[pipeline][coastal][seabed]") {
  const Built on = build("on", "");
  const Built off = build("off", "    remesh_seabed: false\n");
  const double with = seabed_min_angle_deg(on.domain.surface), without = seabed_min_angle_deg(off.domain.surface);
  INFO("seabed min angle " << with << " deg remeshed, " << without << " lifted");
  CHECK(with >= 25.0);
  CHECK(without < 25.0);
  CHECK(on.report.figure("seabed_remesh_min_angle_deg") == Approx(with));
  CHECK(on.report.figure("seabed_remesh_min_angle_deg_before") == Approx(without));
  CHECK(on.report.figure("seabed_remesh_kept_plan", 0.0) == 0.0);
  CHECK(on.report.figure("seabed_remesh_edges_within_1.5") >= 0.95);
  // The bed stays a graph z(x, y): every seabed facet faces down (clockwise in plan), none
  // tipped past the vertical on the cliff.
  std::size_t facing_up = 0;
  for (Index t = 0; t < on.domain.surface.size(); ++t) {
    if (on.domain.surface.tags[t] != coastal::kBottomTag) continue;
    const auto c = on.domain.surface.corners(t);
    facing_up += !(cross(c[1] - c[0], c[2] - c[0]).z < 0.0);
  }
  CHECK(facing_up == 0);
  CHECK(on.report.figure("seabed_remesh_overhanging_facets") == 0.0);
  // Off: no remeshing at all (the surface is build_coastal_surface's).
  CHECK(off.report.figure("seabed_remesh_facets_in", -1.0) == -1.0);
}

TEST_CASE("remesh_seabed: every seabed node lies exactly on the build's bed; walls and free surface unchanged",
          "[pipeline][coastal][seabed]") {
  const Built on = build("exact", "");
  const Built off = build("exact_off", "    remesh_seabed: false\n");
  const SurfaceMesh& s = on.domain.surface;
  const coastal::Seabed& bed = *on.domain.seabed;
  std::vector<char> on_wall(s.points.size(), 0), on_seabed(s.points.size(), 0);
  for (Index t = 0; t < s.size(); ++t)
    for (Index v : s.triangles[t]) (s.tags[t] == coastal::kBottomTag ? on_seabed : on_wall)[v] = 1;
  std::size_t interior = 0, off_bed = 0;
  for (Index v = 0; v < s.points.size(); ++v) {
    if (!on_seabed[v] || on_wall[v]) continue;
    ++interior;
    const Vec3& p = s.points[v];
    off_bed += p.z != bed.z(p.x, p.y);  // bit for bit, not to a tolerance
  }
  CHECK(interior > 100);
  CHECK(off_bed == 0);
  // The remeshed seabed has nodes the plan did not (else nothing was remeshed).
  CHECK(on.report.figure("seabed_remesh_facets_out") != on.report.figure("seabed_remesh_facets_in"));

  // The free surface and the walls are the build's, bit for bit and in the same order.
  const auto kept_on = kept_facets(s), kept_off = kept_facets(off.domain.surface);
  REQUIRE(kept_on.size() == kept_off.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < kept_on.size(); ++k) differ += !same(kept_on[k], kept_off[k]);
  CHECK(differ == 0);
}

TEST_CASE("remesh_seabed: the surface is closed and outward, and the same every run", "[pipeline][coastal][seabed]") {
  const Built first = build("closed", "");
  StageReport order_report;
  const OrderedSurface ordered = stages::order_stage(stages::domain_inputs(first.deck), first.domain.surface, stages::meshing_space(first.deck, 1.0), order_report);
  REQUIRE(ordered.shells.size() == 1);
  CHECK(ordered.shells[0].genus == 0);
  CHECK(ordered.facets_flipped == 0);  // the remesher kept the build's orientation

  const Built second = build("closed", "");
  const SurfaceMesh &a = first.domain.surface, &b = second.domain.surface;
  REQUIRE(a.points.size() == b.points.size());
  REQUIRE(a.triangles == b.triangles);
  CHECK(a.tags == b.tags);
  std::size_t differ = 0;
  for (std::size_t v = 0; v < a.points.size(); ++v)
    differ += a.points[v].x != b.points[v].x || a.points[v].y != b.points[v].y || a.points[v].z != b.points[v].z;
  CHECK(differ == 0);
}

TEST_CASE("remesh_seabed: its preconditions", "[pipeline][coastal][seabed]") {
  const Built off = build("pre", "    remesh_seabed: false\n");
  StageReport report;
  stages::SeabedRemeshOptions options;
  options.vertical_scale = 6.0;  // not a power of two: the mapping back would round
  const SurfaceSpacing spacing = [](const Vec3&) { return 50.0; };
  CHECK_THROWS_AS(stages::remesh_seabed(off.domain.surface, 0, 1, coastal::kBottomTag, *off.domain.seabed,
                                        spacing, options, report),
                  InternalError);
  options.vertical_scale = 8.0;
  CHECK_THROWS_AS(stages::remesh_seabed(off.domain.surface, off.domain.surface.size(), 1, coastal::kBottomTag,
                                        *off.domain.seabed, spacing, options, report),
                  InternalError);
}

// Keep the better of the two per region: a spacing that drops from 80 to 4 across a line at
// x = 800 (a transition no remesh grades well) makes the remeshed bed worse than the flat
// lifted plan there; those regions keep the lifted plan, the others (the cliff among them) are
// remeshed, the seams conform (the surface stays closed) and the bed is never worse than lifted.
TEST_CASE("remesh_seabed: the lifted plan is kept per region where the remesh is worse", "[pipeline][coastal][seabed]") {
  const Built off = build("regions", "    remesh_seabed: false\n");
  const SurfaceMesh& lifted = off.domain.surface;
  std::size_t top = 0;
  for (Tag t : lifted.tags) top += t == coastal::kTopTag;
  stages::SeabedRemeshOptions options;
  options.vertical_scale = kScale;
  options.region_facets = 16;
  const SurfaceSpacing spacing = [](const Vec3& p) { return p.x > 800.0 && p.x < 830.0 ? 4.0 : 80.0; };
  StageReport report;
  stages::SeabedRemeshFigures f;
  const SurfaceMesh out =
      stages::remesh_seabed(lifted, top, top, coastal::kBottomTag, *off.domain.seabed, spacing, options, report, &f);
  INFO("regions " << f.regions << ", kept " << f.regions_kept << ", rounds " << f.rounds << ", bed "
                  << f.min_angle_deg_before << " -> " << f.min_angle_deg_after << " deg (remeshed "
                  << f.remeshed_min_angle_deg << ")");
  CHECK(f.regions > 10);
  CHECK(f.water_bodies == 1);
  CHECK(f.regions_kept > 0);
  CHECK(f.regions_kept < f.regions);
  CHECK_FALSE(f.kept_plan);
  CHECK(f.min_angle_deg_after >= f.min_angle_deg_before);
  CHECK(f.min_angle_deg_after == Approx(seabed_min_angle_deg(out)));
  CHECK(report.figure("seabed_remesh_regions_kept") == static_cast<double>(f.regions_kept));
  // Every kept lifted facet is in the output, bit for bit.
  std::vector<std::array<Vec3, 3>> bed_out;
  for (Index t = 0; t < out.size(); ++t)
    if (out.tags[t] == coastal::kBottomTag) bed_out.push_back(out.corners(t));
  std::size_t found = 0;
  for (Index t = static_cast<Index>(top); t < static_cast<Index>(2 * top); ++t)
    found += std::any_of(bed_out.begin(), bed_out.end(),
                         [&](const std::array<Vec3, 3>& c) { return same(c, lifted.corners(t)); });
  CHECK(found >= f.facets_kept);
  CHECK(f.facets_kept > 0);
  // Closed and outward: the seams between kept and remeshed regions conform.
  StageReport order_report;
  const OrderedSurface ordered = stages::order_stage(stages::domain_inputs(off.deck), out,
                                                     stages::meshing_space(off.deck, 1.0), order_report);
  REQUIRE(ordered.shells.size() == 1);
  CHECK(ordered.facets_flipped == 0);
}

// Issue 12 point 5: stretched 16 times more (z x 128), the cliff falls 2176 over 25 in the
// meshing space; more regions keep the lifted plan than at z x 8, and the figures say how much
// worse the refused remesh was and count the guards' refusals.
TEST_CASE("remesh_seabed: on a steeper cliff more regions keep the plan, and the figures say why",
          "[pipeline][coastal][seabed]") {
  const Built off = build("cliff_figures", "    remesh_seabed: false\n");
  const SurfaceMesh& lifted = off.domain.surface;
  std::size_t top = 0;
  for (Tag t : lifted.tags) top += t == coastal::kTopTag;
  const SurfaceSpacing spacing = [](const Vec3&) { return 80.0; };
  const auto remeshed_at = [&](double scale, StageReport& report) {
    stages::SeabedRemeshOptions options;
      options.vertical_scale = scale;
    stages::SeabedRemeshFigures f;
    stages::remesh_seabed(lifted, top, top, coastal::kBottomTag, *off.domain.seabed, spacing, options, report, &f);
    return f;
  };
  StageReport at_8, at_128;
  const stages::SeabedRemeshFigures f8 = remeshed_at(8.0, at_8), f128 = remeshed_at(128.0, at_128);
  INFO("z x 8: height field " << f8.height_field_refusals << ", fold " << f8.fold_refusals << ", kept "
                              << f8.regions_kept << "/" << f8.regions << "; z x 128: height field "
                              << f128.height_field_refusals << ", fold " << f128.fold_refusals << ", kept "
                              << f128.regions_kept << "/" << f128.regions << ", bed " << f128.min_angle_deg_before
                              << " deg lifted, " << f128.refused_min_angle_deg << " remeshed");
  CHECK(f128.regions_kept > f8.regions_kept);
  CHECK(f128.height_field_refusals + f128.fold_refusals > 0);
  CHECK(f128.refused_min_angle_deg < f128.min_angle_deg_before);
  CHECK(at_128.figure("seabed_remesh_refused_min_angle_deg") == f128.refused_min_angle_deg);
  CHECK(at_128.figure("seabed_remesh_height_field_refusals") == static_cast<double>(f128.height_field_refusals));
  CHECK(at_128.figure("seabed_remesh_fold_refusals") == static_cast<double>(f128.fold_refusals));
}
