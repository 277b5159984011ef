#include "quality/quality_stats.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "box_mesh.hpp"
#include "quality/quality_report.hpp"

using namespace tetfront;

namespace {
TetMesh regular_tet() {
  TetMesh mesh;
  mesh.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  mesh.tets = {{0, 1, 2, 3}};
  if (orient3d(mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]) != Orientation::Positive)
    std::swap(mesh.tets[0][2], mesh.tets[0][3]);
  mesh.tet_regions = {1};
  return mesh;
}
}  // namespace

TEST_CASE("compute_quality: the regular tet has rho 1 and dihedrals of 70.53 deg", "[quality]") {
  const QualityStats s = compute_quality(regular_tet());
  CHECK(s.tet_count == 1);
  CHECK(s.rho_mean == Approx(1.0).epsilon(1e-12));
  CHECK(s.rho_min == Approx(1.0).epsilon(1e-12));
  CHECK(s.rho_geometric_mean == Approx(1.0).epsilon(1e-12));
  CHECK(s.dihedral_min_deg == Approx(std::acos(1.0 / 3.0) * 180.0 / M_PI).epsilon(1e-9));
  CHECK(s.sliver_count == 0);
  CHECK(s.poor_count == 0);
  CHECK(s.histogram.back() == 1);
}

TEST_CASE("compute_quality: Kuhn box tets, statistics and histogram", "[quality]") {
  const TetMesh mesh = test::box_mesh(3);
  const QualityStats s = compute_quality(mesh);
  CHECK(s.tet_count == mesh.tets.size());
  CHECK(std::accumulate(s.histogram.begin(), s.histogram.end(), std::size_t{0}) == s.tet_count);
  CHECK(s.volume == Approx(27.0));
  // Every Kuhn tet is congruent: rho = 3 r_in / R_circ with R = sqrt(3)/2 and r_in = 3V / A.
  const double area = 2 * (0.5) + 2 * (std::sqrt(2.0) / 2);  // two right triangles, two with legs 1, sqrt2
  const double expected = 3 * (3 * (1.0 / 6) / area) / (std::sqrt(3.0) / 2);
  CHECK(s.rho_min == Approx(expected).epsilon(1e-9));
  CHECK(s.rho_mean == Approx(expected).epsilon(1e-9));
  CHECK(s.rho_p1 == Approx(expected).epsilon(1e-9));
  CHECK(s.dihedral_min_deg == Approx(45.0).epsilon(1e-9));
  CHECK(s.dihedral_max_deg == Approx(90.0).epsilon(1e-9));
  CHECK(s.edge_min == Approx(1.0));
  CHECK(s.edge_max == Approx(std::sqrt(3.0)));
}

TEST_CASE("compute_quality: a sliver is counted as sliver and poor", "[quality]") {
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.01}, {0, 1, 0}};
  mesh.tets = {{0, 1, 2, 3}};
  if (orient3d(mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]) != Orientation::Positive)
    std::swap(mesh.tets[0][2], mesh.tets[0][3]);
  mesh.tet_regions = {1};
  const QualityStats s = compute_quality(mesh);
  CHECK(s.sliver_count == 1);
  CHECK(s.poor_count == 1);
  CHECK(s.rho_min < 0.05);
  CHECK(s.dihedral_max_deg > 170.0);
  CHECK(s.histogram.front() == 1);
}

TEST_CASE("quality report: JSON, SVG and table carry the figures", "[quality]") {
  const QualityStats s = compute_quality(test::box_mesh(2));
  const std::string json = quality_json(s);
  CHECK(json.find("\"tets\": 48") != std::string::npos);
  CHECK(json.find("\"geometric_mean\"") != std::string::npos);
  CHECK(json.find("\"slivers\": 0") != std::string::npos);
  CHECK(json == quality_json(s));  // deterministic
  const std::string svg = quality_svg(s, "box <2>");
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("box &lt;2&gt;: 48 tets") != std::string::npos);
  CHECK(svg.find("</svg>") != std::string::npos);
  const std::string table = format_quality_table(s);
  CHECK(table.find("tets 48") != std::string::npos);
}

TEST_CASE("quality SVG with a mesh before: both legends and both histograms on one scale", "[quality]") {
  const QualityStats after = compute_quality(test::box_mesh(2));
  QualityStats before = after;
  before.tet_count = 96;
  before.sliver_count = 7;
  for (std::size_t& count : before.histogram) count *= 2;  // the taller: it sets the scale
  const std::string svg = quality_svg(after, "after.msh", &before, "front & raw.vtu");
  CHECK(svg.find("after.msh: 48 tets") != std::string::npos);
  CHECK(svg.find("front &amp; raw.vtu: 96 tets") != std::string::npos);
  CHECK(svg.find("7 slivers") != std::string::npos);
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  // One outline per bin of the mesh before, one filled bar per bin of the mesh after.
  CHECK(count(R"(fill="none" stroke="#606060")") == before.histogram.size());
  CHECK(count(R"(fill="#3b7dd8">)") == after.histogram.size());
  // The peak on the axis is the larger of the two.
  const std::size_t peak = *std::max_element(before.histogram.begin(), before.histogram.end());
  CHECK(svg.find(fmt::format("tets (peak {})", peak)) != std::string::npos);
  CHECK(quality_svg(after, "after.msh").find("#606060") == std::string::npos);
}
