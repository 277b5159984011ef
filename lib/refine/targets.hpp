// The deck's `refine` rules as the TargetDepth that divide() follows (divide.hpp): the depth a
// tet should reach is the largest that any rule gives it.
//   regions:    a tet whose centroid lies in the box, sphere or cylinder: its `levels`;
//   boundaries: a tet of the starting mesh with a vertex on a face of the tag: its `levels`,
//               inherited by all of its descendants (a band one starting layer thick);
//   elements:   a tet of the starting mesh listed (or whose indicator exceeds `above`) in the
//               file: its `levels`, inherited likewise;
//   oversize:   a tet whose mean edge exceeds factor x the sizing field at its centroid: one
//               more division, up to `levels`.
// The deck's shapes are in true coordinates; the mesh may be in the meshing space (z x scale),
// so centroids are mapped back before the containment test.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "deck/deck.hpp"
#include "mesh/tet_mesh.hpp"
#include "refine/divide.hpp"
#include "sizing/sizing_field.hpp"

namespace tetfront::refine {

// Per tet of a mesh, the levels the `elements` file gives it (0: not flagged). The file holds
// whitespace-separated numbers, `#` to the end of a line a comment: tet numbers, 1 = the first
// tet, or with `above` one value per tet in order. Throws InputError at the file's line and
// column for a word that is not a number, a tet number out of [1, tet_count], or a value count
// other than tet_count.
std::vector<std::uint8_t> read_element_levels(const deck::RefineElements& elements, std::size_t tet_count);

struct TargetInputs {
  const TetMesh* mesh = nullptr;        // the mesh divide() starts from
  double vertical_scale = 1.0;          // mesh z = true z x this
  const SizingField* sizing = nullptr;  // oversize: the spacing, in the mesh's space; required then
  std::vector<std::uint8_t> element_levels;  // read_element_levels() of refine.elements, or empty
};

// How many tets of the starting mesh each rule flags (the stage reports them).
struct TargetCounts {
  std::size_t in_regions = 0, at_boundaries = 0, listed = 0, oversized = 0, any = 0;
};

// The rule for `deck.refine` (which must be set). Throws InputError at the deck's item for a
// boundary tag the mesh does not have (the hint lists the ones it has), and for oversize
// without a sizing field.
TargetDepth target_depth_rule(const deck::Deck& deck, const TargetInputs& inputs, TargetCounts& counts);

}  // namespace tetfront::refine
