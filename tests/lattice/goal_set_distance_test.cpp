// The xy goals' goal-set distance: the goal set exactly the goal test's on whole lattices,
// admissible against an exact multi-goal Dijkstra, consistent on every collision-free edge,
// and the same optimal costs as the straight-distance heuristic with fewer expansions.

#include "mpm/lattice/goal_set_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "brute_force.h"
#include "lattice_cost_to_go.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/lattice_problem.h"
#include "same_search.h"
#include "toy_arm.h"

namespace mpm {
namespace {

using test::allConfigs;
using test::exactCostToGo;
using test::randomFree;
using test::ToyArm;

double eeDistance(ArmChecker& arm, const Lattice& lattice, const LatticeConfig& c, double x,
                  double y) {
  const std::vector<double> q = lattice.toRadians(c);
  const auto p = arm.endEffector(q.data());
  return std::hypot(p[0] - x, p[1] - y);
}

TEST(GoalSetDistance, GoalSetIsTheGoalTestAndTheBoundIsAdmissibleAndConsistent) {
  std::mt19937 rng(5);
  for (int links : {2, 3}) {
    const Lattice lattice(links == 2 ? 48 : 16, test::toyJointRanges(links));
    const std::vector<LatticeConfig> configs = allConfigs(lattice);
    for (int trial = 0; trial < 4; ++trial) {
      ToyArm arm(std::vector<double>(links, 2.0 / links),
                 ToyArm::randomDiscs(rng, 6, 2.2, 0.15, 0.4));
      std::uniform_real_distribution<double> coord(-1.6, 1.6);
      const EndEffectorGoal xy{coord(rng), coord(rng), 0.12};
      LatticeProblem problem(lattice, arm, xy, {},
                             maxEndEffectorStep(arm.reachFromJoint(), lattice.delta()));
      ASSERT_NE(problem.goalSetDistance(), nullptr);
      EXPECT_FALSE(problem.goalSetDistance()->built()) << "built by the first heuristic only";
      problem.heuristic(problem.startKey(configs[0]));
      ASSERT_TRUE(problem.goalSetDistance()->built());
      std::vector<bool> goal(configs.size());
      std::size_t goals = 0;
      for (std::size_t i = 0; i < configs.size(); ++i) {
        goal[i] = eeDistance(arm, lattice, configs[i], xy.x, xy.y) <= xy.tolerance;
        goals += goal[i];
        ASSERT_EQ(problem.goalSetDistance()->isGoal(configs[i].data()), goal[i])
            << "config " << i << " of trial " << trial;
      }
      EXPECT_EQ(problem.goalSetDistance()->goalCells(), goals);
      const std::vector<double> exact = exactCostToGo(lattice, problem, configs, goal);
      int tighter = 0;
      for (std::size_t i = 0; i < configs.size(); ++i) {
        if (!problem.isFree(configs[i])) continue;
        const double h = problem.heuristic(problem.startKey(configs[i]));
        EXPECT_LE(h, exact[i]) << "inadmissible at config " << i;
        const double straight =
            std::max(0.0, eeDistance(arm, lattice, configs[i], xy.x, xy.y) - xy.tolerance) /
            maxEndEffectorStep(arm.reachFromJoint(), lattice.delta());
        EXPECT_GE(h, straight - 1e-9) << "weaker than the straight-distance bound";
        tighter += h > straight + 1.0;
        for (int a = 0; a < lattice.numActions(); ++a) {
          LatticeConfig to = configs[i];
          if (!lattice.applyAction(to.data(), a)) continue;
          if (!problem.isFree(to) || !problem.isMoveFree(configs[i].data(), a)) continue;
          EXPECT_LE(h, 1.0 + problem.heuristic(problem.startKey(to))) << "inconsistent";
        }
      }
      EXPECT_GT(tighter, 0) << "never tighter than the straight distance: a useless bound";
    }
  }
}

TEST(GoalSetDistance, SameCostsAsTheStraightDistanceWithFewerExpansions) {
  std::mt19937 rng(9);
  const Lattice lattice(128, test::toyJointRanges(2));
  const test::BruteForceWorld world = test::worldOf(lattice, 8, CostModel::unit());
  int fewer = 0, solved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 6, 2.1, 0.15, 0.35));
    std::uniform_real_distribution<double> coord(-1.5, 1.5);
    const EndEffectorGoal xy{coord(rng), coord(rng), 0.05};
    const LatticeTask task{randomFree(rng, lattice, arm), xy};
    const ArmReach reach{arm.reachFromJoint(), {0, 0}};
    const auto [a, b] = test::withAndWithoutPrefixHeuristic(lattice, arm, reach, task);
    ASSERT_EQ(a.search.status, b.search.status);
    if (a.search.status != SearchStatus::kSolved) continue;
    ++solved;
    const auto is_goal = [&](const LatticeConfig& c) {
      return eeDistance(arm, lattice, c, xy.x, xy.y) <= xy.tolerance;
    };
    // Both optimal, by an independent Dijkstra, and the path checked independently.
    const auto optimum = test::bruteForceCost(arm, world, task.start, is_goal);
    ASSERT_TRUE(optimum.has_value());
    EXPECT_DOUBLE_EQ(a.search.cost, *optimum);
    EXPECT_DOUBLE_EQ(b.search.cost, *optimum);
    EXPECT_DOUBLE_EQ(test::verifiedCost(a, arm, world, is_goal), *optimum);
    EXPECT_LE(a.search.stats.expansions, b.search.stats.expansions);
    fewer += a.search.stats.expansions < b.search.stats.expansions;
  }
  EXPECT_GT(solved, 5);
  EXPECT_GT(fewer, 0);
}

// Stopped at any of its polls, build() leaves nothing built, and the next build makes the
// very tables of one never stopped.
TEST(GoalSetDistance, AStoppedBuildLeavesNothingAndTheNextIsWhole) {
  std::mt19937 rng(3);
  const Lattice lattice(48, test::toyJointRanges(2));
  const std::vector<LatticeConfig> configs = allConfigs(lattice);
  ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 6, 2.1, 0.15, 0.35));
  const double step = maxEndEffectorStep(arm.reachFromJoint(), lattice.delta());
  const auto d = [&](const int* c) {
    return eeDistance(arm, lattice, LatticeConfig(c, c + 2), 0.8, -0.9);
  };
  GoalSetDistance never(lattice, arm, d, 0.1, step, 1 << 18);
  unsigned polls = 0;
  ASSERT_TRUE(never.build([&polls] { return ++polls, false; }));
  // Each step from its first check or cell on: 12 x 13 blocks by 64 checks (3 polls), 48
  // prefixes (1), then the breadth-first search's 2352 cells by 4096 (1).
  EXPECT_EQ(polls, 5u);
  for (unsigned at = 1; at <= polls; ++at) {
    GoalSetDistance stopped(lattice, arm, d, 0.1, step, 1 << 18);
    unsigned asked = 0;
    EXPECT_FALSE(stopped.build([&] { return ++asked == at; })) << "at poll " << at;
    EXPECT_EQ(asked, at);
    EXPECT_FALSE(stopped.built());
    EXPECT_EQ(stopped.bytes(), 0u) << "nothing half-built kept";
    ASSERT_TRUE(stopped.build());
    EXPECT_EQ(stopped.goalCells(), never.goalCells());
    for (const LatticeConfig& c : configs) {
      ASSERT_EQ(stopped.distance(c.data()), never.distance(c.data()));
      ASSERT_EQ(stopped.isGoal(c.data()), never.isGoal(c.data()));
    }
  }
}

// The search's stop reaches the goal set's build (the start's heuristic, before the first
// expansion): kTimeout, nothing built, and the same problem searched again without a stop
// makes the very search of a fresh one.
TEST(GoalSetDistance, TheSearchsStopEndsTheBuildWithATimeout) {
  std::mt19937 rng(4);
  const Lattice lattice(64, test::toyJointRanges(2));
  int compared = 0;
  for (int trial = 0; trial < 5; ++trial) {
    ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 6, 2.1, 0.15, 0.35));
    const double step = maxEndEffectorStep(arm.reachFromJoint(), lattice.delta());
    std::uniform_real_distribution<double> coord(-1.5, 1.5);
    const EndEffectorGoal xy{coord(rng), coord(rng), 0.05};
    const LatticeConfig start = randomFree(rng, lattice, arm);
    LatticeProblem problem(lattice, arm, xy, {}, step);
    ASSERT_NE(problem.goalSetDistance(), nullptr);
    SearchOptions options;
    unsigned calls = 0;
    options.stop = [&calls] { return ++calls == 2; };  // the build's second poll
    const SearchResult r = searchWithEscalation({problem, problem, problem.startKey(start)},
                                                options, PrefixEscalation{});
    EXPECT_EQ(r.status, SearchStatus::kTimeout);
    EXPECT_EQ(r.stats.expansions, 0u);
    EXPECT_EQ(calls, 2u) << "no poll of the search's own: it never got to an expansion";
    EXPECT_FALSE(problem.goalSetDistance()->built());
    EXPECT_FALSE(problem.stop()) << "the stop is lent for the call only";

    LatticeProblem fresh(lattice, arm, xy, {}, step);
    const SearchResult again = bestFirstSearch(problem, problem.startKey(start), {});
    test::expectSameSearch(again, bestFirstSearch(fresh, fresh.startKey(start), {}));
    compared += again.status == SearchStatus::kSolved;
  }
  EXPECT_GT(compared, 0);
}

TEST(GoalSetDistance, LargeLatticesKeepTheStraightDistance) {
  const Lattice lattice(256, test::toyJointRanges(3));  // 256 * 257 * 257 configurations
  ToyArm arm({0.7, 0.7, 0.6}, {});
  LatticeProblem problem(lattice, arm, EndEffectorGoal{1.0, 0.5, 0.05}, {},
                         maxEndEffectorStep(arm.reachFromJoint(), lattice.delta()));
  EXPECT_EQ(problem.goalSetDistance(), nullptr);
  EXPECT_FALSE(GoalSetDistance::fits(lattice, std::size_t{1} << 18));
  EXPECT_TRUE(GoalSetDistance::fits(Lattice(256, test::toyJointRanges(2)), std::size_t{1} << 18));
}

TEST(GoalSetDistance, RejectsMisuse) {
  const Lattice lattice(16, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {});
  const auto d = [](const int*) { return 1.0; };
  EXPECT_THROW(GoalSetDistance(lattice, arm, d, 0.1, 0.0, 1 << 18), std::invalid_argument);
  EXPECT_THROW(GoalSetDistance(lattice, arm, d, 0.1, NAN, 1 << 18), std::invalid_argument);
  EXPECT_THROW(GoalSetDistance(lattice, arm, d, 0.1, 0.1, 100), std::invalid_argument);
}

}  // namespace
}  // namespace mpm
