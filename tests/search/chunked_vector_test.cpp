// ChunkedVector: values kept across many chunks, memory counted as documented, and the
// growth bound (what a memory limit relies on) never below a real growth.

#include "mpm/search/chunked_vector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mpm {
namespace {

struct Record {
  std::uint64_t key;
  double value;
  std::uint32_t a, b;
};
static_assert(sizeof(Record) == 24);

TEST(ChunkedVector, KeepsEveryValueAcrossChunks) {
  ChunkedVector<Record> v;
  EXPECT_EQ(v.bytes(), 0u);
  constexpr std::size_t kCount = 3 * ChunkedVector<Record>::kChunk + 17;
  for (std::size_t i = 0; i < kCount; ++i) {
    const std::size_t before = v.bytes();
    const std::size_t bound = v.growthBytes(1);
    const Record* first = v.size() > 0 ? &v[0] : nullptr;
    v.push_back(Record{i, 0.5 * static_cast<double>(i), static_cast<std::uint32_t>(i), 7});
    ASSERT_LE(v.bytes(), before + bound) << "push " << i;
    if (first) {
      ASSERT_EQ(first, &v[0]) << "records never move";
    }
  }
  ASSERT_EQ(v.size(), kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(v[i].key, i);
    ASSERT_EQ(v[i].value, 0.5 * static_cast<double>(i));
    ASSERT_EQ(v[i].a, static_cast<std::uint32_t>(i));
  }
}

TEST(ChunkedVector, CountsTheFirstChunkByPagesAndTheOthersWhole) {
  using V = ChunkedVector<Record>;
  V v;
  v.push_back(Record{});
  EXPECT_EQ(v.bytes(), V::kPageBytes + sizeof(void*));  // one page, one chunk pointer
  for (std::size_t i = 1; i < 200; ++i) v.push_back(Record{});
  EXPECT_EQ(v.bytes(), (200 * sizeof(Record) + 4095) / 4096 * 4096 + sizeof(void*));
  while (v.size() < V::kChunk + 1) v.push_back(Record{});
  EXPECT_EQ(v.bytes(),
            (V::kChunk * sizeof(Record) + 4095) / 4096 * 4096 + V::kChunkBytes + 2 * sizeof(void*));
  // Room for the rest of the second chunk costs nothing more; one past it, a chunk.
  EXPECT_LT(v.growthBytes(V::kChunk - 1), V::kChunkBytes);
  EXPECT_GE(v.growthBytes(V::kChunk), V::kChunkBytes);
}

TEST(ChunkedVector, BoundsTheFirstRecordsByTheirPages) {
  // An empty vector's first records take pages of its first chunk, not the chunk: a bound of
  // a whole chunk would stop a search under a 1-MB memory limit before it began.
  using V = ChunkedVector<Record>;
  V v;
  const std::size_t pointer = 2 * sizeof(void*);  // the pointer vector's first growth
  EXPECT_EQ(v.growthBytes(1), sizeof(Record) + V::kPageBytes + pointer);
  EXPECT_EQ(v.growthBytes(V::kChunk), V::kChunk * sizeof(Record) + V::kPageBytes + pointer);
  EXPECT_EQ(v.growthBytes(V::kChunk + 1),
            V::kChunk * sizeof(Record) + V::kPageBytes + V::kChunkBytes + 2 * pointer);
  v.push_back(Record{});
  EXPECT_LE(v.bytes(), sizeof(Record) + V::kPageBytes + pointer);
}

/// Takes every spare chunk out, so that a test sees only its own; hands them back after.
class NoSpareChunks {
 public:
  NoSpareChunks() {
    while (void* p = detail::SpareChunks::take()) taken_.push_back(p);
  }
  ~NoSpareChunks() {
    while (detail::SpareChunks::take() != nullptr) {
    }
    for (void* p : taken_) detail::SpareChunks::give(p);
  }

 private:
  std::vector<void*> taken_;
};

TEST(SpareChunks, KeepsAtMostFourAndHandsEachBackOnce) {
  NoSpareChunks clean;
  char chunks[5];
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(detail::SpareChunks::give(&chunks[i]));
  EXPECT_FALSE(detail::SpareChunks::give(&chunks[4])) << "the fifth is the caller's to free";
  std::vector<void*> back;
  while (void* p = detail::SpareChunks::take()) back.push_back(p);
  std::sort(back.begin(), back.end());
  EXPECT_EQ(back, (std::vector<void*>{&chunks[0], &chunks[1], &chunks[2], &chunks[3]}));
}

TEST(ChunkedVector, TheNextVectorReusesAFreedChunk) {
  NoSpareChunks clean;
  const Record* freed = nullptr;
  {
    ChunkedVector<Record> a;
    a.push_back(Record{1, 1.0, 1, 1});
    freed = &a[0];
  }
  // Kept, not unmapped: and while it stays mapped, no new mapping can have its address.
  void* spare = detail::SpareChunks::take();
  ASSERT_EQ(spare, static_cast<const void*>(freed));
  ASSERT_TRUE(detail::SpareChunks::give(spare));
  ChunkedVector<Record> b;
  b.push_back(Record{2, 2.0, 2, 2});
  EXPECT_EQ(&b[0], freed) << "the chunk already backed by the kernel, not a new mapping";
  EXPECT_EQ(b[0].key, 2u);
  EXPECT_EQ(b.bytes(), ChunkedVector<Record>::kPageBytes + sizeof(void*)) << "counted as before";
}

}  // namespace
}  // namespace mpm
