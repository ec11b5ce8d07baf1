#pragma once
// The narrow interface a best-first search sees (after SBPL/SMPL's split): opaque 64-bit
// state keys, successors with costs, a goal test, a heuristic and an edge check that the
// search may defer (Lazy A*). The domain -- lattice, actions, cost models, collision --
// lives elsewhere and knows nothing of the search algorithm.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace mpm {

/// A search state: integer lattice coordinates (and whatever else the domain needs, such as
/// the previous action) packed into 64 bits by the domain.
using StateKey = std::uint64_t;

/// No state index (SearchProblem::indexesStates).
inline constexpr std::uint32_t kNoStateIndex = 0xffffffffu;

/// What SearchProblem::heuristic returns when a stop of the problem's own ended the work
/// the value needed (a table the heuristic fills as the search asks): no value, rather than
/// a guess that might overestimate.
inline constexpr double kHeuristicStopped = std::numeric_limits<double>::quiet_NaN();

/// One outgoing edge, not yet checked for validity.
struct Successor {
  StateKey state;
  double cost;                          ///< > 0, finite
  std::uint32_t index = kNoStateIndex;  ///< the state's index, if the problem indexes states
};

class SearchProblem {
 public:
  virtual ~SearchProblem() = default;

  /// Appends to `out` (which the caller has cleared) every edge leaving `state` that stays
  /// inside the domain's bounds, without checking it for collisions.
  virtual void successors(StateKey state, std::vector<Successor>& out) = 0;

  /// Whether the motion along the edge `from` -> `to` (a successor of `from`) is valid.
  /// The search calls it at most once per edge; `from` is always a valid state.
  virtual bool isEdgeValid(StateKey from, StateKey to) = 0;

  virtual bool isGoal(StateKey state) = 0;

  /// Estimated cost to the goal. Must be admissible (and, for A*'s optimality without
  /// re-expansions, consistent): the search relies on it. kHeuristicStopped (NaN) if the
  /// problem was told to stop (its own callback) before it knew the value: the search then
  /// ends with kTimeout before it pushes or checks that edge, and a later run goes on with
  /// the expansion from there (ResumableSearch), so no guess is ever pushed.
  virtual double heuristic(StateKey state) = 0;

  /// A bound every key of this problem stays below, if it is small (the search then
  /// indexes its states by key instead of hashing, see KeyTable); 0 if unknown.
  virtual std::uint64_t keyBound() const { return 0; }

  /// Whether the problem numbers its states itself: 0, 1, 2, ... in about the order the
  /// search meets them, one number per key for the problem's life, below kNoStateIndex.
  /// Then every Successor carries its state's index, stateIndex() gives the start's, and
  /// the search keeps its nodes in an array by that index instead of looking each key up
  /// in a table of its own (SMPL's split: the graph interns states, the search indexes).
  /// A problem that keeps a table of its states anyway (a collision cache) saves the
  /// search one look-up per successor so.
  virtual bool indexesStates() const { return false; }
  /// The index of `state`; called only if indexesStates().
  virtual std::uint32_t stateIndex(StateKey /*state*/) { return kNoStateIndex; }
  /// The state whose index is `index` (one that stateIndex() or a Successor gave); called
  /// only if indexesStates(). The search then keeps no keys of its own: the problem's table
  /// has them already, and a node without one is a third smaller.
  virtual StateKey indexedState(std::uint32_t index);
  /// How many indices are taken so far (all below this); if indexesStates(), one expansion
  /// adds at most twice its successors to it, the bound memory limits are predicted with.
  virtual std::size_t indexedStates() const { return 0; }

  /// Bytes the problem holds on the search's behalf (caches of collision results and the
  /// like); counted against SearchOptions::max_memory_bytes and in stats.memory_bytes.
  virtual std::size_t memoryBytes() const { return 0; }
  /// At most how much memoryBytes() grows while the search expands one state (its
  /// successors, their heuristics and edge checks), so that a memory limit can stop the
  /// search before a growth would pass it rather than after.
  virtual std::size_t memoryGrowthBound() const { return 0; }
};

}  // namespace mpm
