// The seabed remeshed in the meshing space; the algorithm is in seabed_remesh.hpp.
#include "pipeline/seabed_remesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "geom/predicates.hpp"
#include "plan/detail/grid_2d.hpp"
#include "surface/check.hpp"
#include "pipeline/vertical_scale.hpp"

namespace tetfront::stages {
namespace {

constexpr double kPi = 3.14159265358979323846;

double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(norm(cross(u, v)), dot(u, v));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)}) * 180.0 / kPi;
}

// Smallest angle of the facets tagged `tag` (meshing-space coordinates).
double min_angle_of_tag(const SurfaceMesh& surface, Tag tag) {
  double smallest = 180.0;
  for (Index t = 0; t < surface.size(); ++t)
    if (surface.tags[t] == tag) {
      const auto [a, b, c] = surface.corners(t);
      smallest = std::min(smallest, smallest_angle_deg(a, b, c));
    }
  return smallest;
}

// Fraction of the distinct edges of `surface`'s facets (those tagged `only`, or all when it is
// kAnyTag) within [1/1.5, 1.5] x the spacing at their midpoint, meshing space. O(F log F).
constexpr Tag kAnyTag = -1;
double edges_within_1_5(const SurfaceMesh& surface, const SurfaceSpacing& spacing, Tag only = kAnyTag) {
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(3 * surface.size());
  for (Index t = 0; t < surface.size(); ++t) {
    if (only != kAnyTag && surface.tags[t] != only) continue;
    const TriangleIds& f = surface.triangles[t];
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(f[k], f[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::size_t within = 0;
  for (const auto& [a, b] : edges) {
    const Vec3 p = surface.points[a], q = surface.points[b];
    const double ratio = distance(p, q) / spacing(0.5 * (p + q));
    within += ratio >= 1.0 / 1.5 && ratio <= 1.5;
  }
  return edges.empty() ? 1.0 : static_cast<double>(within) / static_cast<double>(edges.size());
}

// Calls visit(s, t, sharpness_deg) for every edge shared by facets s < t of `surface` for which
// select(s, t) holds. sharpness_deg is 180 minus the angle between the two facets' normals: 180
// where the surface is flat, 0 where the two facets lie on each other (a fold: a knife edge
// of water or a crack of land, either way a dihedral the volume mesh cannot open). O(F log F).
template <class Select, class Visit>
void for_each_edge_between(const SurfaceMesh& surface, Select select, Visit visit) {
  struct Side {
    Index a, b, facet;
    bool operator<(const Side& o) const { return std::tie(a, b, facet) < std::tie(o.a, o.b, o.facet); }
  };
  std::vector<Side> sides;
  sides.reserve(3 * surface.size());
  for (Index t = 0; t < surface.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = std::minmax(surface.triangles[t][k], surface.triangles[t][(k + 1) % 3]);
      sides.push_back({a, b, t});
    }
  std::sort(sides.begin(), sides.end());
  const auto normal = [&](Index t) {
    const auto [p, q, r] = surface.corners(t);
    return normalized(cross(q - p, r - p));
  };
  for (std::size_t i = 0; i + 1 < sides.size(); ++i) {
    const Side &s = sides[i], &t = sides[i + 1];
    if (s.a != t.a || s.b != t.b || !select(s.facet, t.facet)) continue;
    const double cosine = std::clamp(dot(normal(s.facet), normal(t.facet)), -1.0, 1.0);
    visit(s.facet, t.facet, 180.0 - std::acos(cosine) * 180.0 / kPi);
  }
}

// Edges between two facets tagged `tag` whose normals differ by more than `angle_deg`: the
// creases the remesher keeps inside the seabed. O(F log F).
std::size_t creases_of_tag(const SurfaceMesh& surface, Tag tag, double angle_deg) {
  std::size_t creases = 0;
  for_each_edge_between(
      surface, [&](Index s, Index t) { return surface.tags[s] == tag && surface.tags[t] == tag; },
      [&](Index, Index, double sharpness) { creases += sharpness < 180.0 - angle_deg; });
  return creases;
}

// Facets tagged `tag` that are not clockwise in plan (exact orientation of their (x, y)).
std::size_t folds_of_tag(const SurfaceMesh& surface, Tag tag) {
  std::size_t folds = 0;
  for (Index t = 0; t < surface.size(); ++t)
    if (surface.tags[t] == tag) {
      const auto [a, b, c] = surface.corners(t);
      folds += orient2d_projected(a, b, c, 2) != Orientation::Negative;
    }
  return folds;
}

// The seabed's regions: the lifted facets (surface.triangles[first, first + count)) cut into
// patches of about `size` facets, grown breadth-first over shared edges from the lowest facet
// not yet taken, never across water bodies (the connected components of the seabed); a patch
// under a quarter of `size` (a pocket the growth closed early) joins the neighbouring patch of
// its lowest facet that has one. Deterministic, O(count log count).
struct SeabedRegions {
  std::vector<std::size_t> of_facet;   // per seabed facet (local index): its region
  std::vector<std::size_t> water_body; // per region
  std::vector<std::size_t> facets;     // per region: lifted facets
  std::vector<double> lifted_min_angle_deg;
  std::vector<Vec3> centre;            // per region: mean of its facets' centroids
  std::size_t water_bodies = 0;
};

SeabedRegions seabed_regions(const SurfaceMesh& surface, std::size_t first, std::size_t count, std::size_t size) {
  struct Side {
    Index a, b;
    std::size_t facet;
    bool operator<(const Side& o) const { return std::tie(a, b, facet) < std::tie(o.a, o.b, o.facet); }
  };
  std::vector<Side> sides;
  sides.reserve(3 * count);
  for (std::size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = std::minmax(surface.triangles[first + t][k], surface.triangles[first + t][(k + 1) % 3]);
      sides.push_back({a, b, t});
    }
  std::sort(sides.begin(), sides.end());
  std::vector<std::vector<std::size_t>> next(count);
  for (std::size_t i = 0; i + 1 < sides.size(); ++i)
    if (sides[i].a == sides[i + 1].a && sides[i].b == sides[i + 1].b) {
      next[sides[i].facet].push_back(sides[i + 1].facet);
      next[sides[i + 1].facet].push_back(sides[i].facet);
    }
  for (auto& n : next) std::sort(n.begin(), n.end());

  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  SeabedRegions out;
  std::vector<std::size_t> body(count, kNone);
  for (std::size_t seed = 0; seed < count; ++seed) {
    if (body[seed] != kNone) continue;
    std::vector<std::size_t> stack{seed};
    body[seed] = out.water_bodies;
    while (!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      for (std::size_t n : next[t])
        if (body[n] == kNone) body[n] = out.water_bodies, stack.push_back(n);
    }
    ++out.water_bodies;
  }
  out.of_facet.assign(count, kNone);
  std::vector<std::size_t> patch_size;
  for (std::size_t seed = 0; seed < count; ++seed) {
    if (out.of_facet[seed] != kNone) continue;
    const std::size_t id = patch_size.size();
    std::vector<std::size_t> queue{seed};
    out.of_facet[seed] = id;
    for (std::size_t head = 0; head < queue.size() && queue.size() < size; ++head)
      for (std::size_t n : next[queue[head]])
        if (out.of_facet[n] == kNone && queue.size() < size) out.of_facet[n] = id, queue.push_back(n);
    patch_size.push_back(queue.size());
  }
  // Small patches join a neighbour; then the ids are renumbered densely in facet order.
  std::vector<std::size_t> merged(patch_size.size());
  for (std::size_t p = 0; p < merged.size(); ++p) merged[p] = p;
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t p = out.of_facet[t];
    if (merged[p] != p || 4 * patch_size[p] >= size) continue;
    for (std::size_t n : next[t])
      if (out.of_facet[n] != p && 4 * patch_size[out.of_facet[n]] >= size) {
        merged[p] = merged[out.of_facet[n]];
        break;
      }
  }
  std::vector<std::size_t> dense(merged.size(), kNone);
  std::size_t regions = 0;
  for (std::size_t t = 0; t < count; ++t) {
    std::size_t p = out.of_facet[t];
    while (merged[p] != p) p = merged[p];
    if (dense[p] == kNone) dense[p] = regions++;
    out.of_facet[t] = dense[p];
  }
  out.water_body.assign(regions, 0);
  out.facets.assign(regions, 0);
  out.lifted_min_angle_deg.assign(regions, 180.0);
  out.centre.assign(regions, Vec3{0.0, 0.0, 0.0});
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t r = out.of_facet[t];
    const auto [a, b, c] = surface.corners(static_cast<Index>(first + t));
    out.water_body[r] = body[t];
    ++out.facets[r];
    out.lifted_min_angle_deg[r] = std::min(out.lifted_min_angle_deg[r], smallest_angle_deg(a, b, c));
    out.centre[r] = out.centre[r] + (1.0 / 3.0) * (a + b + c);
  }
  for (std::size_t r = 0; r < regions; ++r) out.centre[r] = (1.0 / static_cast<double>(out.facets[r])) * out.centre[r];
  return out;
}

// Which region of the lifted seabed a facet of the remeshed one lies over: the lifted facet
// whose plan (x, y) holds its centroid's (the bed is a graph, so the remeshed facets cover the
// same plan), by a bucket grid over the lifted facets' boxes; the nearest lifted centroid among
// the candidates when rounding puts the centroid on no facet. O(1) expected per query.
class SeabedLocator {
 public:
  SeabedLocator(const SurfaceMesh& lifted, std::size_t first, std::size_t count)
      : lifted_(lifted), first_(first), grid_(make_grid(lifted, first, count)) {
    for (std::size_t t = 0; t < count; ++t) {
      const auto [a, b, c] = lifted.corners(static_cast<Index>(first + t));
      grid_.insert(static_cast<Index>(t), {std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y})},
                   {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y})});
    }
    count_ = count;
  }

  std::size_t region_of(const SurfaceMesh& surface, Index facet, const SeabedRegions& regions) const {
    const auto [a, b, c] = surface.corners(facet);
    const plan::Vec2 q{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
    std::size_t best = count_;
    double best_distance = std::numeric_limits<double>::infinity();
    for (double reach = 0.0; best == count_; reach = reach == 0.0 ? grid_.cell() : 2.0 * reach) {
      grid_.for_each({q.x - reach, q.y - reach}, {q.x + reach, q.y + reach}, [&](Index t) {
        const auto [p0, p1, p2] = lifted_.corners(static_cast<Index>(first_ + t));
        const double inside = containment(q, p0, p1, p2);
        const double d = inside >= 0.0 ? -1.0 : std::hypot(q.x - (p0.x + p1.x + p2.x) / 3.0, q.y - (p0.y + p1.y + p2.y) / 3.0);
        if (d < best_distance || (d == best_distance && t < best)) best_distance = d, best = t;
      });
      if (reach > 1e6 * grid_.cell()) break;
    }
    return regions.of_facet[best == count_ ? 0 : best];
  }

 private:
  static plan::detail::BucketGrid2d make_grid(const SurfaceMesh& lifted, std::size_t first, std::size_t count) {
    plan::Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    plan::Vec2 hi{-lo.x, -lo.y};
    double area = 0.0;
    for (std::size_t t = 0; t < count; ++t) {
      const auto [a, b, c] = lifted.corners(static_cast<Index>(first + t));
      for (const Vec3& p : {a, b, c}) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
      area += 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    }
    if (count == 0) lo = hi = {0.0, 0.0};
    const double cell = count > 0 && area > 0.0 ? 2.0 * std::sqrt(area / static_cast<double>(count)) : 1.0;
    return plan::detail::BucketGrid2d(lo, hi, cell, 4 * count + 16);
  }
  // >= 0 when q lies in the triangle's plan (either orientation), to a relative tolerance.
  static double containment(plan::Vec2 q, const Vec3& a, const Vec3& b, const Vec3& c) {
    const auto side = [&q](const Vec3& u, const Vec3& v) { return (v.x - u.x) * (q.y - u.y) - (v.y - u.y) * (q.x - u.x); };
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double tol = -1e-12 * std::fabs(area);
    const double s0 = side(a, b), s1 = side(b, c), s2 = side(c, a);
    const double sign = area < 0.0 ? -1.0 : 1.0;
    return std::min({sign * s0, sign * s1, sign * s2}) >= tol ? 0.0 : -1.0;
  }

  const SurfaceMesh& lifted_;
  std::size_t first_ = 0, count_ = 0;
  plan::detail::BucketGrid2d grid_;
};

// The spacing near the seams of the regions kept as lifted: a kept region's border edges are
// the lifted plan's, up to sqrt(1 + m^2) times the spacing on a bed of slope m in the meshing
// space, and the remesher keeps them. At the spacing itself its first row of triangles fans out
// of each long edge's ends into slivers (the Cyclades at z x 64: 17.2 deg remeshed with every
// region free, 0.5 deg in the next round beside the 2 regions kept, and so on until every
// region was kept). So the spacing rises towards each seam edge to the edge's own length,
// max(spacing(p), L - kSeamGrading x distance to the edge's midpoint), and the remeshed side
// grades from it. O(1) expected per query (a bucket grid of the edges' reaches).
class SeamGrading {
 public:
  static constexpr double kSeamGrading = 0.4;  // spacing change per unit distance

  SeamGrading(const SurfaceMesh& input, Tag kept, Tag remeshed, const SurfaceSpacing& spacing)
      : spacing_(spacing), grid_({0.0, 0.0}, {1.0, 1.0}, 1.0, 1) {
    // The first round keeps no region: no seam, and no walk over the whole surface's edges.
    if (std::find(input.tags.begin(), input.tags.end(), kept) == input.tags.end()) return;
    for_each_edge_between(
        input,
        [&](Index s, Index t) {
          return (input.tags[s] == kept && input.tags[t] == remeshed) || (input.tags[s] == remeshed && input.tags[t] == kept);
        },
        [&](Index s, Index t, double) {
          // The shared edge: the two corners of s that t also has.
          std::vector<Index> shared;
          for (Index v : input.triangles[s])
            if (std::find(input.triangles[t].begin(), input.triangles[t].end(), v) != input.triangles[t].end())
              shared.push_back(v);
          if (shared.size() != 2) return;
          const Vec3 a = input.points[shared[0]], b = input.points[shared[1]];
          const Vec3 mid = 0.5 * (a + b);
          if (distance(a, b) > spacing(mid)) seams_.push_back({mid, distance(a, b)});
        });
    grid_ = plan::detail::grid_of_discs(seams_.size(), [this](std::size_t k) {
      return std::pair{plan::Vec2{seams_[k].mid.x, seams_[k].mid.y}, seams_[k].length / kSeamGrading};
    });
  }

  double operator()(const Vec3& p) const {
    double h = spacing_(p);
    if (seams_.empty()) return h;
    grid_.for_each({p.x, p.y}, {p.x, p.y}, [&](Index k) {
      h = std::max(h, seams_[k].length - kSeamGrading * distance(p, seams_[k].mid));
    });
    return h;
  }

 private:
  struct Seam {
    Vec3 mid;
    double length;
  };
  const SurfaceSpacing& spacing_;
  std::vector<Seam> seams_;
  plan::detail::BucketGrid2d grid_;
};

bool is_power_of_two(double s) {
  int exponent = 0;
  return s > 0.0 && std::frexp(s, &exponent) == 0.5;
}

}  // namespace

SurfaceMesh remesh_seabed(const SurfaceMesh& surface, std::size_t first_facet, std::size_t facet_count,
                          Tag bottom_tag, const coastal::Seabed& seabed, const SurfaceSpacing& spacing,
                          const SeabedRemeshOptions& options, StageReport& report, SeabedRemeshFigures* figures) {
  const double scale = options.vertical_scale;
  require_option(is_power_of_two(scale), "surface", "remesh_seabed vertical_scale", scale,
                 "the powers of two (exact_vertical_scale)");
  require_option(first_facet + facet_count <= surface.size(), "surface", "remesh_seabed last seabed facet",
                 static_cast<double>(first_facet + facet_count), "[0, facets of the surface]");
  require_option(options.region_facets >= 1, "surface", "remesh_seabed region_facets",
                 static_cast<double>(options.region_facets), "[1, inf)");
  require_option(options.max_rounds >= 1, "surface", "remesh_seabed max_rounds",
                 static_cast<double>(options.max_rounds), "[1, inf)");
  require_option(options.min_fold_angle_deg >= 0.0 && options.min_fold_angle_deg < 180.0, "surface",
                 "remesh_seabed min_fold_angle_deg", options.min_fold_angle_deg, "[0, 180)");
  SeabedRemeshFigures local;
  SeabedRemeshFigures& f = figures ? *figures : local;
  f = SeabedRemeshFigures{};
  f.facets_in = facet_count;

  // The seabed gets a tag no other facet has: the region selects it, and its border with the
  // walls is a tag boundary (kept) even where a wall segment carries the bottom's tag. The
  // regions kept as lifted get a second one, so that the remesher copies them and keeps their
  // border edges: the seams between a kept and a remeshed region conform.
  Tag seabed_only = bottom_tag;
  for (Tag t : surface.tags) seabed_only = std::max(seabed_only, t);
  for (const auto& [t, name] : surface.tag_names) seabed_only = std::max(seabed_only, t);
  ++seabed_only;
  const Tag seabed_kept = seabed_only + 1;
  SurfaceMesh stretched = stretch_z(surface, scale);
  for (std::size_t t = first_facet; t < first_facet + facet_count; ++t) stretched.tags[t] = seabed_only;
  f.min_angle_deg_before = min_angle_of_tag(stretched, seabed_only);
  f.surface_edges_within_1_5_before = edges_within_1_5(stretched, spacing);
  f.edges_within_1_5_before = edges_within_1_5(stretched, spacing, seabed_only);
  f.creases = creases_of_tag(stretched, seabed_only, options.feature_angle_deg);

  const SeabedRegions regions = seabed_regions(stretched, first_facet, facet_count, options.region_facets);
  f.regions = regions.lifted_min_angle_deg.size();
  f.water_bodies = regions.water_bodies;
  const SeabedLocator locator(stretched, first_facet, facet_count);
  // The sharpest fold at an edge of each region's lifted facets (with a wall or another seabed
  // facet): the remesh may not make a region's sharper than this and min_fold_angle_deg.
  const auto is_seabed = [first_facet, facet_count](Index t) {
    return t >= first_facet && t < first_facet + facet_count;
  };
  std::vector<double> lifted_fold(f.regions, 180.0);
  for_each_edge_between(
      stretched, [&](Index s, Index t) { return is_seabed(s) || is_seabed(t); },
      [&](Index s, Index t, double sharpness) {
        for (const Index x : {s, t})
          if (is_seabed(x)) {
            double& fold = lifted_fold[regions.of_facet[x - first_facet]];
            fold = std::min(fold, sharpness);
          }
      });
  for (const double fold : lifted_fold) f.sharpest_fold_deg_before = std::min(f.sharpest_fold_deg_before, fold);

  const auto onto_bed = [&seabed, scale](const Vec3& q) { return Vec3{q.x, q.y, scale * seabed.z(q.x, q.y)}; };
  RemeshOptions remesh;
  remesh.feature_angle_deg = options.feature_angle_deg;
  remesh.min_angle_target_deg = options.min_angle_target_deg;
  remesh.keep_normal_z_sign = true;  // the bed stays a graph z(x, y): no facet tips past vertical
  remesh.exact.onto_surface = [&onto_bed](Index, const Vec3& q) { return onto_bed(q); };
  remesh.exact.onto_feature = [&onto_bed](Index, Index, const Vec3& q) { return onto_bed(q); };
  RemeshRegion region;
  region.tags = {seabed_only};
  const double first_guard = remesh.max_normal_change_deg;
  // A remeshed region is worse than its lifted one when its minimum angle is below the lifted
  // region's and below `good_enough`: the remesher's target, or the whole lifted bed's minimum
  // if that is higher (so the bed's minimum never falls below the lifted plan's). A region
  // whose lifted triangles are better than that target keeps the remesh where it reaches it.
  const double good_enough = std::max(options.min_angle_target_deg, f.min_angle_deg_before);

  // Keep the better of the two per region: remesh the regions not kept, find those whose
  // remeshed triangles are worse than their lifted ones (or cross), keep them as lifted and
  // remesh the rest again with their borders fixed, until no region is worse. The kept set only
  // grows, so this ends; after max_rounds every region still open is kept.
  std::vector<char> kept(f.regions, 0);
  std::vector<double> remeshed_min(f.regions, 180.0), remeshed_fold(f.regions, 180.0);
  std::vector<double> kept_with(f.regions, 180.0);  // the remeshed minimum that kept a region
  std::vector<double> kept_fold(f.regions, 180.0);  // the remeshed fold that kept it (180: not a fold)
  SurfaceMesh out;
  // An edge of `out` with a remeshed seabed facet on at least one side (for the fold rule).
  const auto touches_remeshed = [&out, seabed_only](Index s, Index t) {
    return out.tags[s] == seabed_only || out.tags[t] == seabed_only;
  };
  bool settled = false;
  for (int round = 0; round < options.max_rounds && !settled; ++round) {
    if (std::all_of(kept.begin(), kept.end(), [](char k) { return k != 0; })) break;
    ++f.rounds;
    SurfaceMesh input = stretched;
    for (std::size_t t = 0; t < facet_count; ++t)
      if (kept[regions.of_facet[t]]) input.tags[first_facet + t] = seabed_kept;
    const SeamGrading graded(input, seabed_kept, seabed_only, spacing);
    const SurfaceSpacing round_spacing = [&graded](const Vec3& p) { return graded(p); };
    // The exact intersection test checks each attempt (the order stage runs it again on the
    // whole surface); on a crossing a stricter guard is tried, then the regions that cross are
    // kept.
    std::vector<FacetPair> crossing;
    for (const double guard : {first_guard, options.retry_normal_change_deg}) {
      ++f.attempts;
      remesh.max_normal_change_deg = guard;
      RemeshReport remeshed;
      out = remesh_surface(input, round_spacing, remesh, region, remeshed);
      f.rejected_operations =
          remeshed.rejected_splits + remeshed.rejected_collapses + remeshed.rejected_flips + remeshed.rejected_moves;
      f.height_field_refusals = remeshed.guard_refusals_height_field;
      f.fold_refusals = remeshed.guard_refusals_fold;
      crossing = find_intersecting_pairs(out);
      if (crossing.empty()) break;
    }
    f.crossing_pairs = crossing.size();
    std::vector<char> crosses(f.regions, 0);
    bool crossing_located = crossing.empty();
    for (const FacetPair& pair : crossing)
      for (const Index t : {pair.first, pair.second})
        if (out.tags[t] == seabed_only) {
          crosses[locator.region_of(out, t, regions)] = 1;
          crossing_located = true;
        }
    if (!crossing_located) {  // a crossing without a remeshed seabed facet: keep the lifted plan
      std::fill(kept.begin(), kept.end(), 1);
      break;
    }
    std::fill(remeshed_min.begin(), remeshed_min.end(), 180.0);
    for (Index t = 0; t < out.size(); ++t)
      if (out.tags[t] == seabed_only) {
        const std::size_t r = locator.region_of(out, t, regions);
        const auto [a, b, c] = out.corners(t);
        remeshed_min[r] = std::min(remeshed_min[r], smallest_angle_deg(a, b, c));
      }
    std::fill(remeshed_fold.begin(), remeshed_fold.end(), 180.0);
    for_each_edge_between(
        out, touches_remeshed,
        [&](Index s, Index t, double sharpness) {
          for (const Index x : {s, t})
            if (out.tags[x] == seabed_only) {
              double& fold = remeshed_fold[locator.region_of(out, x, regions)];
              fold = std::min(fold, sharpness);
            }
        });
    settled = true;
    for (std::size_t r = 0; r < f.regions; ++r) {
      if (kept[r]) continue;
      const bool worse_angle = remeshed_min[r] < std::min(regions.lifted_min_angle_deg[r], good_enough);
      const bool worse_fold = remeshed_fold[r] < std::min(lifted_fold[r], options.min_fold_angle_deg);
      if (crosses[r] || worse_angle || worse_fold) {
        kept[r] = 1;
        kept_with[r] = remeshed_min[r];
        settled = false;
        if (crosses[r]) ++f.regions_kept_for_crossing;
        else if (!worse_angle) ++f.regions_kept_for_fold, kept_fold[r] = remeshed_fold[r];
      }
    }
  }
  if (!settled) std::fill(kept.begin(), kept.end(), 1);
  f.regions_kept = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), 1));
  f.kept_plan = f.regions_kept == f.regions;
  if (f.kept_plan) {
    f.kept_plan_for_angle = f.crossing_pairs == 0;
    out = stretched;
  }
  f.remeshed_min_angle_deg = 180.0;
  for (std::size_t r = 0; r < f.regions; ++r)
    if (!kept[r]) f.remeshed_min_angle_deg = std::min(f.remeshed_min_angle_deg, remeshed_min[r]);
  for (std::size_t r = 0; r < f.regions; ++r)
    if (kept[r]) f.refused_min_angle_deg = std::min(f.refused_min_angle_deg, kept_with[r]);
  for (std::size_t t = 0; t < facet_count; ++t) f.facets_kept += kept[regions.of_facet[t]] != 0;
  std::vector<std::size_t> kept_per_body(regions.water_bodies, 0), per_body(regions.water_bodies, 0);
  for (std::size_t r = 0; r < f.regions; ++r) {
    ++per_body[regions.water_body[r]];
    kept_per_body[regions.water_body[r]] += kept[r] != 0;
  }
  for (std::size_t b = 0; b < regions.water_bodies; ++b) {
    f.water_bodies_kept += kept_per_body[b] == per_body[b];
    f.water_bodies_remeshed += kept_per_body[b] == 0;
  }

  // Back to true coordinates: exact (S is a power of two); the remeshed seabed's own nodes take
  // the build's z at their (x, y) afresh, the value the projector put there divided by S; the
  // kept regions' nodes and those shared with a wall are the build's, mapped back.
  std::vector<char> seabed_node(out.points.size(), 0);
  if (!f.kept_plan) {
    for (Index t = 0; t < out.size(); ++t)
      if (out.tags[t] == seabed_only)
        for (Index v : out.triangles[t]) seabed_node[v] = 1;
    for (Index t = 0; t < out.size(); ++t)
      if (out.tags[t] != seabed_only)
        for (Index v : out.triangles[t]) seabed_node[v] = 0;  // shared with a wall or a kept region
  }
  for (Tag& t : out.tags)
    if (t == seabed_kept) t = seabed_only;
  f.min_angle_deg_after = min_angle_of_tag(out, seabed_only);
  f.sharpest_fold_deg_after = 180.0;
  for_each_edge_between(
      out, touches_remeshed,
      [&](Index, Index, double sharpness) { f.sharpest_fold_deg_after = std::min(f.sharpest_fold_deg_after, sharpness); });
  f.edges_within_1_5 = edges_within_1_5(out, spacing, seabed_only);
  f.surface_edges_within_1_5 = edges_within_1_5(out, spacing);
  f.folds = folds_of_tag(out, seabed_only);
  for (Index v = 0; v < out.points.size(); ++v) {
    Vec3& p = out.points[v];
    p.z = seabed_node[v] ? seabed.z(p.x, p.y) : p.z / scale;
  }
  std::size_t count = 0;
  for (Tag& t : out.tags)
    if (t == seabed_only) t = bottom_tag, ++count;
  f.facets_out = count;
  out.tag_names = surface.tag_names;

  report.add("seabed_remesh_facets_in", static_cast<double>(f.facets_in));
  report.add("seabed_remesh_facets_out", static_cast<double>(f.facets_out));
  report.add("seabed_remesh_min_angle_deg_before", f.min_angle_deg_before);
  report.add("seabed_remesh_min_angle_deg", f.min_angle_deg_after);
  report.add("seabed_remesh_edges_within_1.5_before", f.edges_within_1_5_before);
  report.add("seabed_remesh_edges_within_1.5", f.edges_within_1_5);
  report.add("seabed_remesh_creases", static_cast<double>(f.creases));
  report.add("surface edges within 1.5 of spacing before seabed remesh", f.surface_edges_within_1_5_before);
  report.add("surface edges within 1.5 of spacing", f.surface_edges_within_1_5);
  report.add("seabed_remesh_rejected_operations", static_cast<double>(f.rejected_operations));
  report.add("seabed_remesh_height_field_refusals", static_cast<double>(f.height_field_refusals));
  report.add("seabed_remesh_fold_refusals", static_cast<double>(f.fold_refusals));
  report.add("seabed_remesh_refused_min_angle_deg", f.refused_min_angle_deg);
  report.add("seabed_remesh_attempts", static_cast<double>(f.attempts));
  report.add("seabed_remesh_rounds", static_cast<double>(f.rounds));
  report.add("seabed_remesh_overhanging_facets", static_cast<double>(f.folds));
  report.add("seabed_remesh_remeshed_min_angle_deg", f.remeshed_min_angle_deg);
  report.add("seabed_remesh_regions", static_cast<double>(f.regions));
  report.add("seabed_remesh_regions_kept", static_cast<double>(f.regions_kept));
  report.add("seabed_remesh_regions_kept_for_crossing", static_cast<double>(f.regions_kept_for_crossing));
  report.add("seabed_remesh_regions_kept_for_fold", static_cast<double>(f.regions_kept_for_fold));
  report.add("seabed_remesh_sharpest_fold_deg_before", f.sharpest_fold_deg_before);
  report.add("seabed_remesh_sharpest_fold_deg", f.sharpest_fold_deg_after);
  report.add("seabed_remesh_facets_kept", static_cast<double>(f.facets_kept));
  report.add("seabed_remesh_water_bodies", static_cast<double>(f.water_bodies));
  report.add("seabed_remesh_water_bodies_kept", static_cast<double>(f.water_bodies_kept));
  report.add("seabed_remesh_water_bodies_remeshed", static_cast<double>(f.water_bodies_remeshed));

  // Per region kept for its angle: where, and the two minima that chose it (the log names the
  // first few), also when every region is kept: where the remesh failed is the diagnosis.
  std::size_t named = 0;
  for (std::size_t r = 0; r < f.regions; ++r) {
    if (!kept[r] || kept_with[r] == 180.0) continue;
    std::string line = fmt::format(
        "seabed region {} (water body {}, {} facets, centre ({:.0f}, {:.0f})): lifted plan kept, min angle {:.1f} deg "
        "lifted, {:.1f} deg remeshed",
        r, regions.water_body[r], regions.facets[r], regions.centre[r].x, regions.centre[r].y,
        regions.lifted_min_angle_deg[r], kept_with[r]);
    if (kept_fold[r] < 180.0)
      line += fmt::format("; the remesh folded it to {:.2f} deg at an edge (lifted: {:.1f} deg)", kept_fold[r], lifted_fold[r]);
    if (named++ < 20) report.note(line);
  }
  if (named > 20) report.note(fmt::format("... and {} more seabed region(s) kept as lifted", named - 20));
  if (f.kept_plan) {
    const std::string why =
        f.kept_plan_for_angle
            ? fmt::format("the seabed remeshed in the meshing space is worse than the lifted plan in every one of "
                          "its {} region(s) (min angle {:.1f} deg lifted, {:.1f} deg remeshed): the seabed is kept "
                          "as the plan lifted onto the bed",
                          f.regions, f.min_angle_deg_before, f.refused_min_angle_deg)
            : fmt::format("the seabed remeshed in the meshing space crosses itself or a wall ({} facet pair(s), "
                          "with the fold guard at {:g} deg too): the seabed is kept as the plan lifted onto the "
                          "bed, min angle {:.1f} deg; a finer spacing over the steep bed (a refinement region) "
                          "may let it remesh",
                          f.crossing_pairs, options.retry_normal_change_deg, f.min_angle_deg_before);
    spdlog::warn("surface: {}", why);
    report.note(why);
    report.add("seabed_remesh_kept_plan", 1.0);
    return surface;
  }
  report.note(fmt::format("seabed remeshed in the meshing space (z x {:g}): {} facets -> {}, min angle {:.1f} -> "
                          "{:.1f} deg, nodes on the bed; {} of {} region(s) ({} of {} facets) kept as lifted, "
                          "where the remesh was worse",
                          scale, f.facets_in, f.facets_out, f.min_angle_deg_before, f.min_angle_deg_after,
                          f.regions_kept, f.regions, f.facets_kept, f.facets_in));
  return out;
}

}  // namespace tetfront::stages
