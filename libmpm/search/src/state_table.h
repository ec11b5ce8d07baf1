#pragma once
// The states a search has seen, as dense node indices in order of first sight.
//
// Two ways to number them. By default the search's own KeyTable of keyed nodes
// (mpm/search/key_table.h) looks each key up. A problem that numbers its states itself
// (SearchProblem::indexesStates, as the lattice does with its collision cache) hands each
// successor's index over, and the nodes then sit in an array by that index: one look-up
// of a key per successor instead of two, the problem's and the search's, and no key in the
// node (the problem names the state of an index, SearchProblem::indexedState).
//
// Memory (for the "memory per stored search node" figure): a SearchNode is 16 bytes (g,
// parent, mark), a KeyedNode 24 (and the key), in chunks that never double. A dense table
// (a lattice of up to 2^36 keys) adds 4 bytes of index per key in the pages the search
// reaches: about 28 bytes per state. A hashed one adds a slot of 8 bytes with the table at
// most half full, 16 to 32 bytes per state: 40 to 56. By the problem's index: 16 bytes per
// index the problem has handed out, the problem's own table counted apart
// (SearchProblem::memoryBytes).

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "mpm/search/chunked_vector.h"
#include "mpm/search/key_table.h"
#include "mpm/search/search_problem.h"

namespace mpm::detail {

/// No node: the parent of the start.
inline constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

/// SearchNode::mark of a closed state. Every other value is the stamp of the last expansion
/// that listed the node as a successor, which is how duplicate successors are detected.
inline constexpr std::uint32_t kClosedMark = std::numeric_limits<std::uint32_t>::max();

struct SearchNode {
  /// Best cost from the start found so far through a valid edge (eager) or the final one
  /// (lazy sets it on closing); exact once closed.
  double g;
  // No cached heuristic: it would make the node half as large again, to save one
  // evaluation per push after the first (the lattice's is a table look-up).
  std::uint32_t parent;
  std::uint32_t mark;

  bool closed() const { return mark == kClosedMark; }
  /// A state just seen: no cost, no parent, never listed.
  static SearchNode fresh() { return {std::numeric_limits<double>::infinity(), kNoNode, 0}; }
};
static_assert(sizeof(SearchNode) == 16, "the documented memory figures assume 16 bytes");

/// A node of the search's own table, which must keep the key (KeyTable's Record).
struct KeyedNode : SearchNode {
  StateKey key;
  static KeyedNode fresh(StateKey key) { return {SearchNode::fresh(), key}; }
};
static_assert(sizeof(KeyedNode) == 24, "the documented memory figures assume 24 bytes");

class StateTable {
 public:
  using Keys = KeyTable<KeyedNode>;
  static constexpr std::size_t kMaxRecords = Keys::kMaxRecords;
  static_assert(Keys::kNone == kNoNode && kNoStateIndex == kNoNode,
                "a node index, a table index and a problem's index are one thing");

  /// By the problem's indices if `by_index`, else a KeyTable for `expected_records` keys
  /// below `key_bound` (KeyTable's constructor).
  StateTable(std::size_t expected_records, std::uint64_t key_bound, bool by_index)
      : by_index_(by_index), keys_(by_index ? 0 : expected_records, by_index ? 0 : key_bound) {}

  bool byIndex() const { return by_index_; }

  /// The node of `key`, whose problem index is `index` (by index, the key is not read), made
  /// fresh if it is new.
  std::uint32_t findOrInsert(StateKey key, std::uint32_t index) {
    if (!by_index_) return keys_.findOrInsert(key);
    // Indices the search has not met yet (the problem met them first, or in an earlier
    // search) get nodes too.
    while (nodes_.size() <= index) nodes_.push_back(SearchNode::fresh());
    return index;
  }

  /// The key of node `n`, kept only by key (by index, ask the problem).
  StateKey key(std::uint32_t n) const {
    assert(!by_index_);
    return keys_[n].key;
  }

  /// Starts loading the node findOrInsert(key, index) will return (or, by key, the table's
  /// entry for it): see KeyTable::prefetch.
  void prefetch(StateKey key, std::uint32_t index) const {
    if (!by_index_) {
      keys_.prefetch(key);
    } else if (index < nodes_.size()) {
      __builtin_prefetch(&nodes_[index]);
    }
  }

  /// Starts loading node `n` (an index findOrInsert returned) into the cache.
  void prefetchNode(std::uint32_t n) const { __builtin_prefetch(&(*this)[n]); }

  SearchNode& operator[](std::uint32_t n) { return by_index_ ? nodes_[n] : keys_[n]; }
  const SearchNode& operator[](std::uint32_t n) const { return by_index_ ? nodes_[n] : keys_[n]; }

  /// Nodes held (by index: one per index up to the largest met).
  std::size_t size() const { return by_index_ ? nodes_.size() : keys_.size(); }
  std::size_t bytes() const { return by_index_ ? nodes_.bytes() : keys_.bytes(); }
  /// At most how much more memory meeting `extra` more states takes: by key, their records;
  /// by index, nodes for every index below `indexed` (as far as the problem's count can
  /// reach meanwhile) that has none yet.
  std::size_t growthBytes(std::size_t extra, std::size_t indexed) const {
    if (!by_index_) return keys_.growthBytes(extra);
    return nodes_.growthBytes(std::max(indexed, nodes_.size()) - nodes_.size());
  }

 private:
  bool by_index_;
  Keys keys_;
  ChunkedVector<SearchNode> nodes_;
};

}  // namespace mpm::detail
