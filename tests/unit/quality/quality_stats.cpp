#include "quality/quality_stats.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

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
