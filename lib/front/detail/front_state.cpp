#include "front/detail/front_state.hpp"

#include <algorithm>
#include <cmath>
#include <climits>
#include <functional>
#include <numeric>

#include <fmt/format.h>

#include "core/assert.hpp"
#include "front/detail/morton.hpp"
#include "mesh/adjacency.hpp"

namespace tetfront::front_detail {

namespace {

// The caller's ids in the front's order: the surface points, then the interior nodes, each
// group sorted by Morton key (ties by id), so that nodes close in space are close in memory.
std::vector<Index> morton_order(const std::vector<Vec3>& surface, const std::vector<Vec3>& interior) {
  Box3 box;
  for (const Vec3& p : surface) box.add(p);
  for (const Vec3& p : interior) box.add(p);
  if (box.empty()) box.add(Vec3{});
  const MortonKeys morton(box);
  std::vector<std::pair<std::uint64_t, Index>> keyed;
  keyed.reserve(surface.size() + interior.size());
  std::vector<Index> order;
  order.reserve(surface.size() + interior.size());
  const auto append_sorted = [&](const std::vector<Vec3>& group, Index first) {
    keyed.clear();
    for (Index i = 0; i < group.size(); ++i) keyed.push_back({morton.key(group[i]), first + i});
    std::sort(keyed.begin(), keyed.end());
    for (const auto& [key, id] : keyed) order.push_back(id);
  };
  append_sorted(surface, 0);
  append_sorted(interior, static_cast<Index>(surface.size()));
  return order;
}

std::vector<Vec3> gather_points(const std::vector<Vec3>& surface, const std::vector<Vec3>& interior,
                                const std::vector<Index>& order) {
  std::vector<Vec3> all;
  all.reserve(order.size());
  for (Index id : order) all.push_back(id < surface.size() ? surface[id] : interior[id - surface.size()]);
  return all;
}

bool same_cycle(const TriangleIds& x, const TriangleIds& y) {
  for (int r = 0; r < 3; ++r)
    if (x[0] == y[r] && x[1] == y[(r + 1) % 3] && x[2] == y[(r + 2) % 3]) return true;
  return false;
}

}  // namespace

Box3 grid_box(const std::vector<Vec3>& points) {
  Box3 box;
  for (const Vec3& p : points) box.add(p);
  if (box.empty()) box.add(Vec3{});
  return box;
}

GridLayout make_grid(const std::vector<Vec3>& points) {
  const Box3 box = grid_box(points);
  const Vec3 extent = box.hi - box.lo;
  const double diagonal = std::max(norm(extent), 1e-300);
  // Flat or thin boxes: measure the volume with every side at least 1% of the diagonal.
  double volume = 1.0;
  for (int a = 0; a < 3; ++a) volume *= std::max(extent[a], 0.01 * diagonal);
  const double per_node = volume / static_cast<double>(std::max<std::size_t>(points.size(), 1));
  const double cell = 1.3 * std::cbrt(per_node);
  return fit_grid(box, cell, std::max<std::size_t>(points.size(), 64));
}

FrontState::FrontState(const SurfaceMesh& surface, const std::vector<Vec3>& interior,
                       const SpacingFn& spacing_fn, const FrontOptions& opts)
    : spacing(spacing_fn),
      options(opts),
      external_id_(morton_order(surface.points, interior)),
      points(gather_points(surface.points, interior, external_id_)),
      grid(make_grid(points)),
      point_grid(points, grid),
      face_grid(grid) {
  surface_points_ = static_cast<Index>(surface.points.size());
  interior_end_ = static_cast<Index>(points.size());
  std::vector<Index> internal_id(points.size());
  for (Index i = 0; i < points.size(); ++i) internal_id[external_id_[i]] = i;
  node_front_faces.assign(points.size(), 0);
  node_tets.assign(points.size(), 0);

  // Labels: one per edge-connected component of the input facets, numbered by lowest facet.
  const std::size_t n = surface.triangles.size();
  std::vector<Index> facet_label(n);
  std::iota(facet_label.begin(), facet_label.end(), Index{0});
  const auto root = [&](Index t) {
    while (facet_label[t] != t) t = facet_label[t] = facet_label[facet_label[t]];
    return t;
  };
  const EdgeTriangles edges = build_edge_triangles(surface);
  for (std::size_t k = 0; k < edges.edge_count(); ++k)
    for (Index j = edges.offsets[k] + 1; j < edges.offsets[k + 1]; ++j) {
      const Index a = root(edges.triangles[edges.offsets[k]]), b = root(edges.triangles[j]);
      if (a != b) facet_label[std::max(a, b)] = std::min(a, b);
    }
  std::vector<Index> label_of_root(n, kNoIndex);
  init_blocks();
  faces_.reserve(2 * n + 1024);
  // ~5.9 tets per node (measured: 5.8 on the corpus sphere and icospheres).
  tets.reserve(6 * points.size() + 64);
  tet_label.reserve(tets.capacity());
  std::vector<Index> label_of_facet(n);
  for (Index t = 0; t < n; ++t) {
    const Index r = root(t);
    if (label_of_root[r] == kNoIndex) {
      label_of_root[r] = static_cast<Index>(label_parent.size());
      label_parent.push_back(label_of_root[r]);
      label_min_facet.push_back(t);  // t ascending: the first facet met is the lowest
    }
    label_of_facet[t] = label_of_root[r];
  }
  // The input facets enter the front in Morton order of their centroids: the faces they give
  // rise to inherit that order generation after generation, so consecutive steps work in the
  // same region (an input's own facet order may jump all over its surface).
  const MortonKeys morton(grid_box(points));
  std::vector<std::pair<std::uint64_t, Index>> order(n);
  for (Index t = 0; t < n; ++t) {
    const TriangleIds& f = surface.triangles[t];
    order[t] = {morton.key((surface.points[f[0]] + surface.points[f[1]] + surface.points[f[2]]) / 3.0), t};
  }
  std::sort(order.begin(), order.end());
  for (const auto& [key, t] : order) {
    const TriangleIds& f = surface.triangles[t];
    add_face({internal_id[f[0]], internal_id[f[1]], internal_id[f[2]]}, label_of_facet[t]);
  }
}

Index FrontState::add_steiner_point(const Vec3& p) {
  const Index id = static_cast<Index>(points.size());
  points.push_back(p);
  node_front_faces.push_back(0);
  node_tets.push_back(0);
  point_grid.add_point(id);
  return id;
}

void FrontState::drop_last_steiner_point() {
  points.pop_back();
  node_front_faces.pop_back();
  node_tets.pop_back();
  point_grid.remove_last_added();
}

void FrontState::face_box(Index face, Vec3& lo, Vec3& hi) const {
  const Vec3& a = points[faces_[face].v[0]];
  const Vec3& b = points[faces_[face].v[1]];
  const Vec3& c = points[faces_[face].v[2]];
  lo = {std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})};
  hi = {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})};
}

double FrontState::face_area(Index face) const {
  const auto c = corners(face);
  return 0.5 * norm(cross(c[1] - c[0], c[2] - c[0]));
}

double FrontState::face_mean_edge(Index face) const {
  const auto c = corners(face);
  return (distance(c[0], c[1]) + distance(c[1], c[2]) + distance(c[2], c[0])) / 3.0;
}

Index FrontState::add_face(const TriangleIds& v, Index label) {
  FrontFace f;
  f.v = v;
  f.label = label;
  f.serial = next_serial_++;
  f.alive = 1;
  Index id;
  if (!free_faces_.empty()) {
    id = free_faces_.back();
    free_faces_.pop_back();
    faces_[id] = f;
  } else {
    id = static_cast<Index>(faces_.size());
    faces_.push_back(f);
    face_visit_.push_back(0);
  }
  table.insert(sorted_triple(v[0], v[1], v[2]), id);
  Vec3 lo, hi;
  face_box(id, lo, hi);
  face_grid.insert(id, v, lo, hi);
  for (Index n : v) ++node_front_faces[n];
  ++live_faces_;
  queue(id);
  return id;
}

void FrontState::remove_face(Index face) {
  FrontFace& f = faces_[face];
  f.alive = 0;
  table.erase(sorted_triple(f.v[0], f.v[1], f.v[2]));
  Vec3 lo, hi;
  face_box(face, lo, hi);
  face_grid.erase(face, lo, hi);
  for (Index n : f.v) --node_front_faces[n];
  --live_faces_;
  pending_free_.push_back(face);
}

void FrontState::defer(Index face) {
  TETFRONT_DEBUG_ASSERT("front", faces_[face].alive && faces_[face].state == FaceState::Queued, fmt::format("face {}", face));
  ++faces_[face].deferrals;
  queue(face);
}

void FrontState::park(Index face) {
  TETFRONT_DEBUG_ASSERT("front", faces_[face].alive && faces_[face].state == FaceState::Queued, fmt::format("face {}", face));
  faces_[face].state = FaceState::Parked;
  parked_.push_back(face);
  ++counters.parked;
}

void FrontState::give_back(Index face) {
  TETFRONT_DEBUG_ASSERT("front", faces_[face].alive, fmt::format("face {}", face));
  faces_[face].state = FaceState::Queued;
  faces_[face].deferrals = 0;
  queue(face);
}

void FrontState::abandon(Index face) {
  TETFRONT_DEBUG_ASSERT("front", faces_[face].alive, fmt::format("face {}", face));
  faces_[face].state = FaceState::Abandoned;
}

std::vector<Index> FrontState::live_parked() {
  std::vector<Index> live;
  for (Index f : parked_)
    if (is_parked(f)) live.push_back(f);
  // Oldest face first (face slots are reused, so ids do not tell age; serials do).
  std::sort(live.begin(), live.end(), [this](Index a, Index b) { return faces_[a].serial < faces_[b].serial; });
  live.erase(std::unique(live.begin(), live.end()), live.end());
  parked_ = live;  // drop the dead entries for good
  return live;
}

void FrontState::check_invariants() const {
  std::vector<Index> per_node(points.size(), 0);
  std::size_t live = 0;
  std::vector<std::uint8_t> in_parked(faces_.size(), 0), in_queue(faces_.size(), 0);
  for (Index f : parked_) in_parked[f] = 1;
  const auto mark_queued = [&](const std::vector<HeapEntry>& heap) {
    for (const HeapEntry& e : heap)
      if (faces_[e.face].serial == e.serial && faces_[e.face].deferrals == e.deferrals) in_queue[e.face] = 1;
  };
  mark_queued(heap_);
  for (const BlockQueue& b : blocks_) mark_queued(b.heap);
  for (Index f = 0; f < faces_.size(); ++f) {
    const FrontFace& face = faces_[f];
    if (!face.alive) continue;
    ++live;
    for (Index n : face.v) ++per_node[n];
    TETFRONT_ASSERT("front", table.find(sorted_triple(face.v[0], face.v[1], face.v[2])) == f,
                    fmt::format("live face {} not in the face table", f));
    if (face.state == FaceState::Parked)
      TETFRONT_ASSERT("front", in_parked[f], fmt::format("parked face {} not in the parked list", f));
    if (face.state == FaceState::Queued)
      TETFRONT_ASSERT("front", in_queue[f],
                      fmt::format("face {} (serial {}, {} deferrals) is neither queued, parked nor abandoned", f,
                                  face.serial, face.deferrals));
  }
  TETFRONT_ASSERT("front", live == live_faces_, fmt::format("{} live faces counted, {} recorded", live, live_faces_));
  for (Index n = 0; n < points.size(); ++n)
    TETFRONT_ASSERT("front", per_node[n] == node_front_faces[n],
                    fmt::format("node {}: {} live faces, {} recorded", n, per_node[n], node_front_faces[n]));
}

void FrontState::init_blocks() {
  for (int a = 0; a < 3; ++a) block_counts_[a] = static_cast<int>(((grid.dims[a] - 1) >> kBlockShift) + 1);
  const std::size_t n = static_cast<std::size_t>(block_counts_[0]) * block_counts_[1] * block_counts_[2];
  blocks_.resize(n);
  block_waiting_.assign(n, 0);
  block_key_.resize(n);
  Box3 box;
  box.add(Vec3{0, 0, 0});
  box.add(Vec3{double(block_counts_[0]), double(block_counts_[1]), double(block_counts_[2])});
  const MortonKeys morton(box);
  for (int k = 0; k < block_counts_[2]; ++k)
    for (int j = 0; j < block_counts_[1]; ++j)
      for (int i = 0; i < block_counts_[0]; ++i)
        block_key_[(static_cast<std::size_t>(k) * block_counts_[1] + j) * block_counts_[0] + i] =
            morton.key({i + 0.5, j + 0.5, k + 0.5});
}

std::int32_t FrontState::size_class_of(Index face) const {
  const double area = face_area(face);
  return area > 0.0 ? static_cast<std::int32_t>(std::floor(std::log2(area))) : INT32_MIN;
}

std::size_t FrontState::block_of(Index face) const {
  const auto c = corners(face);
  const Vec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
  std::size_t b = 0;
  for (int a = 2; a >= 0; --a)
    b = b * static_cast<std::size_t>(block_counts_[a]) +
        static_cast<std::size_t>(grid.coordinate(centroid[a], a) >> kBlockShift);
  return b;
}

void FrontState::queue(Index face) {
  const FrontFace& f = faces_[face];
  const bool fresh = f.deferrals == 0 && f.serial + 1 == next_serial_;
  if (fresh) {
    const std::size_t b = block_of(face);
    std::vector<HeapEntry>& heap = blocks_[b].heap;
    heap.push_back(HeapEntry{0, size_class_of(face), f.serial, face});
    std::push_heap(heap.begin(), heap.end());
    if (b != current_block_ && !block_waiting_[b]) {
      block_waiting_[b] = 1;
      waiting_blocks_.push_back({block_key_[b], b});
      std::push_heap(waiting_blocks_.begin(), waiting_blocks_.end(), std::greater<>{});
    }
    return;
  }
  heap_.push_back(HeapEntry{f.deferrals, size_class_of(face), f.serial, face});
  std::push_heap(heap_.begin(), heap_.end());
}

bool FrontState::pop(Index& face) {
  free_faces_.insert(free_faces_.end(), pending_free_.begin(), pending_free_.end());
  pending_free_.clear();
  for (;;) {
    std::uint32_t serial = 0, deferrals = 0;
    BlockQueue* block = current_block_ < blocks_.size() ? &blocks_[current_block_] : nullptr;
    const bool block_has = block != nullptr && !block->heap.empty();
    // Faces given back by closure (not deferred) go first; deferred ones after every fresh one.
    if (!heap_.empty() && (heap_.front().deferrals == 0 || (!block_has && waiting_blocks_.empty()))) {
      std::pop_heap(heap_.begin(), heap_.end());
      const HeapEntry e = heap_.back();
      heap_.pop_back();
      face = e.face;
      serial = e.serial;
      deferrals = e.deferrals;
    } else if (block_has) {
      std::pop_heap(block->heap.begin(), block->heap.end());
      face = block->heap.back().face;
      serial = block->heap.back().serial;
      block->heap.pop_back();
      // Worked through: give the memory back (a block is seldom visited again).
      if (block->heap.empty()) std::vector<HeapEntry>().swap(block->heap);
    } else if (!waiting_blocks_.empty()) {
      std::pop_heap(waiting_blocks_.begin(), waiting_blocks_.end(), std::greater<>{});
      current_block_ = waiting_blocks_.back().second;
      waiting_blocks_.pop_back();
      block_waiting_[current_block_] = 0;
      continue;
    } else {
      return false;
    }
    const FrontFace& f = faces_[face];
    if (f.alive && f.state == FaceState::Queued && f.serial == serial && f.deferrals == deferrals) return true;
  }
}

void FrontState::insert_tet(const TetIds& tet, Index label) {
  tets.push_back(tet);
  tet_label.push_back(label);
  for (Index n : tet) ++node_tets[n];
  for (int i = 0; i < 4; ++i) {
    const TriangleIds out = tet_face(tet, i);  // normal out of the new tet
    const Index existing = find_face(out[0], out[1], out[2]);
    if (existing != kNoIndex) {
      // The front face bounds the region the tet now fills: it has the tet on its negative
      // side, i.e. the same orientation as `out`. Closed: both vanish.
      unite_labels(label, faces_[existing].label);
      remove_face(existing);
    } else {
      add_face({out[0], out[2], out[1]}, label);
    }
  }
}

void FrontState::remove_tet(Index t) {
  const TetIds tet = tets[t];
  const Index label = tet_label[t];
  tets[t][0] = kNoIndex;
  for (Index n : tet) --node_tets[n];
  for (int i = 0; i < 4; ++i) {
    const TriangleIds out = tet_face(tet, i);
    const Index existing = find_face(out[0], out[1], out[2]);
    if (existing != kNoIndex && !same_cycle(faces_[existing].v, out)) {
      remove_face(existing);  // it faced the tet: the region is now one
    } else if (existing == kNoIndex) {
      add_face(out, label);  // the neighbour (or the outside) now bounds the unmeshed region
    }
  }
}

std::size_t FrontState::queue_bytes() const {
  std::size_t bytes = blocks_.capacity() * sizeof(BlockQueue) + block_key_.capacity() * sizeof(std::uint64_t) +
                      waiting_blocks_.capacity() * sizeof(waiting_blocks_[0]) + block_waiting_.capacity() +
                      heap_.capacity() * sizeof(HeapEntry);
  for (const BlockQueue& b : blocks_) bytes += b.heap.capacity() * sizeof(HeapEntry);
  return bytes;
}

Index FrontState::find_label(Index label) {
  while (label_parent[label] != label) label = label_parent[label] = label_parent[label_parent[label]];
  return label;
}

void FrontState::unite_labels(Index a, Index b) {
  a = find_label(a);
  b = find_label(b);
  if (a == b) return;
  // Keep the root with the lowest facet, so roots are deterministic.
  if (label_min_facet[b] < label_min_facet[a]) std::swap(a, b);
  label_parent[b] = a;
}

std::size_t FrontState::memory_bytes() const {
  return points.capacity() * sizeof(Vec3) + (node_front_faces.capacity() + node_tets.capacity()) * sizeof(Index) +
         faces_.capacity() * sizeof(FrontFace) + face_visit_.capacity() * sizeof(std::uint32_t) +
         tets.capacity() * sizeof(TetIds) + tet_label.capacity() * sizeof(Index) +
         queue_bytes() + (parked_.capacity() + free_faces_.capacity() + pending_free_.capacity()) * sizeof(Index) + point_grid.memory_bytes() +
         face_grid.memory_bytes() + table.memory_bytes();
}

}  // namespace tetfront::front_detail
