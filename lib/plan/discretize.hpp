// discretize_ring: boundary nodes along a ring, spaced by the spacing function, every corner
// kept exactly.
//
// Corners: a vertex where the segment tag changes, or where the polyline turns by more than
// corner_angle_deg (turning angle = angle between the incoming and outgoing directions), or a
// vertex the caller forces. A ring without any gets one at its lowest vertex. Between two
// consecutive corners (a chain), the metric length M = integral of ds / s(x) along the input
// polyline is computed by the trapezoid rule on sub-steps of at most a quarter of the local
// spacing; the chain gets n = max(1, round(M)) edges, whose ends sit at metric positions
// k M / n, so that each edge is about one local spacing long. Nodes lie on the input polyline
// (interpolated on its segments, to rounding); input vertices between corners are not kept.
// If the ring would get fewer than min_edges edges, the chains with the longest edges in the
// metric get more. No smoothing of the input: the walls built on these nodes follow the
// input geometry.
// Cost: O(number of input vertices + total metric length x 4) spacing evaluations.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "plan/plan_domain.hpp"

namespace tetfront::plan {

// Target edge length at a point, > 0 and finite (metres, like the coordinates).
using PlanSpacing = std::function<double(Vec2)>;

struct DiscretizeOptions {
  double corner_angle_deg = 30.0;  // a vertex turning by more than this is kept; range [0, 180]
  // An angle corner closer than this x the local spacing (along the ring) to a sharper kept
  // corner is dropped, the least sharp first (a raster shoreline's jogs); tag changes and forced
  // vertices stay. 0 = keep every angle corner. Range [0, 1].
  double min_corner_gap = 0.5;
  std::size_t min_edges = 3;       // fewest edges of a ring (a tiny island still gets a triangle)
};

inline constexpr std::size_t kNotAnInputVertex = std::numeric_limits<std::size_t>::max();

struct DiscreteRing {
  std::vector<Vec2> points;         // the nodes, in the ring's order, first node = a corner
  std::vector<Tag> segment_tags;    // tag of edge k (points[k] -> points[k + 1 mod n])
  std::vector<std::size_t> input_vertex;  // per node: the input vertex it is, or kNotAnInputVertex
};

// Per input vertex: true when it is a corner by the tag or the angle rule.
std::vector<bool> corner_vertices(const Ring& ring, double corner_angle_deg);

// Precondition: ring as after arrange_rings (>= 3 distinct vertices, no repeats). forced:
// empty, or one flag per input vertex (true = keep it as a corner too). Throws InputError
// (file "spacing") when the spacing function returns a non-positive or non-finite value.
DiscreteRing discretize_ring(const Ring& ring, const PlanSpacing& spacing, const DiscretizeOptions& options,
                             const std::vector<bool>& forced = {});

// The spacing at x, checked (> 0 and finite) or InputError.
double checked_spacing(const PlanSpacing& spacing, Vec2 x);

}  // namespace tetfront::plan
