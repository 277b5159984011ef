// The meshing space: the deck's geometry as the stages use it, z multiplied by the vertical
// scale S (vertical_scale.hpp: a power of two, so stretching and unstretching are exact). Built
// once per run by run_deck; the stages take it instead of a scale, and the writer maps the mesh
// back to true coordinates. What is stretched here: the clustering nodes' positions (their
// spacing resolved, Courant ones from the bathymetry), the refinement regions and
// domain.remesh.within. What is not: the bathymetry (true z; its users multiply depths by S) and
// the shapes (meshed in true coordinates; their spacing is looked up at stretched points).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "coastal/bathymetry.hpp"
#include "coastal/crs.hpp"
#include "coastal/read_outline.hpp"
#include "deck/deck.hpp"
#include "geom/vec3.hpp"
#include "sizing/refinement_region.hpp"
#include "sizing/spacing_nodes.hpp"

namespace tetfront::stages {

struct MeshingSpace {
  double scale = 1.0;                                    // S: z x S while meshing
  std::shared_ptr<const coastal::Bathymetry> bathymetry;  // coastal decks: the deck's grid (true z)
  std::shared_ptr<const coastal::Outline> outline;       // coastal decks with outline.file: its rings
  std::optional<coastal::Crs> crs;                       // coastal decks: the CRS of every coordinate
                                                         //   (coastal/georeference.hpp); nullopt: none known
  std::vector<SpacingNode> clustering;                   // sizing.clustering, positions z x S
  std::vector<RefinementRegion> regions;                 // sizing.refine, z x S
  std::optional<Box3> remesh_within;                     // domain.remesh.within, z x S

  Vec3 stretched(const Vec3& p) const;  // a true point in the meshing space
};

// The deck's meshing space with z x `scale` (run_deck passes exact_vertical_scale of the deck's
// domain.vertical_scale); a coastal deck's bathymetry and outline file are read here and put
// into one CRS (domain.coastal.crs), which the log names. Throws InputError at a
// Courant clustering node without `h` when there is no bathymetry to take it from.
MeshingSpace meshing_space(const deck::Deck& deck, double scale);

}  // namespace tetfront::stages
