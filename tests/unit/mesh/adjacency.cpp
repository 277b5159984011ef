#include "mesh/adjacency.hpp"

#include <algorithm>
#include <cstdint>
#include <span>

#include <catch2/catch.hpp>

#include "mesh/surface_mesh.hpp"
#include "mesh/tet_mesh.hpp"

using namespace tetfront;

namespace {

// The unit cube's surface: 8 points, 12 triangles, normals out.
SurfaceMesh cube_surface() {
  SurfaceMesh s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  s.tags.assign(12, 1);
  return s;
}

// Two tets sharing the face (0, 1, 2), both positively oriented.
TetMesh two_tets() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  m.tet_regions = {1, 1};
  return m;
}

}  // namespace

TEST_CASE("face_key and edge_key: independent of order and orientation", "[mesh]") {
  CHECK(face_key({5, 2, 9}) == FaceKey{2, 5, 9});
  CHECK(face_key({9, 5, 2}) == FaceKey{2, 5, 9});
  CHECK(face_key({2, 9, 5}) == face_key({5, 9, 2}));
  CHECK(edge_key(7, 3) == EdgeKey{3, 7});
  CHECK(edge_key(3, 7) == EdgeKey{3, 7});
}

TEST_CASE("build_edge_triangles: a closed cube has 18 edges with two triangles each", "[mesh]") {
  const EdgeTriangles edges = build_edge_triangles(cube_surface());
  REQUIRE(edges.edge_count() == 18);
  for (std::size_t k = 0; k < edges.edge_count(); ++k) CHECK(edges.degree(k) == 2);
  CHECK(std::is_sorted(edges.edges.begin(), edges.edges.end()));
}

TEST_CASE("build_edge_triangles: an open edge has one triangle", "[mesh]") {
  SurfaceMesh open = cube_surface();
  open.triangles.pop_back();
  open.tags.pop_back();
  const EdgeTriangles edges = build_edge_triangles(open);
  std::size_t boundary = 0;
  for (std::size_t k = 0; k < edges.edge_count(); ++k) boundary += edges.degree(k) == 1;
  CHECK(boundary == 3);
}

TEST_CASE("enclosed_volume: the unit cube, outward and inward", "[mesh]") {
  SurfaceMesh cube = cube_surface();
  CHECK(enclosed_volume(cube) == Approx(1.0).epsilon(1e-15));
  for (TriangleIds& t : cube.triangles) std::swap(t[1], t[2]);
  CHECK(enclosed_volume(cube) == Approx(-1.0).epsilon(1e-15));
  // Far from the origin (UTM-like coordinates) the volume keeps its digits.
  SurfaceMesh far = cube_surface();
  for (Vec3& p : far.points) p += Vec3{5.0e5, 4.2e6, -30.0};
  CHECK(enclosed_volume(far) == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("build_face_tets and build_tet_neighbors: two tets across one face", "[mesh]") {
  const TetMesh mesh = two_tets();
  const FaceTets faces = build_face_tets(mesh);
  CHECK(faces.face_count() == 7);
  std::size_t shared = 0;
  for (std::size_t k = 0; k < faces.face_count(); ++k) {
    if (faces.degree(k) == 2) {
      ++shared;
      CHECK(faces.faces[k] == FaceKey{0, 1, 2});
    }
  }
  CHECK(shared == 1);
  const std::vector<Index> neighbors = build_tet_neighbors(mesh);
  REQUIRE(neighbors.size() == 8);
  // Face 3 of tet 0 is (0, 2, 1) = face opposite vertex 3; face 3 of tet 1 is (0, 1, 2).
  CHECK(neighbors[4 * 0 + 3] == 4 * 1 + 3);
  CHECK(neighbors[4 * 1 + 3] == 4 * 0 + 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(neighbors[4 * 0 + i] == kNoIndex);
    CHECK(neighbors[4 * 1 + i] == kNoIndex);
  }
}

TEST_CASE("tet_face: faces listed with outward normals for a positive tet", "[mesh]") {
  const TetMesh mesh = two_tets();
  const TetIds& tet = mesh.tets[0];
  for (int f = 0; f < 4; ++f) {
    const TriangleIds face = tet_face(tet, f);
    const Vec3 a = mesh.points[face[0]], b = mesh.points[face[1]], c = mesh.points[face[2]];
    const Vec3 opposite = mesh.points[tet[f]];
    // The opposite vertex lies on the inner side: against the right-hand normal.
    CHECK(dot(cross(b - a, c - a), opposite - a) < 0.0);
  }
}

TEST_CASE("boundary_surface: shares the points, keeps tags and names", "[mesh]") {
  TetMesh mesh = two_tets();
  mesh.boundary = {{1, 2, 3}};
  mesh.boundary_tags = {4};
  mesh.boundary_names = {{4, "seabed"}};
  const SurfaceMesh s = boundary_surface(mesh);
  CHECK(s.points.size() == mesh.points.size());
  CHECK(s.triangles == mesh.boundary);
  CHECK(s.tags == mesh.boundary_tags);
  CHECK(tag_name(s.tag_names, 4) == "seabed");
  CHECK(tag_name(s.tag_names, 7) == "tag7");
}

namespace {

// Tets over `points` ids drawn by a fixed linear congruential generator: faces shared by 1, 2 or
// more tets, repeated ids inside a tet (1 in 16) and exact copies of earlier tets (1 in 32).
TetMesh random_tets(std::size_t tets, Index points) {
  TetMesh m;
  m.points.resize(points);
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<Index>((state >> 33) % points);
  };
  for (std::size_t t = 0; t < tets; ++t) {
    TetIds tet{next(), next(), next(), next()};
    if (t % 16 == 3) tet[2] = tet[0];
    if (t % 32 == 9 && t > 0) tet = m.tets[t / 2];
    m.tets.push_back(tet);
  }
  m.tet_regions.assign(tets, 1);
  return m;
}

// The reference: every (face key, 4 t + i) pair, sorted, grouped.
std::vector<std::pair<FaceKey, std::vector<Index>>> faces_by_global_sort(const TetMesh& mesh) {
  std::vector<std::pair<FaceKey, Index>> pairs;
  for (Index t = 0; t < mesh.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) pairs.push_back({face_key(tet_face(mesh.tets[t], i)), 4 * t + static_cast<Index>(i)});
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::pair<FaceKey, std::vector<Index>>> groups;
  for (const auto& [key, entry] : pairs) {
    if (groups.empty() || groups.back().first != key) groups.push_back({key, {}});
    groups.back().second.push_back(entry);
  }
  return groups;
}

}  // namespace

TEST_CASE("for_each_face: the faces, their order and their entries of a global sort", "[mesh]") {
  // Few points for many tets: faces of degree 3 and more, and points owning many faces.
  for (const auto& [tets, points] : {std::pair<std::size_t, Index>{2000, 40}, {5000, 3000}, {1, 4}}) {
    const TetMesh mesh = random_tets(tets, points);
    const auto expected = faces_by_global_sort(mesh);
    std::vector<std::pair<FaceKey, std::vector<Index>>> visited;
    for_each_face(mesh, [&](const FaceKey& key, std::span<const Index> entries) {
      visited.push_back({key, std::vector<Index>(entries.begin(), entries.end())});
    });
    INFO(tets << " tets on " << points << " points");
    REQUIRE(visited.size() == expected.size());
    CHECK(visited == expected);

    const FaceTets stored = build_face_tets(mesh);
    REQUIRE(stored.face_count() == expected.size());
    bool same = true;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      same = same && stored.faces[k] == expected[k].first;
      same = same && std::equal(stored.tet_faces.begin() + stored.offsets[k], stored.tet_faces.begin() + stored.offsets[k + 1],
                                expected[k].second.begin(), expected[k].second.end());
    }
    CHECK(same);
    CHECK(stored.offsets.back() == 4 * mesh.tets.size());

    const std::vector<Index> neighbors = build_tet_neighbors(mesh);
    std::vector<Index> expected_neighbors(4 * mesh.tets.size(), kNoIndex);
    for (const auto& [key, entries] : expected)
      if (entries.size() == 2) expected_neighbors[entries[0]] = entries[1], expected_neighbors[entries[1]] = entries[0];
    CHECK(neighbors == expected_neighbors);
  }
}

TEST_CASE("for_each_face: an empty mesh visits nothing", "[mesh]") {
  const TetMesh empty;
  std::size_t calls = 0;
  for_each_face(empty, [&](const FaceKey&, std::span<const Index>) { ++calls; });
  CHECK(calls == 0);
  CHECK(build_face_tets(empty).offsets == std::vector<Index>{0});
}
