#pragma once
// The states a search has seen: a KeyTable (mpm/search/key_table.h) of search nodes.
//
// Memory (for the "memory per stored search node" figure): a SearchNode is 32 bytes (key,
// g, h, parent, mark) and a slot 8 bytes with the table at most half full, so 16 to 32
// bytes of slots per state. Both live in doubling vectors: a stored state costs 48 bytes
// when they are just full, up to 96 right after both grow.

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
  /// Heuristic cached at first use (the domain's heuristic may be costly and, in the lazy
  /// variant, a state is pushed once per parent); NaN until computed.
  double h;
  std::uint32_t parent;
  std::uint32_t mark;

  bool closed() const { return mark == kClosedMark; }
  /// A state just seen: no cost, no heuristic yet, no parent, never listed.
  static SearchNode fresh(StateKey key) {
    return {key, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
            kNoNode, 0};
  }
};
static_assert(sizeof(SearchNode) == 32, "the documented memory figures assume 32 bytes");

/// The search's states: dense node indices, in order of first sight.
using StateTable = KeyTable<SearchNode>;
static_assert(StateTable::kNone == kNoNode, "a node index and a table index are one thing");

}  // namespace mpm::detail
