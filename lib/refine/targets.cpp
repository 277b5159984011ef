#include "refine/targets.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <variant>

#include <fmt/format.h>

#include "core/error.hpp"

namespace tetfront::refine {
namespace {

Vec3 to_vec(const deck::DeckPoint& p) { return {p[0], p[1], p[2]}; }

// Containment of a true-coordinate point in a deck shape (closed: the boundary counts as inside).
struct ShapeTest {
  bool operator()(const deck::RefineBox& box) const {
    for (int i = 0; i < 3; ++i)
      if (p[i] < box.min[static_cast<std::size_t>(i)] || p[i] > box.max[static_cast<std::size_t>(i)]) return false;
    return true;
  }
  bool operator()(const deck::SphereShape& sphere) const {
    return squared_distance(p, to_vec(sphere.center)) <= sphere.radius * sphere.radius;
  }
  bool operator()(const deck::CylinderShape& cylinder) const {
    const Vec3 axis = to_vec(cylinder.axis), from_base = p - to_vec(cylinder.base);
    const double t = dot(from_base, axis) / dot(axis, axis);
    if (t < 0.0 || t > 1.0) return false;
    const Vec3 off_axis = from_base - t * axis;
    return dot(off_axis, off_axis) <= cylinder.radius * cylinder.radius;
  }
  Vec3 p;
};

Vec3 centroid_of(const std::array<Vec3, 4>& c) { return 0.25 * (c[0] + c[1] + c[2] + c[3]); }

double mean_edge(const std::array<Vec3, 4>& c) {
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) sum += distance(c[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(j)]);
  return sum / 6.0;
}

// What the rule keeps between calls: shared, so that copies of the std::function are cheap.
struct RuleState {
  std::vector<std::uint8_t> origin_levels;  // per starting tet: boundaries and elements
  std::vector<deck::RefineShapeRegion> regions;
  std::optional<deck::RefineOversize> oversize;
  const SizingField* sizing = nullptr;
  double inverse_scale = 1.0;

  int region_levels(const Vec3& centroid_true) const {
    int levels = 0;
    for (const deck::RefineShapeRegion& region : regions)
      if (region.levels > levels && std::visit(ShapeTest{centroid_true}, region.region)) levels = region.levels;
    return levels;
  }
  int target(const LeafView& leaf) const {
    int depth = origin_levels.empty() ? 0 : origin_levels[leaf.origin];
    if (!regions.empty()) {
      Vec3 c = centroid_of(leaf.corners);
      c.z *= inverse_scale;
      depth = std::max(depth, region_levels(c));
    }
    if (oversize && leaf.depth < oversize->levels &&
        mean_edge(leaf.corners) > oversize->factor * sizing->spacing_at(centroid_of(leaf.corners)))
      depth = std::max(depth, leaf.depth + 1);
    return depth;
  }
};

// The starting tets with a vertex on a boundary face of `tag`.
std::vector<bool> tets_at_tag(const TetMesh& mesh, Tag tag) {
  std::vector<bool> on_tag(mesh.points.size(), false);
  for (std::size_t f = 0; f < mesh.boundary.size(); ++f)
    if (mesh.boundary_tags[f] == tag)
      for (Index v : mesh.boundary[f]) on_tag[v] = true;
  std::vector<bool> touching(mesh.tets.size(), false);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (Index v : mesh.tets[t]) touching[t] = touching[t] || on_tag[v];
  return touching;
}

Tag tag_named(const deck::Deck& deck, const TetMesh& mesh, const deck::RefineBoundary& boundary) {
  std::string known;
  for (const auto& [tag, name] : mesh.boundary_names) {
    if (name == boundary.tag) return tag;
    known += (known.empty() ? "" : ", ") + name;
  }
  // The location says where the tag was asked for: a refine.boundaries item of the deck, or
  // "(command line)" for tetfront refine --boundary.
  throw InputError(deck.locate(boundary.where), fmt::format("the mesh has no boundary tag '{}' to refine at", boundary.tag),
                   known.empty() ? std::string("the mesh has no named boundary tags") : "its tags are " + known);
}

}  // namespace

std::vector<std::uint8_t> read_element_levels(const deck::RefineElements& elements, std::size_t tet_count) {
  std::ifstream in(elements.file);
  if (!in) throw InputError(location_in(elements.file.string()), "cannot read the refine.elements file", "check that it exists and is readable");
  std::vector<std::uint8_t> levels(tet_count, 0);
  const auto level = static_cast<std::uint8_t>(elements.levels);
  std::size_t values = 0;
  std::string line;
  for (std::int64_t line_number = 1; std::getline(in, line); ++line_number) {
    const std::size_t comment = line.find('#');
    if (comment != std::string::npos) line.resize(comment);
    std::size_t at = 0;
    while (true) {
      at = line.find_first_not_of(" \t\r,", at);
      if (at == std::string::npos) break;
      const std::size_t end = std::min(line.find_first_of(" \t\r,", at), line.size());
      InputLocation where = location_in(elements.file.string());
      where.line = line_number;
      where.column = static_cast<std::int64_t>(at) + 1;
      const std::string word = line.substr(at, end - at);
      double value = 0.0;
      const auto [last, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (error != std::errc{} || last != word.data() + word.size())
        throw InputError(where, fmt::format("'{}' is not a number", word),
                         elements.above ? "the file holds one indicator value per tet" : "the file lists tet numbers, 1 = the first tet");
      if (elements.above) {
        if (values < tet_count && value > *elements.above) levels[values] = level;
      } else {
        if (value != static_cast<double>(static_cast<std::int64_t>(value)) || value < 1 || value > static_cast<double>(tet_count))
          throw InputError(where, fmt::format("tet number {} is not in [1, {}]", word, tet_count),
                           "tet numbers count the mesh's tets from 1, in the file's order");
        levels[static_cast<std::size_t>(value) - 1] = level;
      }
      ++values;
      at = end;
    }
  }
  if (elements.above && values != tet_count)
    throw InputError(location_in(elements.file.string()),
                     fmt::format("{} indicator values for a mesh of {} tets", values, tet_count),
                     "give one value per tet, in the mesh file's order");
  return levels;
}

TargetDepth target_depth_rule(const deck::Deck& deck, const TargetInputs& inputs, TargetCounts& counts) {
  const deck::RefineSection& refine = *deck.refine;
  const TetMesh& mesh = *inputs.mesh;
  auto state = std::make_shared<RuleState>();
  state->regions = refine.regions;
  state->oversize = refine.oversize;
  state->sizing = inputs.sizing;
  state->inverse_scale = 1.0 / inputs.vertical_scale;
  if (refine.oversize && !inputs.sizing)
    throw InputError(deck.locate(refine.oversize->where), "refine.oversize needs the sizing field, which this run has not built",
                     "tetfront run builds it; for tetfront refine, keep the deck's sizing section");

  if (!refine.boundaries.empty() || !inputs.element_levels.empty()) state->origin_levels.assign(mesh.tets.size(), 0);
  for (const deck::RefineBoundary& boundary : refine.boundaries) {
    const std::vector<bool> touching = tets_at_tag(mesh, tag_named(deck, mesh, boundary));
    for (std::size_t t = 0; t < touching.size(); ++t)
      if (touching[t]) {
        state->origin_levels[t] = std::max<std::uint8_t>(state->origin_levels[t], static_cast<std::uint8_t>(boundary.levels));
        ++counts.at_boundaries;
      }
  }
  for (std::size_t t = 0; t < inputs.element_levels.size(); ++t)
    if (inputs.element_levels[t] > 0) {
      state->origin_levels[t] = std::max(state->origin_levels[t], inputs.element_levels[t]);
      ++counts.listed;
    }

  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    LeafView leaf;
    leaf.corners = mesh.corners(static_cast<Index>(t));
    leaf.region = mesh.tet_regions[t];
    leaf.origin = static_cast<Index>(t);
    Vec3 c = centroid_of(leaf.corners);
    c.z *= state->inverse_scale;
    if (!state->regions.empty() && state->region_levels(c) > 0) ++counts.in_regions;
    if (state->oversize && state->oversize->levels > 0 &&
        mean_edge(leaf.corners) > state->oversize->factor * state->sizing->spacing_at(centroid_of(leaf.corners)))
      ++counts.oversized;
    if (state->target(leaf) > 0) ++counts.any;
  }
  return [state](const LeafView& leaf) { return state->target(leaf); };
}

}  // namespace tetfront::refine
