// ARA* (anytimeSearch) against an independent Dijkstra on the random grids and graphs of
// best_first_search_test.cpp: every iteration within its weight of the optimum, costs never
// rising, the last one the optimum and proven so; less work than separate Weighted A*
// searches at the same weights; the callback, the stops and the options.

#include "mpm/search/anytime_search.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "mpm/search/best_first_search.h"
#include "search_test_problems.h"

namespace mpm {
namespace {

using namespace mpm::test;  // NOLINT: the shared test problems

AnytimeOptions anytime(double initial_weight, double step, bool lazy) {
  AnytimeOptions options;
  options.initial_weight = initial_weight;
  options.weight_step = step;
  options.search.lazy = lazy;
  return options;
}

SearchResult asResult(const AnytimeSolution& solution) {
  SearchResult r;
  r.status = SearchStatus::kSolved;
  r.path = solution.path;
  r.cost = solution.cost;
  return r;
}

/// Every solution of a search that ran to its end: valid, within its weight (and its bound)
/// of the optimum, no dearer than the one before, the last one optimal and proven.
void expectAnytimeSolutions(const CountingProblem& problem, StateKey start, const AnytimeResult& r,
                            double optimum, double initial_weight) {
  ASSERT_EQ(r.search.status, SearchStatus::kSolved);
  ASSERT_FALSE(r.solutions.empty());
  EXPECT_EQ(r.solutions.front().weight, initial_weight);
  double last_cost = kInf;
  double last_weight = kInf;
  std::uint64_t last_expansions = 0;
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    SCOPED_TRACE("solution " + std::to_string(i));
    const AnytimeSolution& s = r.solutions[i];
    expectValidPath(problem, start, asResult(s));
    EXPECT_LE(s.cost, s.weight * optimum + tolerance(optimum));
    EXPECT_GE(s.bound, 1.0);
    EXPECT_LE(s.bound, s.weight);
    EXPECT_LE(s.cost, s.bound * optimum + tolerance(optimum));
    EXPECT_LE(s.cost, last_cost);
    EXPECT_LT(s.weight, last_weight);
    EXPECT_GE(s.expansions, last_expansions);
    EXPECT_EQ(s.proven_optimal, i + 1 == r.solutions.size());
    if (s.proven_optimal) {
      EXPECT_EQ(s.bound, 1.0);
    }
    last_cost = s.cost;
    last_weight = s.weight;
    last_expansions = s.expansions;
  }
  EXPECT_NEAR(r.solutions.back().cost, optimum, tolerance(optimum));
  EXPECT_TRUE(r.proven_optimal);
  EXPECT_EQ(r.search.cost, r.solutions.back().cost);
  EXPECT_EQ(r.search.path, r.solutions.back().path);
  EXPECT_EQ(r.search.stats.expansions, r.solutions.back().expansions);
}

// ---------------------------------------------------------------------------------------
// Bounds and optimality on random instances

TEST(AnytimeSearchRandom, EveryIterationWithinItsWeightAndTheLastOptimalEagerAndLazy) {
  int improved = 0;  // instances whose costs fell at least once: the test has teeth
  for (bool lazy : {false, true}) {
    for (int i = 0; i < kInstances; ++i) {
      Instance instance = makeInstance(i);
      SCOPED_TRACE(instance.description + (lazy ? ", lazy" : ", eager"));
      CountingProblem& problem = *instance.problem;
      const Reference ref = dijkstra(problem, instance.start);
      const double w0 = 1.0 + (i % 7) * 0.75;
      const AnytimeResult r =
          anytimeSearch(problem, instance.start, anytime(w0, 0.25 + (i % 3) * 0.5, lazy));
      if (!ref.found) {
        EXPECT_EQ(r.search.status, SearchStatus::kNoPath);
        EXPECT_TRUE(r.solutions.empty());
        EXPECT_TRUE(r.search.path.empty());
        continue;
      }
      expectAnytimeSolutions(problem, instance.start, r, ref.cost, w0);
      if (r.solutions.front().cost > r.solutions.back().cost) ++improved;
    }
  }
  EXPECT_GT(improved, 20);
}

TEST(AnytimeSearchRandom, FirstIterationIsWeightedAStar) {
  // Grids list no state twice, so ARA*'s first iteration pushes what WA* pushes, in the
  // same order, and ends after as many expansions.
  for (int i = 0; i < kInstances; ++i) {
    if (i % 3 == 2) continue;  // graphs: parallel edges, which WA* merges first
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    SearchOptions wastar;
    wastar.weight = 3.0;
    const SearchResult reference = bestFirstSearch(*instance.problem, instance.start, wastar);
    const AnytimeResult r =
        anytimeSearch(*instance.problem, instance.start, anytime(3.0, 1.0, false));
    if (reference.status != SearchStatus::kSolved) continue;
    ASSERT_FALSE(r.solutions.empty());
    EXPECT_EQ(r.solutions.front().expansions, reference.stats.expansions);
    // No dearer: ARA* also takes the improvements of states already expanded (into INCONS),
    // which WA* drops, and the path follows them.
    EXPECT_LE(r.solutions.front().cost, reference.cost);
  }
}

TEST(AnytimeSearchRandom, FewerExpansionsThanSeparateSearchesAtTheSameWeights) {
  std::uint64_t anytime_total = 0, separate_total = 0;
  for (bool lazy : {false, true}) {
    for (int i = 0; i < kInstances; ++i) {
      Instance instance = makeInstance(i);
      SCOPED_TRACE(instance.description + (lazy ? ", lazy" : ", eager"));
      const AnytimeResult r =
          anytimeSearch(*instance.problem, instance.start, anytime(4.0, 0.5, lazy));
      if (r.solutions.size() < 2) continue;
      std::uint64_t separate = 0;
      for (const AnytimeSolution& s : r.solutions) {
        SearchOptions options;
        options.weight = s.weight;
        options.lazy = lazy;
        separate += bestFirstSearch(*instance.problem, instance.start, options).stats.expansions;
      }
      EXPECT_LE(r.search.stats.expansions, separate);
      anytime_total += r.search.stats.expansions;
      separate_total += separate;
    }
  }
  // Reuse pays: less than searching afresh at every weight costs, on every instance.
  EXPECT_LT(anytime_total, separate_total);
}

// ---------------------------------------------------------------------------------------
// The callback and stopping

/// A grid whose first solution at w = 3 is not optimal, so there are several iterations: no
/// obstacles (a path always exists), but costs from 1 to 3 that Manhattan h does not see.
GridProblem detourGrid() {
  GridProblem::Config config;
  config.nx = 30;
  config.ny = 30;
  config.random_costs = true;
  config.seed = 11;
  return GridProblem(config, {0, 0, 0}, {29, 29, 0});
}

TEST(AnytimeSearch, CallbackSeesEverySolutionInOrder) {
  GridProblem grid = detourGrid();
  std::vector<AnytimeSolution> seen;
  const AnytimeResult r = anytimeSearch(grid, grid.start(), anytime(3.0, 0.5, false),
                                        [&](const AnytimeSolution& s) { seen.push_back(s); });
  ASSERT_GE(r.solutions.size(), 2u);
  ASSERT_EQ(seen.size(), r.solutions.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].weight, r.solutions[i].weight);
    EXPECT_EQ(seen[i].cost, r.solutions[i].cost);
    EXPECT_EQ(seen[i].path, r.solutions[i].path);
    EXPECT_EQ(seen[i].expansions, r.solutions[i].expansions);
  }
  EXPECT_LT(r.solutions.back().cost, r.solutions.front().cost);
}

TEST(AnytimeSearch, StoppedBetweenIterationsReturnsTheBestSoFarNotProven) {
  GridProblem grid = detourGrid();
  const AnytimeResult full = anytimeSearch(grid, grid.start(), anytime(3.0, 0.5, false));
  ASSERT_GE(full.solutions.size(), 2u);
  ASSERT_FALSE(full.solutions.front().proven_optimal);

  bool found = false;
  AnytimeOptions options = anytime(3.0, 0.5, false);
  options.search.stop = [&] { return found; };
  const AnytimeResult r =
      anytimeSearch(grid, grid.start(), options, [&](const AnytimeSolution&) { found = true; });
  EXPECT_EQ(r.search.status, SearchStatus::kSolved);
  EXPECT_FALSE(r.proven_optimal);
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_EQ(r.search.path, full.solutions.front().path);
  EXPECT_EQ(r.search.cost, full.solutions.front().cost);
  // Stopped before the second iteration began.
  EXPECT_EQ(r.weight, nextAnytimeWeight(full.solutions.front(), 0.5));
}

TEST(AnytimeSearch, ExpansionLimitBetweenIterationsKeepsTheBestSoFar) {
  GridProblem grid = detourGrid();
  const AnytimeResult full = anytimeSearch(grid, grid.start(), anytime(3.0, 0.5, false));
  ASSERT_GE(full.solutions.size(), 2u);
  AnytimeOptions options = anytime(3.0, 0.5, false);
  options.search.max_expansions = full.solutions.front().expansions + 1;
  const AnytimeResult r = anytimeSearch(grid, grid.start(), options);
  EXPECT_EQ(r.search.status, SearchStatus::kSolved);
  EXPECT_FALSE(r.proven_optimal);
  ASSERT_GE(r.solutions.size(), 1u);
  EXPECT_LE(r.search.stats.expansions, options.search.max_expansions);
  EXPECT_EQ(r.search.cost, r.solutions.back().cost);
}

TEST(AnytimeSearch, StoppedBeforeAnySolutionSaysWhy) {
  GridProblem grid = detourGrid();
  AnytimeOptions options = anytime(3.0, 0.5, false);
  options.search.stop = [] { return true; };
  AnytimeResult r = anytimeSearch(grid, grid.start(), options);
  EXPECT_EQ(r.search.status, SearchStatus::kTimeout);
  EXPECT_TRUE(r.solutions.empty());
  EXPECT_TRUE(r.search.path.empty());
  EXPECT_FALSE(r.proven_optimal);

  options = anytime(3.0, 0.5, true);
  options.search.max_expansions = 5;
  r = anytimeSearch(grid, grid.start(), options);
  EXPECT_EQ(r.search.status, SearchStatus::kExpansionLimit);
  EXPECT_EQ(r.search.stats.expansions, 5u);
}

TEST(AnytimeSearch, WeightOneIsAStar) {
  GridProblem grid = detourGrid();
  const SearchResult astar = bestFirstSearch(grid, grid.start(), SearchOptions{});
  const AnytimeResult r = anytimeSearch(grid, grid.start(), anytime(1.0, 0.5, false));
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_TRUE(r.proven_optimal);
  EXPECT_EQ(r.search.cost, astar.cost);
  EXPECT_EQ(r.search.path, astar.path);
  EXPECT_EQ(r.search.stats.expansions, astar.stats.expansions);
}

TEST(AnytimeSearch, StartIsGoal) {
  GridProblem::Config config;
  GridProblem grid(config, {3, 3, 0}, {3, 3, 0});
  for (bool lazy : {false, true}) {
    const AnytimeResult r = anytimeSearch(grid, grid.start(), anytime(2.0, 0.5, lazy));
    ASSERT_EQ(r.solutions.size(), 1u);
    EXPECT_EQ(r.search.path, std::vector<StateKey>{grid.start()});
    EXPECT_EQ(r.search.cost, 0.0);
    EXPECT_TRUE(r.proven_optimal);
    EXPECT_EQ(r.search.stats.expansions, 0u);
  }
}

// Each iteration runs a step below the last one's weight or its bound, whichever is lower:
// a weight the last path already meets is skipped.
TEST(AnytimeSearch, WeightsTheBoundHasPassedAreSkipped) {
  GridProblem grid = detourGrid();
  const AnytimeResult r = anytimeSearch(grid, grid.start(), anytime(5.0, 0.5, false));
  ASSERT_GE(r.solutions.size(), 2u);
  bool skipped = false;
  for (std::size_t i = 1; i < r.solutions.size(); ++i) {
    const AnytimeSolution& last = r.solutions[i - 1];
    EXPECT_EQ(r.solutions[i].weight, std::max(1.0, std::min(last.weight, last.bound) - 0.5));
    skipped |= last.bound < last.weight - 1e-9;
  }
  EXPECT_TRUE(skipped) << "no bound below its weight: the test shows nothing";
}

TEST(AnytimeSearch, ProvenBeforeWeightOneEndsEarly) {
  // An open grid with Manhattan h: the first path is optimal and the bound says so at once.
  GridProblem::Config config;
  GridProblem grid(config, {0, 0, 0}, {9, 9, 0});
  const AnytimeResult r = anytimeSearch(grid, grid.start(), anytime(5.0, 1.0, false));
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_EQ(r.solutions[0].weight, 5.0);
  EXPECT_TRUE(r.proven_optimal);
  EXPECT_EQ(r.search.cost, 18.0);
}

TEST(AnytimeSearchOptions, OutOfRangeThrows) {
  GridProblem grid = detourGrid();
  for (const auto& [w0, step] : std::vector<std::pair<double, double>>{
           {0.5, 0.5}, {kInf, 0.5}, {std::nan(""), 0.5}, {2.0, 0.0}, {2.0, -1.0}, {2.0, kInf}}) {
    EXPECT_THROW(anytimeSearch(grid, grid.start(), anytime(w0, step, false)), std::invalid_argument)
        << w0 << " " << step;
  }
  EXPECT_EQ(nextAnytimeWeight(2.0, 0.5), 1.5);
  EXPECT_EQ(nextAnytimeWeight(1.2, 0.5), 1.0);
}

}  // namespace
}  // namespace mpm
