// The multi-piece STL deck: seven files, six open patches and a closed block, weld into one
// outer shell and one cavity with the analytic volume, every facet keeping its file's tag.
#include <catch2/catch.hpp>

#include <map>

#include "deck/deck.hpp"
#include "pipeline/stages.hpp"

using namespace tetfront;

TEST_CASE("deck flume: patches in several files weld into one shell with a cavity", "[pipeline]") {
  const deck::Deck deck = deck::load_deck(TETFRONT_SOURCE_DIR "/decks/flume.yaml");
  StageReport surface_report, order_report;
  const stages::DomainSurface domain = stages::surface_stage(deck, 1.0, surface_report);
  const OrderedSurface ordered = stages::order_stage(deck, domain.surface, 1.0, order_report);
  REQUIRE(ordered.shells.size() == 2);
  CHECK(ordered.shells[0].kind == ShellKind::Outer);
  CHECK(ordered.shells[1].kind == ShellKind::Inner);
  // 10 x 4 x 2 m less the 1 m^3 block; lattice coordinates, so exact up to rounding.
  CHECK(enclosed_volume(ordered) == Approx(79.0).epsilon(1e-12));
  std::map<std::string, std::size_t> facets;
  for (Tag tag : ordered.mesh.tags) ++facets[tag_name(ordered.mesh.tag_names, tag)];
  const std::map<std::string, std::size_t> expected{{"bed", 1280},     {"free_surface", 1280}, {"wall", 1280},
                                                    {"inflow", 256},   {"outflow", 256},       {"obstacle", 192}};
  CHECK(facets == expected);
}
