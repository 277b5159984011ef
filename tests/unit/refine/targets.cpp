// The deck's refine rules as target depths (refine/targets.hpp): what each rule flags on a box
// mesh, the largest depth winning, the element file's forms and errors, and the whole division
// following the rule.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "refine/targets.hpp"
#include "refine_checks.hpp"

using namespace tetfront;
namespace fs = std::filesystem;

namespace {

// A deck with the domain every deck needs and the given refine block.
deck::Deck deck_with(const std::string& refine) {
  return deck::parse_deck("tetfront: 1\ndomain:\n  shapes: [{box: {min: [0, 0, 0], max: [4, 4, 4]}, tag: wall}]\n"
                          "sizing: {default: 1}\nrefine:\n" + refine,
                          fs::temp_directory_path() / "targets_inline.yaml");
}

TetMesh named_box(int n) {
  TetMesh mesh = test::box_mesh(n);
  mesh.boundary_names = {{1, "west"}, {2, "east"}, {3, "south"}, {4, "north"}, {5, "bottom"}, {6, "top"}};
  return mesh;
}

refine::LeafView leaf_of(const TetMesh& mesh, Index t, int depth = 0) {
  refine::LeafView leaf;
  leaf.corners = mesh.corners(t);
  leaf.origin = t;
  leaf.depth = depth;
  return leaf;
}

Vec3 centroid(const TetMesh& mesh, Index t) {
  const auto c = mesh.corners(t);
  return 0.25 * (c[0] + c[1] + c[2] + c[3]);
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST_CASE("refine targets: regions by centroid in true coordinates, the largest depth wins", "[refine]") {
  const TetMesh mesh = named_box(4);
  const deck::Deck deck = deck_with(
      "  regions:\n"
      "    - {box: [[0, 0, 0], [2, 4, 4]], levels: 1}\n"
      "    - {sphere: {center: [1, 1, 1], radius: 1}, levels: 2}\n"
      "    - {cylinder: {base: [3, 3, 0], axis: [0, 0, 4], radius: 0.6}, levels: 3}\n");
  refine::TargetCounts counts;
  refine::TargetInputs inputs;
  inputs.mesh = &mesh;
  const refine::TargetDepth target = refine::target_depth_rule(deck, inputs, counts);
  std::size_t flagged = 0;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    const Vec3 c = centroid(mesh, t);
    int expected = 0;
    if (c.x <= 2) expected = 1;
    if (squared_distance(c, {1, 1, 1}) <= 1.0) expected = 2;
    if ((c.x - 3) * (c.x - 3) + (c.y - 3) * (c.y - 3) <= 0.36) expected = 3;
    CHECK(target(leaf_of(mesh, t)) == expected);
    flagged += expected > 0 ? 1 : 0;
  }
  CHECK(counts.any == flagged);
  CHECK(counts.in_regions == flagged);

  // The mesh in the meshing space (z x 4): the same tets flagged, the shapes being in true z.
  const TetMesh stretched = [&] {
    TetMesh m = mesh;
    for (Vec3& p : m.points) p.z *= 4.0;
    return m;
  }();
  inputs.mesh = &stretched;
  inputs.vertical_scale = 4.0;
  refine::TargetCounts stretched_counts;
  const refine::TargetDepth stretched_target = refine::target_depth_rule(deck, inputs, stretched_counts);
  for (Index t = 0; t < mesh.tets.size(); ++t) CHECK(stretched_target(leaf_of(stretched, t)) == target(leaf_of(mesh, t)));
}

TEST_CASE("refine targets: a boundary band, inherited by the descendants", "[refine]") {
  const TetMesh mesh = named_box(4);
  refine::TargetCounts counts;
  refine::TargetInputs inputs;
  inputs.mesh = &mesh;
  const refine::TargetDepth target = refine::target_depth_rule(deck_with("  boundaries: [{tag: east, levels: 2}]\n"), inputs, counts);
  std::size_t touching = 0;
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    bool on_east = false;
    for (Index v : mesh.tets[t]) on_east = on_east || mesh.points[v].x == 4.0;
    CHECK(target(leaf_of(mesh, t)) == (on_east ? 2 : 0));
    // A descendant (same origin, deeper, anywhere in its parent) keeps the origin's depth.
    CHECK(target(leaf_of(mesh, t, 1)) == (on_east ? 2 : 0));
    touching += on_east ? 1 : 0;
  }
  CHECK(counts.at_boundaries == touching);

  refine::TargetCounts none;
  const auto error = [&] {
    try {
      refine::target_depth_rule(deck_with("  boundaries: [{tag: shore}]\n"), inputs, none);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  CHECK(error.find("the mesh has no boundary tag 'shore'") != std::string::npos);
  CHECK(error.find("its tags are west, east, south, north, bottom, top") != std::string::npos);
}

TEST_CASE("refine targets: oversize divides until the mean edge is within the factor", "[refine]") {
  const TetMesh mesh = named_box(4);  // Kuhn tets of unit cubes: mean edge (3 + 2 sqrt2 + sqrt3) / 6 = 1.26
  const SizingField sizing = SizingField::uniform(0.5);
  refine::TargetInputs inputs;
  inputs.mesh = &mesh;
  inputs.sizing = &sizing;
  refine::TargetCounts counts;
  const refine::TargetDepth target =
      refine::target_depth_rule(deck_with("  oversize: {factor: 1.5, levels: 3}\n"), inputs, counts);
  CHECK(counts.oversized == mesh.tets.size());
  // 1.26 > 0.75: divide; its children (0.63) are within 1.5 x 0.5.
  const refine::TargetDepth& rule = target;
  CHECK(rule(leaf_of(mesh, 0)) == 1);
  refine::DivideReport report;
  const TetMesh divided = refine::divide(mesh, target, {}, report);
  CHECK(report.steps.size() == 1);
  CHECK(divided.tets.size() == 8 * mesh.tets.size());
  test::require_division_of(divided, mesh);

  refine::TargetCounts no_field;
  inputs.sizing = nullptr;
  CHECK_THROWS_AS(refine::target_depth_rule(deck_with("  oversize: {factor: 1.5}\n"), inputs, no_field), InputError);
}

TEST_CASE("refine targets: element files, tet numbers or indicator values", "[refine]") {
  deck::RefineElements listed;
  listed.file = write_file("targets_ids.txt", "# tets to divide\n1 3, 5\n\n7  # and one more\n");
  listed.levels = 2;
  const auto levels = refine::read_element_levels(listed, 8);
  CHECK(levels == std::vector<std::uint8_t>{2, 0, 2, 0, 2, 0, 2, 0});

  deck::RefineElements indicator;
  indicator.file = write_file("targets_values.txt", "0.1 0.9\n0.5 0.51\n");
  indicator.above = 0.5;
  CHECK(refine::read_element_levels(indicator, 4) == std::vector<std::uint8_t>{0, 1, 0, 1});

  auto message = [](const deck::RefineElements& elements, std::size_t tets) {
    try {
      refine::read_element_levels(elements, tets);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message(indicator, 5).find("4 indicator values for a mesh of 5 tets") != std::string::npos);
  listed.file = write_file("targets_bad.txt", "1 2\n3 x7\n");
  CHECK(message(listed, 8).find("targets_bad.txt:2:3: 'x7' is not a number") != std::string::npos);
  listed.file = write_file("targets_far.txt", "9\n");
  CHECK(message(listed, 8).find("tet number 9 is not in [1, 8]") != std::string::npos);
  listed.file = write_file("targets_half.txt", "2.5\n");
  CHECK(message(listed, 8).find("tet number 2.5 is not in [1, 8]") != std::string::npos);
}
