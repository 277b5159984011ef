// The surface files of a `domain.surfaces` deck, checked against each other as they are read:
// a facet that two files share (the same three corners, bit for bit, in any order) must have
// one tag. The weld would drop one of the two copies, and with it a tag the user asked for
// (an empty physical group), so two tags on one facet are bad input naming both files.
// Cost: O(F log F) for F facets in all files; memory one key per facet.
#pragma once

#include <array>
#include <map>
#include <string>

#include "deck/deck.hpp"
#include "geom/vec3.hpp"
#include "mesh/surface_mesh.hpp"

namespace tetfront::stages {

class SharedFacetCheck {
 public:
  // Adds the facets of `piece` (read from `spec.file`, tagged `spec.tag`). Throws InputError at
  // the facet (the later file, element = its facet number) if it equals a facet of an earlier
  // file with another tag.
  void add(const SurfaceMesh& piece, const deck::SurfaceSpec& spec);

 private:
  struct Owner {
    std::string file;
    std::string tag;
    std::size_t facet = 0;
  };
  using Key = std::array<std::array<double, 3>, 3>;  // the corners, sorted
  std::map<Key, Owner> owners_;
};

}  // namespace tetfront::stages
