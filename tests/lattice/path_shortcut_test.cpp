#include "mpm/lattice/path_shortcut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

#include "brute_force.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/search/best_first_search.h"
#include "toy_arm.h"

namespace mpm {
namespace {

using test::BruteForceWorld;
using test::randomFree;
using test::ToyArm;
using test::verifiedCost;
using test::worldOf;

constexpr int kChecks = 4;

LatticeProblem problemFor(const Lattice& lattice, ToyArm& arm, const LatticeConfig& goal,
                          const CostModel& cost = CostModel::unit()) {
  LatticeProblemOptions options;
  options.checks_per_step = kChecks;
  options.cost = cost;
  return LatticeProblem(lattice, arm, ConfigurationGoal{goal}, options,
                        maxEndEffectorStep(arm.reachFromJoint(), lattice.delta()));
}

SearchResult search(LatticeProblem& problem, const LatticeConfig& start, double weight,
                    bool lazy = false) {
  SearchOptions options;
  options.weight = weight;
  options.lazy = lazy;
  return bestFirstSearch(problem, problem.startKey(start), options);
}

// The keys of a path of configurations joined by unit moves, as the problem writes them.
std::vector<StateKey> keysOf(LatticeProblem& problem, const std::vector<LatticeConfig>& configs) {
  std::vector<StateKey> keys{problem.startKey(configs.front())};
  for (std::size_t k = 1; k < configs.size(); ++k) {
    const int action = problem.lattice().actionBetween(configs[k - 1].data(), configs[k].data());
    EXPECT_GE(action, 0) << "the test's path is not a chain of unit moves at " << k;
    keys.push_back(problem.stateKey(configs[k].data(), action));
  }
  return keys;
}

LatticePlan planOf(const Lattice& lattice, const std::vector<StateKey>& keys) {
  LatticePlan plan;
  for (StateKey key : keys) plan.path.push_back(lattice.decode(key));
  return plan;
}

// b[k] - a[k], the short way round on a wrapping joint (+ for half a turn, as the shortcut
// goes).
int shortWay(const Lattice& lattice, std::size_t k, const LatticeConfig& a,
             const LatticeConfig& b) {
  int diff = b[k] - a[k];
  if (lattice.joint(k).wraps) {
    if (diff > lattice.units() / 2) diff -= lattice.units();
    if (diff <= -lattice.units() / 2) diff += lattice.units();
  }
  return diff;
}

// A free path from a to b that keeps inside the box between them but zigzags: each joint in
// turn moves towards b two steps forward and one back while two or more remain.
std::vector<LatticeConfig> zigzag(const Lattice& lattice, const LatticeConfig& a,
                                  const LatticeConfig& b) {
  std::vector<LatticeConfig> path{a};
  LatticeConfig c = a;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const int diff = shortWay(lattice, k, a, b);
    const int sign = diff < 0 ? -1 : 1;
    auto step = [&](int s) {
      lattice.applyAction(c.data(), static_cast<int>(2 * k) + (s > 0 ? 0 : 1));
      path.push_back(c);
    };
    for (int left = std::abs(diff); left > 0;) {
      if (left >= 2) {
        step(sign);
        step(sign);
        step(-sign);
        left -= 1;
      } else {
        step(sign);
        left -= 1;
      }
    }
  }
  return path;
}

// Whether every configuration and unit move inside the joint box between a and b (the short
// way round on wrapping joints) is free, by the brute force's own checks: then every
// monotone path from a to b is.
bool boxIsFree(ToyArm& arm, const Lattice& lattice, const BruteForceWorld& w,
               const LatticeConfig& a, const LatticeConfig& b) {
  const std::size_t n = a.size();
  std::vector<int> sign(n), length(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int diff = shortWay(lattice, k, a, b);
    sign[k] = diff < 0 ? -1 : 1;
    length[k] = std::abs(diff);
  }
  std::vector<int> offset(n, 0);
  for (;;) {
    LatticeConfig c = a;
    for (std::size_t k = 0; k < n; ++k) {
      for (int s = 0; s < offset[k]; ++s) {
        c[k] = *test::stepJoint(w, static_cast<int>(k), c[k], sign[k]);
      }
    }
    if (!test::configFree(arm, w, c)) return false;
    for (std::size_t k = 0; k < n; ++k) {
      if (offset[k] < length[k] && !test::moveFree(arm, w, c, static_cast<int>(k), sign[k])) {
        return false;
      }
    }
    std::size_t k = 0;
    while (k < n && ++offset[k] > length[k]) offset[k++] = 0;
    if (k == n) return true;
  }
}

struct Case {
  int links;
  int units;
  double smoothness;  // < 0: unit cost
  int trials;
  int discs;  // enough clutter for Weighted A* to detour now and then
};

class ShortcutOnToyWorlds : public ::testing::TestWithParam<Case> {};

// Weighted A*'s paths, shortcut: never costlier, from the same start to the same goal, every
// move a free unit move by an independent check, the cost the brute force's formula gives.
TEST_P(ShortcutOnToyWorlds, NeverCostlierAndStillAValidPath) {
  const Case c = GetParam();
  std::mt19937 rng(100 * c.links + c.units);
  const CostModel cost = c.smoothness < 0 ? CostModel::unit() : CostModel::smooth(c.smoothness);
  const Lattice lattice(c.units, test::toyJointRanges(c.links));
  int shortened = 0, solved = 0;
  for (int trial = 0; trial < c.trials; ++trial) {
    ToyArm arm(std::vector<double>(c.links, 2.0 / c.links),
               ToyArm::randomDiscs(rng, c.discs, 2.2, 0.1, 0.4));
    const LatticeConfig start = randomFree(rng, lattice, arm);
    const LatticeConfig goal = randomFree(rng, lattice, arm);
    for (const double weight : {2.0, 5.0}) {
      for (const bool lazy : {false, true}) {
        SCOPED_TRACE("trial " + std::to_string(trial) + " w " + std::to_string(weight) +
                     (lazy ? " lazy" : " eager"));
        LatticeProblem problem = problemFor(lattice, arm, goal, cost);
        const SearchResult result = search(problem, start, weight, lazy);
        if (result.status != SearchStatus::kSolved) continue;
        ++solved;
        std::vector<StateKey> path = result.path;
        const PathShortcutStats stats = shortcutPath(problem, path);
        EXPECT_EQ(stats.cost_before, result.cost);
        EXPECT_LE(stats.cost_after, stats.cost_before);
        const LatticePlan plan = planOf(lattice, path);
        EXPECT_EQ(plan.path.front(), start);
        const BruteForceWorld w = worldOf(lattice, kChecks, cost);
        const double verified =
            verifiedCost(plan, arm, w, [&goal](const LatticeConfig& q) { return q == goal; });
        EXPECT_NEAR(verified, stats.cost_after, 1e-9);
        // The keys are the problem's own: what the search would have made for these moves.
        EXPECT_EQ(path, keysOf(problem, plan.path));
        if (stats.cost_after < stats.cost_before) ++shortened;
        EXPECT_EQ(stats.shortcuts == 0, stats.cost_after == stats.cost_before);
      }
    }
  }
  EXPECT_GT(solved, 0);
  if (c.smoothness < 0) {
    EXPECT_GT(shortened, 0);  // the worlds do exercise replacements
  }
}

INSTANTIATE_TEST_SUITE_P(Lattice, ShortcutOnToyWorlds,
                         ::testing::Values(Case{2, 64, -1, 12, 6}, Case{2, 64, 0.5, 6, 6},
                                           Case{3, 16, -1, 6, 10}, Case{3, 16, 1.0, 4, 10}));

// Where every monotone path from start to goal is free, a zigzag path shorter than the window
// becomes an optimal one in one replacement: the staircase from start to goal, checked once
// at the problem's resolution (kChecks configurations a move, on a problem that has checked
// nothing yet).
TEST(PathShortcut, ReachesTheOptimumWhereTheStraightStaircaseIsFree) {
  std::mt19937 rng(7);
  int tested = 0;
  for (const int links : {2, 3}) {
    const Lattice lattice(links == 2 ? 32 : 16, test::toyJointRanges(links));
    const BruteForceWorld w = worldOf(lattice, kChecks, CostModel::unit());
    for (int trial = 0; trial < 40; ++trial) {
      ToyArm arm(std::vector<double>(links, 2.0 / links),
                 ToyArm::randomDiscs(rng, 3, 2.2, 0.1, 0.3));
      const LatticeConfig start = randomFree(rng, lattice, arm);
      const LatticeConfig goal = randomFree(rng, lattice, arm);
      if (!boxIsFree(arm, lattice, w, start, goal)) continue;
      ++tested;
      const auto optimal = test::bruteForceCost(
          arm, w, start, [&goal](const LatticeConfig& q) { return q == goal; });
      ASSERT_TRUE(optimal.has_value());
      EXPECT_EQ(*optimal, lattice.distance(start, goal));
      LatticeProblem problem = problemFor(lattice, arm, goal);
      const std::vector<LatticeConfig> detour = zigzag(lattice, start, goal);
      std::vector<StateKey> path = keysOf(problem, detour);
      const std::uint64_t checks_before = arm.collisionChecks();
      PathShortcutOptions options;
      options.max_window = detour.size();
      const PathShortcutStats stats = shortcutPath(problem, path, options);
      const std::uint64_t checks = arm.collisionChecks() - checks_before;
      SCOPED_TRACE("start " + formatConfig(start) + " goal " + formatConfig(goal));
      EXPECT_EQ(stats.cost_before, static_cast<double>(detour.size() - 1));
      EXPECT_EQ(stats.cost_after, *optimal);
      const LatticePlan plan = planOf(lattice, path);
      EXPECT_EQ(verifiedCost(plan, arm, w, [&goal](const LatticeConfig& q) { return q == goal; }),
                *optimal);
      if (stats.cost_before > *optimal) {
        EXPECT_EQ(stats.shortcuts, 1u);
        EXPECT_EQ(stats.candidates, 1u);
        EXPECT_EQ(stats.passes, 2);  // the second finds nothing left to shorten
        EXPECT_EQ(stats.edges_checked, static_cast<std::uint64_t>(*optimal));
        EXPECT_EQ(stats.collision_checks, static_cast<std::uint64_t>(kChecks * *optimal));
        EXPECT_EQ(checks, stats.collision_checks);
      }
    }
  }
  EXPECT_GE(tested, 10);
}

// The staircase follows the straight segment: from (0, 0) to (4, 2) the moves come in the
// order the segment crosses the half-way lines, at joint 1's 1/8, 3/8, 5/8, 7/8 and joint
// 2's 1/4, 3/4 of the way.
TEST(PathShortcut, TheStaircaseFollowsTheSegment) {
  const Lattice lattice(64, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {});
  LatticeProblem problem = problemFor(lattice, arm, {4, 2});
  std::vector<StateKey> path =
      keysOf(problem, {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 3}, {2, 3}, {3, 3}, {4, 3}, {4, 2}});
  shortcutPath(problem, path);
  EXPECT_EQ(planOf(lattice, path).path,
            (std::vector<LatticeConfig>{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {3, 2}, {4, 2}}));
}

// From (14, 0) to (-14, 0) at 32 units, the long way round joint 1: 28 moves for 4.
std::vector<LatticeConfig> longWayRound() {
  std::vector<LatticeConfig> path;
  for (int v = 14; v >= -14; --v) path.push_back({v, 0});
  return path;
}

// A wrapping joint is shortcut the short way round, across the end of its index range.
TEST(PathShortcut, WrapsTheShortWayRound) {
  const Lattice lattice(32, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {});
  LatticeProblem problem = problemFor(lattice, arm, {-14, 0});
  std::vector<StateKey> path = keysOf(problem, longWayRound());
  const PathShortcutStats stats = shortcutPath(problem, path);
  EXPECT_EQ(stats.cost_before, 28.0);
  EXPECT_EQ(stats.cost_after, 4.0);
  EXPECT_EQ(planOf(lattice, path).path,
            (std::vector<LatticeConfig>{{14, 0}, {15, 0}, {-16, 0}, {-15, 0}, {-14, 0}}));
}

// A* paths are optimal: no staircase is cheaper, so the path stays exactly as it was, under
// either cost model.
TEST(PathShortcut, LeavesAnOptimalPathAsItIs) {
  std::mt19937 rng(21);
  const Lattice lattice(64, test::toyJointRanges(2));
  int solved = 0;
  for (int trial = 0; trial < 12; ++trial) {
    ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4));
    const LatticeConfig start = randomFree(rng, lattice, arm);
    const LatticeConfig goal = randomFree(rng, lattice, arm);
    for (const CostModel& cost : {CostModel::unit(), CostModel::smooth(0.5)}) {
      LatticeProblem problem = problemFor(lattice, arm, goal, cost);
      const SearchResult result = search(problem, start, 1.0);
      if (result.status != SearchStatus::kSolved) continue;
      ++solved;
      std::vector<StateKey> path = result.path;
      const PathShortcutStats stats = shortcutPath(problem, path);
      EXPECT_EQ(path, result.path) << "trial " << trial << " " << cost.name();
      EXPECT_EQ(stats.cost_after, result.cost);
      EXPECT_EQ(stats.shortcuts, 0u);
    }
  }
  EXPECT_GT(solved, 0);
}

// The same input gives the same path and the same counts, run after run.
TEST(PathShortcut, IsDeterministic) {
  std::mt19937 rng(3);
  const Lattice lattice(64, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4));
  const LatticeConfig start = randomFree(rng, lattice, arm);
  const LatticeConfig goal = randomFree(rng, lattice, arm);
  std::vector<std::vector<StateKey>> paths;
  std::set<std::uint64_t> checks;
  for (int run = 0; run < 3; ++run) {
    LatticeProblem problem = problemFor(lattice, arm, goal);
    const SearchResult result = search(problem, start, 5.0);
    ASSERT_EQ(result.status, SearchStatus::kSolved);
    std::vector<StateKey> path = result.path;
    checks.insert(shortcutPath(problem, path).collision_checks);
    paths.push_back(path);
  }
  EXPECT_EQ(paths[0], paths[1]);
  EXPECT_EQ(paths[0], paths[2]);
  EXPECT_EQ(checks.size(), 1u);
}

TEST(PathShortcut, StopKeepsThePathAsFarAsShortened) {
  const Lattice lattice(32, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {});
  LatticeProblem problem = problemFor(lattice, arm, {-14, 0});
  const std::vector<StateKey> given = keysOf(problem, longWayRound());
  std::vector<StateKey> path = given;
  PathShortcutOptions options;
  options.stop = [] { return true; };
  const PathShortcutStats stats = shortcutPath(problem, path, options);
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(path, given);
  EXPECT_EQ(stats.cost_after, stats.cost_before);
  EXPECT_EQ(stats.collision_checks, 0u);
}

TEST(PathShortcut, RejectsBadOptionsAndPaths) {
  const Lattice lattice(32, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {});
  LatticeProblem problem = problemFor(lattice, arm, {2, 0});
  std::vector<StateKey> path = keysOf(problem, {{0, 0}, {1, 0}, {2, 0}});
  auto message = [&](const PathShortcutOptions& options, std::vector<StateKey> keys) {
    try {
      shortcutPath(problem, keys, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  PathShortcutOptions window;
  window.max_window = 1;
  EXPECT_EQ(message(window, path), "shortcut max_window must be >= 2 moves, got 1");
  PathShortcutOptions passes;
  passes.max_passes = 0;
  EXPECT_EQ(message(passes, path), "shortcut max_passes must be >= 1, got 0");
  EXPECT_EQ(message({}, {}), "cannot shortcut an empty path");
  EXPECT_EQ(message({}, {path[0], path[2]}), "path states 0 and 1 are not one unit move apart");
  EXPECT_EQ(message({}, {path[0], path[0]}), "path states 0 and 1 are not one unit move apart");
}

}  // namespace
}  // namespace mpm
