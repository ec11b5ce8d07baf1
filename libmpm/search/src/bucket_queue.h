#pragma once
// Open-list entries whose f and g are small whole numbers, in one LIFO stack per (f, g):
// pushes and pops in O(1), in exactly the order of popsBefore (smaller f, then larger g,
// then the later push). The stack order is the push order, so an entry's push counter
// need not be stored: 16 bytes an entry (an open list of 20 M entries, as a 4-link search
// holds, takes 320 MB), and a power of two, so that finding an item in its chunk is a shift
// (24-byte items made the 2-link hard set 4 % slower).
//
// Why: on a lattice with unit costs and a heuristic in whole moves (the source paper's
// setting, and mpm's default), every f and g is a whole number, and the binary heap's
// pop, a chain of dependent loads log2(n) deep, was a fifth of a 2-link search's time.
// Entries that do not fit (fractional costs or weights, f or g out of range) go to the
// heap beside it, and OpenList pops whichever of the two fronts comes first, so the order
// stays exactly the heap's whatever the mix.
//
// Layout: one Bucket per f value. A non-empty bucket holds a Directory of the g values in
// runs of 64, and each run with an entry a Block: 64 stack heads, their states, and a bitmap
// of the non-empty ones, so the next-largest g is two bit scans away. Items are pooled and
// linked through `next`. Emptied blocks and directories go to spare lists, so the memory follows
// the (f, g) runs open at once, not all the search meets. The item pool grows in chunks
// (ChunkedVector), never by doubling: a 4-link A* search holding 20 M open entries would
// otherwise copy 480 MB at once, and the search, which must predict such a stall against
// its deadline, gave up 0.9 s before a 10-s limit rather than risk it.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <vector>

#include "mpm/search/chunked_vector.h"

namespace mpm::detail {

class BucketQueue {
 public:
  /// f and g are kept here when they are whole numbers below these bounds.
  static constexpr std::uint32_t kFValues = 4096;
  static constexpr std::uint32_t kGValues = 4096;

  /// One queued entry's fields, f and g as the bucket and stack it sits in.
  struct Front {
    std::uint32_t f;
    std::uint32_t g;
    std::uint32_t state;
    std::uint32_t parent;
  };

  BucketQueue() : buckets_(kFValues), occupied_(kFValues / 64, 0) {}

  /// Whether f and g are whole numbers in range (NaN fails every comparison).
  static bool fits(double f, double g) {
    return f >= 0.0 && f < kFValues && g >= 0.0 && g < kGValues &&
           f == static_cast<double>(static_cast<std::uint32_t>(f)) &&
           g == static_cast<double>(static_cast<std::uint32_t>(g));
  }

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t bytes() const {
    return items_.bytes() + buckets_.capacity() * sizeof(Bucket) +
           occupied_.capacity() * sizeof(std::uint64_t) +
           blocks_.capacity() * sizeof(std::unique_ptr<Block>) + blocks_.size() * sizeof(Block) +
           directories_.capacity() * sizeof(Directory) +
           (spare_blocks_.capacity() + spare_directories_.capacity()) * sizeof(std::uint32_t);
  }
  /// At most how much more memory `extra` more pushes take: each may add an item, a block
  /// and a directory, and each pool may reallocate meanwhile (old and new buffer at once).
  std::size_t growthBytes(std::size_t extra) const {
    constexpr std::size_t kIndex = sizeof(std::uint32_t);  // a spare list's entry
    return extra * sizeof(Block) + items_.growthBytes(extra) +
           regrowthBytes(blocks_, extra, sizeof(std::unique_ptr<Block>) + kIndex) +
           regrowthBytes(directories_, extra, sizeof(Directory) + kIndex);
  }

  /// Precondition: fits(f, g).
  /// Of two entries with the same f and g, the one pushed later pops first.
  void push(double f, double g, std::uint32_t state, std::uint32_t parent) {
    const auto fi = static_cast<std::uint32_t>(f);
    const auto gi = static_cast<std::uint32_t>(g);
    const std::uint32_t run = gi / 64;
    const std::uint64_t g_bit = std::uint64_t{1} << (gi % 64);
    if (buckets_[fi].count == 0) {
      buckets_[fi].directory = takeDirectory();
      buckets_[fi].top_g = gi;
      occupied_[fi / 64] |= std::uint64_t{1} << (fi % 64);
      if (size_ == 0 || fi < min_f_) min_f_ = fi;
    }
    Bucket& bucket = buckets_[fi];
    Directory& directory = directories_[bucket.directory];
    if (directory.runs[run] == kNone) {
      directory.runs[run] = takeBlock();
      directory.nonempty |= std::uint64_t{1} << run;
    }
    Block& block = *blocks_[directory.runs[run]];
    const std::uint32_t item = takeItem();
    std::uint32_t& head = block.heads[gi % 64];
    std::uint32_t& head_state = block.head_states[gi % 64];
    items_[item] = Item{parent, head, head_state, 0};
    head = item;
    head_state = state;
    block.nonempty |= g_bit;
    bucket.top_g = std::max(bucket.top_g, gi);
    ++bucket.count;
    ++size_;
  }

  /// The entry that pops first, but for its parent. Precondition: !empty().
  Front front() const {
    const Bucket& bucket = buckets_[min_f_];
    const Block& block = *blocks_[directories_[bucket.directory].runs[bucket.top_g / 64]];
    return Front{min_f_, bucket.top_g, block.head_states[bucket.top_g % 64], kNone};
  }

  /// Removes and returns the entry that pops first. Precondition: !empty().
  Front pop() {
    Bucket& bucket = buckets_[min_f_];
    Directory& directory = directories_[bucket.directory];
    const std::uint32_t g = bucket.top_g;
    const std::uint32_t run = g / 64;
    Block& block = *blocks_[directory.runs[run]];
    std::uint32_t& head = block.heads[g % 64];
    std::uint32_t& head_state = block.head_states[g % 64];
    const std::uint32_t index = head;
    const Item item = items_[index];
    const Front front{min_f_, g, head_state, item.parent};
    giveItem(index);
    head = item.next;
    head_state = item.below_state;
    --size_;
    --bucket.count;
    if (item.next != kNone) {
      // The stack, and so the bucket's top, remain: the item below is popped next unless
      // something is pushed above it first.
      items_.prefetch(item.next);
      return front;
    }
    // The stack emptied: g was the bucket's largest, so every other entry has a smaller g.
    block.nonempty &= ~(std::uint64_t{1} << (g % 64));
    if (block.nonempty == 0) {
      spare_blocks_.push_back(directory.runs[run]);  // its heads are all empty again
      directory.runs[run] = kNone;
      directory.nonempty &= ~(std::uint64_t{1} << run);
    }
    if (bucket.count == 0) {
      spare_directories_.push_back(bucket.directory);  // every run handed back
      occupied_[min_f_ / 64] &= ~(std::uint64_t{1} << (min_f_ % 64));
      if (size_ > 0) min_f_ = nextOccupied(min_f_);
      return front;
    }
    const std::uint32_t top_run = highestBit(directory.nonempty);
    const Block& top = *blocks_[directory.runs[top_run]];
    bucket.top_g = top_run * 64 + highestBit(top.nonempty);
    items_.prefetch(top.heads[bucket.top_g % 64]);
    return front;
  }

 private:
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t kRuns = kGValues / 64;
  static_assert(kRuns <= 64, "a directory's runs are one 64-bit mask");

  // A stack's top state sits in its block (head_states), and each item holds the state of
  // the one below it: front() then reads no item, and a pop only its own, which the pop
  // before asked the cache for. An item, one of millions in a pool, was otherwise a cache
  // miss at nearly every pop, and the popped node another behind it (perf: together a sixth
  // of a long 4-link search); the search now asks for the next node while it expands.
  struct Item {
    std::uint32_t parent;
    std::uint32_t next;         ///< the item below in its stack, or the next free one
    std::uint32_t below_state;  ///< the state of the item below (any value if none)
    std::uint32_t unused;
  };
  static_assert(sizeof(Item) == 16, "a power of two: ChunkedVector indexes by a shift");
  struct Block {
    Block() { std::fill(std::begin(heads), std::end(heads), kNone); }
    std::uint32_t heads[64];
    std::uint32_t head_states[64];  ///< the state of each stack's top item
    std::uint64_t nonempty = 0;     ///< bit i: the stack of g = 64 run + i has an entry
  };
  struct Directory {
    Directory() { std::fill(std::begin(runs), std::end(runs), kNone); }
    std::uint32_t runs[kRuns];   ///< per run of 64 g values: its block, or kNone
    std::uint64_t nonempty = 0;  ///< bit r: run r has a block
  };
  struct Bucket {
    std::uint32_t count = 0;
    std::uint32_t top_g = 0;      ///< the largest g with a non-empty stack, while count > 0
    std::uint32_t directory = 0;  ///< while count > 0
  };

  /// What `extra` more elements can take if `v` reallocates: its old buffer and a new one
  /// of at most twice the size needed, `bytes` per element (a spare list grows with its pool).
  template <class V>
  static std::size_t regrowthBytes(const V& v, std::size_t extra, std::size_t bytes) {
    if (v.size() + extra <= v.capacity()) return 0;
    return (v.capacity() + 2 * (v.size() + extra)) * bytes;
  }

  static std::uint32_t highestBit(std::uint64_t bits) {
    return 63 - static_cast<std::uint32_t>(__builtin_clzll(bits));
  }

  /// The smallest occupied f > `after`. Precondition: there is one.
  std::uint32_t nextOccupied(std::uint32_t after) const {
    std::uint32_t word = after / 64;
    std::uint64_t bits =
        after % 64 == 63 ? 0 : occupied_[word] & (~std::uint64_t{0} << (after % 64 + 1));
    while (bits == 0) bits = occupied_[++word];
    return word * 64 + static_cast<std::uint32_t>(__builtin_ctzll(bits));
  }

  // Whatever is taken can be given back without allocating: the spare lists keep room for
  // every block and directory there is, so pops (outside the search's memory checks, which
  // come before expansions) never allocate.
  std::uint32_t takeBlock() {
    if (!spare_blocks_.empty()) {
      const std::uint32_t block = spare_blocks_.back();
      spare_blocks_.pop_back();
      return block;
    }
    blocks_.push_back(std::make_unique<Block>());
    if (spare_blocks_.capacity() < blocks_.size()) spare_blocks_.reserve(blocks_.capacity());
    return static_cast<std::uint32_t>(blocks_.size() - 1);
  }

  std::uint32_t takeDirectory() {
    if (!spare_directories_.empty()) {
      const std::uint32_t directory = spare_directories_.back();
      spare_directories_.pop_back();
      return directory;
    }
    directories_.emplace_back();
    if (spare_directories_.capacity() < directories_.size()) {
      spare_directories_.reserve(directories_.capacity());
    }
    return static_cast<std::uint32_t>(directories_.size() - 1);
  }

  std::uint32_t takeItem() {
    if (free_ != kNone) {
      const std::uint32_t item = free_;
      free_ = items_[item].next;
      return item;
    }
    items_.push_back(Item{});
    return static_cast<std::uint32_t>(items_.size() - 1);
  }

  void giveItem(std::uint32_t item) {
    items_[item].next = free_;
    free_ = item;
  }

  ChunkedVector<Item> items_;            ///< in chunks: never a doubling that stalls the search
  std::uint32_t free_ = kNone;           ///< the free items, linked through `next`
  std::vector<Bucket> buckets_;          ///< per f
  std::vector<std::uint64_t> occupied_;  ///< per f: whether its bucket is non-empty
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<Directory> directories_;
  std::vector<std::uint32_t> spare_blocks_;
  std::vector<std::uint32_t> spare_directories_;
  std::uint32_t min_f_ = 0;  ///< the smallest occupied f, while !empty()
  std::size_t size_ = 0;
};

}  // namespace mpm::detail
