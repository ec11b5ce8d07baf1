#pragma once
// The states a search has seen: a KeyTable (mpm/search/key_table.h) of search nodes.
//
// Memory (for the "memory per stored search node" figure): a SearchNode is 24 bytes (key,
// g, parent, mark), in chunks that never double. A dense table (a lattice of up to 2^28
// keys) adds 4 bytes of index per key in the pages the search reaches: about 28 bytes per
// state. A hashed one adds a slot of 8 bytes with the table at most half full, 16 to 32
// bytes per state: 40 to 56.

#include <cstdint>
#include <limits>

#include "mpm/search/key_table.h"
#include "mpm/search/search_problem.h"

namespace mpm::detail {

/// No node: the parent of the start.
inline constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

/// SearchNode::mark of a closed state. Every other value is the stamp of the last expansion
/// that listed the node as a successor, which is how duplicate successors are detected.
inline constexpr std::uint32_t kClosedMark = std::numeric_limits<std::uint32_t>::max();

struct SearchNode {
  StateKey key;
  /// Best cost from the start found so far through a valid edge (eager) or the final one
  /// (lazy sets it on closing); exact once closed.
  double g;
  // No cached heuristic: it would make the node 32 bytes, a third more memory per state,
  // to save one evaluation per push after the first (the lattice's is a table look-up).
  std::uint32_t parent;
  std::uint32_t mark;

  bool closed() const { return mark == kClosedMark; }
  /// A state just seen: no cost, no parent, never listed.
  static SearchNode fresh(StateKey key) {
    return {key, std::numeric_limits<double>::infinity(), kNoNode, 0};
  }
};
static_assert(sizeof(SearchNode) == 24, "the documented memory figures assume 24 bytes");

/// The search's states: dense node indices, in order of first sight.
using StateTable = KeyTable<SearchNode>;
static_assert(StateTable::kNone == kNoNode, "a node index and a table index are one thing");

}  // namespace mpm::detail
