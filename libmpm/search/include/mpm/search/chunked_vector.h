#pragma once
// An append-only array of trivially copyable records in fixed 2-MiB chunks that never move.
//
// Why not std::vector: a vector of millions of records doubles by copying all of them into
// a buffer twice the size, holding both at once. That is 3x the records' memory at the peak
// (a full 3-link lattice's 16.9 M states then need more than a GiB that they fit in), and
// a stall of 0.1-0.4 s that no clock poll can interrupt (a time limit overran by that
// much). Here growing adds one chunk: no copy, no old buffer, and the memory held is the
// records' own, rounded up to a chunk.
//
// Indexing costs a division by a compile-time constant (a multiply) and one more load, of a
// chunk pointer that stays in the cache. Every chunk after the first is 2-MiB aligned and
// madvise(MADV_HUGEPAGE)d, so a big table faults in huge pages (see large_page_allocator.h);
// the first stays on small pages, so a short search only backs the few it touches.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mpm {

namespace detail {

/// Up to four freed 2-MiB chunks, shared by every ChunkedVector in the process. A search
/// maps its tables' first chunks anew, and the kernel backs each of their small pages with
/// a fault when it is first written: perf showed 8 % of the 2-link hard set's time
/// (27 k expansions a task, about 300 faults) in those faults. Chunks handed back here
/// are already backed, and a chunk's old contents do not matter (records are written
/// before they are read). The cost: up to 8 MiB the process keeps after its searches. A
/// spare may become another vector's first chunk whatever it was before (huge-page advised
/// or not); bytes() still counts a first chunk by the pages its records reach.
class SpareChunks {
 public:
  static constexpr int kSlots = 4;
  /// A spare chunk, or null.
  static void* take() {
    for (auto& slot : slots_) {
      if (slot.load(std::memory_order_relaxed) == nullptr) continue;
      if (void* p = slot.exchange(nullptr, std::memory_order_acquire)) return p;
    }
    return nullptr;
  }
  /// Keeps `chunk` if a slot is free; false if the caller must release it.
  static bool give(void* chunk) {
    for (auto& slot : slots_) {
      void* empty = nullptr;
      if (slot.compare_exchange_strong(empty, chunk, std::memory_order_release)) return true;
    }
    return false;
  }

 private:
  static inline std::atomic<void*> slots_[kSlots] = {};
};

}  // namespace detail

template <class T>
class ChunkedVector {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "chunks hold raw records: no constructors or destructors are run");

 public:
  static constexpr std::size_t kChunkBytes = std::size_t{2} << 20;
  static constexpr std::size_t kChunk = kChunkBytes / sizeof(T);  ///< records per chunk
  /// The granule in which the first chunk's use is counted: the kernel's small page.
  static constexpr std::size_t kPageBytes = 4096;

  T& operator[](std::size_t i) { return chunks_[i / kChunk].get()[i % kChunk]; }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunk].get()[i % kChunk]; }
  /// Starts loading record `i` into the cache. Precondition: i < size().
  void prefetch(std::size_t i) const { __builtin_prefetch(&(*this)[i]); }

  std::size_t size() const { return size_; }

  void push_back(const T& value) {
    if (size_ == chunks_.size() * kChunk) addChunk();
    (*this)[size_] = value;
    ++size_;
  }

  /// Memory held: every chunk after the first in full (a huge page, backed whole at its first
  /// touch), the first by the small pages its records reach.
  std::size_t bytes() const {
    if (chunks_.empty()) return 0;
    const std::size_t first = std::min(size_, kChunk) * sizeof(T);
    return (first + kPageBytes - 1) / kPageBytes * kPageBytes + (chunks_.size() - 1) * kChunkBytes +
           chunks_.capacity() * sizeof(chunks_[0]);
  }
  /// At most how much bytes() grows when `extra` more records are appended. Never a doubling:
  /// the new records' pages in the first chunk (counted so, as bytes() counts it), and the
  /// chunks after it whole.
  std::size_t growthBytes(std::size_t extra) const {
    const std::size_t needed = (size_ + extra + kChunk - 1) / kChunk;
    const std::size_t chunks = needed > chunks_.size() ? needed - chunks_.size() : 0;
    const std::size_t whole = chunks - (chunks > 0 && chunks_.empty() ? 1 : 0);
    const std::size_t in_first = std::min(size_ + extra, kChunk) - std::min(size_, kChunk);
    const std::size_t first = in_first > 0 ? in_first * sizeof(T) + kPageBytes : 0;
    // The pointer vector may double too (8 bytes a chunk: 16 KiB at 4 GiB of records).
    const std::size_t pointers = chunks_.size() + chunks > chunks_.capacity()
                                     ? 2 * std::max(chunks_.capacity(), chunks) * sizeof(chunks_[0])
                                     : 0;
    return whole * kChunkBytes + first + pointers;
  }

 private:
  /// Chunks are mapped and unmapped directly, not taken from malloc: malloc keeps freed
  /// blocks of this size in its heap, so a process that ran one large search would go on
  /// holding its memory (measured: peak RSS 969 MB instead of 806 MB over 30 4-link tasks),
  /// and a huge-page-advised block reused from the heap is already backed in full. A few
  /// freed chunks are kept for the next vector instead (SpareChunks).
  struct Unmap {
    void operator()(T* p) const {
      if (detail::SpareChunks::give(p)) return;
#if defined(__linux__)
      ::munmap(p, kChunkBytes);
#else
      std::free(p);
#endif
    }
  };

  void addChunk() {
    const bool huge = !chunks_.empty();
    void* spare = detail::SpareChunks::take();
    std::unique_ptr<T, Unmap> chunk(
        static_cast<T*>(spare ? spare : map(huge)));  // freed if push throws
    chunks_.push_back(std::move(chunk));
  }

  static void* map(bool huge) {
#if defined(__linux__)
    // A huge page needs a 2-MiB-aligned range: map twice that, keep the aligned middle.
    const std::size_t length = huge ? 2 * kChunkBytes : kChunkBytes;
    void* raw = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    if (!huge) return raw;
    const auto begin = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (begin + kChunkBytes - 1) / kChunkBytes * kChunkBytes;
    const std::size_t head = aligned - begin;
    if (head > 0) ::munmap(raw, head);
    if (length - head > kChunkBytes) {
      ::munmap(reinterpret_cast<void*>(aligned + kChunkBytes), length - head - kChunkBytes);
    }
    void* p = reinterpret_cast<void*>(aligned);
#if defined(MADV_HUGEPAGE)
    ::madvise(p, kChunkBytes, MADV_HUGEPAGE);  // a hint: without THP the pages stay small
#endif
    return p;
#else
    void* p = std::aligned_alloc(huge ? kChunkBytes : 64, kChunkBytes);
    if (!p) throw std::bad_alloc();
    return p;
#endif
  }

  std::vector<std::unique_ptr<T, Unmap>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace mpm
