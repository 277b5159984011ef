// FrontState: everything one run of the front owns, in one object passed by reference (no
// globals), so that a later MPI/threaded version can run one per subdomain.
//
//   points        all nodes: the surface points, then the interior nodes, then Steiner points;
//                 within the first two groups in Morton order (external_id() gives the
//                 caller's id), so that the nodes one step touches are close in memory
//   faces         the faces on the front, and free slots: a removed face's slot is reused by a
//                 later face (so the array holds about the peak front, not every face ever
//                 made: ~40 bytes per tet less). Each face carries its creation serial, which
//                 orders faces deterministically (older first, as ids did before slots were
//                 reused) and tells stale heap entries from the slot's current face. A slot
//                 freed by remove_face is reused only after the next pop(), so that the face
//                 ids a caller holds between two steps (closure's pockets, the fan of a Steiner
//                 point) never change meaning under it. A face (v0, v1, v2) is oriented so the
//                 tet still to build lies on its NEGATIVE side: orient3d(v0, v1, v2, P) ==
//                 Negative (the input facets as given, normals out)
//   tets          positively oriented; a tet dug out by closure gets v[0] = kNoIndex
//   bodies        union-find over "labels" (one per connected component of input facets):
//                 a face carries its label, a tet inherits it, and a tet face closing a front
//                 face unites the two labels, so at the end a root is one connected body
//
// The update rules (paper section 4): inserting a tet toggles its four faces on the front:
// a tet face already on the front (same vertices, orientation out of the new tet) is removed,
// otherwise its reverse is added. Removing a tet (closure) is the exact inverse.
// Cost: O(1) expected per face toggle (hash table + grid cells of the face's box).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "front/detail/face_grid.hpp"
#include "front/detail/face_table.hpp"
#include "front/detail/node_grid.hpp"
#include "front/front.hpp"

namespace tetfront::front_detail {

// Where a live face stands: waiting in the queue (or being advanced), handed to closure, or
// given up by closure (reported in an UnclosedRegion).
enum class FaceState : std::uint8_t { Queued = 0, Parked = 1, Abandoned = 2 };

struct FrontFace {
  TriangleIds v{};
  Index label = 0;              // body label (union-find element)
  std::uint32_t serial = 0;     // creation order of the faces, 0 first
  std::uint16_t deferrals = 0;  // times it was re-queued
  std::uint8_t alive = 0;       // on the front now
  FaceState state = FaceState::Queued;
};

// Queue order (see FrontState's queue): every fresh face before any deferred one; fresh faces
// block by block (8 x 8 x 8 grid cells, blocks in Morton order), and within a block by size
// class (area in octaves: smaller first), then serial (older first). Deferred faces: fewer
// deferrals first, then size class, then serial. Within a size class the front so advances
// layer by layer instead of pushing a tentacle of slightly smaller faces into the interior
// (which jams an advancing front); blocks keep consecutive steps in the same part of memory
// (docs/front.md).
struct HeapEntry {
  std::uint32_t deferrals;
  std::int32_t size_class;
  std::uint32_t serial;
  Index face;
  // std heaps are max-heaps: "less" means "later".
  friend bool operator<(const HeapEntry& a, const HeapEntry& b) {
    if (a.deferrals != b.deferrals) return a.deferrals > b.deferrals;
    if (a.size_class != b.size_class) return a.size_class > b.size_class;
    return a.serial > b.serial;
  }
};

// Figures for the stage report.
struct FrontCounters {
  std::size_t faces_tried = 0;
  std::size_t candidates_examined = 0;  // candidates given the exact validity checks
  std::size_t rejected_wrong_side = 0;
  std::size_t rejected_node_inside = 0;
  std::size_t rejected_intersection = 0;
  std::size_t rejected_quality = 0;      // deferrals because the best gamma was poor
  std::size_t deferrals = 0;
  std::size_t parked = 0;                // faces handed to closure
  std::size_t regenerations = 0;
  std::size_t regeneration_tets_removed = 0;
  std::size_t largest_regeneration = 0;  // tets removed by the largest dig
  std::size_t steiner_points = 0;
  std::size_t steiner_fan_tets = 0;
  // Cavities whose fan failed the exact checks, left open to the ordinary front: star-shaped
  // (fill_star_cavity) and grown (fill_grown_cavity) ones.
  std::size_t star_fans_rejected = 0;
  std::size_t grown_fans_rejected = 0;
  // The ordinary front stopped at its work budget (FrontOptions::front_work_factor): closure
  // is not tried and every face left is returned Unclosed.
  bool front_out_of_work = false;
};

class FrontState {
 public:
  FrontState(const SurfaceMesh& surface, const std::vector<Vec3>& interior,
             const SpacingFn& spacing, const FrontOptions& options);

  // --- nodes
  // The front numbers the nodes its own way (Morton order within the surface points and
  // within the interior nodes, Steiner points appended); this is the caller's id of a node:
  // surface point i is i, interior node j is surface_point_count() + j, a Steiner point keeps
  // its own id.
  Index external_id(Index node) const { return node < external_id_.size() ? external_id_[node] : node; }
  Index surface_point_count() const { return surface_points_; }
  Index interior_end() const { return interior_end_; }
  bool on_front(Index node) const { return node_front_faces[node] > 0; }
  bool unused(Index node) const { return node_tets[node] == 0; }
  // P may be a fourth vertex: on the front, or an interior node not yet in a tet.
  bool is_candidate(Index node) const { return on_front(node) || (unused(node) && node >= surface_points_); }
  Index add_steiner_point(const Vec3& p);
  // Takes back the last Steiner point added, which must be in no tet and on no face (a trial
  // position that failed), so that failed trials cost no query time later.
  void drop_last_steiner_point();

  // --- faces
  // A face's state changes only through the methods below, which keep these invariants
  // (check_invariants() tests them all): a live face is Queued, Parked or Abandoned; a Queued
  // face has a heap entry matching its serial and deferrals (so pop() returns it); a Parked
  // one is in the parked list; live_faces() counts the live faces, and each node's
  // node_front_faces its live faces.
  const FrontFace& face(Index f) const { return faces_[f]; }
  std::size_t face_slots() const { return faces_.size(); }
  std::size_t live_faces() const { return live_faces_; }
  bool is_parked(Index f) const { return faces_[f].alive && faces_[f].state == FaceState::Parked; }
  std::array<Vec3, 3> corners(Index face) const {
    const TriangleIds& f = faces_[face].v;
    return {points[f[0]], points[f[1]], points[f[2]]};
  }
  Index find_face(Index a, Index b, Index c) const { return table.find(sorted_triple(a, b, c)); }
  Index add_face(const TriangleIds& v, Index label);  // also queues it; may reuse a free slot
  void remove_face(Index face);
  bool pop(Index& face);   // next live queued face; false when the queue is empty
  // The face just popped goes back in the queue behind the fresh faces, one deferral more.
  void defer(Index face);
  // The face just popped found no fourth point after all its deferrals: handed to closure.
  void park(Index face);
  // A parked face (or a live face a cavity left open) back in the queue, deferrals forgotten.
  void give_back(Index face);
  // Closure gave up on a parked face: it stays on the front, reported unclosed.
  void abandon(Index face);
  // The live parked faces, oldest (lowest serial) first; drops the dead entries of the list.
  std::vector<Index> live_parked();
  // Throws InternalError (core/assert.hpp) naming the first broken invariant of the face
  // state. O(faces + queue); called at the paranoid level after the front and closure.
  void check_invariants() const;
  double face_area(Index face) const;
  double face_mean_edge(Index face) const;

  // --- tets
  // Inserts the positively oriented tet and toggles its faces (the four rules).
  void insert_tet(const TetIds& tet, Index label);
  void remove_tet(Index tet);
  bool tet_alive(Index tet) const { return tets[tet][0] != kNoIndex; }

  // --- bodies
  Index find_label(Index label);
  void unite_labels(Index a, Index b);

  // Visit stamps, to de-duplicate faces met in several grid cells during one query.
  std::uint32_t next_visit() {
    if (++visit_epoch_ == 0) {
      std::fill(face_visit_.begin(), face_visit_.end(), 0u);
      visit_epoch_ = 1;
    }
    return visit_epoch_;
  }
  bool first_visit(Index face, std::uint32_t stamp) {
    if (face_visit_[face] == stamp) return false;
    face_visit_[face] = stamp;
    return true;
  }

  std::size_t memory_bytes() const;

  const SpacingFn& spacing;
  const FrontOptions& options;

 private:
  std::vector<Index> external_id_;  // declared before `points`, which is built from it

 public:
  std::vector<Vec3> points;
  std::vector<Index> node_front_faces;  // live front faces per node
  std::vector<Index> node_tets;         // live tets per node
  std::vector<TetIds> tets;
  std::vector<Index> tet_label;
  std::vector<Index> label_parent;      // union-find
  std::vector<Index> label_min_facet;   // lowest input facet id of each label's component
  FrontCounters counters;
  GridLayout grid;
  NodeGrid point_grid;
  FaceGrid face_grid;
  FaceTable table;

 private:
  void face_box(Index face, Vec3& lo, Vec3& hi) const;
  void queue(Index face);  // (re)pushes with its current deferral count

  std::vector<FrontFace> faces_;
  std::vector<Index> parked_;  // faces handed to closure (may hold dead or given-back ones)
  std::size_t live_faces_ = 0;

  Index surface_points_ = 0;
  Index interior_end_ = 0;
  // The queue. Fresh faces (never deferred) wait in small heaps, one per block of 8 x 8 x 8
  // grid cells (the block of the face's centroid); the front works through one block until
  // its heap is empty, then moves to the waiting block with the smallest Morton key. Faces
  // given back by closure (deferrals 0, not fresh) go first, deferred ones after every fresh
  // one, both from heap_.
  struct BlockQueue {
    std::vector<HeapEntry> heap;  // deferrals 0: by size class, then serial
  };
  static constexpr int kBlockShift = 3;  // blocks of 2^3 cells per axis
  void init_blocks();
  std::size_t block_of(Index face) const;
  std::int32_t size_class_of(Index face) const;  // floor(log2(area))
  std::size_t queue_bytes() const;
  std::array<int, 3> block_counts_{1, 1, 1};
  std::vector<BlockQueue> blocks_;
  std::vector<std::uint64_t> block_key_;  // Morton key of each block's coordinates
  // Blocks with waiting faces, by (Morton key, block): a min-heap; a block is in it at most once.
  std::vector<std::pair<std::uint64_t, std::size_t>> waiting_blocks_;
  std::vector<std::uint8_t> block_waiting_;
  std::size_t current_block_ = SIZE_MAX;  // the block being worked through (not in the heap)
  std::vector<HeapEntry> heap_;
  std::vector<Index> free_faces_;     // slots add_face may reuse
  std::vector<Index> pending_free_;   // slots freed since the last pop()
  std::uint32_t next_serial_ = 0;
  std::vector<std::uint32_t> face_visit_;
  std::uint32_t visit_epoch_ = 0;
};

// The bounding box and reference cell size for the grids: the box of all points, and a cell
// side of about 1.3 x the mean spacing between nodes ((box volume / nodes)^(1/3)).
GridLayout make_grid(const std::vector<Vec3>& points);
Box3 grid_box(const std::vector<Vec3>& points);  // the box of the points (a point when empty)

}  // namespace tetfront::front_detail
