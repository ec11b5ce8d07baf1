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
// Dense mode: when every key is known to lie below a bound (a lattice of up to four joints
// at 256 units has 2^16 .. 2^35 keys), the slots become one 4-byte record index per possible
// key, looked up directly: no hash, no probe, no growth. That array is paged: pages of it
// are made (zeroed) when a key in them first occurs, so a search pays for the part of the
// key space it reaches, and a lattice whose packed keys leave values unused (a limited
// joint with 257 values takes 9 bits) never pays for those at all. Up to 2^28 keys the
// pages hold 4096 keys (16 KiB, calloc'd) under one flat array of pointers (512 KiB at
// most). Above, pages hold 256 keys (1 KiB: a 4-link lattice's block of 4 x 4 x 4 x 4
// configurations, see Lattice), so that a small search does not zero 16 KiB for each of its
// scattered states; they are carved from 2-MiB chunks (ChunkedVector) in order of first
// use, so that a large search's million pages are not freed one by one after its time limit
// (0.1 s), and their pointers come in directories of 512 (4 KiB), made on first use too,
// under one calloc'd array of directory pointers (2 MiB for 2^35 keys, paged in by the
// kernel only where touched). (One layout for all cost 2-link searches: the directory's
// extra load 4 %, pages from chunks 8 %.) bytes() counts what is allocated. On a 4-link
// search this halved the time of 4 M expansions against hashing: successors share pages
// with their parent, and no probe chases a slot and then a record.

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
#include "mpm/search/hash_slots.h"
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

  /// The largest key bound dense mode takes: 8 bytes of directory pointers per 2^17
  /// possible keys (512 pages of 256), 4 MiB of them at most, calloc'd.
  static constexpr std::uint64_t kMaxDenseKeys = std::uint64_t{1} << 36;
  /// The largest key bound whose page pointers are one flat array.
  static constexpr std::uint64_t kMaxFlatKeys = std::uint64_t{1} << 28;
  /// Keys per page of the dense index (16 KiB).
  static constexpr std::uint64_t kPageKeys = 4096;
  /// Page pointers per directory (4 KiB), and keys per page, above kMaxFlatKeys.
  static constexpr std::uint64_t kDirectoryPages = 512;
  static constexpr std::uint64_t kDirectoryPageKeys = 256;

  /// `key_bound` > 0 promises that every key is below it; up to kMaxDenseKeys that makes
  /// the table dense. 0 (or a larger bound) hashes, starting with room for
  /// `expected_records` without a re-hash.
  explicit KeyTable(std::size_t expected_records = 0, std::uint64_t key_bound = 0) {
    if (key_bound > 0 && key_bound <= kMaxDenseKeys) {
      dense_bound_ = key_bound;
      if (key_bound <= kMaxFlatKeys) {
        flat_.resize((key_bound + kPageKeys - 1) / kPageKeys);
        return;
      }
      page_shift_ = 8;  // kDirectoryPageKeys
      const std::uint64_t pages = (key_bound + kDirectoryPageKeys - 1) / kDirectoryPageKeys;
      const std::size_t count = (pages + kDirectoryPages - 1) / kDirectoryPages;
      directories_ = {static_cast<Directory*>(std::calloc(count, sizeof(Directory))),
                      FreeDirectories{count}};
      if (!directories_) throw std::bad_alloc();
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
      const std::uint64_t page_no = key >> page_shift_;
      std::uint32_t* page;
      if (!flat_.empty()) {
        FlatPage& flat = flat_[page_no];
        if (!flat) newFlatPage(flat);
        page = flat.get();
      } else {
        Page& in_directory = pageOf(page_no);
        if (!in_directory) in_directory = newDirectoryPage();
        page = in_directory;
      }
      // The index + 1; 0 for no record.
      std::uint32_t& entry = page[key & (pageKeys() - 1)];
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

  /// Starts loading what findOrInsert(key) will read first (a dense table's index entry,
  /// if its page exists; a hashed table's home slot), so that a caller with several keys
  /// to look up waits for their cache misses together rather than one after another.
  void prefetch(StateKey key) const {
    if (dense()) {
      const std::uint64_t page_no = key >> page_shift_;
      const std::uint32_t* page = nullptr;
      if (!flat_.empty()) {
        page = flat_[page_no].get();
      } else if (const Directory directory = directories_.get()[page_no / kDirectoryPages]) {
        page = directory[page_no % kDirectoryPages];
      }
      if (page) __builtin_prefetch(page + (key & (pageKeys() - 1)));
      return;
    }
    __builtin_prefetch(&slots_[static_cast<std::size_t>(mix(key)) & mask_]);
  }

  Record& operator[](std::uint32_t index) { return records_[index]; }
  const Record& operator[](std::uint32_t index) const { return records_[index]; }

  std::size_t size() const { return records_.size(); }
  bool full() const { return records_.size() >= kMaxRecords; }

  /// Bytes held: the records' chunks (ChunkedVector::bytes), the slots by capacity, the dense
  /// index by the pages allocated and their pointers.
  std::size_t bytes() const {
    if (dense()) {
      return records_.bytes() + flat_pages_ * kPageKeys * sizeof(std::uint32_t) +
             page_blocks_.bytes() + flat_.capacity() * sizeof(FlatPage) +
             directories_used_ * kDirectoryPages * sizeof(Page) +
             directories_.get_deleter().count * sizeof(Directory);
    }
    return records_.bytes() + slots_.capacity() * sizeof(Slot);
  }
  /// At most how much more memory inserting `extra` more records takes at its peak: the
  /// records' chunks, and a doubling of the slots (old and new array at once) or a new page
  /// (and directory) of the dense index per record.
  std::size_t growthBytes(std::size_t extra) const {
    std::size_t add = records_.growthBytes(extra);
    if (dense()) {
      if (!flat_.empty()) return add + extra * kPageKeys * sizeof(std::uint32_t);
      return add + page_blocks_.growthBytes(extra) + extra * kDirectoryPages * sizeof(Page);
    }
    if (2 * (records_.size() + extra) > slots_.size()) add += 2 * slots_.size() * sizeof(Slot);
    return add;
  }

 private:
  using Slot = HashSlot;
  static_assert(HashSlot::kEmpty == kNone, "an empty slot names no record");

  static std::uint64_t mix(std::uint64_t x) { return mixBits(x); }

  /// Doubles the slots (doubleSlots: in their order, two streams of writes).
  void grow() {
    doubleSlots(slots_, mask_, [this](std::uint32_t index) { return mix(records_[index].key); });
  }

  ChunkedVector<Record> records_;
  std::vector<Slot, LargePageAllocator<Slot>> slots_;
  std::size_t mask_ = 0;
  struct Free {
    void operator()(std::uint32_t* p) const { std::free(p); }
  };
  using FlatPage = std::unique_ptr<std::uint32_t, Free>;  // kPageKeys entries, or null
  using Page = std::uint32_t*;  // kDirectoryPageKeys entries in page_blocks_, or null
  using Directory = Page*;      // kDirectoryPages pages, or null
  /// A directory page's storage.
  struct PageBlock {
    std::uint32_t entries[kDirectoryPageKeys];
  };
  struct FreeDirectories {
    std::size_t count = 0;
    void operator()(Directory* p) const {
      for (std::size_t i = 0; i < count; ++i) delete[] p[i];
      std::free(p);
    }
  };
  /// The pointer of page `page_no` in the directories, which it makes if it is new.
  Page& pageOf(std::uint64_t page_no) {
    Directory& directory = directories_.get()[page_no / kDirectoryPages];
    if (!directory) {
      directory = new Page[kDirectoryPages]();
      ++directories_used_;
    }
    return directory[page_no % kDirectoryPages];
  }

  /// Keys per page of the dense index: kPageKeys in the flat array, kDirectoryPageKeys in
  /// directories.
  std::uint64_t pageKeys() const { return std::uint64_t{1} << page_shift_; }

  /// A zeroed page of the flat array (up to 2^28 keys: at most 65536 of them, so freeing
  /// them one by one is quick, and calloc reuses a freed page of the last search in place).
  void newFlatPage(FlatPage& page) {
    page.reset(static_cast<std::uint32_t*>(std::calloc(kPageKeys, sizeof(std::uint32_t))));
    if (!page) throw std::bad_alloc();
    ++flat_pages_;
  }
  /// A zeroed page of a directory, from the chunks.
  Page newDirectoryPage() {
    page_blocks_.push_back(PageBlock{});
    return page_blocks_[page_blocks_.size() - 1].entries;
  }

  std::vector<FlatPage> flat_;  // dense mode up to kMaxFlatKeys: null until used
  std::size_t flat_pages_ = 0;
  std::unique_ptr<Directory, FreeDirectories> directories_;  // above: null until used
  int page_shift_ = 12;                                      // kPageKeys
  static_assert(kPageKeys == 1u << 12 && kDirectoryPageKeys == 1u << 8, "page_shift_'s values");
  std::size_t directories_used_ = 0;
  ChunkedVector<PageBlock> page_blocks_;  // the directories' pages, in order of first use
  std::uint64_t dense_bound_ = 0;
};

}  // namespace mpm
