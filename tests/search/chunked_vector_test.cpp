// ChunkedVector: values kept across many chunks, memory counted as documented, and the
// growth bound (what a memory limit relies on) never below a real growth.

#include "mpm/search/chunked_vector.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>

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

}  // namespace
}  // namespace mpm
