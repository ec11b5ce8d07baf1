#pragma once
// A map from StateKey to a small record, as an open-addressing hash table of 8-byte slots
// (a record index and 32 hash bits) over the records themselves, stored densely in order of
// insertion in a ChunkedVector. No per-record allocation and no pointer chase per lookup,
// unlike std::unordered_map (a heap node per element): the search's state table and the
// lattice's collision cache are both this, and both sit on the hot path of every expansion.
//
// Memory: records are dense (their size each, in 2-MiB chunks that never move or double),
// slots are at most half full, so 16 to 32 bytes of slots per record; the slots double.
//
// Records are addressed by index, stable for the table's life; so are references to them
// (chunks never move), but an index is what the table hands out.
//
// Dense mode: when every key is known to lie below a bound (a lattice of a few joints has
// 2^16 .. 2^26 keys), the slots become one 4-byte record index per possible key, looked up
// directly: no hash, no probe, no growth. That array is paged: 16-KiB pages of it are
// calloc'd when a key in them first occurs, so a search pays for the part of the key space
// it reaches, and a lattice whose packed keys leave values unused (a limited joint with
// 257 values takes 9 bits) never pays for those at all. bytes() counts the pages allocated.

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include "mpm/search/chunked_vector.h"
#include "mpm/search/large_page_allocator.h"
#include "mpm/search/search_problem.h"

namespace mpm {

/// `Record` has a public `StateKey key` and a static `Record fresh(StateKey)`, the record a
/// new key starts with.
template <class Record>
class KeyTable {
 public:
  /// Index of no record; the largest index a table hands out is kNone - 1.
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::size_t kMaxRecords = kNone - 1;

  /// The largest key bound dense mode takes: 8 bytes of page pointers per 4096 possible keys,
  /// 512 KiB of them at most.
  static constexpr std::uint64_t kMaxDenseKeys = std::uint64_t{1} << 28;
  /// Keys per page of the dense index (16 KiB).
  static constexpr std::uint64_t kPageKeys = 4096;

  /// `key_bound` > 0 promises that every key is below it; up to kMaxDenseKeys that makes
  /// the table dense. 0 (or a larger bound) hashes, starting with room for
  /// `expected_records` without a re-hash.
  explicit KeyTable(std::size_t expected_records = 0, std::uint64_t key_bound = 0) {
    if (key_bound > 0 && key_bound <= kMaxDenseKeys) {
      dense_bound_ = key_bound;
      pages_.resize((key_bound + kPageKeys - 1) / kPageKeys);
      return;
    }
    std::size_t slots = 16;
    while (slots < 2 * expected_records) slots *= 2;
    slots_.assign(slots, Slot{kNone, 0});
    mask_ = slots - 1;
  }

  /// Whether keys index the table directly (see the file comment).
  bool dense() const { return dense_bound_ > 0; }

  /// The index of `key`'s record, appending Record::fresh(key) if `key` is new; `inserted`
  /// says which. Precondition: !full(), and key < the key bound of a dense table.
  std::uint32_t findOrInsert(StateKey key, bool& inserted) {
    if (dense()) {
      assert(key < dense_bound_);
      auto& page = pages_[key / kPageKeys];
      if (!page) {
        page.reset(static_cast<std::uint32_t*>(std::calloc(kPageKeys, sizeof(std::uint32_t))));
        if (!page) throw std::bad_alloc();
        ++pages_used_;
      }
      std::uint32_t& entry = page.get()[key % kPageKeys];  // the index + 1; 0 for no record
      inserted = entry == 0;
      if (!inserted) return entry - 1;
      assert(!full());
      const auto index = static_cast<std::uint32_t>(records_.size());
      records_.push_back(Record::fresh(key));
      entry = index + 1;
      return index;
    }
    const std::uint64_t hash = mix(key);
    const auto tag = static_cast<std::uint32_t>(hash);
    std::size_t i = static_cast<std::size_t>(hash) & mask_;
    while (true) {
      const Slot& slot = slots_[i];
      if (slot.index == kNone) break;
      if (slot.tag == tag && records_[slot.index].key == key) {
        inserted = false;
        return slot.index;
      }
      i = (i + 1) & mask_;
    }
    assert(!full());
    inserted = true;
    const auto index = static_cast<std::uint32_t>(records_.size());
    records_.push_back(Record::fresh(key));
    if (2 * records_.size() > slots_.size()) {
      grow();
      i = static_cast<std::size_t>(hash) & mask_;
      while (slots_[i].index != kNone) i = (i + 1) & mask_;
    }
    slots_[i] = Slot{index, tag};
    return index;
  }

  std::uint32_t findOrInsert(StateKey key) {
    bool inserted = false;
    return findOrInsert(key, inserted);
  }

  Record& operator[](std::uint32_t index) { return records_[index]; }
  const Record& operator[](std::uint32_t index) const { return records_[index]; }

  std::size_t size() const { return records_.size(); }
  bool full() const { return records_.size() >= kMaxRecords; }

  /// Bytes held: the records' chunks (ChunkedVector::bytes), the slots by capacity, the dense
  /// index by the pages allocated and their pointers.
  std::size_t bytes() const {
    if (dense()) {
      return records_.bytes() + pages_used_ * kPageKeys * sizeof(std::uint32_t) +
             pages_.capacity() * sizeof(pages_[0]);
    }
    return records_.bytes() + slots_.capacity() * sizeof(Slot);
  }
  /// At most how much more memory inserting `extra` more records takes at its peak: the
  /// records' chunks, and a doubling of the slots (old and new array at once) or a new page
  /// of the dense index per record.
  std::size_t growthBytes(std::size_t extra) const {
    std::size_t add = records_.growthBytes(extra);
    if (dense()) return add + extra * kPageKeys * sizeof(std::uint32_t);
    if (2 * (records_.size() + extra) > slots_.size()) add += 2 * slots_.size() * sizeof(Slot);
    return add;
  }

 private:
  struct Slot {
    std::uint32_t index;  ///< kNone if empty
    std::uint32_t tag;    ///< low hash bits: most mismatches are rejected without a record read
  };

  /// splitmix64's finalizer: lattice keys are packed small integers whose low bits alone
  /// would cluster badly under linear probing.
  static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
  }

  /// Doubles the slots, re-placing the old slots in their order rather than the records in
  /// theirs. A slot's home in the new array is its home in the old one or that plus the old
  /// size, so the writes run through the new array as two streams instead of landing at
  /// random: measured on a 4-link search, re-placing 4 M records by record order took
  /// 160-175 ms (a cache miss each), a stall that no clock poll can interrupt. The tag holds
  /// the low 32 hash bits, the home, for every array of up to 2^32 slots; the 2^33-slot array
  /// that a table of more than 2^31 records needs hashes its keys again.
  void grow() {
    std::vector<Slot, LargePageAllocator<Slot>> old(2 * slots_.size(), Slot{kNone, 0});
    old.swap(slots_);
    mask_ = slots_.size() - 1;
    const bool tag_is_home = mask_ <= std::numeric_limits<std::uint32_t>::max();
    for (const Slot& slot : old) {
      if (slot.index == kNone) continue;
      std::size_t i = tag_is_home ? slot.tag & mask_
                                  : static_cast<std::size_t>(mix(records_[slot.index].key)) & mask_;
      while (slots_[i].index != kNone) i = (i + 1) & mask_;
      slots_[i] = slot;
    }
  }

  struct Free {
    void operator()(std::uint32_t* p) const { std::free(p); }
  };

  ChunkedVector<Record> records_;
  std::vector<Slot, LargePageAllocator<Slot>> slots_;
  std::size_t mask_ = 0;
  std::vector<std::unique_ptr<std::uint32_t, Free>> pages_;  // dense mode: null until used
  std::size_t pages_used_ = 0;
  std::uint64_t dense_bound_ = 0;
};

}  // namespace mpm
