// Check 8 of the validator: pairs of tets that overlap in volume without sharing a face.
#pragma once

#include <cstdint>
#include <functional>

#include "mesh/tet_mesh.hpp"

namespace tetfront::detail {

// Calls on_overlap(t, u) for every pair t < u of tets whose open interiors intersect and that
// do not share a face; returns the number of pairs given to the exact test. Pairs are found by
// bucketing bounding boxes in a uniform grid whose cell is the median tet extent, each pair
// tested once (in the cell that holds the low corner of the boxes' intersection). Every tet
// must have a positive volume (check 2 first; flat tets are skipped).
std::size_t find_overlapping_tets(const TetMesh& mesh,
                                  const std::function<void(Index, Index)>& on_overlap);

}  // namespace tetfront::detail
