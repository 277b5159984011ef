#include "plan/narrow_passages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plan/detail/grid_2d.hpp"

namespace tetfront::plan {
namespace {

double length(Vec2 a) { return std::sqrt(dot(a, a)); }

struct Segment {
  Vec2 a, b;
  std::size_t ring;      // index among the region's rings
  double arc_start;      // arc length of a along its ring
};

struct Sample {
  Vec2 at;
  Vec2 inward;           // unit normal into the water (left of the ring's direction)
  std::size_t ring, segment;
  double arc;
  double spacing;
};

// Nearest point of segment s to p, and its parameter.
Vec2 nearest_on(const Segment& s, Vec2 p, double& t) {
  const Vec2 d = s.b - s.a;
  const double dd = dot(d, d);
  t = dd > 0.0 ? std::clamp(dot(p - s.a, d) / dd, 0.0, 1.0) : 0.0;
  return s.a + t * d;
}

}  // namespace

NarrowPassages find_narrow_passages(const PlanDomain& domain, const PlanSpacing& spacing,
                                    const NarrowPassageOptions& options) {
  NarrowPassages out;
  const double cos_cone = 0.5;  // 60 deg
  for (std::size_t region = 0; region < domain.regions.size(); ++region) {
    std::vector<const Ring*> rings{&domain.regions[region].outer};
    for (const Ring& h : domain.regions[region].holes) rings.push_back(&h);
    std::vector<Segment> segments;
    std::vector<double> ring_length(rings.size(), 0.0);
    Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, hi{-lo.x, -lo.y};
    double smallest_spacing = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const auto& pts = rings[r]->points;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec2 a = pts[i], b = pts[(i + 1) % pts.size()];
        segments.push_back({a, b, r, ring_length[r]});
        ring_length[r] += length(b - a);
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
        hi = {std::max(hi.x, a.x), std::max(hi.y, a.y)};
        smallest_spacing = std::min(smallest_spacing, checked_spacing(spacing, a));
      }
    }
    if (segments.empty()) continue;
    detail::BucketGrid2d grid(lo, hi, smallest_spacing, 4 * segments.size() + 64);
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const Segment& s = segments[k];
      grid.insert(static_cast<Index>(k), {std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y)},
                  {std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)});
    }
    // Samples along every ring, in ring order.
    for (std::size_t r = 0; r < rings.size(); ++r) {
      std::vector<Sample> samples;
      std::vector<double> width;
      std::vector<Vec2> across;
      for (std::size_t k = 0; k < segments.size(); ++k) {
        const Segment& s = segments[k];
        if (s.ring != r) continue;
        const Vec2 d = s.b - s.a;
        const double len = length(d);
        if (len <= 0.0) continue;
        const Vec2 inward{-d.y / len, d.x / len};
        const double sm = checked_spacing(spacing, 0.5 * (s.a + s.b));
        const auto steps = static_cast<std::size_t>(std::clamp(std::ceil(len / (0.25 * sm)), 1.0, 1e5));
        for (std::size_t j = 0; j < steps; ++j) {
          const double t = (static_cast<double>(j) + 0.5) / static_cast<double>(steps);
          const Vec2 p = s.a + t * d;
          samples.push_back({p, inward, r, k, s.arc_start + t * len, checked_spacing(spacing, p)});
        }
      }
      for (const Sample& p : samples) {
        const double reach = options.narrow_ratio * p.spacing;
        double best = reach;
        Vec2 best_q{};
        grid.for_each({p.at.x - reach, p.at.y - reach}, {p.at.x + reach, p.at.y + reach}, [&](Index id) {
          const Segment& s = segments[id];
          if (id == p.segment) return;
          double t = 0.0;
          const Vec2 q = nearest_on(s, p.at, t);
          const Vec2 pq = q - p.at;
          const double dist = length(pq);
          if (!(dist < best) || dist <= 0.0) return;
          if (dot(pq, p.inward) < cos_cone * dist) return;
          const Vec2 sd = s.b - s.a;
          const double sl = length(sd);
          const Vec2 q_inward{-sd.y / sl, sd.x / sl};
          if (dot(p.at - q, q_inward) < cos_cone * dist) return;
          if (s.ring == p.ring) {
            const double arc_q = s.arc_start + t * sl;
            const double along = std::fabs(arc_q - p.arc);
            if (std::min(along, ring_length[r] - along) <= 4.0 * dist) return;
          }
          best = dist;
          best_q = q;
        });
        width.push_back(best < reach ? best : -1.0);
        across.push_back(best_q);
      }
      // Runs of narrow samples along the ring (a run may wrap around the ring's start).
      const std::size_t n = samples.size();
      if (n == 0) continue;
      std::size_t start = 0;
      while (start < n && width[start] >= 0.0) ++start;
      if (start == n) start = 0;  // all narrow: one run from 0
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (start + k) % n;
        if (width[i] < 0.0) continue;
        if (k > 0 && width[(i + n - 1) % n] >= 0.0) continue;  // not the first of its run
        NarrowPassage passage;
        passage.region = region;
        passage.ring = r;
        passage.first_sample = out.samples.size();
        double narrowest = std::numeric_limits<double>::infinity();
        std::size_t m = 0;
        for (; m < n && width[(i + m) % n] >= 0.0; ++m) {
          const std::size_t j = (i + m) % n;
          const Sample& p = samples[j];
          const double floor = options.min_fraction * p.spacing;
          const double target = std::max(0.5 * width[j], floor);
          out.samples.push_back({p.at, target});
          passage.length += 0.25 * p.spacing;
          if (width[j] < narrowest) {
            narrowest = width[j];
            passage.at = p.at;
            passage.across = across[j];
            passage.width = width[j];
            passage.spacing = p.spacing;
            passage.target = target;
            passage.floored = 0.5 * width[j] < floor;
          }
        }
        if (m == n) k = n;  // the whole ring: one run
        passage.sample_count = out.samples.size() - passage.first_sample;
        out.passages.push_back(passage);
      }
    }
  }
  // Each passage is seen from both banks: of two runs that each reach the other's opposite
  // point, keep the one on the lower ring (then with the lower narrowest point).
  const auto reaches = [&out](const NarrowPassage& run, Vec2 point, double within) {
    for (std::size_t k = run.first_sample; k < run.first_sample + run.sample_count; ++k)
      if (length(out.samples[k].at - point) <= within) return true;
    return false;
  };
  std::vector<NarrowPassage> kept;
  for (const NarrowPassage& p : out.passages) {
    bool duplicate = false;
    for (const NarrowPassage& q : out.passages) {
      if (&p == &q || p.region != q.region) continue;
      const bool mirror = reaches(q, p.across, 0.5 * p.spacing) && reaches(p, q.across, 0.5 * q.spacing);
      const bool q_first = q.ring < p.ring || (q.ring == p.ring && (q.at.x < p.at.x || (q.at.x == p.at.x && q.at.y < p.at.y)));
      if (mirror && q_first) duplicate = true;
    }
    if (!duplicate) kept.push_back(p);
  }
  out.passages = std::move(kept);
  return out;
}

PassageLimit::PassageLimit(std::vector<NarrowSample> samples, double grade)
    : samples_(std::move(samples)), grade_(std::max(grade, 1e-3)) {
  if (samples_.empty()) return;
  Vec2 lo = samples_[0].at, hi = lo;
  minimum_ = samples_[0].target;
  for (const NarrowSample& s : samples_) {
    lo = {std::min(lo.x, s.at.x), std::min(lo.y, s.at.y)};
    hi = {std::max(hi.x, s.at.x), std::max(hi.y, s.at.y)};
    minimum_ = std::min(minimum_, s.target);
  }
  auto grid = std::make_shared<detail::BucketGrid2d>(lo, hi, 4.0 * minimum_, 4 * samples_.size() + 64);
  for (std::size_t k = 0; k < samples_.size(); ++k) grid->insert(static_cast<Index>(k), samples_[k].at);
  grid_ = std::move(grid);
}

double PassageLimit::at(Vec2 x, double current) const {
  if (samples_.empty() || !(current > minimum_)) return current;
  const double reach = (current - minimum_) / grade_;
  double limit = current;
  grid_->for_each({x.x - reach, x.y - reach}, {x.x + reach, x.y + reach}, [&](Index k) {
    const NarrowSample& s = samples_[k];
    const double dx = x.x - s.at.x, dy = x.y - s.at.y;
    if (s.target + grade_ * std::max(std::fabs(dx), std::fabs(dy)) >= limit) return;
    limit = std::min(limit, s.target + grade_ * std::sqrt(dx * dx + dy * dy));
  });
  return limit;
}

}  // namespace tetfront::plan
