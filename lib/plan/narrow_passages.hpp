// Narrow passages of a plan domain: places where the water between two pieces of shore (two
// rings, or two stretches of one ring far apart along it) is narrower than the spacing, so
// that the plan front cannot put two triangles across and leaves thin triangles between the
// banks (Zadar at z x 128: a strip of water half a cell wide between the grid's edge and the
// shore, 19.3 deg).
//
// The rule (issue 12): a passage narrower than `narrow_ratio` x the spacing is meshed with at
// least two elements across, by limiting the spacing there to width / 2 (never below
// `min_fraction` x the spacing: a passage narrower than 2 x min_fraction x the spacing is
// refined to that floor only and reported as such; closing it would change the water body),
// graded away from the passage by `grade` per unit distance.
//
// Detection: every ring is sampled at steps of at most a quarter of the spacing; at a sample p
// the width is the distance to the nearest point q of the region's shore such that q - p points
// into the water at p (within 60 deg of the shore's inward normal), p - q points into the water
// at q, and, when q lies on p's own ring, the shore between them is longer than 4 x |p - q|
// (so that a corner, whose sides see each other across the water, is no passage unless it is
// sharper than about 28 deg). Samples in a row along a ring that are narrow make one passage
// (its narrowest sample names it); each passage is found from both banks, and reported once:
// from the bank of the lower ring (then the lower narrowest point) of two runs each of which
// has a sample within half a spacing of the other's narrowest point's opposite point.
// Cost: O(samples x segments within a spacing) with a bucket grid over the segments.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "plan/detail/grid_2d.hpp"
#include "plan/discretize.hpp"
#include "plan/plan_domain.hpp"

namespace tetfront::plan {

struct NarrowPassageOptions {
  double narrow_ratio = 1.0;   // a width below this x the spacing is narrow; > 0
  double min_fraction = 0.125; // the limit never goes below this x the spacing; (0, 1]
};

// One narrow sample: the spacing there is limited to `target`.
struct NarrowSample {
  Vec2 at;
  double target = 0.0;
};

struct NarrowPassage {
  Vec2 at, across;        // the narrowest sample and its nearest point on the other bank
  double width = 0.0;     // |at - across|
  double spacing = 0.0;   // the spacing at `at` before the limit
  double target = 0.0;    // the limited spacing there: max(width / 2, min_fraction x spacing)
  double length = 0.0;    // along the bank
  std::size_t region = 0, ring = 0;  // ring 0 = the region's outer ring, k = hole k - 1
  bool floored = false;   // width / 2 was below the floor: fewer than two elements across
  std::size_t first_sample = 0, sample_count = 0;  // its samples in NarrowPassages::samples
};

struct NarrowPassages {
  std::vector<NarrowPassage> passages;  // one per passage (from one bank), in ring order
  std::vector<NarrowSample> samples;    // every narrow sample, both banks
};

NarrowPassages find_narrow_passages(const PlanDomain& domain, const PlanSpacing& spacing,
                                    const NarrowPassageOptions& options = {});

// The spacing limited by the passages: min(current, min over samples of target + grade x
// |x - at|), grade > 0 (sizing.growth - 1). Only the samples within (current - smallest
// target) / grade can matter: a bucket grid finds them. Cost O(samples near x).
class PassageLimit {
 public:
  PassageLimit() = default;
  PassageLimit(std::vector<NarrowSample> samples, double grade);
  bool empty() const { return samples_.empty(); }
  double minimum() const { return minimum_; }  // the smallest target
  // min(current, the limit at x).
  double at(Vec2 x, double current) const;

 private:
  std::vector<NarrowSample> samples_;
  double grade_ = 0.3, minimum_ = 0.0;
  std::shared_ptr<const detail::BucketGrid2d> grid_;
};

}  // namespace tetfront::plan
