// One parser per deck section, each turning a checked Section into its options struct. They run
// in deck order (domain before sizing, because sizing's rules depend on the kind of domain) and
// are called only by parse_deck() in parse_deck.cpp.
#pragma once

#include <string>
#include <vector>

#include "deck/deck.hpp"
#include "deck/detail/yaml_reader.hpp"

namespace tetfront::deck::detail {

DomainOptions parse_domain(const Reader& reader, const Section& domain);
// A box given as [[xmin, ymin, zmin], [xmax, ymax, zmax]], max > min in every coordinate.
RefineBox parse_box(const Reader& reader, const Entry& box_entry);
// `units` sets the default g of Courant clustering nodes.
SizingSection parse_sizing(const Reader& reader, const Section& sizing,
                           const DomainOptions& domain, const std::string& units);
SeedingSection parse_seeding(const Reader& reader, const Section& seeding);
FrontSection parse_front(const Reader& reader, const Section& front);
RepairOptions parse_repair(const Reader& reader, const Section& repair);
SmoothOptions parse_smooth(const Reader& reader, const Section& smooth);
// `output` absent: <name>.msh and <name>.vtu.
std::vector<OutputSpec> parse_output(const Reader& reader, const std::optional<Entry>& output,
                                     const std::string& name);

}  // namespace tetfront::deck::detail
