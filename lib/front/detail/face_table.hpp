// FaceTable: the front's faces by their vertex set, for the paper's four update rules: "is the
// face (a, b, c), in any orientation, on the front?" O(1) expected per find/insert/erase.
// Open addressing with linear probing on the sorted triple, erase by backward shift (no
// tombstones, so the table never degrades however many faces pass through it). The table
// doubles when it is more than half full. Lookups only: nothing ever iterates over it, so
// hash order cannot leak into the output.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/ids.hpp"

namespace tetfront::front_detail {

using SortedTriple = std::array<Index, 3>;

inline SortedTriple sorted_triple(Index a, Index b, Index c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

class FaceTable {
 public:
  FaceTable() { slots_.assign(64, Slot{}); }

  // The face id stored under this vertex set, or kNoIndex.
  Index find(const SortedTriple& key) const {
    for (std::size_t i = home(key);; i = (i + 1) & mask()) {
      const Slot& s = slots_[i];
      if (s.face == kNoIndex) return kNoIndex;
      if (s.key == key) return s.face;
    }
  }
  // Precondition: the key is absent.
  void insert(const SortedTriple& key, Index face) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    place(key, face);
    ++size_;
  }
  // Removes the key if present.
  void erase(const SortedTriple& key) {
    std::size_t i = home(key);
    for (;; i = (i + 1) & mask()) {
      if (slots_[i].face == kNoIndex) return;
      if (slots_[i].key == key) break;
    }
    // Backward-shift deletion: move later members of the probe run into the hole when their
    // home position does not lie cyclically in (hole, j].
    std::size_t hole = i;
    for (std::size_t j = (hole + 1) & mask(); slots_[j].face != kNoIndex; j = (j + 1) & mask()) {
      const std::size_t h = home(slots_[j].key);
      const bool stays = (hole < j) ? (hole < h && h <= j) : (hole < h || h <= j);
      if (!stays) {
        slots_[hole] = slots_[j];
        hole = j;
      }
    }
    slots_[hole] = Slot{};
    --size_;
  }
  std::size_t size() const { return size_; }
  std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    SortedTriple key{};
    Index face = kNoIndex;
  };
  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t home(const SortedTriple& k) const {
    std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
    h ^= (k[1] + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
    h ^= (k[2] + 0x165667B19E3779F9ull) * 0xD6E8FEB86659FD93ull;
    h ^= h >> 29;
    return static_cast<std::size_t>(h) & mask();
  }
  void place(const SortedTriple& key, Index face) {
    std::size_t i = home(key);
    while (slots_[i].face != kNoIndex) i = (i + 1) & mask();
    slots_[i] = Slot{key, face};
  }
  void grow() {
    std::vector<Slot> old(2 * slots_.size(), Slot{});
    old.swap(slots_);
    for (const Slot& s : old)
      if (s.face != kNoIndex) place(s.key, s.face);
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace tetfront::front_detail
