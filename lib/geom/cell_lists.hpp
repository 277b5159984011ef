// The buckets of the uniform grid (see grid_layout.hpp for the module).
//
// CellLists: items known up front, listed per cell in compressed form: two flat arrays (offsets
// per cell, item ids), built by a counting sort in two passes over the items, so each cell
// lists its items in increasing id whatever the build order. 4 bytes per cell + 4 per entry.
//
// LinkedCellLists: items 0, 1, 2, ... added one at a time, each to one cell (points as they are
// made): a head per cell and a next per item, 4 bytes each, no other allocation. A cell is
// visited newest first.
//
// ChunkedCellLists: entries inserted and erased one by one (a front's faces). Each cell is a
// list of chunks of kChunk entries from one pool with a free list (all chunks full but the
// cell's first); a chunk goes back to the pool when it empties. So the lists hold the live
// entries only, 4 bytes per cell plus about sizeof(Entry) + 8 / kChunk per live entry, however
// many entries pass through a cell (per-cell vectors would keep every cell's peak occupancy),
// and no allocation happens once the pool has grown. A cell is visited newest chunk first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geom/grid_layout.hpp"

namespace tetfront {

class CellLists {
 public:
  CellLists() : start_(2, 0) {}
  // `cells_of(item, emit)` calls emit(cell) for each cell the item is listed in (once each).
  template <class CellsOf>
  CellLists(std::size_t cell_count, std::size_t item_count, CellsOf&& cells_of) : start_(cell_count + 1, 0) {
    for (std::size_t i = 0; i < item_count; ++i) cells_of(i, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 0; c < cell_count; ++c) start_[c + 1] += start_[c];
    items_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < item_count; ++i)
      cells_of(i, [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(i); });
  }

  std::size_t cell_count() const { return start_.size() - 1; }
  std::size_t entry_count() const { return items_.size(); }
  // The items of cell c, in increasing id.
  std::span<const std::uint32_t> items(std::size_t c) const {
    return {items_.data() + start_[c], items_.data() + start_[c + 1]};
  }
  std::size_t memory_bytes() const { return (start_.capacity() + items_.capacity()) * sizeof(std::uint32_t); }

 private:
  std::vector<std::uint32_t> start_;  // cell_count + 1 offsets into items_
  std::vector<std::uint32_t> items_;
};

// Each point in the cell that holds it.
inline CellLists bucket_points(const GridLayout& layout, const std::vector<Vec3>& points) {
  return CellLists(layout.cell_count(), points.size(), [&](std::size_t i, auto&& emit) { emit(layout.cell_of(points[i])); });
}

// Each box in every cell it meets.
inline CellLists bucket_boxes(const GridLayout& layout, const std::vector<Box3>& boxes) {
  return CellLists(layout.cell_count(), boxes.size(),
                   [&](std::size_t i, auto&& emit) { layout.for_each_cell(boxes[i].lo, boxes[i].hi, emit); });
}

class LinkedCellLists {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  LinkedCellLists() = default;
  explicit LinkedCellLists(std::size_t cell_count) : head_(cell_count, kNone) {}

  std::size_t size() const { return next_.size(); }
  // Adds item size() to cell c; returns its id.
  std::uint32_t push(std::size_t cell) {
    const auto id = static_cast<std::uint32_t>(next_.size());
    next_.push_back(head_[cell]);
    head_[cell] = id;
    return id;
  }
  // Calls f(item) for every item of the cell.
  template <class F>
  void for_each(std::size_t cell, F&& f) const {
    for (std::uint32_t i = head_[cell]; i != kNone; i = next_[i]) f(i);
  }
  // The first item of the cell (in the order of for_each) for which pred(item) holds, or kNone.
  template <class Pred>
  std::uint32_t find(std::size_t cell, Pred&& pred) const {
    for (std::uint32_t i = head_[cell]; i != kNone; i = next_[i])
      if (pred(i)) return i;
    return kNone;
  }
  std::size_t memory_bytes() const { return (head_.capacity() + next_.capacity()) * sizeof(std::uint32_t); }

 private:
  std::vector<std::uint32_t> head_;  // last item added to each cell, kNone when empty
  std::vector<std::uint32_t> next_;  // per item: the previous item of its cell
};

template <class Entry, std::uint32_t kChunk>
class ChunkedCellLists {
 public:
  ChunkedCellLists() = default;
  explicit ChunkedCellLists(std::size_t cell_count) : head_(cell_count, kNone) {}

  void insert(std::size_t cell, const Entry& e) {
    std::uint32_t h = head_[cell];
    if (h == kNone || pool_[h].count == kChunk) {
      const std::uint32_t fresh = new_chunk();
      pool_[fresh].next = h;
      head_[cell] = h = fresh;
    }
    Chunk& chunk = pool_[h];
    chunk.entries[chunk.count++] = e;
  }

  // Erases the first entry of the cell (in visiting order) for which match(entry) holds; the
  // last entry of the cell's first chunk takes its place. False when none matches.
  template <class Match>
  bool erase(std::size_t cell, Match&& match) {
    const std::uint32_t h = head_[cell];
    for (std::uint32_t k = h; k != kNone; k = pool_[k].next) {
      Chunk& chunk = pool_[k];
      for (std::uint32_t i = 0; i < chunk.count; ++i)
        if (match(chunk.entries[i])) {
          Chunk& first = pool_[h];
          chunk.entries[i] = first.entries[--first.count];
          if (first.count == 0) {
            head_[cell] = first.next;
            first.next = free_;
            free_ = h;
          }
          return true;
        }
    }
    return false;
  }

  // Calls f(entry) for every entry of the cell.
  template <class F>
  void for_each(std::size_t cell, F&& f) const {
    for (std::uint32_t k = head_[cell]; k != kNone; k = pool_[k].next) {
      const Chunk& chunk = pool_[k];
      for (std::uint32_t i = 0; i < chunk.count; ++i) f(chunk.entries[i]);
    }
  }

  std::size_t memory_bytes() const {
    return head_.capacity() * sizeof(std::uint32_t) + pool_.capacity() * sizeof(Chunk);
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Chunk {  // the list fields first: they share the first cache line with the entries
    std::uint32_t count = 0;
    std::uint32_t next = kNone;
    Entry entries[kChunk];
  };

  std::uint32_t new_chunk() {
    if (free_ != kNone) {
      const std::uint32_t k = free_;
      free_ = pool_[k].next;
      pool_[k].count = 0;
      return k;
    }
    pool_.emplace_back();
    return static_cast<std::uint32_t>(pool_.size() - 1);
  }

  std::vector<std::uint32_t> head_;  // first chunk of each cell, kNone when empty
  std::vector<Chunk> pool_;
  std::uint32_t free_ = kNone;       // free chunks, linked by `next`
};

}  // namespace tetfront
