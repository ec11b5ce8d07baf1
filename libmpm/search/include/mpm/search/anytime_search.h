#pragma once
// ARA*: Anytime Repairing A* (Likhachev, Gordon, Thrun, "ARA*: Anytime A* with Provable
// Bounds on Sub-Optimality", NIPS 2003) over a SearchProblem.
//
// A first Weighted A* search at the initial weight w0, then the weight lowered by a step at a
// time down to 1, each iteration reusing the work of the ones before it: the states whose g
// improved after they were expanded in an iteration wait in INCONS instead of being
// re-expanded in it, and the next iteration starts from OPEN and INCONS, re-sorted by its
// weight, instead of from the start. So no state is expanded twice in one iteration, and
// states expanded in an earlier iteration only again if their cost improved since.
//
// Assumptions: positive edge costs, an admissible and consistent heuristic (h = 0 at every
// goal). Then every iteration at weight w ends with a path of cost <= w * optimum, costs
// never increase from one iteration to the next, and the iteration at w = 1 ends with the
// optimum, proven (the suboptimality bound of the paper's epsilon', cost / min over OPEN and
// INCONS of g + h, reaching 1; it may do so at a larger weight, which ends the search then).
//
// Eager or lazy (SearchOptions::lazy, as bestFirstSearch's Lazy A*): a lazy iteration pushes
// unchecked candidates (parent, state) and checks the edge when one pops, and a candidate
// that would improve a state already expanded in the iteration waits in INCONS unchecked. An
// edge may be checked again in a later iteration when its source improves; the problem
// answers repeats from its cache if it keeps one (LatticeProblem does).
//
// Separate from bestFirstSearch, whose loop is tuned for A* (whole-number buckets, no per
// state heuristic or iteration mark): weighted f values are rarely whole numbers, and every
// state here keeps its heuristic (re-sorting OPEN at a new weight needs it) and the cost of
// the edge from its parent (an iteration's path may be cheaper than its goal's g, after
// improvements of g that did not reach the goal, and the cost reported is the path's).
//
// Termination: the options' stop, deadline (polled every kStopPollInterval expansions; large
// reallocations are not predicted as bestFirstSearch does), expansion and memory limits hold
// for all iterations together. A stopped search with a solution returns it as solved, not
// proven optimal; one without returns the stop's status, as bestFirstSearch does.

#include <cstdint>
#include <functional>
#include <vector>

#include "mpm/search/best_first_search.h"
#include "mpm/search/search_problem.h"
#include "mpm/search/search_result.h"

namespace mpm {

struct AnytimeOptions {
  static constexpr double kDefaultInitialWeight = 3.0;
  static constexpr double kDefaultWeightStep = 0.5;
  double initial_weight = kDefaultInitialWeight;  ///< w0 >= 1, finite
  /// The weight falls by this much after every iteration (> 0), to 1 at the last; from the
  /// iteration's bound rather than its weight if that is lower (nextAnytimeWeight).
  double weight_step = kDefaultWeightStep;
  /// Lazy evaluation, the limits, the stop callback and the deadline; `weight` is ignored.
  SearchOptions search;
};

/// The solution of one iteration.
struct AnytimeSolution {
  double weight = 1.0;  ///< the iteration's weight
  /// cost <= bound * optimum: the smaller of the weight and the cost over a lower bound on
  /// the optimum (epsilon' of the paper); 1 once proven optimal.
  double bound = 1.0;
  double cost = 0.0;
  std::vector<StateKey> path;    ///< start first, goal last
  std::uint64_t expansions = 0;  ///< all iterations' so far
  double time_ms = 0.0;          ///< since the search began
  bool proven_optimal = false;
};

struct AnytimeResult {
  /// The best solution (the last) with the statistics of all iterations: kSolved if any
  /// iteration ended, else why none did (kNoPath, kTimeout, kExpansionLimit, kMemoryLimit).
  SearchResult search;
  /// Every iteration's solution, in order; costs never increase.
  std::vector<AnytimeSolution> solutions;
  /// Whether the best is proven optimal; false if the search was stopped before.
  bool proven_optimal = false;
  /// The weight of the iteration that was running or ended last.
  double weight = 1.0;
  /// How the iterations ended, whether or not one had a solution: kSolved when the last
  /// proved its path optimal, kNoPath when no path exists, else the limit that stopped them
  /// (a caller that goes on with another search needs to know which).
  SearchStatus ended = SearchStatus::kTimeout;
};

using AnytimeCallback = std::function<void(const AnytimeSolution&)>;

/// The weight of the iteration after one at `weight`: `step` lower, never below 1.
double nextAnytimeWeight(double weight, double step);
/// The weight of the iteration after the one that found `solution`: `step` below the
/// smaller of its weight and its bound. An iteration at a weight the path already meets
/// could promise nothing better, so the weights the bound has passed are skipped.
double nextAnytimeWeight(const AnytimeSolution& solution, double step);

/// Runs ARA* from `start`, calling `on_solution` (if set) with every iteration's solution as
/// soon as it is found, from the search's thread. Throws std::invalid_argument for options out
/// of range (initial weight < 1, a step <= 0, either NaN or infinite).
AnytimeResult anytimeSearch(SearchProblem& problem, StateKey start, const AnytimeOptions& options,
                            const AnytimeCallback& on_solution = {});

}  // namespace mpm
