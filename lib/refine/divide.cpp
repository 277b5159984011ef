#include "refine/divide.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "core/error.hpp"
#include "geom/predicates.hpp"
#include "refine/detail/edge_midpoints.hpp"
#include "refine/detail/split_patterns.hpp"

namespace tetfront::refine {
namespace {

using detail::EdgeMidpoints;
using detail::kCentroidNode;
using detail::kEdgeVertex;
using detail::kNodeCount;
using detail::LocalTet;
using detail::SplitKind;

// A tet being divided, as a red leaf or a family's parent: what its children inherit.
struct Element {
  TetIds v{};
  std::array<Index, 4> root{kNoIndex, kNoIndex, kNoIndex, kNoIndex};  // input boundary face per face
  Index origin = 0;
  Tag region = 1;
  int depth = 0;
};

// A current tet. Red leaves (family == kNoIndex) come from 1:8 splits or the input; closure
// leaves belong to the family whose parent they close.
struct Leaf {
  Element element;
  Index family = kNoIndex;
};

// A closure family: the red tet whose closure children are leaves now. It is always re-divided
// from this parent, never from its children, so closure never stacks on closure.
struct Family {
  Element parent;
  unsigned marks = 0;          // the parent's split edges its current children close
  Index centroid = kNoPoint;   // the centroidal closure's point, if any
};

constexpr int kMaxSteps = 1000;  // far beyond any max_depth: only a bug loops this long

class Divider {
 public:
  explicit Divider(const TetMesh& mesh);
  // One step: 1:8 splits of the leaves below their target, then closure. False when no leaf
  // is below its target (nothing done).
  bool step(const TargetDepth& target_depth, int max_depth, StepRecord& record);
  TetMesh finish(const TetMesh& input) const;
  std::size_t point_count() const { return points_.size(); }

 private:
  void assign_boundary_roots(const TetMesh& mesh);
  LeafView view_of(const Leaf& leaf) const;
  void flag(const TargetDepth& target_depth, int max_depth, StepRecord& record);
  void split_edges(const TetIds& v);
  void upgrade(Index family);
  void propagate();
  unsigned marks_of(const TetIds& v) const;
  void divide_leaves(StepRecord& record);
  void divide_family(Index family, StepRecord& record);
  void split_regular(const Element& element, StepRecord& record);
  void close(Index family, unsigned marks, SplitKind kind, StepRecord& record);
  void emit(const Element& parent, const std::array<Index, kNodeCount>& ids, const LocalTet& child, int depth,
            Index family);
  void retire_centroid(Family& family);

  std::vector<Vec3> points_;
  std::vector<Leaf> leaves_, next_;
  std::vector<Family> families_;
  std::vector<bool> boundary_flipped_;  // the chosen side of input boundary face b faces inwards
  std::vector<Index> unused_points_;    // retired centroids
  std::size_t closure_leaves_ = 0;
  EdgeMidpoints edges_;

  // Per step.
  std::vector<unsigned char> flagged_;   // per leaf
  std::vector<unsigned char> upgraded_;  // per family: its parent is split 1:8 this step
  std::vector<unsigned char> decided_;   // per family: 0 not yet seen, 1 kept, 2 divided
  std::vector<std::array<Index, 2>> new_edges_;  // edges split this step, for propagation
  Index step_first_point_ = 0;           // points from here on were made this step
};

Divider::Divider(const TetMesh& mesh) : points_(mesh.points) {
  leaves_.resize(mesh.tets.size());
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    Element& e = leaves_[t].element;
    e.v = mesh.tets[t];
    e.origin = t;
    e.region = t < mesh.tet_regions.size() ? mesh.tet_regions[t] : 1;
  }
  assign_boundary_roots(mesh);
}

// Marks each input boundary face on one tet face, preferring the tet whose face it is as
// listed (normal out of that tet): the children on that side carry it, and an internal face
// between two regions is written once, from that side.
void Divider::assign_boundary_roots(const TetMesh& mesh) {
  std::vector<bool> on_boundary(mesh.points.size(), false);
  std::vector<std::pair<std::array<Index, 3>, Index>> keys;
  keys.reserve(mesh.boundary.size());
  for (Index b = 0; b < mesh.boundary.size(); ++b) {
    std::array<Index, 3> key = mesh.boundary[b];
    for (Index v : key) on_boundary[v] = true;
    std::sort(key.begin(), key.end());
    keys.push_back({key, b});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Index> chosen(mesh.boundary.size(), kNoIndex);  // 4 * tet + face
  boundary_flipped_.assign(mesh.boundary.size(), false);
  for (Index t = 0; t < mesh.tets.size(); ++t) {
    for (int i = 0; i < 4; ++i) {
      const TriangleIds face = tet_face(mesh.tets[t], i);
      if (!on_boundary[face[0]] || !on_boundary[face[1]] || !on_boundary[face[2]]) continue;
      std::array<Index, 3> key = face;
      std::sort(key.begin(), key.end());
      const auto it = std::lower_bound(keys.begin(), keys.end(), std::pair{key, Index{0}});
      if (it == keys.end() || it->first != key) continue;
      const Index b = it->second;
      const TriangleIds& listed = mesh.boundary[b];
      const bool same = (face[0] == listed[0] && face[1] == listed[1]) || (face[0] == listed[1] && face[1] == listed[2]) ||
                        (face[0] == listed[2] && face[1] == listed[0]);
      if (chosen[b] == kNoIndex || (boundary_flipped_[b] && same)) {
        chosen[b] = 4 * t + static_cast<Index>(i);
        boundary_flipped_[b] = !same;
      }
    }
  }
  for (Index b = 0; b < chosen.size(); ++b)
    if (chosen[b] != kNoIndex) leaves_[chosen[b] / 4].element.root[chosen[b] % 4] = b;
}

LeafView Divider::view_of(const Leaf& leaf) const {
  const Element& e = leaf.element;
  LeafView view;
  view.corners = {points_[e.v[0]], points_[e.v[1]], points_[e.v[2]], points_[e.v[3]]};
  view.region = e.region;
  view.origin = e.origin;
  view.depth = e.depth;
  view.closure = leaf.family != kNoIndex;
  return view;
}

void Divider::flag(const TargetDepth& target_depth, int max_depth, StepRecord& record) {
  flagged_.assign(leaves_.size(), 0);
  upgraded_.assign(families_.size(), 0);
  for (std::size_t k = 0; k < leaves_.size(); ++k) {
    const Leaf& leaf = leaves_[k];
    const int goal = std::min(target_depth(view_of(leaf)), max_depth);
    if (leaf.element.depth >= goal) continue;
    flagged_[k] = 1;
    ++record.flagged;
  }
}

// Creates the midpoints of the six edges of v (those not split yet).
void Divider::split_edges(const TetIds& v) {
  for (const auto& [p, q] : kEdgeVertex) {
    const Index a = v[p], b = v[q];
    const bool inserted = edges_.find_or_insert(a, b, [&] {
      points_.push_back(0.5 * (points_[a] + points_[b]));
      return static_cast<Index>(points_.size() - 1);
    }).second;
    if (inserted && closure_leaves_ > 0) new_edges_.push_back({a, b});
  }
}

void Divider::upgrade(Index family) {
  if (upgraded_[family]) return;
  upgraded_[family] = 1;
  split_edges(families_[family].parent.v);
}

bool has_edge(const TetIds& v, Index a, Index b) {
  const auto contains = [&v](Index x) { return v[0] == x || v[1] == x || v[2] == x || v[3] == x; };
  return contains(a) && contains(b);
}

// The closure leaves on a newly split edge: when the edge is one of the family parent's, the
// parent just gains a mark (it is re-closed from the parent); when it is an edge the closure
// made, the parent is split 1:8 instead, whose new midpoints propagate in turn. Red leaves need
// nothing here: divide_leaves() looks their edges up.
void Divider::propagate() {
  // Closure leaves by vertex, compressed; new midpoints are no leaf's vertices yet.
  std::vector<Index> offsets(step_first_point_ + 1, 0);
  for (const Leaf& leaf : leaves_)
    if (leaf.family != kNoIndex)
      for (Index v : leaf.element.v) ++offsets[v + 1];
  for (std::size_t v = 0; v < step_first_point_; ++v) offsets[v + 1] += offsets[v];
  std::vector<Index> incident(offsets.back());
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (Index k = 0; k < leaves_.size(); ++k)
    if (leaves_[k].family != kNoIndex)
      for (Index v : leaves_[k].element.v) incident[fill[v]++] = k;

  for (std::size_t w = 0; w < new_edges_.size(); ++w) {
    const auto [a, b] = new_edges_[w];
    if (a >= step_first_point_ || b >= step_first_point_) continue;
    for (Index k = offsets[a]; k < offsets[a + 1]; ++k) {
      const Leaf& leaf = leaves_[incident[k]];
      if (!has_edge(leaf.element.v, a, b) || upgraded_[leaf.family]) continue;
      if (!has_edge(families_[leaf.family].parent.v, a, b)) upgrade(leaf.family);
    }
  }
}

unsigned Divider::marks_of(const TetIds& v) const {
  unsigned marks = 0;
  for (int e = 0; e < 6; ++e)
    if (edges_.find(v[kEdgeVertex[e][0]], v[kEdgeVertex[e][1]]) != kNoPoint) marks |= 1u << e;
  return marks;
}

bool Divider::step(const TargetDepth& target_depth, int max_depth, StepRecord& record) {
  flag(target_depth, max_depth, record);
  if (record.flagged == 0) return false;
  step_first_point_ = static_cast<Index>(points_.size());
  new_edges_.clear();
  edges_.reserve(edges_.size() + 6 * record.flagged);
  points_.reserve(points_.size() + 6 * record.flagged);
  for (std::size_t k = 0; k < leaves_.size(); ++k) {
    if (!flagged_[k]) continue;
    if (leaves_[k].family == kNoIndex) split_edges(leaves_[k].element.v);
    else upgrade(leaves_[k].family);
  }
  if (closure_leaves_ > 0) propagate();
  divide_leaves(record);
  record.upgraded = static_cast<std::size_t>(std::count(upgraded_.begin(), upgraded_.end(), 1));
  record.tets_after = leaves_.size();
  return true;
}

// Walks the leaves in order: a kept leaf is copied, the first leaf of a divided element is
// replaced by all of its children and its other leaves are dropped.
void Divider::divide_leaves(StepRecord& record) {
  decided_.assign(families_.size(), 0);
  next_.clear();
  next_.reserve(leaves_.size() + 7 * record.flagged);
  for (std::size_t k = 0; k < leaves_.size(); ++k) {
    const Leaf& leaf = leaves_[k];
    if (leaf.family == kNoIndex) {
      const unsigned marks = flagged_[k] ? detail::kAllEdges : marks_of(leaf.element.v);
      if (marks == 0) {
        next_.push_back(leaf);
        continue;
      }
      const SplitKind kind = detail::classify_marks(marks);
      if (kind == SplitKind::Regular) {
        split_regular(leaf.element, record);
      } else {
        families_.push_back(Family{leaf.element, 0, kNoPoint});
        close(static_cast<Index>(families_.size() - 1), marks, kind, record);
      }
      continue;
    }
    if (decided_[leaf.family] == 0) divide_family(leaf.family, record);
    if (decided_[leaf.family] == 1) next_.push_back(leaf);
  }
  leaves_.swap(next_);
  closure_leaves_ = static_cast<std::size_t>(
      std::count_if(leaves_.begin(), leaves_.end(), [](const Leaf& leaf) { return leaf.family != kNoIndex; }));
}

// Decides a family at its first leaf: kept (its parent's marks have not changed), re-closed
// from the parent with the new marks, or its parent split 1:8 (upgraded, or all six marked).
void Divider::divide_family(Index f, StepRecord& record) {
  const unsigned marks = upgraded_[f] ? detail::kAllEdges : marks_of(families_[f].parent.v);
  if (marks == families_[f].marks) {
    decided_[f] = 1;
    return;
  }
  decided_[f] = 2;
  retire_centroid(families_[f]);
  const SplitKind kind = detail::classify_marks(marks);
  if (kind == SplitKind::Regular) {
    const Element parent = families_[f].parent;
    split_regular(parent, record);
  } else {
    close(f, marks, kind, record);
  }
}

void Divider::retire_centroid(Family& family) {
  if (family.centroid == kNoPoint) return;
  unused_points_.push_back(family.centroid);
  family.centroid = kNoPoint;
}

// The 1:8 split. Its children are red, one level deeper. When some of its midpoints were there
// before this step (an upgraded family's parent), a neighbour may already have split the
// children's edges: such a child is closed (or split again) at once, so the step ends conforming.
void Divider::split_regular(const Element& element, StepRecord& record) {
  ++record.regular;
  std::array<Index, kNodeCount> ids{};
  std::array<Vec3, 6> midpoints{};
  bool had_midpoints = false;
  for (int j = 0; j < 4; ++j) ids[j] = element.v[j];
  for (int e = 0; e < 6; ++e) {
    ids[4 + e] = edges_.find(element.v[kEdgeVertex[e][0]], element.v[kEdgeVertex[e][1]]);
    midpoints[e] = points_[ids[4 + e]];
    had_midpoints = had_midpoints || ids[4 + e] < step_first_point_;
  }
  ids[kCentroidNode] = kNoPoint;
  const auto& children = detail::regular_children(detail::shortest_diagonal(midpoints));
  const std::size_t first = next_.size();
  for (const LocalTet& child : children) emit(element, ids, child, element.depth + 1, kNoIndex);
  if (!had_midpoints) return;
  // Re-examine the children just emitted: pop them and re-divide those with marks.
  std::array<Element, 8> emitted{};
  for (int c = 0; c < 8; ++c) emitted[c] = next_[first + c].element;
  next_.resize(first);
  for (const Element& child : emitted) {
    const unsigned marks = marks_of(child.v);
    const SplitKind kind = detail::classify_marks(marks);
    if (kind == SplitKind::None) {
      next_.push_back(Leaf{child, kNoIndex});
    } else if (kind == SplitKind::Regular) {
      split_regular(child, record);
    } else {
      families_.push_back(Family{child, 0, kNoPoint});
      close(static_cast<Index>(families_.size() - 1), marks, kind, record);
    }
  }
}

// Replaces family f's children by the closure of its parent for `marks`.
void Divider::close(Index f, unsigned marks, SplitKind kind, StepRecord& record) {
  const Element parent = families_[f].parent;
  std::array<Index, kNodeCount> ids{};
  std::array<Vec3, kNodeCount> pos{};
  for (int j = 0; j < 4; ++j) {
    ids[j] = parent.v[j];
    pos[j] = points_[ids[j]];
  }
  for (int e = 0; e < 6; ++e) {
    ids[4 + e] = (marks >> e) & 1u ? edges_.find(parent.v[kEdgeVertex[e][0]], parent.v[kEdgeVertex[e][1]]) : kNoPoint;
    if (ids[4 + e] != kNoPoint) pos[4 + e] = points_[ids[4 + e]];
  }
  ids[kCentroidNode] = kNoPoint;
  if (kind == SplitKind::Centroidal) {
    points_.push_back(0.25 * ((pos[0] + pos[1]) + (pos[2] + pos[3])));
    ids[kCentroidNode] = static_cast<Index>(points_.size() - 1);
    pos[kCentroidNode] = points_.back();
    families_[f].centroid = ids[kCentroidNode];
    ++record.centroidal;
  } else if (kind == SplitKind::Half) {
    ++record.halves;
  } else {
    ++record.quarters;
  }
  families_[f].marks = marks;
  const detail::LocalTets children = detail::closure_children(marks, kind, ids, pos);
  for (int c = 0; c < children.count; ++c) emit(parent, ids, children.tets[c], parent.depth, f);
}

// Appends one child: its point ids, the input boundary faces its faces lie on (through the
// supports of split_patterns.hpp), and the exact check that rounding did not flatten it.
void Divider::emit(const Element& parent, const std::array<Index, kNodeCount>& ids, const LocalTet& child, int depth,
                   Index family) {
  Leaf leaf;
  Element& e = leaf.element;
  for (int j = 0; j < 4; ++j) e.v[j] = ids[child[j]];
  const Orientation orientation = orient3d(points_[e.v[0]], points_[e.v[1]], points_[e.v[2]], points_[e.v[3]]);
  if (orientation != Orientation::Positive) {
    throw MeshingError(fmt::format(
        "refine: dividing input tet {} (region {}) would make a {} child: the midpoints round onto a near-flat tet",
        parent.origin, parent.region, orientation == Orientation::Zero ? "flat" : "inverted"));
  }
  for (int i = 0; i < 4; ++i) {
    const unsigned support = detail::node_support(child[kTetFaceVertex[i][0]]) |
                             detail::node_support(child[kTetFaceVertex[i][1]]) |
                             detail::node_support(child[kTetFaceVertex[i][2]]);
    e.root[i] = support == 0xfu ? kNoIndex : parent.root[std::countr_zero(~support & 0xfu)];
  }
  e.origin = parent.origin;
  e.region = parent.region;
  e.depth = depth;
  leaf.family = family;
  next_.push_back(leaf);
}

// The output mesh: unused centroids dropped (appended points renumbered in order), and each
// input boundary face written as it was when no step cut it, or else replaced in place by the
// leaf faces that carry it.
TetMesh Divider::finish(const TetMesh& input) const {
  TetMesh out;
  std::vector<Index> renumber;
  if (!unused_points_.empty()) {
    std::vector<bool> unused(points_.size(), false);
    for (Index p : unused_points_) unused[p] = true;
    renumber.assign(points_.size(), kNoPoint);
    out.points.reserve(points_.size() - unused_points_.size());
    for (Index p = 0; p < points_.size(); ++p) {
      if (unused[p]) continue;
      renumber[p] = static_cast<Index>(out.points.size());
      out.points.push_back(points_[p]);
    }
  } else {
    out.points = points_;
  }
  const auto id = [&renumber](Index p) { return renumber.empty() ? p : renumber[p]; };
  out.tets.resize(leaves_.size());
  out.tet_regions.resize(leaves_.size());
  for (std::size_t k = 0; k < leaves_.size(); ++k) {
    const Element& e = leaves_[k].element;
    out.tets[k] = {id(e.v[0]), id(e.v[1]), id(e.v[2]), id(e.v[3])};
    out.tet_regions[k] = e.region;
  }

  // The leaf faces of each input boundary face, compressed by face, in leaf order.
  const std::size_t faces = input.boundary.size();
  std::vector<Index> offsets(faces + 1, 0);
  for (const Leaf& leaf : leaves_)
    for (Index root : leaf.element.root)
      if (root != kNoIndex) ++offsets[root + 1];
  for (std::size_t b = 0; b < faces; ++b) offsets[b + 1] += offsets[b];
  std::vector<TriangleIds> pieces(offsets.back());
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t k = 0; k < leaves_.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const Index root = leaves_[k].element.root[i];
      if (root == kNoIndex) continue;
      TriangleIds face = tet_face(out.tets[k], i);
      if (boundary_flipped_[root]) std::swap(face[1], face[2]);
      pieces[fill[root]++] = face;
    }
  out.boundary.reserve(offsets.back() + faces);
  out.boundary_tags.reserve(offsets.back() + faces);
  for (std::size_t b = 0; b < faces; ++b) {
    const Tag tag = b < input.boundary_tags.size() ? input.boundary_tags[b] : 1;
    if (offsets[b + 1] - offsets[b] <= 1) {
      out.boundary.push_back(input.boundary[b]);
      out.boundary_tags.push_back(tag);
      continue;
    }
    for (Index k = offsets[b]; k < offsets[b + 1]; ++k) {
      out.boundary.push_back(pieces[k]);
      out.boundary_tags.push_back(tag);
    }
  }
  out.region_names = input.region_names;
  out.boundary_names = input.boundary_names;
  return out;
}

}  // namespace

TetMesh divide(const TetMesh& mesh, const TargetDepth& target_depth, const DivideOptions& options,
               DivideReport& report) {
  require_option(options.max_depth >= 0 && options.max_depth <= 10, "refine", "max_depth", options.max_depth,
                 "[0, 10]");
  report = DivideReport{};
  report.tets_before = mesh.tets.size();
  report.points_before = mesh.points.size();
  report.boundary_before = mesh.boundary.size();
  Divider divider(mesh);
  for (int step = 0;; ++step) {
    if (step == kMaxSteps) throw InternalError("refine: divide() did not converge (target_depth not pure?)");
    StepRecord record;
    if (!divider.step(target_depth, options.max_depth, record)) break;
    report.steps.push_back(record);
  }
  TetMesh out = divider.finish(mesh);
  report.tets_after = out.tets.size();
  report.points_after = out.points.size();
  report.boundary_after = out.boundary.size();
  return out;
}

}  // namespace tetfront::refine
