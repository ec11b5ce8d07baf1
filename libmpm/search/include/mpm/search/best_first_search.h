#pragma once
// A*, Weighted A* and Lazy (Weighted) A* over a SearchProblem.
//
// - A* (Hart, Nilsson, Raphael 1968) and Weighted A* (Pohl 1970): f = g + w h, w >= 1.
//   With an admissible, consistent heuristic A* (w = 1) returns an optimal path and WA* a
//   path of cost <= w * optimal. No variant re-expands a closed state: with a consistent
//   heuristic A* never needs to, and WA* keeps its w-bound without re-opening (Likhachev,
//   Gordon, Thrun, ARA*, 2003).
// - Lazy A* (as in the source paper; cf. Cohen, Phillips, Likhachev, "Planning single-arm
//   manipulations with n-arm robots", 2014 for lazy edge evaluation in arm lattices): an
//   edge is not checked when it is generated; each (parent, state) candidate is pushed
//   unchecked, and the edge is checked when that candidate is popped. An invalid candidate
//   is dropped and the next one popped, so the state may still be reached through another
//   parent. Same path cost as A* with a consistent heuristic, far fewer edge checks.
//
// Tie-breaking among equal f: larger g first (deeper, closer to the goal), then the entry
// pushed last first. Both are deterministic, so the same problem gives the same path.
//
// Termination: `stop` is polled before every expansion, a deadline (SearchOptions::deadline)
// kept even across the reallocations of large containers; limits on expansions and on the
// bytes held by the search's containers end the search with their own status. A heuristic
// stopped by the problem's own callback (kHeuristicStopped) ends it with kTimeout too.

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include "mpm/search/search_problem.h"
#include "mpm/search/search_result.h"

namespace mpm {

struct SearchOptions {
  double weight = 1.0;  ///< heuristic weight w >= 1 (1 = A*)
  bool lazy = false;    ///< Lazy (Weighted) A*
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();
  /// Bound on the bytes the search's containers and the problem's caches hold (by capacity,
  /// as stats.memory_bytes reports them), checked before every expansion together with how
  /// much that expansion could add (SearchProblem::memoryGrowthBound), so it is never
  /// exceeded, except by the containers the search starts with (~100 KB) if it is smaller.
  std::uint64_t max_memory_bytes = std::numeric_limits<std::uint64_t>::max();
  /// Polled before every expansion; returning true ends the search with kTimeout.
  std::function<bool()> stop;
  /// A wall-clock deadline, if any: the search ends with kTimeout once it has passed (the
  /// clock read every kStopPollInterval expansions), or earlier, right before an expansion
  /// that may reallocate a large container, if that reallocation would end after it. A
  /// doubling state table moves and re-hashes every record at once (about 0.1 s at a few
  /// million states), which a deadline polled between expansions cannot interrupt; the
  /// search times its earlier reallocations to predict the next.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// The deadline `seconds` after `from` (steady clock; now by default).
std::chrono::steady_clock::time_point deadlineIn(
    double seconds, std::chrono::steady_clock::time_point from = std::chrono::steady_clock::now());

/// `stop` asked at the first and then every `interval`-th poll only, and true from its
/// first true on. For a clock: reading one costs 25-50 ns in a VM, as much as a tenth of a
/// 2-link expansion, and a time limit need not be honoured to the expansion.
std::function<bool()> pollEvery(unsigned interval, std::function<bool()> stop);
/// The interval mpm's planners poll their clocks at: 16 expansions are 15-200 us.
inline constexpr unsigned kStopPollInterval = 16;

/// The options' stop callback and deadline as one callback (the deadline read at the first
/// and every `interval`-th call, and true from then on), for work before, inside (a
/// problem's heuristic tables) or after the search under the same limits. 1 for a caller
/// that polls only every so much work of its own.
std::function<bool()> stopOrDeadline(const SearchOptions& options,
                                     unsigned interval = kStopPollInterval);

/// A best-first search that can stop and go on: each run() continues where the last one
/// stopped, as if the search had never stopped. Why: the lattice planner searches from both
/// ends at once on one core, in turns, and gives the next turn to the direction nearer its
/// end (lattice_planner.h). Both runs below and bestFirstSearch make the same expansions in
/// the same order. The problem must outlive the object and not change between runs.
class ResumableSearch {
 public:
  /// Throws std::invalid_argument for options out of range (as bestFirstSearch).
  /// options.max_expansions and max_memory_bytes are ignored: run() takes them.
  ResumableSearch(SearchProblem& problem, StateKey start, const SearchOptions& options);
  ~ResumableSearch();
  ResumableSearch(const ResumableSearch&) = delete;
  ResumableSearch& operator=(const ResumableSearch&) = delete;

  /// Searches on until the search ends (solved, or no path), has made `max_expansions`
  /// expansions in all its runs, would hold more than `max_memory_bytes`, or is stopped by
  /// the options' stop callback or deadline. Statistics count all runs; after kSolved or
  /// kNoPath, further runs return the same result.
  SearchResult run(std::uint64_t max_expansions, std::uint64_t max_memory_bytes);

  /// The f value of the state closed last (0 before the first): with w = 1 and a consistent
  /// heuristic, a lower bound on the cost of every path not yet found, never decreasing.
  double lastF() const;
  /// Bytes the search and its problem hold now (0 before the first run).
  std::uint64_t bytes() const;

 private:
  class Search;
  std::unique_ptr<Search> search_;
};

/// Runs the search from `start`. Throws std::invalid_argument for options out of range
/// (w < 1, NaN or infinite). The start is assumed valid (the domain checks it); if it is a goal the
/// result is a one-state path of cost 0.
SearchResult bestFirstSearch(SearchProblem& problem, StateKey start, const SearchOptions& options);

}  // namespace mpm
