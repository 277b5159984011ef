// lib/refine/divide.hpp  (the API the pipeline will call; keep these names and meanings)
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <vector>
#include "mesh/tet_mesh.hpp"

namespace tetfront::refine {

// One tet of the mesh being divided, as the flagging rule sees it.
struct LeafView {
  std::array<Vec3, 4> corners;
  Tag region = 1;
  Index origin = 0;   // the id of the input tet it descends from (TetMesh::tets index)
  int depth = 0;      // regular (1:8) divisions between the input tet and this one
  bool closure = false;  // a closure (1:2, 1:4, centroidal) child
};

// The depth a leaf should reach (0: leave it). Called repeatedly; must be a pure function.
using TargetDepth = std::function<int(const LeafView&)>;

struct DivideOptions {
  int max_depth = 6;   // hard cap on regular divisions, whatever target_depth says. Range [0, 10].
};

// What one division step did (one step = one pass of 1:8 splits plus its closure).
struct StepRecord {
  std::size_t flagged = 0;         // leaves below their target depth at the start of the step
  std::size_t regular = 0;         // 1:8 splits (flagged leaves, upgraded closure parents, 6-mark elements)
  std::size_t upgraded = 0;        // closure families replaced by their parent's 1:8 split
  std::size_t halves = 0;          // 1:2 closures
  std::size_t quarters = 0;        // 1:4 closures
  std::size_t centroidal = 0;      // centroidal closures
  std::size_t tets_after = 0;
};

struct DivideReport {
  std::size_t tets_before = 0, tets_after = 0;
  std::size_t points_before = 0, points_after = 0;
  std::size_t boundary_before = 0, boundary_after = 0;
  std::vector<StepRecord> steps;
};

// Divides every tet until target_depth(leaf) <= leaf.depth everywhere (or max_depth), keeping
// the mesh conforming by closure. Input: a valid mesh (positive tets, conforming, boundary
// listed). Output: valid, same boundary surface (faces subdivided, tags kept), volume
// conserved, input points first with their ids unchanged, tets that no step touched
// unchanged (same vertex ids, same order relative to one another), deterministic.
// Throws MeshingError (core/error.hpp) naming the tet if a child would not be positive.
// Closure leaves are never divided themselves: a family is re-divided from its parent (re-closed
// with the parent's new marks, or split 1:8 when one of its leaves is flagged or a neighbour
// splits an edge the closure made); the children of such a 1:8 split whose edges a finer
// neighbour has already split are closed in the same step, so every step ends conforming.
TetMesh divide(const TetMesh& mesh, const TargetDepth& target_depth, const DivideOptions& options,
               DivideReport& report);

}  // namespace tetfront::refine
