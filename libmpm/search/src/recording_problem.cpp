#include "mpm/search/recording_problem.h"

#include <algorithm>

namespace mpm {

RecordingProblem::RecordingProblem(SearchProblem& inner, bool record_tree,
                                   std::atomic<std::uint64_t>& expansions,
                                   std::atomic<std::uint64_t>& edge_evaluations)
    : inner_(inner),
      record_tree_(record_tree),
      expansions_(expansions),
      edge_evaluations_(edge_evaluations) {}

void RecordingProblem::setGoal(std::function<bool(StateKey)> is_goal,
                               std::function<double(StateKey)> heuristic) {
  is_goal_ = std::move(is_goal);
  heuristic_ = std::move(heuristic);
}

void RecordingProblem::successors(StateKey state, std::vector<Successor>& out) {
  // The search asks for successors once per expansion.
  expansions_.fetch_add(1, std::memory_order_relaxed);
  inner_.successors(state, out);
}

bool RecordingProblem::isEdgeValid(StateKey from, StateKey to) {
  edge_evaluations_.fetch_add(1, std::memory_order_relaxed);
  const bool valid = inner_.isEdgeValid(from, to);
  if (valid && record_tree_) edges_.emplace_back(to, from);
  return valid;
}

bool RecordingProblem::isGoal(StateKey state) {
  return is_goal_ ? is_goal_(state) : inner_.isGoal(state);
}

double RecordingProblem::heuristic(StateKey state) {
  return heuristic_ ? heuristic_(state) : inner_.heuristic(state);
}

namespace {
// As many successors as one expansion of any lattice has (2 per joint, at most 32 joints).
constexpr std::size_t kMaxSuccessors = 64;
}  // namespace

std::size_t RecordingProblem::memoryBytes() const {
  return inner_.memoryBytes() + edges_.capacity() * sizeof(TreeEdges::value_type);
}

std::size_t RecordingProblem::memoryGrowthBound() const {
  // A doubling of the edge buffer holds the old and the new one at once.
  const std::size_t tree =
      record_tree_ && edges_.size() + kMaxSuccessors > edges_.capacity()
          ? 2 * std::max(edges_.capacity(), kMaxSuccessors) * sizeof(TreeEdges::value_type)
          : 0;
  return inner_.memoryGrowthBound() + tree;
}

}  // namespace mpm
