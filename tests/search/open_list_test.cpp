// The open list's order against a sort with the same comparison, under heavy ties, with
// entries in its buckets, in its heap and in both.

#include "open_list.h"
#include "state_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace mpm::detail {
namespace {

OpenEntry entry(double f, double g, std::uint64_t seq) {
  return OpenEntry{f, g, seq, static_cast<std::uint32_t>(seq), static_cast<std::uint32_t>(3 * seq)};
}

TEST(OpenList, TieBreakingOrder) {
  EXPECT_TRUE(popsBefore(entry(1, 0, 0), entry(2, 5, 9)));   // smaller f first
  EXPECT_TRUE(popsBefore(entry(2, 5, 0), entry(2, 4, 9)));   // then larger g
  EXPECT_TRUE(popsBefore(entry(2, 5, 9), entry(2, 5, 3)));   // then the later push
  EXPECT_FALSE(popsBefore(entry(2, 5, 3), entry(2, 5, 3)));  // irreflexive
}

/// Pushes entries drawn by `draw` and pops, interleaved, checking every pop and top against a
/// sorted reference with the same comparison.
template <class Draw>
void expectSortedOrder(unsigned seed, int steps, Draw draw) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coin(0, 7);
  OpenList open;
  std::vector<OpenEntry> reference;  // kept sorted, best last
  std::uint64_t seq = 0;
  for (int step = 0; step < steps; ++step) {
    if (reference.empty() || coin(rng) < 5) {
      const auto [f, g] = draw(rng);
      const OpenEntry e = entry(f, g, seq++);
      open.push(e);
      reference.insert(
          std::upper_bound(reference.begin(), reference.end(), e,
                           [](const OpenEntry& a, const OpenEntry& b) { return popsBefore(b, a); }),
          e);
    } else {
      ASSERT_FALSE(open.empty());
      // By state (unique here: the push counter): an entry from the buckets has no seq.
      EXPECT_EQ(open.top().state, reference.back().state);
      const OpenEntry popped = open.pop();
      ASSERT_EQ(popped.state, reference.back().state);
      EXPECT_EQ(popped.f, reference.back().f);
      EXPECT_EQ(popped.g, reference.back().g);
      EXPECT_EQ(popped.parent, reference.back().parent);
      reference.pop_back();
    }
    ASSERT_EQ(open.size(), reference.size());
  }
  while (!open.empty()) {
    ASSERT_EQ(open.pop().state, reference.back().state);
    reference.pop_back();
  }
  EXPECT_TRUE(reference.empty());
}

TEST(OpenList, PopsInSortedOrderWithInterleavedPushes) {
  // Few distinct f and g values, so that the g and seq rules decide most comparisons. All
  // whole numbers: every entry waits in the buckets.
  for (unsigned round = 0; round < 50; ++round) {
    expectSortedOrder(42 + round, 2000, [](std::mt19937& rng) {
      std::uniform_int_distribution<int> small(0, 7);
      return std::pair<double, double>(small(rng), small(rng));
    });
  }
}

TEST(OpenList, KeepsTheOrderAcrossBucketsAndHeap) {
  // Whole and fractional values mixed, and whole ones past the buckets' range on either
  // side (f and g at and beyond kFValues and kGValues, negative ones), so that every
  // comparison between a bucket entry and a heap entry comes up, ties in f and g included.
  constexpr double kF = BucketQueue::kFValues, kG = BucketQueue::kGValues;
  const std::vector<double> fs = {0, 1, 1.5, 2, 3, 3.25, kF - 1, kF, kF + 1, 1e9, -1};
  const std::vector<double> gs = {0, 1, 0.5, 2, 63, 64, kG - 1, kG, kG + 1000, -2};
  for (unsigned round = 0; round < 50; ++round) {
    expectSortedOrder(7 + round, 3000, [&](std::mt19937& rng) {
      std::uniform_int_distribution<std::size_t> f(0, fs.size() - 1);
      std::uniform_int_distribution<std::size_t> g(0, gs.size() - 1);
      return std::pair<double, double>(fs[f(rng)], gs[g(rng)]);
    });
  }
}

TEST(OpenList, DrainsManyBucketsInOrder) {
  // Wide ranges: many f buckets open at once, stacks far apart within a bucket (in runs
  // of 64 g values, whose blocks are handed back and taken again), directories reused.
  for (unsigned round = 0; round < 10; ++round) {
    expectSortedOrder(100 + round, 20000, [](std::mt19937& rng) {
      std::uniform_int_distribution<int> f(0, BucketQueue::kFValues - 1);
      std::uniform_int_distribution<int> g(0, BucketQueue::kGValues - 1);
      return std::pair<double, double>(f(rng), g(rng));
    });
  }
}

TEST(BucketQueue, FitsOnlyWholeNumbersInRange) {
  EXPECT_TRUE(BucketQueue::fits(0, 0));
  EXPECT_TRUE(BucketQueue::fits(BucketQueue::kFValues - 1, BucketQueue::kGValues - 1));
  EXPECT_FALSE(BucketQueue::fits(BucketQueue::kFValues, 0));
  EXPECT_FALSE(BucketQueue::fits(0, BucketQueue::kGValues));
  EXPECT_FALSE(BucketQueue::fits(2.5, 1));
  EXPECT_FALSE(BucketQueue::fits(2, 0.5));
  EXPECT_FALSE(BucketQueue::fits(-1, 0));
  EXPECT_FALSE(BucketQueue::fits(std::nan(""), 0));
  EXPECT_FALSE(BucketQueue::fits(1e300, 0));
}

TEST(OpenList, BytesFollowCapacity) {
  OpenList open;
  open.reserve(100);
  EXPECT_GE(open.bytes(), 100 * sizeof(OpenEntry));
  EXPECT_EQ(sizeof(OpenEntry), 32u);
}

}  // namespace
}  // namespace mpm::detail
