#include "recording_problem.h"

namespace mpm::bridge {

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
  if (valid && record_tree_) parents_[to] = from;
  return valid;
}

bool RecordingProblem::isGoal(StateKey state) {
  return is_goal_ ? is_goal_(state) : inner_.isGoal(state);
}

double RecordingProblem::heuristic(StateKey state) {
  return heuristic_ ? heuristic_(state) : inner_.heuristic(state);
}

namespace {
// One heap node per entry (next pointer, key, parent) and one bucket pointer each.
constexpr std::size_t kNode = sizeof(void*) + 2 * sizeof(StateKey);
// More successors than one expansion of any lattice has (2 per joint, at most 16 joints).
constexpr std::size_t kMaxSuccessors = 32;
}  // namespace

std::size_t RecordingProblem::memoryBytes() const {
  return inner_.memoryBytes() + parents_.size() * kNode + parents_.bucket_count() * sizeof(void*);
}

std::size_t RecordingProblem::memoryGrowthBound() const {
  // New nodes, and a rehash that doubles the buckets.
  const std::size_t tree =
      record_tree_ ? kMaxSuccessors * kNode + parents_.bucket_count() * sizeof(void*) : 0;
  return inner_.memoryGrowthBound() + tree;
}

}  // namespace mpm::bridge
