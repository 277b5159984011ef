#include "refine/snap.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geom/predicates.hpp"
#include "geom/tet_measures.hpp"
#include "repair/tet_quality.hpp"

namespace tetfront::refine {
namespace {

// items[offsets[v] .. offsets[v + 1]) for every point v: a compressed point -> item list.
struct PointLists {
  std::vector<Index> offsets, items;
  std::span<const Index> of(std::size_t v) const {
    return {items.data() + offsets[v], items.data() + offsets[v + 1]};
  }
};

template <class Ids>
PointLists point_lists(std::size_t point_count, const std::vector<Ids>& elements) {
  PointLists lists;
  lists.offsets.assign(point_count + 1, 0);
  for (const Ids& e : elements)
    for (Index v : e) ++lists.offsets[v + 1];
  for (std::size_t v = 0; v < point_count; ++v) lists.offsets[v + 1] += lists.offsets[v];
  lists.items.resize(lists.offsets[point_count]);
  std::vector<Index> fill(lists.offsets.begin(), lists.offsets.end() - 1);
  for (std::size_t k = 0; k < elements.size(); ++k)
    for (Index v : elements[k]) lists.items[fill[v]++] = static_cast<Index>(k);
  return lists;
}

// The vertex of the tet holding boundary face f that is not on f (searched in the star of the
// face's first corner).
Index opposite_vertex(const TetMesh& mesh, const PointLists& tets_of, const TriangleIds& f) {
  for (Index t : tets_of.of(f[0])) {
    const TetIds& e = mesh.tets[t];
    const auto has = [&e](Index v) { return std::find(e.begin(), e.end(), v) != e.end(); };
    if (!has(f[1]) || !has(f[2])) continue;
    for (Index v : e)
      if (v != f[0] && v != f[1] && v != f[2]) return v;
  }
  return kNoIndex;
}

// One trial of rules 1 and 2 of snap.hpp for point v: toward `target`, the full way, then half,
// then a quarter (from where v is now). Returns whether v is now at its target.
bool try_move(TetMesh& mesh, const PointLists& tets_of, const PointLists& faces_of, Index v, const Vec3& target,
              const SnapOptions& options, SnapReport& report) {
  const Vec3 p = mesh.points[v];
  if (p == target) return true;
  const std::span<const Index> around = faces_of.of(v);
  const std::span<const Index> star = tets_of.of(v);
  std::vector<Index> opposite;
  for (Index f : around) opposite.push_back(opposite_vertex(mesh, tets_of, mesh.boundary[f]));
  double worst_before = HUGE_VAL, volume_before = 0.0;
  for (Index t : star) {
    const auto c = mesh.corners(t);
    worst_before = std::min(worst_before, repair::tet_quality(c[0], c[1], c[2], c[3]));
    volume_before += tet_volume(c[0], c[1], c[2], c[3]);
  }
  const double floor = std::min(options.keep_fraction * worst_before, options.target_quality);

  // Rules 1 and 2 at position q; the star's volume there when they pass.
  const auto passes = [&](const Vec3& q, double& volume) {
    mesh.points[v] = q;
    bool ok = true;
    double worst = HUGE_VAL;
    volume = 0.0;
    for (Index t : star) {
      const auto c = mesh.corners(t);
      if (orient3d(c[0], c[1], c[2], c[3]) != Orientation::Positive) {
        ok = false;
        break;
      }
      worst = std::min(worst, repair::tet_quality(c[0], c[1], c[2], c[3]));
      volume += tet_volume(c[0], c[1], c[2], c[3]);
    }
    for (std::size_t k = 0; ok && k < around.size(); ++k) {
      const TriangleIds& f = mesh.boundary[around[k]];
      ok = opposite[k] != kNoIndex &&
           orient3d(mesh.points[f[0]], mesh.points[f[1]], mesh.points[f[2]], mesh.points[opposite[k]]) ==
               Orientation::Negative;
    }
    ok = ok && worst >= floor;
    mesh.points[v] = p;
    return ok;
  };

  for (const double fraction : {1.0, 0.5, 0.25}) {
    const Vec3 q = fraction == 1.0 ? target : p + fraction * (target - p);
    double volume = 0.0;
    if (!passes(q, volume)) continue;
    mesh.points[v] = q;
    report.volume_change += volume - volume_before;
    return fraction == 1.0;
  }
  return false;
}

}  // namespace

void snap_boundary_points(TetMesh& mesh, std::size_t first_new_point, const BoundaryProjectors& projectors,
                          const SnapOptions& options, SnapReport& report) {
  report = SnapReport{};
  if (projectors.empty() || first_new_point >= mesh.points.size()) return;
  const std::size_t n = mesh.points.size();
  const PointLists tets_of = point_lists(n, mesh.tets);
  const PointLists faces_of = point_lists(n, mesh.boundary);

  // The targets, asked of the projectors in point id order on the divided mesh.
  struct Move {
    Index point;
    Vec3 start, target;
  };
  std::vector<Move> moves;
  std::vector<BoundaryFaceView> faces;
  for (std::size_t v = first_new_point; v < n; ++v) {
    const std::span<const Index> around = faces_of.of(v);
    if (around.empty()) continue;
    // The projector every tag of the point's faces maps to; a tag without one: not a candidate
    // (the facets are its geometry); two different ones: a border no projector knows whole.
    BoundaryProjector* projector = nullptr;
    bool all_known = true, one_projector = true, one_tag = true;
    const Tag first_tag = mesh.boundary_tags[around.front()];
    for (Index f : around) {
      const Tag tag = mesh.boundary_tags[f];
      one_tag = one_tag && tag == first_tag;
      const auto it = projectors.find(tag);
      if (it == projectors.end() || !it->second) {
        all_known = false;
        break;
      }
      if (projector && projector != it->second.get()) one_projector = false;
      projector = it->second.get();
    }
    if (!all_known) continue;
    ++report.candidates;
    const Vec3 p = mesh.points[v];
    faces.clear();
    for (Index f : around) {
      const TriangleIds& ids = mesh.boundary[f];
      faces.push_back({{mesh.points[ids[0]], mesh.points[ids[1]], mesh.points[ids[2]]}, mesh.boundary_tags[f]});
    }
    std::optional<Vec3> target;
    if (one_projector) target = one_tag ? projector->onto_surface(first_tag, p, faces) : projector->onto_border(p, faces);
    if (!target || !std::isfinite(target->x) || !std::isfinite(target->y) || !std::isfinite(target->z)) {
      ++report.left;
      ++report.left_no_target;
      continue;
    }
    if (*target == p) ++report.already_on;
    moves.push_back({static_cast<Index>(v), p, *target});
  }

  // The moves, in rounds over the points not yet at their target (in id order): a point refused,
  // or moved only part of the way, is tried again once its neighbours have moved, which often
  // unblocks it.
  std::vector<Index> pending(moves.size());
  for (std::size_t k = 0; k < moves.size(); ++k) pending[k] = static_cast<Index>(k);
  for (int round = 0; round < options.rounds && !pending.empty(); ++round) {
    std::vector<Index> still;
    for (Index k : pending)
      if (!try_move(mesh, tets_of, faces_of, moves[k].point, moves[k].target, options, report)) still.push_back(k);
    pending = std::move(still);
  }
  for (const Move& move : moves) {
    const Vec3& now = mesh.points[move.point];
    if (now == move.target) ++report.moved;
    else if (now != move.start) ++report.moved_partly;
    else ++report.left;
    report.largest_move = std::max(report.largest_move, distance(move.start, now));
    report.largest_miss = std::max(report.largest_miss, distance(now, move.target));
  }
}

}  // namespace tetfront::refine
