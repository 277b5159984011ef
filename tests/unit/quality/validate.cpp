#include "quality/validate.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>

#include "box_mesh.hpp"

using namespace tetfront;

namespace {

bool reports(const ValidationReport& r, DefectKind kind, std::int64_t element) {
  return std::any_of(r.defects.begin(), r.defects.end(),
                     [&](const Defect& d) { return d.kind == kind && (d.element == element || d.other == element); });
}

}  // namespace

TEST_CASE("validate_mesh: a structured box mesh is valid, against itself and its surface", "[quality][validate]") {
  const TetMesh mesh = test::box_mesh(4);
  REQUIRE(mesh.tets.size() == 6 * 64);
  const ValidationReport alone = validate_mesh(mesh);
  INFO(alone.summary());
  CHECK(alone.valid());
  CHECK(alone.boundary_faces == 6 * 16 * 2);
  CHECK(alone.tet_volume == Approx(64.0).epsilon(1e-12));
  CHECK(alone.overlaps_checked);
  CHECK(alone.overlap_pairs_tested > 0);

  const SurfaceMesh surface = boundary_surface(mesh);
  const ValidationReport with_surface = validate_mesh(mesh, &surface);
  INFO(with_surface.summary());
  CHECK(with_surface.valid());
}

TEST_CASE("validate_mesh: an inverted tet is reported by id", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(3);
  std::swap(mesh.tets[17][0], mesh.tets[17][1]);
  const ValidationReport r = validate_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(r.count(DefectKind::InvertedTet) == 1);
  CHECK(reports(r, DefectKind::InvertedTet, 17));
}

TEST_CASE("validate_mesh: a flat tet is reported by id", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(2);
  mesh.points.push_back({0.5, 0.0, 0.0});
  mesh.points.push_back({0.25, 0.0, 0.0});
  const Index a = static_cast<Index>(mesh.points.size() - 2);
  mesh.tets.push_back({0, 1, a, a + 1});  // four collinear points
  mesh.tet_regions.push_back(1);
  const ValidationReport r = validate_mesh(mesh);
  CHECK(reports(r, DefectKind::FlatTet, static_cast<std::int64_t>(mesh.tets.size() - 1)));
}

TEST_CASE("validate_mesh: a missing tet leaves a hole", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(3);
  // Tet 6 * 13 + 2 lies in the central cube (1,1,1): all its faces are interior.
  mesh.tets.erase(mesh.tets.begin() + 6 * 13 + 2);
  mesh.tet_regions.pop_back();
  const ValidationReport r = validate_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(r.count(DefectKind::UnlistedBoundaryFace) == 4);
}

TEST_CASE("validate_mesh: a duplicated tet is reported", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(2);
  mesh.tets.push_back(mesh.tets[5]);
  mesh.tet_regions.push_back(1);
  const ValidationReport r = validate_mesh(mesh);
  CHECK(r.count(DefectKind::DuplicateTet) == 1);
  CHECK(reports(r, DefectKind::DuplicateTet, 5));
  CHECK(reports(r, DefectKind::DuplicateTet, static_cast<std::int64_t>(mesh.tets.size() - 1)));
}

TEST_CASE("validate_mesh: copies of tets, permuted or not, are each reported once, before the face defects",
          "[quality][validate]") {
  TetMesh mesh = test::box_mesh(3);
  const std::size_t n = mesh.tets.size();
  auto copy = [&](std::size_t t, bool rotate) {
    TetIds tet = mesh.tets[t];
    if (rotate) tet = {tet[1], tet[2], tet[0], tet[3]};  // an even permutation: same orientation
    mesh.tets.push_back(tet);
    mesh.tet_regions.push_back(1);
  };
  copy(40, false);
  copy(5, true);
  copy(40, true);
  copy(77, false);
  const ValidationReport r = validate_mesh(mesh);
  // Reference: sorted point sets, ties by id; each copy names itself and the one before it.
  std::vector<std::pair<TetIds, Index>> keys;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    TetIds k = mesh.tets[t];
    std::sort(k.begin(), k.end());
    keys.push_back({k, t});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> expected, listed;
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first) expected.push_back({keys[i].second, keys[i - 1].second});
  REQUIRE(expected.size() == 4);
  std::size_t first_face_defect = r.defects.size(), last_duplicate = 0;
  for (std::size_t i = 0; i < r.defects.size(); ++i) {
    const Defect& d = r.defects[i];
    if (d.kind == DefectKind::DuplicateTet) listed.push_back({d.element, d.other}), last_duplicate = i;
    if (d.kind == DefectKind::NonManifoldFace) first_face_defect = std::min(first_face_defect, i);
  }
  CHECK(listed == expected);
  CHECK(r.count(DefectKind::DuplicateTet) == 4);
  CHECK(r.count(DefectKind::NonManifoldFace) > 0);  // each copy's faces are used three times or more
  CHECK(last_duplicate < first_face_defect);
  CHECK(reports(r, DefectKind::DuplicateTet, static_cast<std::int64_t>(n + 3)));
}

TEST_CASE("validate_mesh: two overlapping tets are reported by id", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(3);
  // A big tet through the box's corner region, made of existing points: it overlaps many.
  const Index o = 0, x = 2, y = 2 * 4, z = 2 * 16;
  mesh.tets.push_back({o, x, y, z});
  mesh.tet_regions.push_back(1);
  const auto added = static_cast<std::int64_t>(mesh.tets.size() - 1);
  const ValidationReport r = validate_mesh(mesh);
  CHECK(r.count(DefectKind::OverlappingTets) > 0);
  CHECK(reports(r, DefectKind::OverlappingTets, added));
  for (const Defect& d : r.defects)
    if (d.kind == DefectKind::OverlappingTets) CHECK((d.element == added || d.other == added));
}

TEST_CASE("validate_mesh: a flipped boundary face is reported by id", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(2);
  std::swap(mesh.boundary[7][1], mesh.boundary[7][2]);
  const ValidationReport r = validate_mesh(mesh);
  CHECK(r.count(DefectKind::FlippedBoundaryFace) == 1);
  CHECK(reports(r, DefectKind::FlippedBoundaryFace, 7));
}

TEST_CASE("validate_mesh: the boundary must be exactly the given surface", "[quality][validate]") {
  const TetMesh mesh = test::box_mesh(2);
  SurfaceMesh surface = boundary_surface(mesh);
  surface.triangles.pop_back();  // one facet fewer than the mesh's boundary
  surface.tags.pop_back();
  ValidationReport r = validate_mesh(mesh, &surface);
  CHECK(r.count(DefectKind::ExtraBoundaryFace) == 1);

  surface = boundary_surface(mesh);
  surface.points.push_back({0.5, 0.5, 0.0});  // a facet on a point the mesh lacks
  surface.triangles.push_back({0, 1, static_cast<Index>(surface.points.size() - 1)});
  r = validate_mesh(mesh, &surface);
  CHECK(r.count(DefectKind::SurfacePointMissing) == 1);

  surface = boundary_surface(mesh);
  surface.triangles.push_back({0, 4, 13});  // an interior face of the mesh as a facet
  r = validate_mesh(mesh, &surface);
  CHECK(r.count(DefectKind::SurfaceFacetMissing) == 1);
}

TEST_CASE("validate_mesh: duplicated and unused points are reported", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(2);
  mesh.points.push_back(mesh.points[4]);
  const ValidationReport r = validate_mesh(mesh);
  CHECK(r.count(DefectKind::UnusedPoint) == 1);
  CHECK(r.count(DefectKind::DuplicatePoint) == 1);
  CHECK(reports(r, DefectKind::DuplicatePoint, static_cast<std::int64_t>(mesh.points.size() - 1)));
}

TEST_CASE("validate_mesh: two tets on the same side of their common face", "[quality][validate]") {
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.25, 0.25, 2}};
  mesh.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};  // both positive, both above the face (0, 1, 2)
  mesh.tet_regions = {1, 1};
  const ValidationReport r = validate_mesh(mesh);
  CHECK(r.count(DefectKind::InvertedTet) == 0);
  CHECK(r.count(DefectKind::SameOrientationFace) == 1);
  CHECK(reports(r, DefectKind::SameOrientationFace, 1));
}

TEST_CASE("validate_mesh: out-of-range point ids stop the check with the element id", "[quality][validate]") {
  TetMesh mesh = test::box_mesh(1);
  mesh.tets[3][2] = 999;
  const ValidationReport r = validate_mesh(mesh);
  CHECK(r.count(DefectKind::PointIdOutOfRange) == 1);
  CHECK(reports(r, DefectKind::PointIdOutOfRange, 3));
}

TEST_CASE("validate_mesh: surface points written with fewer digits match within a tolerance", "[quality][validate]") {
  const TetMesh mesh = test::box_mesh(2);
  SurfaceMesh surface = boundary_surface(mesh);
  for (Vec3& p : surface.points) p += Vec3{1e-12, -1e-12, 1e-12};  // as if printed with 12 digits
  CHECK(validate_mesh(mesh, &surface).count(DefectKind::SurfacePointMissing) > 0);
  ValidateOptions options;
  options.surface_match_tolerance_rel = 1e-9;
  const ValidationReport r = validate_mesh(mesh, &surface, options);
  INFO(r.summary());
  CHECK(r.valid());
}

TEST_CASE("validate_mesh: issue 13 D5, a mesh with no tets is invalid", "[quality][validate]") {
  const TetMesh empty;
  const ValidationReport none = validate_mesh(empty);
  CHECK_FALSE(none.valid());
  CHECK(none.count(DefectKind::NoTets) == 1);

  TetMesh points_only = test::box_mesh(1);
  points_only.tets.clear();
  points_only.tet_regions.clear();
  const ValidationReport r = validate_mesh(points_only);
  CHECK_FALSE(r.valid());
  CHECK(r.count(DefectKind::NoTets) == 1);
  CHECK(r.summary().find("no tets") != std::string::npos);
}
