// The state table against std::unordered_map, across many growths, hashed and dense.

#include "state_table.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <unordered_map>
#include <vector>

namespace mpm::detail {
namespace {

/// The table of the search's own keys (not indexed by the problem).
using Table = StateTable::Keys;

TEST(StateTable, MatchesUnorderedMap) {
  std::mt19937_64 rng(7);
  Table table(4);  // start tiny so the test crosses many growths
  std::unordered_map<StateKey, std::uint32_t> reference;
  std::vector<StateKey> keys;
  for (int i = 0; i < 200000; ++i) {
    StateKey key = 0;
    switch (i % 4) {
      case 0:
        key = rng();  // scattered
        break;
      case 1:
        key = static_cast<StateKey>(i);  // dense, as packed small coordinates
        break;
      case 2:
        key = static_cast<StateKey>(i) << 32;  // only high bits differ
        break;
      default:
        key = keys.empty() ? 0 : keys[rng() % keys.size()];  // a repeat
    }
    bool inserted = false;
    const std::uint32_t index = table.findOrInsert(key, inserted);
    const auto [it, fresh] = reference.emplace(key, static_cast<std::uint32_t>(reference.size()));
    ASSERT_EQ(inserted, fresh);
    ASSERT_EQ(index, it->second) << "indices are dense, in order of insertion";
    if (fresh) keys.push_back(key);
    ASSERT_EQ(table[index].key, key);
  }
  EXPECT_EQ(table.size(), reference.size());
  // Every key still found after all the growths, nothing inserted twice.
  for (const auto& [key, index] : reference) {
    bool inserted = true;
    EXPECT_EQ(table.findOrInsert(key, inserted), index);
    EXPECT_FALSE(inserted);
  }
  EXPECT_EQ(table.size(), reference.size());
  // Capacity-based: at least a node and two slots (load <= 1/2) per state.
  EXPECT_GE(table.bytes(), table.size() * (sizeof(KeyedNode) + 16));
}

/// The directories' pages as the table stores them: 1-KiB blocks in 2-MiB chunks; `blocks`
/// of them held.
ChunkedVector<std::array<std::uint32_t, Table::kDirectoryPageKeys>> pageBlocks(std::size_t blocks) {
  ChunkedVector<std::array<std::uint32_t, Table::kDirectoryPageKeys>> held;
  for (std::size_t i = 0; i < blocks; ++i) held.push_back({});
  return held;
}

TEST(StateTable, DenseMatchesUnorderedMap) {
  constexpr std::uint64_t kBound = std::uint64_t{1} << 18;
  std::mt19937_64 rng(11);
  Table table(4, kBound);
  ASSERT_TRUE(table.dense());
  std::unordered_map<StateKey, std::uint32_t> reference;
  for (int i = 0; i < 100000; ++i) {
    // Both ends of the range, and many repeats: 100,000 draws from 2^18 keys.
    const StateKey key = i < 2 ? (i == 0 ? 0 : kBound - 1) : rng() % kBound;
    bool inserted = false;
    const std::uint32_t index = table.findOrInsert(key, inserted);
    const auto [it, fresh] = reference.emplace(key, static_cast<std::uint32_t>(reference.size()));
    ASSERT_EQ(inserted, fresh);
    ASSERT_EQ(index, it->second) << "indices are dense, in order of insertion";
    ASSERT_EQ(table[index].key, key);
  }
  EXPECT_EQ(table.size(), reference.size());
  // 100,000 draws from 2^18 keys reach all 64 pages of the index; the records take their
  // chunks, and growing never doubles anything.
  const std::size_t pages = kBound / Table::kPageKeys;
  ChunkedVector<KeyedNode> records;
  for (std::size_t i = 0; i < table.size(); ++i) records.push_back(KeyedNode::fresh(0));
  EXPECT_EQ(table.bytes(), records.bytes() + pages * (Table::kPageKeys * 4 + sizeof(void*)));
  EXPECT_EQ(table.growthBytes(3), records.growthBytes(3) + 3 * Table::kPageKeys * 4);
}

TEST(StateTable, DenseIndexPaysOnlyForThePagesReached) {
  // A lattice's packed keys leave values unused (a 257-value joint takes 9 bits): a bound of
  // 2^26 with keys in one corner of it allocates one 16-KiB page of index, not 256 MiB.
  constexpr std::uint64_t kBound = std::uint64_t{1} << 26;
  Table table(4, kBound);
  ASSERT_TRUE(table.dense());
  for (StateKey key = 0; key < 1000; ++key) table.findOrInsert(key);
  bool inserted = false;
  EXPECT_EQ(table.findOrInsert(kBound - 1, inserted), 1000u);  // a second page, far away
  EXPECT_TRUE(inserted);
  EXPECT_EQ(table.findOrInsert(17, inserted), 17u);
  EXPECT_FALSE(inserted);
  const std::size_t pointers = kBound / Table::kPageKeys * sizeof(void*);
  const std::size_t records = (1001 * sizeof(KeyedNode) + 4095) / 4096 * 4096 + sizeof(void*);
  EXPECT_EQ(table.bytes(), records + 2 * Table::kPageKeys * 4 + pointers);
}

TEST(StateTable, DenseIndexCoversA4LinkLattice) {
  // 2^35 keys (8 + 9 + 9 + 9 bits): pages in directories, made as keys reach them. Keys in a
  // few blobs, as a search's, and at both ends of the range, against a hash map.
  constexpr std::uint64_t kBound = std::uint64_t{1} << 35;
  Table table(4, kBound);
  ASSERT_TRUE(table.dense());
  std::mt19937_64 rng(9);
  std::unordered_map<StateKey, std::uint32_t> reference;
  for (int i = 0; i < 200000; ++i) {
    const StateKey centre = (rng() % 4) * (kBound / 4) + kBound / 8;
    const StateKey key = i < 2 ? (i == 0 ? 0 : kBound - 1) : centre + rng() % 100000;
    bool inserted = false;
    const std::uint32_t index = table.findOrInsert(key, inserted);
    const auto [it, fresh] = reference.emplace(key, static_cast<std::uint32_t>(reference.size()));
    ASSERT_EQ(inserted, fresh);
    ASSERT_EQ(index, it->second);
    ASSERT_EQ(table[index].key, key);
  }
  EXPECT_EQ(table.size(), reference.size());
  // Six directories (the two ends and four blobs, each within one) and their pointers,
  // 2^35 / 256 / 512 of them: 2 MiB, not the 1 GiB of one pointer per page.
  std::set<StateKey> pages;
  for (const auto& [key, index] : reference) pages.insert(key / Table::kDirectoryPageKeys);
  ChunkedVector<KeyedNode> records;
  for (std::size_t i = 0; i < table.size(); ++i) records.push_back(KeyedNode::fresh(0));
  const std::size_t pointers = kBound / Table::kDirectoryPageKeys / Table::kDirectoryPages;
  const auto blocks = pageBlocks(pages.size());
  EXPECT_EQ(table.bytes(), records.bytes() + blocks.bytes() +
                               6 * Table::kDirectoryPages * sizeof(void*) +
                               pointers * sizeof(void*));
  EXPECT_EQ(table.growthBytes(3), records.growthBytes(3) + blocks.growthBytes(3) +
                                      3 * Table::kDirectoryPages * sizeof(void*));
}

TEST(StateTable, LargeOrUnknownBoundsHash) {
  EXPECT_FALSE(Table(4).dense());
  EXPECT_FALSE(Table(4, Table::kMaxDenseKeys + 1).dense());
  EXPECT_TRUE(Table(4, Table::kMaxDenseKeys).dense());
}

TEST(StateTable, FreshNodeDefaults) {
  Table table(16);
  bool inserted = false;
  const std::uint32_t index = table.findOrInsert(std::numeric_limits<StateKey>::max(), inserted);
  EXPECT_TRUE(inserted);
  const KeyedNode& node = table[index];
  EXPECT_EQ(node.key, std::numeric_limits<StateKey>::max());
  EXPECT_EQ(node.g, std::numeric_limits<double>::infinity());
  EXPECT_EQ(node.parent, kNoNode);
  EXPECT_FALSE(node.closed());
}

// A prefetch is only a hint, but it reads the index to find the address: keys whose page
// or directory was never made, at both ends of the range, in every mode, change nothing
// (and under ASan read nothing they should not).
TEST(StateTable, PrefetchChangesNothing) {
  for (const std::uint64_t bound :
       {std::uint64_t{0}, std::uint64_t{1} << 20, std::uint64_t{1} << 35}) {
    Table table(4, bound);
    const StateKey top = bound == 0 ? ~StateKey{0} : bound - 1;
    for (const StateKey key : {StateKey{0}, StateKey{5000}, top}) table.prefetch(key);
    table.findOrInsert(5000);
    for (const StateKey key : {StateKey{0}, StateKey{5000}, StateKey{5001}, top}) {
      table.prefetch(key);
    }
    EXPECT_EQ(table.size(), 1u);
    bool inserted = true;
    EXPECT_EQ(table.findOrInsert(5000, inserted), 0u);
    EXPECT_FALSE(inserted);
  }
  StateTable by_index(4, 0, true);
  by_index.prefetch(7, 1000);  // no node yet
  by_index.findOrInsert(7, 3);
  by_index.prefetch(7, 3);
  EXPECT_EQ(by_index.size(), 4u);
}

TEST(StateTable, ByIndexKeepsANodePerProblemIndex) {
  // The problem's indices name the nodes; indices it handed out before the search met them
  // (an earlier search's, say) get fresh nodes. The keys stay the problem's.
  StateTable table(16, 1 << 10, true);
  ASSERT_TRUE(table.byIndex());
  EXPECT_EQ(table.findOrInsert(700, 3), 3u);
  EXPECT_EQ(table.size(), 4u);
  EXPECT_EQ(table[3].g, std::numeric_limits<double>::infinity());
  table[3].g = 5.0;
  EXPECT_EQ(table.findOrInsert(700, 3), 3u);
  EXPECT_EQ(table[3].g, 5.0) << "met again: the same node";
  EXPECT_EQ(table.findOrInsert(12, 0), 0u);
  EXPECT_EQ(table.size(), 4u);
  EXPECT_EQ(table[1].parent, kNoNode);
  EXPECT_FALSE(table[1].closed());
  // Its memory is the nodes' (16 bytes each: no key, no index of keys), and a growth bound
  // covers every index the problem may hand out meanwhile.
  ChunkedVector<SearchNode> nodes;
  for (int i = 0; i < 4; ++i) nodes.push_back(SearchNode::fresh());
  EXPECT_EQ(table.bytes(), nodes.bytes());
  EXPECT_EQ(table.growthBytes(8, 4), 0u);
  EXPECT_EQ(table.growthBytes(8, 100000), nodes.growthBytes(100000 - 4));
  EXPECT_GE(table.growthBytes(8, 100000), (100000 - 4) * sizeof(SearchNode));
}

}  // namespace
}  // namespace mpm::detail
