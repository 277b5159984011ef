// arrange_rings: closed rings as read from a shoreline file (any orientation, any order) ->
// a PlanDomain whose regions are water bodies (an outer ring and its holes), with the
// orientation conventions of plan_domain.hpp.
//
// Algorithm:
//   1. per ring: check the tags (one per segment, each >= 1) and the coordinates (finite);
//      drop repeated consecutive vertices (also a closing vertex equal to the first);
//      reject a ring with fewer than 3 distinct vertices or with all vertices collinear;
//   2. reject any contact between segments, of one ring or of two (detail/segment_contacts:
//      exact tests on pairs found by a uniform grid, expected O(n));
//   3. nesting: ring A lies inside ring B iff A's first vertex is inside B (exact crossing
//      parity; the rings are disjoint, so one vertex decides). A bounding box test only rules
//      out B quickly when the vertex is outside B's box (exact comparisons). depth(A) = number
//      of rings containing A: even depth = outer ring of a region, odd = hole of the region of
//      its innermost container (water inside an island inside a lake is a new region);
//   4. orient outer rings counter-clockwise and holes clockwise (exact sign at the lowest
//      vertex); a reversed ring keeps each segment's tag on the same segment;
//   5. order regions by their outer ring's lowest vertex (y, then x), holes likewise.
// Cost: O(n) expected for steps 1, 2, 4; step 3 is O(R^2) box tests plus O(size of B) per
// containing box, for R rings (fine for thousands of islands).
//
// Errors: InputError with file = source_name, element_id = the ring's index in the input and
// the vertex index in the message, and a hint on what to fix.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "plan/plan_domain.hpp"

namespace tetfront::plan {

// Tags used by a segment and missing from tag_names get the name "boundary_<tag>".
PlanDomain arrange_rings(std::vector<Ring> rings, std::map<Tag, std::string> tag_names,
                         const std::string& source_name);

// The ring with its vertex order reversed, starting at the same vertex; segment k of the
// result (q_k -> q_k+1) is the input segment between the same two points and keeps its tag.
Ring reversed_ring(const Ring& ring);

}  // namespace tetfront::plan
