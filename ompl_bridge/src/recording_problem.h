#pragma once
// A SearchProblem that forwards to the lattice problem and watches the search through the
// calls it makes: it counts expansions and edge evaluations into atomics (read by OMPL's
// progress properties from another thread while the search runs), can replace the goal test
// and heuristic (goals the lattice layer does not know), and records the search tree.
//
// The tree: bestFirstSearch checks an edge from -> to right before it makes `from` the
// parent of `to` (eager: when the edge improves g(to); lazy: when `to` is closed through
// it), and never otherwise, so the last valid isEdgeValid(from, to) names to's parent.
// A test checks the recorded tree against the path the search returns.

#include <atomic>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "mpm/search/search_problem.h"

namespace mpm::bridge {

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
  std::size_t memoryBytes() const override;
  std::size_t memoryGrowthBound() const override;

  /// child -> parent for every state the search reached through an edge.
  const std::unordered_map<StateKey, StateKey>& parents() const { return parents_; }
  /// Moves the recorded tree out (the problem is done with it).
  std::unordered_map<StateKey, StateKey> takeParents() { return std::move(parents_); }

 private:
  SearchProblem& inner_;
  bool record_tree_;
  std::atomic<std::uint64_t>& expansions_;
  std::atomic<std::uint64_t>& edge_evaluations_;
  std::function<bool(StateKey)> is_goal_;
  std::function<double(StateKey)> heuristic_;
  std::unordered_map<StateKey, StateKey> parents_;
};

}  // namespace mpm::bridge
