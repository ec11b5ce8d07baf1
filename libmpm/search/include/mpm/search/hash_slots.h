#pragma once
// The open-addressing slots of the search's and the lattice's hash tables (KeyTable,
// LatticeStates): a record index and 32 hash bits each, linear probing, at most half full.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "mpm/search/large_page_allocator.h"

namespace mpm {

/// splitmix64's finalizer: lattice keys and configurations are small integers whose low
/// bits alone would cluster badly under linear probing.
inline std::uint64_t mixBits(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

struct HashSlot {
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t index;  ///< kEmpty if empty
  std::uint32_t tag;    ///< low hash bits: most mismatches are rejected without a record read
};
using HashSlots = std::vector<HashSlot, LargePageAllocator<HashSlot>>;

/// Doubles `slots` (mask: their count - 1), re-placing the old slots in their order rather
/// than the records in theirs. A slot's home in the new array is its home in the old one or
/// that plus the old size, so the writes run through the new array as two streams instead
/// of landing at random: measured on a 4-link search, re-placing 4 M records by record
/// order took 160-175 ms (a cache miss each), a stall that no clock poll can interrupt. The
/// tag holds the low 32 hash bits, the home, for every array of up to 2^32 slots; the
/// 2^33-slot array that a table of more than 2^31 records needs asks `hash(index)` again.
template <class Hash>
void doubleSlots(HashSlots& slots, std::size_t& mask, const Hash& hash) {
  HashSlots old(2 * slots.size(), HashSlot{HashSlot::kEmpty, 0});
  old.swap(slots);
  mask = slots.size() - 1;
  const bool tag_is_home = mask <= std::numeric_limits<std::uint32_t>::max();
  for (const HashSlot& slot : old) {
    if (slot.index == HashSlot::kEmpty) continue;
    std::size_t i =
        tag_is_home ? slot.tag & mask : static_cast<std::size_t>(hash(slot.index)) & mask;
    while (slots[i].index != HashSlot::kEmpty) i = (i + 1) & mask;
    slots[i] = slot;
  }
}

}  // namespace mpm
