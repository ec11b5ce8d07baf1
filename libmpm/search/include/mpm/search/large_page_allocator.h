#pragma once
// An allocator for the search's big flat containers that still double (the key tables' hash
// slots, the open list; records live in ChunkedVector, which maps its own): blocks of 32 MiB and
// more are 2-MiB aligned and, on Linux, marked for transparent huge pages (madvise(MADV_HUGEPAGE);
// Debian's default THP mode is "madvise", so nothing else asks for them). A table of millions of
// records then faults its memory in 2-MiB pages instead of 4-KiB ones: perf showed 9 % of a 4-link
// search's time in page faults, most of it while a doubling container wrote its new buffer, the
// stall that a time limit has to wait out. Smaller blocks are 64-byte aligned (a cache line), as
// the open list's heap layout wants, and stay on small pages: a short search that touches a few
// pages of a table would otherwise have whole 2-MiB pages zeroed for it.

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mpm {

template <class T>
struct LargePageAllocator {
  using value_type = T;
  static constexpr std::size_t kLargePage = std::size_t{2} << 20;
  static constexpr std::size_t kLargeBlock = std::size_t{32} << 20;
  static constexpr std::align_val_t kCacheLine{64};

  LargePageAllocator() = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeBlock) return static_cast<T*>(::operator new(bytes, kCacheLine));
    const std::size_t rounded = (bytes + kLargePage - 1) / kLargePage * kLargePage;
    void* p = std::aligned_alloc(kLargePage, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without THP the pages stay small
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kLargeBlock) {
      ::operator delete(p, kCacheLine);
    } else {
      std::free(p);
    }
  }

  friend bool operator==(const LargePageAllocator&, const LargePageAllocator&) { return true; }
  friend bool operator!=(const LargePageAllocator&, const LargePageAllocator&) { return false; }
};

}  // namespace mpm
