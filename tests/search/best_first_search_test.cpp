// bestFirstSearch against an independent Dijkstra on random grids and graphs, plus the
// hand-built cases that pin down tie-breaking, limits, options and statistics.

#include "mpm/search/best_first_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "same_search.h"
#include "search_test_problems.h"

namespace mpm {
namespace {

using namespace mpm::test;  // NOLINT: the test problems, shared with anytime_search_test

/// What every search must satisfy whatever its outcome.
void expectConsistentStats(const CountingProblem& problem, const SearchResult& r, bool lazy) {
  const SearchStats& s = r.stats;
  // Each state expanded at most once, and every expansion asked for successors once.
  std::uint64_t successor_calls = 0;
  for (const auto& [state, calls] : problem.successor_calls) {
    EXPECT_EQ(calls, 1) << "state " << state << " expanded twice";
    successor_calls += static_cast<std::uint64_t>(calls);
  }
  EXPECT_EQ(successor_calls, s.expansions);
  // Each edge evaluated at most once; only edges out of expanded states; all counted.
  std::uint64_t checks = 0;
  for (const auto& [edge, calls] : problem.edge_checks) {
    EXPECT_EQ(calls, 1) << "edge " << edge.first << "->" << edge.second << " evaluated twice";
    EXPECT_EQ(problem.successor_calls.count(edge.first), 1u);
    checks += static_cast<std::uint64_t>(calls);
  }
  EXPECT_EQ(checks, s.edge_evaluations);
  // h is asked once per push (the start's and each candidate's), and otherwise only of a
  // listed successor that was not closed, at most once per listing.
  std::uint64_t h_calls = 0;
  for (const auto& [state, calls] : problem.heuristic_calls) h_calls += calls;
  std::uint64_t listed = 0;
  for (const auto& [state, calls] : problem.successor_calls) {
    std::vector<Successor> out;
    problem.listSuccessors(state, out);
    listed += out.size();
  }
  EXPECT_GE(h_calls, s.generated);
  EXPECT_LE(h_calls, 1 + listed);
  if (lazy) {
    EXPECT_LE(s.edge_evaluations + 1, s.generated);  // each one pops a pushed candidate
  } else {
    EXPECT_EQ(s.generated, 1 + problem.valid_checks);  // eager pushes only valid edges
  }
  EXPECT_GE(s.generated, s.expansions);
  EXPECT_LE(s.max_open, s.generated);
  // Closed = expanded, plus the state whose pop ended the search (goal or limit).
  const bool ended_on_a_pop = r.status != SearchStatus::kNoPath;
  EXPECT_EQ(s.max_closed, s.expansions + (ended_on_a_pop ? 1 : 0));
  // Every state closed once needs at least a node and a hash slot (or dense index entry).
  EXPECT_GE(s.memory_bytes, s.max_closed * 28);
  EXPECT_EQ(s.collision_checks, 0u);
  EXPECT_GE(s.time_edge_checks_ms, 0.0);
  EXPECT_LE(s.time_edge_checks_ms, s.time_total_ms);
  if (r.status != SearchStatus::kSolved) {
    EXPECT_TRUE(r.path.empty());
    EXPECT_EQ(r.cost, 0.0);
  }
}

SearchResult search(CountingProblem& problem, StateKey start, double weight, bool lazy) {
  problem.resetCounters();
  SearchOptions options;
  options.weight = weight;
  options.lazy = lazy;
  SearchResult r = bestFirstSearch(problem, start, options);
  expectConsistentStats(problem, r, lazy);
  return r;
}

// ---------------------------------------------------------------------------------------
// Optimality and bounds on random instances

TEST(BestFirstSearchRandom, AStarMatchesDijkstraEagerAndLazy) {
  int solved = 0;
  int unsolvable = 0;
  for (int i = 0; i < kInstances; ++i) {
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    CountingProblem& problem = *instance.problem;
    const Reference ref = dijkstra(problem, instance.start);
    const SearchStatus expected = ref.found ? SearchStatus::kSolved : SearchStatus::kNoPath;
    (ref.found ? solved : unsolvable) += 1;
    for (bool lazy : {false, true}) {
      SCOPED_TRACE(lazy ? "lazy" : "eager");
      const SearchResult r = search(problem, instance.start, 1.0, lazy);
      ASSERT_EQ(r.status, expected) << toString(r.status);
      if (ref.found) {
        EXPECT_NEAR(r.cost, ref.cost, tolerance(ref.cost));
        expectValidPath(problem, instance.start, r);
      } else if (problem.finiteHeuristic()) {
        // Exhausted: everything reachable was closed, and nothing else.
        EXPECT_EQ(r.stats.max_closed, ref.reachable);
      }
    }
  }
  // The generator must exercise both outcomes substantially.
  EXPECT_GT(solved, kInstances / 3);
  EXPECT_GT(unsolvable, kInstances / 20);
}

TEST(BestFirstSearchRandom, WeightedAStarWithinBound) {
  for (int i = 0; i < kInstances; ++i) {
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    CountingProblem& problem = *instance.problem;
    const Reference ref = dijkstra(problem, instance.start);
    for (double w : {1.5, 2.0, 5.0}) {
      for (bool lazy : {false, true}) {
        SCOPED_TRACE(std::string(lazy ? "lazy" : "eager") + " w=" + std::to_string(w));
        const SearchResult r = search(problem, instance.start, w, lazy);
        ASSERT_EQ(r.status, ref.found ? SearchStatus::kSolved : SearchStatus::kNoPath);
        if (!ref.found) continue;
        EXPECT_LE(r.cost, w * ref.cost + 1e-9);
        EXPECT_GE(r.cost, ref.cost - tolerance(ref.cost));
        expectValidPath(problem, instance.start, r);
      }
    }
  }
}

TEST(BestFirstSearchRandom, LazyEvaluatesNoMoreEdgesThanEager) {
  // Per instance this holds when no two candidates for one state tie exactly on g: every
  // edge lazy checks, eager checked too when it expanded the parent (the state was open and
  // the candidate improved its g, or lazy would have closed the state through the better
  // one first). With exact ties it can fail by a few edges (see LazyCanPayForEqualGTies),
  // so on the tie-prone grids (costs from a small set) only the totals are compared.
  std::uint64_t eager_total = 0;
  std::uint64_t lazy_total = 0;
  for (int i = 0; i < kInstances; ++i) {
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    const bool continuous_costs = i % 3 == 2;  // the random graphs
    for (double w : {1.0, 2.0}) {
      const SearchResult eager = search(*instance.problem, instance.start, w, false);
      const SearchResult lazy = search(*instance.problem, instance.start, w, true);
      if (continuous_costs) {
        EXPECT_LE(lazy.stats.edge_evaluations, eager.stats.edge_evaluations) << "w=" << w;
      }
      eager_total += eager.stats.edge_evaluations;
      lazy_total += lazy.stats.edge_evaluations;
    }
  }
  // Many instances are small or exhausted (no path), where both check almost everything.
  EXPECT_LT(lazy_total, eager_total * 9 / 10);
}

TEST(BestFirstSearch, LazyCanPayForEqualGTies) {
  // The exception to "lazy checks no more edges than eager": h = 0, unit costs, S -> A,
  // S -> B, A -> G invalid, B -> G valid. B (pushed last) is expanded first.
  //   Eager: checks S->A, S->B, B->G (valid, g(G) = 2); expanding A offers G g = 2 again,
  //   not an improvement, so A->G is never checked: 3 evaluations.
  //   Lazy: candidates G via B, then G via A, both g = 2; LIFO pops the one via A first,
  //   checks A->G (invalid), then B->G: 4 evaluations.
  constexpr StateKey S = 1, A = 2, B = 3, G = 4;
  ExplicitGraph graph;
  graph.edge(S, A, 1.0);
  graph.edge(S, B, 1.0);
  graph.edge(A, G, 1.0, /*valid=*/false);
  graph.edge(B, G, 1.0);
  graph.setGoal(G);
  const SearchResult eager = search(graph, S, 1.0, false);
  EXPECT_EQ(eager.path, (std::vector<StateKey>{S, B, G}));
  EXPECT_EQ(eager.stats.edge_evaluations, 3u);
  const SearchResult lazy = search(graph, S, 1.0, true);
  EXPECT_EQ(lazy.path, (std::vector<StateKey>{S, B, G}));
  EXPECT_EQ(lazy.stats.edge_evaluations, 4u);
}

TEST(BestFirstSearchRandom, Deterministic) {
  for (int i = 0; i < 30; ++i) {
    Instance instance = makeInstance(i);
    for (bool lazy : {false, true}) {
      const SearchResult a = search(*instance.problem, instance.start, 1.5, lazy);
      const SearchResult b = search(*instance.problem, instance.start, 1.5, lazy);
      test::expectSameSearch(a, b);
      EXPECT_EQ(a.stats.max_open, b.stats.max_open);
      EXPECT_EQ(a.stats.memory_bytes, b.stats.memory_bytes);
    }
  }
}

/// Another problem with its states numbered in order of first sight (SearchProblem::
/// indexesStates): the search then keeps its nodes by those numbers, without keys, and asks
/// this problem for them.
class IndexingProblem : public SearchProblem {
 public:
  explicit IndexingProblem(SearchProblem& inner) : inner_(inner) {}
  void successors(StateKey state, std::vector<Successor>& out) override {
    inner_.successors(state, out);
    for (Successor& s : out) s.index = stateIndex(s.state);
  }
  bool isEdgeValid(StateKey from, StateKey to) override { return inner_.isEdgeValid(from, to); }
  bool isGoal(StateKey state) override { return inner_.isGoal(state); }
  double heuristic(StateKey state) override { return inner_.heuristic(state); }
  bool indexesStates() const override { return true; }
  std::uint32_t stateIndex(StateKey state) override {
    const auto [it, inserted] = indices_.emplace(state, static_cast<std::uint32_t>(keys_.size()));
    if (inserted) keys_.push_back(state);
    return it->second;
  }
  StateKey indexedState(std::uint32_t index) override { return keys_.at(index); }
  std::size_t indexedStates() const override { return keys_.size(); }

 private:
  SearchProblem& inner_;
  std::unordered_map<StateKey, std::uint32_t> indices_;
  std::vector<StateKey> keys_;
};

// Nodes by the problem's numbers, without keys, make the very same search as the search's
// own table of keys: the same path and cost, the same expansions, pushes and edge checks.
TEST(BestFirstSearchRandom, ByTheProblemsIndicesTheSameSearch) {
  for (int i = 0; i < 60; ++i) {
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    for (double w : {1.0, 2.0}) {
      for (bool lazy : {false, true}) {
        SCOPED_TRACE(std::string(lazy ? "lazy" : "eager") + " w=" + std::to_string(w));
        const SearchResult keyed = search(*instance.problem, instance.start, w, lazy);
        IndexingProblem indexing(*instance.problem);
        SearchOptions options;
        options.weight = w;
        options.lazy = lazy;
        const SearchResult indexed = bestFirstSearch(indexing, instance.start, options);
        test::expectSameSearch(indexed, keyed);
        EXPECT_EQ(indexed.stats.max_closed, keyed.stats.max_closed);
      }
    }
  }
}

// A problem that numbers its states but cannot name the state of a number is misused, and
// says so instead of searching with wrong keys.
TEST(BestFirstSearch, IndexingWithoutNamingThrows) {
  struct Unnamed : IndexingProblem {
    using IndexingProblem::IndexingProblem;
    StateKey indexedState(std::uint32_t index) override {
      return SearchProblem::indexedState(index);
    }
  };
  GridProblem grid({}, {0, 0, 0}, {3, 4, 0});
  Unnamed unnamed(grid);
  EXPECT_THROW(bestFirstSearch(unnamed, grid.start(), {}), std::logic_error);
}

// ---------------------------------------------------------------------------------------
// Hand-built cases

TEST(BestFirstSearch, StartIsGoal) {
  GridProblem grid({}, {3, 4, 0}, {3, 4, 0});
  for (bool lazy : {false, true}) {
    const SearchResult r = search(grid, grid.start(), 1.0, lazy);
    EXPECT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.path, std::vector<StateKey>{grid.start()});
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_EQ(r.stats.expansions, 0u);
    EXPECT_EQ(r.stats.generated, 1u);
    EXPECT_EQ(r.stats.max_open, 1u);
    EXPECT_EQ(r.stats.edge_evaluations, 0u);
    EXPECT_EQ(r.stats.max_closed, 1u);
  }
}

TEST(BestFirstSearch, StartIsGoalDespiteLimits) {
  // The goal test precedes every limit: a start that is a goal needs no expansion.
  GridProblem grid({}, {0, 0, 0}, {0, 0, 0});
  SearchOptions options;
  options.max_expansions = 0;
  options.max_memory_bytes = 1;
  options.stop = [] { return true; };
  EXPECT_EQ(bestFirstSearch(grid, grid.start(), options).status, SearchStatus::kSolved);
}

TEST(BestFirstSearch, GoalBehindWallIsUnreachable) {
  // A full wall at x = 5 of a 10x8 grid: the start's side has 5 * 8 cells.
  GridProblem::Config config;
  config.nx = 10;
  config.ny = 8;
  GridProblem grid(config, {0, 0, 0}, {9, 7, 0});
  for (int y = 0; y < config.ny; ++y) grid.block({5, y, 0});
  for (bool lazy : {false, true}) {
    const SearchResult r = search(grid, grid.start(), 1.0, lazy);
    EXPECT_EQ(r.status, SearchStatus::kNoPath);
    EXPECT_EQ(r.stats.expansions, 40u);
    EXPECT_EQ(r.stats.max_closed, 40u);
    EXPECT_TRUE(r.path.empty());
  }
}

TEST(BestFirstSearch, DijkstraModeOnOpenGrid) {
  // h = 0: A* is Dijkstra. On an open 20x20 unit grid from a corner to the opposite corner
  // every state with g < 38 must be closed before the goal (g = 38) can be; only the
  // larger-g / LIFO tie-breaking decides how much of the g = 38 anti-diagonal precedes it.
  GridProblem::Config config;
  config.nx = 20;
  config.ny = 20;
  config.h_scale = 0.0;
  GridProblem grid(config, {0, 0, 0}, {19, 19, 0});
  for (bool lazy : {false, true}) {
    const SearchResult r = search(grid, grid.start(), 1.0, lazy);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.cost, 38.0);
    EXPECT_EQ(r.path.size(), 39u);
    EXPECT_EQ(r.stats.expansions, 399u);  // all but the goal: g = 38 is the last layer
  }
}

TEST(BestFirstSearch, ManhattanOnOpenGridExpandsOnlyThePath) {
  // With a perfect heuristic the whole rectangle has f = f*; preferring larger g walks
  // straight to the goal, so only the path's states are expanded. And with no invalid
  // edge, lazy evaluates exactly one edge per closed state but the start.
  GridProblem::Config config;
  config.nx = 30;
  config.ny = 30;
  GridProblem grid(config, {0, 0, 0}, {29, 29, 0});
  for (bool lazy : {false, true}) {
    const SearchResult r = search(grid, grid.start(), 1.0, lazy);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.cost, 58.0);
    EXPECT_EQ(r.stats.expansions, 58u);
    if (lazy) {
      EXPECT_EQ(r.stats.edge_evaluations, r.stats.max_closed - 1);
    }
  }
}

TEST(BestFirstSearch, TieBreakPrefersLargerG) {
  // S -> Y (2) -> G (1) and S -> X (1) -> G (2); h(S) = 3, h(X) = 2, h(Y) = 1: both paths
  // cost 3 and X, Y both have f = 3. S lists Y first, so LIFO alone would pop X first (and
  // then find G through X: G via Y is not generated until Y is expanded). The larger-g
  // rule pops Y (g = 2) first; G is then pushed with f = 3, g = 3 and beats X (g = 1).
  constexpr StateKey S = 1, X = 2, Y = 3, G = 4;
  ExplicitGraph graph;
  graph.edge(S, Y, 2.0);
  graph.edge(S, X, 1.0);
  graph.edge(X, G, 2.0);
  graph.edge(Y, G, 1.0);
  graph.setH(S, 3.0);
  graph.setH(X, 2.0);
  graph.setH(Y, 1.0);
  graph.setGoal(G);
  for (bool lazy : {false, true}) {
    const SearchResult r = search(graph, S, 1.0, lazy);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.path, (std::vector<StateKey>{S, Y, G}));
    EXPECT_EQ(r.stats.expansions, 2u);  // S, Y: X is never expanded
  }
}

TEST(BestFirstSearch, TieBreakPrefersLastPushed) {
  // S -> A -> G and S -> B -> G, all unit costs, h(A) = h(B) = 1: A and B tie on f and on
  // g, so the one pushed last (listed last by S) is expanded first; G is then generated
  // from it with g = 2 > g(A or B) and popped next, so the path goes through the later one.
  constexpr StateKey S = 1, A = 2, B = 3, G = 4;
  for (bool a_first : {true, false}) {
    ExplicitGraph graph;
    if (a_first) {
      graph.edge(S, A, 1.0);
      graph.edge(S, B, 1.0);
    } else {
      graph.edge(S, B, 1.0);
      graph.edge(S, A, 1.0);
    }
    graph.edge(A, G, 1.0);
    graph.edge(B, G, 1.0);
    graph.setH(S, 2.0);
    graph.setH(A, 1.0);
    graph.setH(B, 1.0);
    graph.setGoal(G);
    const StateKey last = a_first ? B : A;
    for (bool lazy : {false, true}) {
      const SearchResult r = search(graph, S, 1.0, lazy);
      ASSERT_EQ(r.status, SearchStatus::kSolved);
      EXPECT_EQ(r.path, (std::vector<StateKey>{S, last, G}));
      EXPECT_EQ(r.stats.expansions, 2u);
    }
  }
}

TEST(BestFirstSearch, EqualCostParentsEagerKeepsFirstLazyTakesLast) {
  // h = 0, S -> A, S -> B, A -> G, B -> G, unit costs. B (pushed last) is expanded first
  // and G gets g = 2 through B; then A is expanded and offers G the same g = 2. Eager keeps
  // the first parent (it only updates on a strict improvement, and does not even check the
  // edge A -> G); lazy pushed both candidates and pops the later one, through A.
  constexpr StateKey S = 1, A = 2, B = 3, G = 4;
  ExplicitGraph graph;
  graph.edge(S, A, 1.0);
  graph.edge(S, B, 1.0);
  graph.edge(A, G, 1.0);
  graph.edge(B, G, 1.0);
  graph.setGoal(G);
  const SearchResult eager = search(graph, S, 1.0, false);
  EXPECT_EQ(eager.path, (std::vector<StateKey>{S, B, G}));
  EXPECT_EQ(eager.stats.edge_evaluations, 3u);  // S->A, S->B, B->G
  const SearchResult lazy = search(graph, S, 1.0, true);
  EXPECT_EQ(lazy.path, (std::vector<StateKey>{S, A, G}));
  EXPECT_EQ(lazy.stats.edge_evaluations, 3u);  // S->B, S->A, A->G
}

TEST(BestFirstSearch, LazyFallsBackToCostlierCandidate) {
  // G is offered g = 2 through A (edge invalid) and g = 3 through B. Lazy pops the g = 2
  // candidate first, finds its edge invalid, drops it and closes G through B: the costlier
  // candidate had to be kept.
  constexpr StateKey S = 1, A = 2, B = 3, G = 4;
  ExplicitGraph graph;
  graph.edge(S, A, 1.0);
  graph.edge(S, B, 2.0);
  graph.edge(A, G, 1.0, /*valid=*/false);
  graph.edge(B, G, 1.0);
  graph.setGoal(G);
  for (bool lazy : {false, true}) {
    const SearchResult r = search(graph, S, 1.0, lazy);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.path, (std::vector<StateKey>{S, B, G}));
    EXPECT_EQ(r.cost, 3.0);
    EXPECT_EQ(r.stats.edge_evaluations, 4u);
    EXPECT_EQ(graph.edge_checks.count({A, G}), 1u);
  }
}

TEST(BestFirstSearch, DuplicateSuccessorsAreOneEdge) {
  // S lists A three times (costs 3, 1, 2) and A lists G twice: the search must use the
  // cheapest and check each edge once.
  constexpr StateKey S = 10, A = 20, G = 30;
  ExplicitGraph graph;
  graph.edge(S, A, 3.0);
  graph.edge(S, A, 1.0);
  graph.edge(S, A, 2.0);
  graph.edge(A, G, 5.0);
  graph.edge(A, G, 4.0);
  graph.setGoal(G);
  for (bool lazy : {false, true}) {
    const SearchResult r = search(graph, S, 1.0, lazy);  // checks "evaluated twice"
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.cost, 5.0);
    EXPECT_EQ(r.stats.edge_evaluations, 2u);
    EXPECT_EQ(r.stats.generated, 3u);
  }
}

TEST(BestFirstSearch, InfiniteHeuristicPrunes) {
  // D is a dead end the (admissible) heuristic knows about: it is never pushed, so neither
  // its edge nor its successors are looked at.
  constexpr StateKey S = 1, D = 2, E = 3, G = 4;
  ExplicitGraph graph;
  graph.edge(S, D, 1.0);
  graph.edge(D, E, 1.0);
  graph.edge(S, G, 10.0);
  graph.setH(D, kInf);
  graph.setGoal(G);
  for (bool lazy : {false, true}) {
    const SearchResult r = search(graph, S, 1.0, lazy);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    EXPECT_EQ(r.path, (std::vector<StateKey>{S, G}));
    EXPECT_EQ(graph.edge_checks.count({S, D}), 0u);
    EXPECT_EQ(graph.successor_calls.count(D), 0u);
  }
}

TEST(BestFirstSearch, HeuristicAskedOncePerPush) {
  // Nodes do not cache h (16 or 24 bytes a state instead of 24 or 32): the lazy variant asks it for
  // every candidate it pushes, once per parent; the eager one for every candidate that would
  // improve g, before its edge is checked. With h finite everywhere both counts are exact.
  GridProblem::Config config;
  config.nx = 25;
  config.ny = 25;
  config.blocked_fraction = 0.2;
  config.h_scale = 0.5;
  for (bool lazy : {false, true}) {
    GridProblem grid(config, {0, 0, 0}, {24, 24, 0});
    const SearchResult r = search(grid, grid.start(), 1.0, lazy);
    ASSERT_EQ(r.status, SearchStatus::kSolved);
    std::uint64_t h_calls = 0;
    for (const auto& [state, calls] : grid.heuristic_calls) h_calls += calls;
    if (lazy) {
      EXPECT_GT(r.stats.generated, r.stats.max_closed) << "the case must have duplicates";
      EXPECT_EQ(h_calls, r.stats.generated);
    } else {
      EXPECT_EQ(h_calls, 1 + r.stats.edge_evaluations);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Limits

GridProblem bigOpenGrid() {
  GridProblem::Config config;
  config.nx = 200;
  config.ny = 200;
  config.h_scale = 0.0;  // many expansions before the goal
  return GridProblem(config, {0, 0, 0}, {199, 199, 0});
}

TEST(BestFirstSearchLimits, StopCallbackPolledBeforeEachExpansion) {
  GridProblem grid = bigOpenGrid();
  for (bool lazy : {false, true}) {
    for (std::uint64_t k : {0u, 1u, 7u, 100u}) {
      SCOPED_TRACE("k=" + std::to_string(k));
      std::uint64_t polls = 0;
      SearchOptions options;
      options.lazy = lazy;
      options.stop = [&] { return polls++ >= k; };  // false for the first k polls
      grid.resetCounters();
      const SearchResult r = bestFirstSearch(grid, grid.start(), options);
      EXPECT_EQ(r.status, SearchStatus::kTimeout);
      EXPECT_EQ(r.stats.expansions, k);
      EXPECT_EQ(polls, k + 1);
      expectConsistentStats(grid, r, lazy);
    }
  }
}

TEST(BestFirstSearchLimits, StopCallbackNeverTrueSolves) {
  GridProblem::Config config;
  config.nx = 15;
  config.ny = 15;
  GridProblem grid(config, {0, 0, 0}, {14, 3, 0});
  std::uint64_t polls = 0;
  SearchOptions options;
  options.stop = [&] {
    ++polls;
    return false;
  };
  const SearchResult r = bestFirstSearch(grid, grid.start(), options);
  EXPECT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(polls, r.stats.expansions);  // once per expansion, not for the goal's pop
}

TEST(BestFirstSearchLimits, ExpansionLimit) {
  GridProblem grid = bigOpenGrid();
  for (bool lazy : {false, true}) {
    for (std::uint64_t limit : {0u, 1u, 50u, 1234u}) {
      SearchOptions options;
      options.lazy = lazy;
      options.max_expansions = limit;
      grid.resetCounters();
      const SearchResult r = bestFirstSearch(grid, grid.start(), options);
      EXPECT_EQ(r.status, SearchStatus::kExpansionLimit);
      EXPECT_EQ(r.stats.expansions, limit);
      expectConsistentStats(grid, r, lazy);
    }
  }
}

TEST(BestFirstSearchLimits, ExpansionLimitBoundary) {
  // Exactly the expansions the solution needs is enough; one fewer is not.
  GridProblem::Config config;
  config.nx = 30;
  config.ny = 20;
  config.blocked_fraction = 0.2;
  config.seed = 3;
  GridProblem grid(config, {0, 0, 0}, {25, 10, 0});
  const SearchResult free_run = search(grid, grid.start(), 1.0, false);
  ASSERT_EQ(free_run.status, SearchStatus::kSolved);
  const std::uint64_t needed = free_run.stats.expansions;
  ASSERT_GT(needed, 10u);
  SearchOptions options;
  options.max_expansions = needed;
  const SearchResult enough = bestFirstSearch(grid, grid.start(), options);
  EXPECT_EQ(enough.status, SearchStatus::kSolved);
  EXPECT_EQ(enough.path, free_run.path);
  options.max_expansions = needed - 1;
  const SearchResult short_by_one = bestFirstSearch(grid, grid.start(), options);
  EXPECT_EQ(short_by_one.status, SearchStatus::kExpansionLimit);
  EXPECT_EQ(short_by_one.stats.expansions, needed - 1);
}

TEST(BestFirstSearchLimits, MemoryLimit) {
  GridProblem grid = bigOpenGrid();
  for (bool lazy : {false, true}) {
    // Less than the initial containers: stops before the first expansion.
    SearchOptions options;
    options.lazy = lazy;
    options.max_memory_bytes = 1;
    grid.resetCounters();
    const SearchResult tiny = bestFirstSearch(grid, grid.start(), options);
    EXPECT_EQ(tiny.status, SearchStatus::kMemoryLimit);
    EXPECT_EQ(tiny.stats.expansions, 0u);
    EXPECT_GT(tiny.stats.memory_bytes, 1u);

    // 1 MB: some thousands of states, far fewer than the 40000 the search needs.
    options.max_memory_bytes = 1 << 20;
    grid.resetCounters();
    const SearchResult small = bestFirstSearch(grid, grid.start(), options);
    EXPECT_EQ(small.status, SearchStatus::kMemoryLimit);
    // Stopped before a growth would pass the limit: never over it.
    EXPECT_LE(small.stats.memory_bytes, options.max_memory_bytes);
    EXPECT_GT(small.stats.expansions, 1000u);
    EXPECT_LT(small.stats.expansions, 40000u);
    expectConsistentStats(grid, small, lazy);

    // Unlimited: solves, and reports a peak in line with the documented bytes per state.
    options.max_memory_bytes = std::numeric_limits<std::uint64_t>::max();
    grid.resetCounters();
    const SearchResult full = bestFirstSearch(grid, grid.start(), options);
    EXPECT_EQ(full.status, SearchStatus::kSolved);
    EXPECT_GT(full.stats.memory_bytes, small.stats.memory_bytes);
    EXPECT_GE(full.stats.memory_bytes, 40000u * 40);  // a 24-byte node, 16 bytes of slots
    // At most 2x slack on nodes (32 B) and open entries (32 B), 4x on slots (8 B).
    EXPECT_LE(full.stats.memory_bytes, 40000u * 96 + full.stats.max_open * 64 + 4096);
  }
}

/// The open grid, claiming that every expansion may grow the problem's caches by `growth`.
class GrowingGrid : public GridProblem {
 public:
  GrowingGrid(std::size_t growth) : GridProblem(bigOpenGrid()), growth_(growth) {}
  std::size_t memoryGrowthBound() const override { return growth_; }

 private:
  std::size_t growth_;
};

TEST(BestFirstSearchLimits, DeadlinePassedStopsBeforeTheFirstExpansion) {
  GridProblem grid = bigOpenGrid();
  SearchOptions options;
  options.deadline = deadlineIn(-1.0);
  const SearchResult r = bestFirstSearch(grid, grid.start(), options);
  EXPECT_EQ(r.status, SearchStatus::kTimeout);
  EXPECT_EQ(r.stats.expansions, 0u);
  options.deadline = deadlineIn(3600.0);
  EXPECT_EQ(bestFirstSearch(grid, grid.start(), options).path,
            bestFirstSearch(grid, grid.start(), SearchOptions{}).path);
}

// A reallocation no poll can interrupt is not started if it would end after the deadline:
// before any has been timed the search assumes 2 ns a byte, so one of 2^50 bytes (26 days)
// cannot end within the hour; one below the timed size (4 MiB) is never predicted.
TEST(BestFirstSearchLimits, ReallocationThatWouldEndAfterTheDeadlineIsNotStarted) {
  SearchOptions options;
  options.deadline = deadlineIn(3600.0);
  GrowingGrid huge(std::size_t{1} << 50);
  const SearchResult stopped = bestFirstSearch(huge, huge.start(), options);
  EXPECT_EQ(stopped.status, SearchStatus::kTimeout);
  EXPECT_EQ(stopped.stats.expansions, 0u);
  GrowingGrid small(std::size_t{1} << 20);
  EXPECT_EQ(bestFirstSearch(small, small.start(), options).status, SearchStatus::kSolved);
  options.deadline.reset();  // no deadline, nothing to predict against
  EXPECT_EQ(bestFirstSearch(huge, huge.start(), options).status, SearchStatus::kSolved);
}

TEST(BestFirstSearchLimits, StopOrDeadlineAsksBoth) {
  SearchOptions options;
  EXPECT_FALSE(stopOrDeadline(options)());
  options.deadline = deadlineIn(-1.0);
  EXPECT_TRUE(stopOrDeadline(options)());
  options.deadline = deadlineIn(3600.0);
  EXPECT_FALSE(stopOrDeadline(options)());
  options.stop = [] { return true; };
  EXPECT_TRUE(stopOrDeadline(options)());
}

// ---------------------------------------------------------------------------------------
// Options

TEST(BestFirstSearchOptions, InvalidWeightThrows) {
  GridProblem grid({}, {0, 0, 0}, {5, 5, 0});
  const std::pair<double, std::string> cases[] = {
      {0.5, "0.5"}, {0.0, "0"}, {-1.0, "-1"}, {std::nan(""), "nan"}, {kInf, "inf"}, {-kInf, "-inf"},
  };
  for (const auto& [weight, spelling] : cases) {
    SearchOptions options;
    options.weight = weight;
    try {
      bestFirstSearch(grid, grid.start(), options);
      ADD_FAILURE() << "no exception for weight " << weight;
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("weight"), std::string::npos) << message;
      EXPECT_NE(message.find(spelling), std::string::npos) << message;
    }
  }
  EXPECT_TRUE(grid.successor_calls.empty()) << "options are checked before searching";
}

TEST(BestFirstSearchOptions, LargeFiniteWeightIsAccepted) {
  GridProblem grid({}, {0, 0, 0}, {5, 5, 0});
  SearchOptions options;
  options.weight = 1e6;
  const SearchResult r = bestFirstSearch(grid, grid.start(), options);
  EXPECT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(r.cost, 10.0);
}

TEST(SearchStatus, Spellings) {
  EXPECT_STREQ(toString(SearchStatus::kSolved), "solved");
  EXPECT_STREQ(toString(SearchStatus::kNoPath), "no_path");
  EXPECT_STREQ(toString(SearchStatus::kTimeout), "timeout");
  EXPECT_STREQ(toString(SearchStatus::kExpansionLimit), "expansion_limit");
  EXPECT_STREQ(toString(SearchStatus::kMemoryLimit), "memory_limit");
  EXPECT_STREQ(toString(SearchStatus::kInvalidStart), "invalid_start");
  EXPECT_STREQ(toString(SearchStatus::kInvalidGoal), "invalid_goal");
}

}  // namespace
}  // namespace mpm

namespace mpm {
namespace {

TEST(PollEvery, AsksAtTheFirstAndEveryNthPollAndStaysTrue) {
  int asked = 0;
  auto stop = pollEvery(4, [&asked] { return ++asked == 3; });  // true at the third ask
  std::vector<bool> answers;
  for (int i = 0; i < 12; ++i) answers.push_back(stop());
  // Asked at polls 0, 4 and 8; true from poll 8 on, and never asked again.
  EXPECT_EQ(answers, (std::vector<bool>{false, false, false, false, false, false, false, false,
                                        true, true, true, true}));
  EXPECT_EQ(asked, 3);
}

TEST(PollEvery, IntervalOneAsksEveryPollAndEmptyNeverStops) {
  int asked = 0;
  auto stop = pollEvery(1, [&asked] { return ++asked > 100; });
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(stop());
  EXPECT_EQ(asked, 5);
  auto never = pollEvery(3, nullptr);
  for (int i = 0; i < 7; ++i) EXPECT_FALSE(never());
  EXPECT_THROW(pollEvery(0, [] { return true; }), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// Resumable: a search run in slices is the search run at once

TEST(ResumableSearch, SlicesMakeTheSameSearchAsOneRun) {
  int sliced = 0;
  for (int i = 0; i < 60; ++i) {
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    for (bool lazy : {false, true}) {
      for (double weight : {1.0, 2.5}) {
        SearchOptions options;
        options.lazy = lazy;
        options.weight = weight;
        const SearchResult whole = bestFirstSearch(*instance.problem, instance.start, options);
        for (std::uint64_t slice : {1u, 3u, 17u}) {
          ResumableSearch search(*instance.problem, instance.start, options);
          EXPECT_EQ(search.bytes(), 0u) << "nothing held before the first run";
          SearchResult part;
          double f = 0.0;
          std::uint64_t runs = 0, limit = 0;
          do {
            limit += slice;
            part = search.run(limit, std::numeric_limits<std::uint64_t>::max());
            ++runs;
            EXPECT_LE(part.stats.expansions, limit);
            // With w = 1 and a consistent heuristic the closed f never decreases.
            if (weight == 1.0) {
              EXPECT_GE(search.lastF(), f - 1e-9);
            }
            f = search.lastF();
            ASSERT_LT(runs, 100000u);
          } while (part.status == SearchStatus::kExpansionLimit);
          sliced += runs > 1;
          test::expectSameSearch(part, whole);
          EXPECT_EQ(part.stats.max_open, whole.stats.max_open);
          EXPECT_EQ(part.stats.max_closed, whole.stats.max_closed);
          // An ended search stays ended.
          test::expectSameSearch(search.run(limit + slice, 0), whole);
        }
      }
    }
  }
  EXPECT_GT(sliced, 100) << "the instances were too small to be sliced: a useless test";
}

/// Forwards to a problem, but answers the `at`-th heuristic query (1: the first; 0: none)
/// with kHeuristicStopped, as a heuristic whose own table search was stopped does.
class StoppedHeuristic : public SearchProblem {
 public:
  StoppedHeuristic(SearchProblem& inner, std::uint64_t at) : inner_(inner), at_(at) {}
  void successors(StateKey state, std::vector<Successor>& out) override {
    inner_.successors(state, out);
  }
  bool isEdgeValid(StateKey from, StateKey to) override { return inner_.isEdgeValid(from, to); }
  bool isGoal(StateKey state) override { return inner_.isGoal(state); }
  double heuristic(StateKey state) override {
    return ++calls_ == at_ ? kHeuristicStopped : inner_.heuristic(state);
  }
  std::uint64_t calls() const { return calls_; }

 private:
  SearchProblem& inner_;
  std::uint64_t at_;
  std::uint64_t calls_ = 0;
};

// A stopped heuristic ends the search with kTimeout before anything of that edge is pushed
// or checked, and the next run goes on with the expansion from there: the same search as
// one never stopped, whichever query it was (the start's included).
TEST(ResumableSearch, AStoppedHeuristicTimesOutAndTheNextRunGoesOn) {
  int stopped = 0;
  for (int i = 0; i < 60; ++i) {
    Instance instance = makeInstance(i);
    SCOPED_TRACE(instance.description);
    for (bool lazy : {false, true}) {
      SearchOptions options;
      options.lazy = lazy;
      StoppedHeuristic never(*instance.problem, 0);
      const SearchResult whole = bestFirstSearch(never, instance.start, options);
      for (std::uint64_t at :
           {std::uint64_t{1}, std::uint64_t{2}, never.calls() / 2, never.calls()}) {
        if (at == 0 || at > never.calls()) continue;
        StoppedHeuristic problem(*instance.problem, at);
        ResumableSearch search(problem, instance.start, options);
        const std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();
        const SearchResult first = search.run(kNoLimit, kNoLimit);
        ASSERT_EQ(first.status, SearchStatus::kTimeout) << "stopped at query " << at;
        EXPECT_TRUE(first.path.empty());
        EXPECT_LE(first.stats.expansions, whole.stats.expansions);
        if (at == 1) {
          EXPECT_EQ(first.stats.expansions, 0u);
          EXPECT_EQ(first.stats.generated, 0u) << "the start was pushed with no heuristic";
        }
        ++stopped;
        test::expectSameSearch(search.run(kNoLimit, kNoLimit), whole);
        EXPECT_EQ(problem.calls(), never.calls() + 1) << "the stopped query asked again, no other";
      }
    }
  }
  EXPECT_GT(stopped, 300);
}

TEST(ResumableSearch, StopsAtTheLimitsItIsGivenAndGoesOn) {
  GridProblem grid = bigOpenGrid();
  SearchOptions options;
  options.weight = 1.0;
  const SearchResult whole = bestFirstSearch(grid, grid.start(), options);
  ResumableSearch search(grid, grid.start(), options);
  // Too little memory for the next expansion: stopped, nothing lost.
  SearchResult r = search.run(std::numeric_limits<std::uint64_t>::max(), 1);
  EXPECT_EQ(r.status, SearchStatus::kMemoryLimit);
  EXPECT_GT(search.bytes(), 0u);
  r = search.run(100, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(r.status, SearchStatus::kExpansionLimit);
  EXPECT_EQ(r.stats.expansions, 100u);
  r = search.run(std::numeric_limits<std::uint64_t>::max(),
                 std::numeric_limits<std::uint64_t>::max());
  test::expectSameSearch(r, whole);
}

}  // namespace
}  // namespace mpm
