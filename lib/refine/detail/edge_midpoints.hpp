// The split edges of the mesh being divided: (min id, max id) -> the id of the midpoint.
// A flat open-addressing table with linear probing, keyed by the two ids packed in a uint64
// (the key 0 would be the edge (0, 0), which no tet has, so it marks an empty slot). Entries
// are never removed: once split, an edge stays split (divide() never coarsens). A table of
// 16-byte slots at load <= 1/2 is ~32 bytes per split edge; one probe is one cache line
// almost always, where a node-based map would cost an allocation per edge.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "mesh/ids.hpp"

namespace tetfront::refine::detail {

class EdgeMidpoints {
 public:
  std::size_t size() const { return size_; }

  // Room for `edges` entries in all without rehashing.
  void reserve(std::size_t edges) {
    if (2 * edges > slots_.size()) rehash(std::bit_ceil(std::max<std::size_t>(16, 2 * edges)));
  }

  // The midpoint of edge (a, b), or kNoPoint if the edge is not split.
  Index find(Index a, Index b) const {
    if (slots_.empty()) return kNoPoint;
    const std::uint64_t key = key_of(a, b);
    for (std::size_t s = slot_of(key);; s = (s + 1) & mask_) {
      if (slots_[s].key == key) return slots_[s].midpoint;
      if (slots_[s].key == 0) return kNoPoint;
    }
  }

  // The midpoint of edge (a, b), and whether it was just inserted: when absent, `make()` is
  // called once and its result stored.
  template <class Make>
  std::pair<Index, bool> find_or_insert(Index a, Index b, Make&& make) {
    if (2 * (size_ + 1) > slots_.size()) rehash(std::max<std::size_t>(16, 2 * slots_.size()));
    const std::uint64_t key = key_of(a, b);
    std::size_t s = slot_of(key);
    for (; slots_[s].key != 0; s = (s + 1) & mask_)
      if (slots_[s].key == key) return {slots_[s].midpoint, false};
    slots_[s] = {key, make()};
    ++size_;
    return {slots_[s].midpoint, true};
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    Index midpoint = kNoPoint;
  };

  static std::uint64_t key_of(Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
  }
  // Fibonacci hashing: the top bits of key * 2^64 / phi spread consecutive ids over the table.
  std::size_t slot_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
  }

  void rehash(std::size_t capacity) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    shift_ = 64 - std::countr_zero(capacity);
    for (const Slot& slot : old) {
      if (slot.key == 0) continue;
      std::size_t s = slot_of(slot.key);
      while (slots_[s].key != 0) s = (s + 1) & mask_;
      slots_[s] = slot;
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

}  // namespace tetfront::refine::detail
