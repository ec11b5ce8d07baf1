#pragma once
// A SearchProblem that forwards to another and watches the search through the calls it
// makes: it counts expansions and edge evaluations into atomics (which another thread may
// read while the search runs: OMPL's progress properties), can replace the goal test and
// heuristic (goals the inner problem does not know), and records the search tree.
//
// The tree: bestFirstSearch checks an edge from -> to right before it makes `from` the
// parent of `to` (eager: when the edge improves g(to); lazy: when `to` is closed through
// it), and never otherwise, so the last valid isEdgeValid(from, to) names to's parent.
// A test checks the recorded tree against the path the search returns. The edges are
// appended to a flat vector, not kept in a map: a node-based map of millions of entries
// re-hashed for 0.1 s at a time inside the search, where no deadline can interrupt it,
// and its growth is now the kind the search predicts (a doubling buffer).

#include <atomic>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "mpm/search/large_page_allocator.h"
#include "mpm/search/search_problem.h"

namespace mpm {

class RecordingProblem : public SearchProblem {
 public:
  RecordingProblem(SearchProblem& inner, bool record_tree, std::atomic<std::uint64_t>& expansions,
                   std::atomic<std::uint64_t>& edge_evaluations);

  /// Replaces the inner problem's goal test and heuristic.
  void setGoal(std::function<bool(StateKey)> is_goal, std::function<double(StateKey)> heuristic);

  void successors(StateKey state, std::vector<Successor>& out) override;
  bool isEdgeValid(StateKey from, StateKey to) override;
  bool isGoal(StateKey state) override;
  double heuristic(StateKey state) override;
  std::uint64_t keyBound() const override { return inner_.keyBound(); }
  bool indexesStates() const override { return inner_.indexesStates(); }
  std::uint32_t stateIndex(StateKey state) override { return inner_.stateIndex(state); }
  StateKey indexedState(std::uint32_t index) override { return inner_.indexedState(index); }
  std::size_t indexedStates() const override { return inner_.indexedStates(); }
  std::size_t memoryBytes() const override;
  std::size_t memoryGrowthBound() const override;

  using TreeEdges =
      std::vector<std::pair<StateKey, StateKey>, LargePageAllocator<std::pair<StateKey, StateKey>>>;
  /// (child, parent) for every valid edge checked, in order: a child's last one names its
  /// parent.
  const TreeEdges& treeEdges() const { return edges_; }
  /// Forgets the recorded tree: the search starts over.
  void clearTree() { edges_.clear(); }
  /// Moves the recorded tree out (the problem is done with it).
  TreeEdges takeTreeEdges() { return std::move(edges_); }

 private:
  SearchProblem& inner_;
  bool record_tree_;
  std::atomic<std::uint64_t>& expansions_;
  std::atomic<std::uint64_t>& edge_evaluations_;
  std::function<bool(StateKey)> is_goal_;
  std::function<double(StateKey)> heuristic_;
  TreeEdges edges_;
};

}  // namespace mpm
