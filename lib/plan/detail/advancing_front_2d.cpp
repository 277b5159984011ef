#include "plan/detail/advancing_front_2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"
#include "plan/detail/exact_2d.hpp"
#include "plan/detail/grid_2d.hpp"
#include "plan/detail/triangle_2d.hpp"

namespace tetfront::plan::detail {
namespace {

struct FrontEdge {
  Index a, b;
  bool alive;
  int attempts;
};

std::uint64_t edge_key(Index a, Index b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

Vec2 min_corner(Vec2 a, Vec2 b) { return {std::min(a.x, b.x), std::min(a.y, b.y)}; }
Vec2 max_corner(Vec2 a, Vec2 b) { return {std::max(a.x, b.x), std::max(a.y, b.y)}; }

// cos(15 degrees): at the first attempt, an existing node must make a smallest angle >= 15 deg.
const double kFirstAttemptMaxCosine = std::cos(15.0 * std::numbers::pi / 180.0);

// All the state of one region's front (no globals: one object per region, passed nowhere).
class Front {
 public:
  Front(std::vector<Vec2> points, const std::vector<std::vector<Index>>& loops, const PlanSpacing& spacing,
        const Front2dOptions& options)
      : points_(std::move(points)),
        spacing_(spacing),
        options_(options),
        nodes_(make_grid(loops)),
        edges_grid_(nodes_) {
    degree_.assign(points_.size(), 0);
    for (Index i = 0; i < points_.size(); ++i) nodes_.insert(i, points_[i]);
    for (const auto& loop : loops)
      for (std::size_t k = 0; k < loop.size(); ++k) add_edge(loop[k], loop[(k + 1) % loop.size()]);
  }

  FrontResult run() {
    std::vector<Index> deferred;
    for (;;) {
      while (!heap_.empty()) {
        const Index e = heap_.top().second;
        heap_.pop();
        if (!edges_[e].alive) continue;
        if (!advance(e)) {
          deferred.push_back(e);
          ++result_.deferred_edges;
        }
      }
      bool any = false;
      for (Index e : deferred) {
        if (!edges_[e].alive) continue;
        ++edges_[e].attempts;
        push(e);
        any = true;
      }
      deferred.clear();
      if (!any) break;
    }
    result_.points = std::move(points_);
    result_.triangles = std::move(triangles_);
    return std::move(result_);
  }

 private:
  BucketGrid2d make_grid(const std::vector<std::vector<Index>>& loops) {
    Vec2 lo = points_.empty() ? Vec2{} : points_[0], hi = lo;
    double perimeter = 0.0, area = 0.0;
    std::size_t count = 0;
    for (const auto& loop : loops) {
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const Vec2 p = points_[loop[k]], q = points_[loop[(k + 1) % loop.size()]];
        lo = min_corner(lo, p);
        hi = max_corner(hi, p);
        perimeter += distance(p, q);
        area += 0.5 * cross(p, q);
        ++count;
      }
    }
    const double mean = count > 0 ? perimeter / static_cast<double>(count) : 1.0;
    const double estimate = std::fabs(area) / (0.43 * mean * mean) + static_cast<double>(count);
    const auto max_cells = static_cast<std::size_t>(std::clamp(2.0 * estimate, 1024.0, 4.0e6));
    diagonal_ = distance(lo, hi);
    return BucketGrid2d(lo, hi, std::max(mean, 1e-300), max_cells);
  }

  void push(Index e) {
    const Vec2 d = points_[edges_[e].b] - points_[edges_[e].a];
    // Deferred edges wait behind every fresh edge of their attempt class.
    heap_.emplace(std::make_pair(edges_[e].attempts, dot(d, d)), e);
  }

  void add_edge(Index a, Index b) {
    const auto e = static_cast<Index>(edges_.size());
    edges_.push_back({a, b, true, 0});
    edge_of_.emplace(edge_key(a, b), e);
    ++degree_[a];
    ++degree_[b];
    edges_grid_.insert(e, min_corner(points_[a], points_[b]), max_corner(points_[a], points_[b]));
    stamp_.push_back(0);
    push(e);
  }

  void remove_edge(Index e) {
    edges_[e].alive = false;
    edge_of_.erase(edge_key(edges_[e].a, edges_[e].b));
    --degree_[edges_[e].a];
    --degree_[edges_[e].b];
  }

  Index find_edge(Index a, Index b) const {
    const auto it = edge_of_.find(edge_key(a, b));
    return it == edge_of_.end() ? kNoIndex : it->second;
  }

  // The triangle (a, b, c) closes edge e = a->b; c is a node id, or kNoIndex for `apex`.
  bool valid(Index e, Index c, Vec2 apex) {
    const Index a = edges_[e].a, b = edges_[e].b;
    const Vec2 pa = points_[a], pb = points_[b];
    const Vec2 pc = c == kNoIndex ? apex : points_[c];
    if (orient(pa, pb, pc) <= 0) return false;
    const bool close_bc = c != kNoIndex && find_edge(b, c) != kNoIndex;
    const bool close_ca = c != kNoIndex && find_edge(c, a) != kNoIndex;
    const Vec2 lo = min_corner(min_corner(pa, pb), pc), hi = max_corner(max_corner(pa, pb), pc);
    ++query_;
    bool ok = true;
    auto meets = [&](Index x, Index y, Vec2 px, Vec2 py, const FrontEdge& f) {
      // New edge x->y (y may be the new point, id kNoIndex) against front edge f.
      const bool share_x = f.a == x || f.b == x;
      const bool share_y = y != kNoIndex && (f.a == y || f.b == y);
      if (share_x && share_y) return true;  // the reverse of a front edge: wrong side
      if (share_x) return shared_end_segments_overlap(px, py, points_[f.a == x ? f.b : f.a]);
      if (share_y) return shared_end_segments_overlap(py, px, points_[f.a == y ? f.b : f.a]);
      return segments_meet(px, py, points_[f.a], points_[f.b]);
    };
    edges_grid_.for_each(lo, hi, [&](Index f) {
      if (!ok || f == e || !edges_[f].alive || stamp_[f] == query_) return;
      stamp_[f] = query_;
      const FrontEdge& edge = edges_[f];
      if (!close_bc && meets(b, c, pb, pc, edge)) ok = false;
      if (ok && !close_ca && meets(a, c, pa, pc, edge)) ok = false;
    });
    if (!ok) return false;
    nodes_.for_each(lo, hi, [&](Index x) {
      if (!ok || degree_[x] == 0 || x == a || x == b || x == c) return;
      const Vec2 px = points_[x];
      if (orient(pa, pb, px) >= 0 && orient(pb, pc, px) >= 0 && orient(pc, pa, px) >= 0) ok = false;
    });
    return ok;
  }

  // A new node at p keeps its distance from every node and from every front edge but e.
  bool roomy(Index e, Vec2 p, double node_gap, double edge_gap) {
    bool ok = true;
    const double reach = std::max(node_gap, edge_gap);
    const Vec2 lo{p.x - reach, p.y - reach}, hi{p.x + reach, p.y + reach};
    nodes_.for_each(lo, hi, [&](Index x) {
      if (ok && distance(points_[x], p) < node_gap) ok = false;
    });
    if (!ok) return false;
    edges_grid_.for_each(lo, hi, [&](Index f) {
      if (!ok || f == e || !edges_[f].alive) return;
      if (distance_to_segment(p, points_[edges_[f].a], points_[edges_[f].b]) < edge_gap) ok = false;
    });
    return ok;
  }

  void commit(Index e, Index c) {
    const Index a = edges_[e].a, b = edges_[e].b;
    triangles_.push_back({a, b, c});
    remove_edge(e);
    if (const Index f = find_edge(b, c); f != kNoIndex) remove_edge(f);
    else add_edge(c, b);
    if (const Index f = find_edge(c, a); f != kNoIndex) remove_edge(f);
    else add_edge(a, c);
  }

  Index add_point(Vec2 p) {
    const auto id = static_cast<Index>(points_.size());
    points_.push_back(p);
    degree_.push_back(0);
    nodes_.insert(id, p);
    return id;
  }

  // Front nodes strictly left of a->b within the box of half-side `reach` around `center`.
  std::vector<Index> front_nodes_near(Index e, Vec2 center, double reach) const {
    const Index a = edges_[e].a, b = edges_[e].b;
    std::vector<Index> found;
    nodes_.for_each({center.x - reach, center.y - reach}, {center.x + reach, center.y + reach}, [&](Index x) {
      if (degree_[x] == 0 || x == a || x == b) return;
      if (distance(points_[x], center) > reach) return;
      if (orient(points_[a], points_[b], points_[x]) > 0) found.push_back(x);
    });
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
  }

  // Candidates sorted by the smallest angle of (a, b, c), best first (lowest cosine), ties by id.
  std::vector<std::pair<double, Index>> by_quality(Index e, const std::vector<Index>& nodes) const {
    std::vector<std::pair<double, Index>> ranked;
    const Vec2 pa = points_[edges_[e].a], pb = points_[edges_[e].b];
    for (Index x : nodes) ranked.emplace_back(min_angle_cosine(pa, pb, points_[x]), x);
    std::sort(ranked.begin(), ranked.end());
    return ranked;
  }

  bool advance(Index e) {
    const int attempt = edges_[e].attempts;
    if (attempt >= options_.max_attempts) return close_by_fallback(e);
    const Vec2 pa = points_[edges_[e].a], pb = points_[edges_[e].b];
    const double length = distance(pa, pb);
    const Vec2 mid = 0.5 * (pa + pb);
    const Vec2 normal = (1.0 / length) * Vec2{pa.y - pb.y, pb.x - pa.x};
    auto apex_for = [&](double target, double& d) {
      d = std::clamp(target, options_.min_distance_ratio * length, options_.max_distance_ratio * length);
      return mid + std::sqrt(std::max(d * d - 0.25 * length * length, 0.0)) * normal;
    };
    double d = 0.0;
    const double h_mid = checked_spacing(spacing_, mid);
    Vec2 apex = apex_for(h_mid, d);
    apex = apex_for(0.5 * (h_mid + checked_spacing(spacing_, apex)), d);

    const double relax = std::pow(0.6, attempt);
    const double node_gap = options_.node_exclusion * d * relax;
    const double edge_gap = options_.edge_exclusion * d * relax;
    const std::vector<Index> near = front_nodes_near(e, apex, 2.0 * d * (1.0 + attempt));

    // 1. Nodes close to the ideal apex, nearest first.
    std::vector<std::pair<double, Index>> close;
    for (Index x : near)
      if (const double r = distance(points_[x], apex); r < node_gap) close.emplace_back(r, x);
    std::sort(close.begin(), close.end());
    for (const auto& [r, x] : close)
      if (valid(e, x, {})) return commit(e, x), true;
    // 2. The ideal apex as a new node.
    if (close.empty() && roomy(e, apex, node_gap, edge_gap) && valid(e, kNoIndex, apex)) {
      commit(e, add_point(apex));
      return true;
    }
    // 3. Other front nodes around, best shape first.
    for (const auto& [cosine, x] : by_quality(e, near)) {
      if (attempt == 0 && cosine > kFirstAttemptMaxCosine) break;
      if (valid(e, x, {})) return commit(e, x), true;
    }
    return false;
  }

  bool close_by_fallback(Index e) {
    const Vec2 pa = points_[edges_[e].a], pb = points_[edges_[e].b];
    const Vec2 mid = 0.5 * (pa + pb);
    double reach = 2.0 * distance(pa, pb);
    for (;;) {
      const std::vector<Index> near = front_nodes_near(e, mid, reach);
      for (const auto& [cosine, x] : by_quality(e, near)) {
        if (valid(e, x, {})) {
          commit(e, x);
          ++result_.fallback_triangles;
          return true;
        }
      }
      if (reach > 4.0 * diagonal_)
        throw InternalError("plan front: no valid node closes front edge " + std::to_string(e) +
                            "; please send the input outline");
      reach *= 2.0;
    }
  }

  std::vector<Vec2> points_;
  double diagonal_ = 0.0;  // of the boundary's bounding box: the fallback's largest search
  const PlanSpacing& spacing_;
  Front2dOptions options_;
  BucketGrid2d nodes_;
  BucketGrid2d edges_grid_;
  std::vector<FrontEdge> edges_;
  std::unordered_map<std::uint64_t, Index> edge_of_;  // live directed edge -> id (look-up only)
  std::vector<int> degree_;                            // live front edges at each node
  std::vector<std::uint32_t> stamp_;                   // per edge: last query that tested it
  std::uint32_t query_ = 0;
  using HeapEntry = std::pair<std::pair<int, double>, Index>;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<>> heap_;
  std::vector<std::array<Index, 3>> triangles_;
  FrontResult result_;
};

}  // namespace

FrontResult advance_front(std::vector<Vec2> points, const std::vector<std::vector<Index>>& loops,
                          const PlanSpacing& spacing, const Front2dOptions& options) {
  Front front(std::move(points), loops, spacing, options);
  return front.run();
}

}  // namespace tetfront::plan::detail
