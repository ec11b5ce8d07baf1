#pragma once
// The open list: buckets for whole-number f and g, a binary min-heap for the rest, over
// 32-byte POD entries.
//
// Duplicates with lazy deletion rather than decrease-key: the lazy variant needs several
// entries per state anyway (one per unchecked parent, any of which may turn out invalid),
// and for the eager variant an indexed heap would cost a position per node and a write to
// that position on every move of every sift, against one stale entry per improvement of g
// (rare with a consistent heuristic on a lattice) that is popped and discarded in O(1)
// after the heap's O(log n). One entry type and one heap serve both variants.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "bucket_queue.h"
#include "mpm/search/large_page_allocator.h"

namespace mpm::detail {

struct OpenEntry {
  double f;           ///< g + w h
  double g;           ///< cost from the start through `parent` (the candidate's, if lazy)
  std::uint64_t seq;  ///< push counter: the last tie-breaker, so the order is total
  std::uint32_t state;
  std::uint32_t parent;  ///< kNoNode for the start
};
static_assert(sizeof(OpenEntry) == 32, "the documented memory figures assume 32 bytes");

/// Whether `a` leaves the open list before `b`: smaller f; among equal f larger g (deeper,
/// so nearer the goal under a consistent heuristic: this is what keeps A* from expanding
/// the whole f = f* plateau of an open grid); then the later push (LIFO, which follows one
/// branch down a plateau rather than interleaving branches). seq is unique, so two distinct
/// entries are never tied and the expansion order is fully deterministic.
///
/// Written without branches (every comparison made, combined with & and |; f and g are never
/// NaN): which child of a heap entry goes first is a coin toss that a branch predictor loses
/// half the time, and perf put most of a 2-link search's heap time on those mispredictions.
inline bool popsBefore(const OpenEntry& a, const OpenEntry& b) {
  const bool f_less = a.f < b.f;
  const bool f_equal = a.f == b.f;
  const bool g_more = a.g > b.g;
  const bool g_equal = a.g == b.g;
  const bool seq_more = a.seq > b.seq;
  return f_less | (f_equal & (g_more | (g_equal & seq_more)));
}

/// Entries whose f and g are whole numbers in range wait in a BucketQueue (bucket_queue.h),
/// the others in a binary heap; a pop takes whichever front pops first, so the order is
/// popsBefore's whatever the mix.
///
/// The heap is 1-based (slot 0 is a dummy) on 64-byte-aligned storage (LargePageAllocator), so the
/// two children 2i and 2i + 1 of any entry share one cache line: a pop walking down a heap far
/// larger than the cache takes one miss per level instead of up to two. Measured on a 1000x1000
/// grid search with a 2M-entry open list: about 35% less time per search than 0-based.
///
/// In front of both sits one entry that pops before every other, when there is one. A push
/// that would pop before everything (the front included) takes that place, moving the old
/// front back; the next pop then takes it without touching the heap or the buckets. Along a
/// lattice plateau this is the common case: the successor one step nearer the goal has the
/// same f and a larger g than anything open. (Measured with the buckets: sending whole-number
/// entries straight to them instead made 2-link searches 4 % slower.)
class OpenList {
 public:
  OpenList() { heap_.resize(1); }

  void reserve(std::size_t n) { heap_.reserve(n + 1); }
  bool empty() const { return !has_front_ && backEmpty(); }
  std::size_t size() const { return heap_.size() - 1 + buckets_.size() + (has_front_ ? 1 : 0); }
  std::size_t bytes() const { return heap_.capacity() * sizeof(OpenEntry) + buckets_.bytes(); }
  /// At most how much more memory `extra` more entries take at the peak of a doubling
  /// (old and new buffer at once), wherever they go.
  std::size_t growthBytes(std::size_t extra) const {
    const std::size_t heap = heap_.size() + extra > heap_.capacity()
                                 ? 2 * std::max(heap_.capacity(), extra) * sizeof(OpenEntry)
                                 : 0;
    return heap + buckets_.growthBytes(extra);
  }
  /// The entry that pops first, but for its parent if it waits in the buckets (kNoNode
  /// there: they keep it where only a pop reads it). Precondition: !empty().
  OpenEntry top() const { return has_front_ ? front_ : backTop(); }
  /// The state that pops first. Precondition: !empty().
  std::uint32_t topState() const { return top().state; }

  void push(const OpenEntry& entry) {
    if (has_front_) {
      if (!popsBefore(entry, front_)) {
        pushBack(entry);
        return;
      }
      pushBack(front_);
    } else if (!backEmpty() && !popsBefore(entry, backTop())) {
      pushBack(entry);
      return;
    }
    front_ = entry;
    has_front_ = true;
  }

  /// Removes and returns the first entry. Precondition: !empty().
  OpenEntry pop() {
    if (has_front_) {
      has_front_ = false;
      return front_;
    }
    return bucketsFirst() ? fromBuckets(buckets_.pop()) : popHeap();
  }

 private:
  /// A bucket entry as an OpenEntry. Its seq is not kept (0 here), and never needed: no
  /// heap entry has the same whole f and g in the buckets' range, and an entry pushed now,
  /// the only other comparison, is later than every one waiting (seq > 0).
  static OpenEntry fromBuckets(const BucketQueue::Front& e) {
    return OpenEntry{static_cast<double>(e.f), static_cast<double>(e.g), 0, e.state, e.parent};
  }
  bool backEmpty() const { return heap_.size() == 1 && buckets_.empty(); }
  /// Whether the buckets hold the first entry behind the front slot. Precondition: !backEmpty().
  bool bucketsFirst() const {
    if (buckets_.empty()) return false;
    return heap_.size() == 1 || popsBefore(fromBuckets(buckets_.front()), heap_[1]);
  }
  /// Precondition: !backEmpty().
  OpenEntry backTop() const { return bucketsFirst() ? fromBuckets(buckets_.front()) : heap_[1]; }

  void pushBack(const OpenEntry& entry) {
    if (BucketQueue::fits(entry.f, entry.g)) {
      // Entries of one f and g reach the buckets in the order of their seq: the front
      // entry goes back only for a later one, and any later one of its f and g would have
      // taken its place.
      buckets_.push(entry.f, entry.g, entry.state, entry.parent);
    } else {
      pushHeap(entry);
    }
  }

  void pushHeap(const OpenEntry& entry) {
    // Sift a hole up instead of swapping: one copy per level instead of three.
    std::size_t i = heap_.size();
    heap_.push_back(entry);
    while (i > 1) {
      const std::size_t parent = i / 2;
      if (!popsBefore(entry, heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = entry;
  }

  /// Removes and returns the heap's first entry. Precondition: the heap is not empty.
  OpenEntry popHeap() {
    const OpenEntry first = heap_[1];
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size() - 1;
    if (n == 0) return first;
    // Floyd's bottom-up deletion: walk the hole down to a leaf along the better child
    // (one comparison per level), then sift `last` up from there. `last` came from the
    // bottom and almost always belongs near it, so this beats the textbook sift-down's two
    // comparisons per level.
    std::size_t hole = 1;
    std::size_t child = 2;
    while (child < n) {  // both children exist
      child += popsBefore(heap_[child + 1], heap_[child]);
      heap_[hole] = heap_[child];
      hole = child;
      child = 2 * hole;
    }
    if (child == n) {  // an only child, the last entry
      heap_[hole] = heap_[child];
      hole = child;
    }
    while (hole > 1) {
      const std::size_t parent = hole / 2;
      if (!popsBefore(last, heap_[parent])) break;
      heap_[hole] = heap_[parent];
      hole = parent;
    }
    heap_[hole] = last;
    return first;
  }

  std::vector<OpenEntry, LargePageAllocator<OpenEntry>> heap_;
  BucketQueue buckets_;
  OpenEntry front_{};
  bool has_front_ = false;
};

}  // namespace mpm::detail
