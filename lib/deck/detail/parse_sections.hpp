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
// A sphere's {center, radius} and a cylinder's {base, axis, radius} (axis not zero), for the
// domain's shapes and the sizing's and refine's regions alike.
SphereShape parse_sphere(const Reader& reader, const Section& body);
CylinderShape parse_cylinder(const Reader& reader, const Section& body);
// `units` sets the default g of Courant clustering nodes.
SizingSection parse_sizing(const Reader& reader, const Section& sizing,
                           const DomainOptions& domain, const std::string& units);
SeedingSection parse_seeding(const Reader& reader, const Section& seeding);
FrontSection parse_front(const Reader& reader, const Section& front);
RepairOptions parse_repair(const Reader& reader, const Section& repair);
SmoothOptions parse_smooth(const Reader& reader, const Section& smooth);
RegressOptions parse_regress(const Reader& reader, const Section& regress);
RefineSection parse_refine(const Reader& reader, const Section& refine);
// Shapes whose coordinates a double cannot hold with the spacing, or that the spacing cannot
// resolve (sizing.default or the shape's own spacing larger than half its smallest size):
// fails at the shape, naming it, the spacing and the numbers.
inline constexpr double kMaxShapeCoordinate = 1e100;  // cubes of coordinates stay finite
inline constexpr double kMinSpacingInUlps = 1 << 24;  // a spacing spans 2^24 representable steps
void check_shapes_resolvable(const Reader& reader, const DomainOptions& domain, const SizingSection& sizing);

// `output` absent: <name>.msh and <name>.vtu.
std::vector<OutputSpec> parse_output(const Reader& reader, const std::optional<Entry>& output,
                                     const std::string& name);
// The report (deck `report`, at `report`) must not be one of the files the outputs write.
void check_report_apart(const Reader& reader, const Entry& report, const std::filesystem::path& report_file,
                        const std::vector<OutputSpec>& outputs);

}  // namespace tetfront::deck::detail
