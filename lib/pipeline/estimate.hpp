// How large a run will be, known before the expensive stages: the element counts and the
// memory the deck asks for, so that a run beyond the machine is refused at once (exit 2, the
// keys named) instead of failing after minutes with std::bad_alloc.
//
// Two estimates, each a check against RunOptions::max_memory_bytes:
//   - from the deck, before the surface stage (shapes at a number spacing: their area and
//     volume in closed form over the spacing);
//   - from the sizing field, before seeding (any domain): the enclosed volume times the mean
//     of 1/h^3 over a 24^3 sample of the surface's bounding box.
// Calibration (a unit sphere at 0.04: 13 520 facets, 265 989 tets): 1.72 facets per h^2 of
// area, 4.1 tets per h^3 of volume; memory about 200 bytes per tet and 300 per surface facet at
// the peak (front state, the mesh, the writers' buffers). The estimates are good to a factor of
// about 2; the limit is for runs that cannot fit by orders of magnitude.
#pragma once

#include <cstdint>
#include <string>

#include "deck/deck.hpp"
#include "sizing/sizing_field.hpp"
#include "surface/orient.hpp"

namespace tetfront {

struct SizeEstimate {
  double facets = 0.0;
  double tets = 0.0;
  double bytes() const;
};

inline constexpr double kFacetsPerSpacingSquared = 1.72;
inline constexpr double kTetsPerSpacingCubed = 4.1;
inline constexpr double kBytesPerTet = 200.0;
inline constexpr double kBytesPerFacet = 300.0;

// The memory a run may use by default: the least of the machine's physical memory, the cgroup's
// memory.max and RLIMIT_AS (0 if none can be read: no limit).
std::uint64_t default_memory_limit_bytes();

// From the deck alone (shapes with a number spacing; zero for other domains).
SizeEstimate estimate_from_deck(const deck::Deck& deck);

// From the sizing field and the ordered surface, in the meshing space.
SizeEstimate estimate_from_field(const OrderedSurface& surface, const SizingField& sizing);

// Throws InputError (at the deck) if `estimate` needs more than `limit_bytes` (0: no limit),
// naming the estimate, the limit and the keys that set the size; `when` says which estimate.
void check_memory(const deck::Deck& deck, const SizeEstimate& estimate, std::uint64_t limit_bytes,
                  const std::string& when);

}  // namespace tetfront
