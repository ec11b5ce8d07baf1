// The prefix-distance heuristic: admissible against an exact backward Dijkstra, consistent
// on every collision-free edge, never more expansions than the L1 heuristic for the same
// optimal cost, and "no path" at once when the first links are walled off.

#include "mpm/lattice/prefix_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>

#include "brute_force.h"
#include "lattice_cost_to_go.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/lattice_problem.h"
#include "toy_arm.h"

namespace mpm {
namespace {

using test::randomFree;
using test::ToyArm;

TEST(PrefixDistance, IsAdmissibleAndConsistentOnWholeLattices) {
  std::mt19937 rng(21);
  for (int links : {2, 3}) {
    const int units = links == 2 ? 32 : 16;
    const Lattice lattice(units, test::toyJointRanges(links));
    for (int trial = 0; trial < 4; ++trial) {
      ToyArm arm(std::vector<double>(links, 2.0 / links),
                 ToyArm::randomDiscs(rng, 6, 2.2, 0.15, 0.4));
      const LatticeConfig goal = randomFree(rng, lattice, arm);
      LatticeProblem problem(lattice, arm, ConfigurationGoal{goal}, {},
                             maxEndEffectorStep(arm.reachFromJoint(), lattice.delta()));
      ASSERT_NE(problem.prefixDistance(), nullptr);
      EXPECT_EQ(problem.prefixDistance()->joints(), static_cast<std::size_t>(links - 1));
      const std::vector<LatticeConfig> configs = test::allConfigs(lattice);
      std::vector<bool> is_goal(configs.size());
      for (std::size_t i = 0; i < configs.size(); ++i) is_goal[i] = configs[i] == goal;
      const std::vector<double> exact = test::exactCostToGo(lattice, problem, configs, is_goal);
      int finite = 0, tighter = 0;
      for (std::size_t i = 0; i < configs.size(); ++i) {
        if (!problem.isFree(configs[i])) continue;
        const StateKey s = problem.startKey(configs[i]);
        const double h = problem.heuristic(s);
        EXPECT_LE(h, exact[i]) << "inadmissible";
        if (h < std::numeric_limits<double>::infinity()) ++finite;
        if (h > lattice.distance(configs[i], goal)) ++tighter;
        // Consistent along every collision-free move.
        for (int a = 0; a < lattice.numActions(); ++a) {
          LatticeConfig to = configs[i];
          if (!lattice.applyAction(to.data(), a)) continue;
          if (!problem.isFree(to) || !problem.isMoveFree(configs[i].data(), a)) continue;
          EXPECT_LE(h, 1.0 + problem.heuristic(problem.startKey(to)));
        }
      }
      EXPECT_GT(finite, 0);
      RecordProperty("tighter_" + std::to_string(links) + "_" + std::to_string(trial), tighter);
    }
  }
}

TEST(PrefixDistance, SameCostsFewerExpansionsThanL1) {
  std::mt19937 rng(8);
  const Lattice lattice(64, test::toyJointRanges(3));
  int fewer = 0;
  for (int trial = 0; trial < 12; ++trial) {
    ToyArm arm({0.7, 0.7, 0.6}, ToyArm::randomDiscs(rng, 7, 2.1, 0.15, 0.35));
    const LatticeTask task{randomFree(rng, lattice, arm),
                           ConfigurationGoal{randomFree(rng, lattice, arm)}};
    const ArmReach reach{arm.reachFromJoint(), {0, 0}};
    const auto [a, b] = test::withAndWithoutPrefixHeuristic(lattice, arm, reach, task);
    ASSERT_EQ(a.search.status, b.search.status);
    if (a.search.status != SearchStatus::kSolved) continue;
    EXPECT_DOUBLE_EQ(a.search.cost, b.search.cost);
    EXPECT_LE(a.search.stats.expansions, b.search.stats.expansions);
    fewer += a.search.stats.expansions < b.search.stats.expansions;
  }
  EXPECT_GT(fewer, 0) << "the obstacles never mattered to the first links: a useless test";
}

TEST(PrefixDistance, WalledOffFirstLinkEndsTheSearchAtOnce) {
  // Two discs across the first link's circle cut joint 0's range in two: a goal on the
  // other side is unreachable, which the L1 heuristic would only learn by exhausting the
  // lattice.
  const Lattice lattice(64, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {{0.0, 0.6, 0.2}, {0.0, -0.6, 0.2}});
  const ArmReach reach{arm.reachFromJoint(), {0, 0}};
  const LatticeTask task{{0, 0}, ConfigurationGoal{{-32, 0}}};  // pointing right, then left
  const auto [a, b] = test::withAndWithoutPrefixHeuristic(lattice, arm, reach, task);
  EXPECT_EQ(a.search.status, SearchStatus::kNoPath);
  EXPECT_EQ(b.search.status, SearchStatus::kNoPath);
  EXPECT_EQ(a.search.stats.expansions, 1u);
  EXPECT_GT(b.search.stats.expansions, 1000u);
}

// The first three joints' distances of a 4-link toy arm by a plain breadth-first search
// over their lattice (its unit moves: Lattice::applyAction), keyed by the configuration
// with the last joint at 0; blocked and unreachable cells are absent.
std::map<LatticeConfig, int> prefixBreadthFirst(const Lattice& lattice, ToyArm& arm,
                                                const LatticeConfig& goal) {
  const auto cellOf = [](LatticeConfig c) {
    c[3] = 0;
    return c;
  };
  const auto blocked = [&](const LatticeConfig& c) {
    std::vector<double> q(4, 0.0);
    for (std::size_t i = 0; i < 3; ++i) q[i] = lattice.toRadians(i, c[i]);
    return arm.isPrefixColliding(q.data(), 3);
  };
  std::map<LatticeConfig, int> dist;
  std::deque<LatticeConfig> queue;
  if (!blocked(cellOf(goal))) {
    dist[cellOf(goal)] = 0;
    queue.push_back(cellOf(goal));
  }
  while (!queue.empty()) {
    const LatticeConfig c = queue.front();
    queue.pop_front();
    for (int a = 0; a < 6; ++a) {  // the moves of joints 0..2
      LatticeConfig n = c;
      if (!lattice.applyAction(n.data(), a) || dist.count(n) || blocked(n)) continue;
      dist[n] = dist[c] + 1;
      queue.push_back(n);
    }
  }
  return dist;
}

// Lazy in any order: whichever cell is asked first (the one the search towards it aims
// at) and whatever follows, every distance is the breadth-first one.
TEST(PrefixDistance, EqualsBreadthFirstSearchWhateverTheOrderOfQueries) {
  std::mt19937 rng(5);
  const Lattice lattice(12, test::toyJointRanges(4));
  const std::vector<LatticeConfig> configs = test::allConfigs(lattice);
  for (int trial = 0; trial < 4; ++trial) {
    ToyArm arm({0.55, 0.5, 0.5, 0.45}, ToyArm::randomDiscs(rng, 6, 2.0, 0.15, 0.35));
    const LatticeConfig goal = randomFree(rng, lattice, arm);
    const std::map<LatticeConfig, int> expected = prefixBreadthFirst(lattice, arm, goal);
    int reached = 0;
    for (int order = 0; order < 3; ++order) {
      std::vector<LatticeConfig> asked = configs;
      std::shuffle(asked.begin(), asked.end(), rng);
      PrefixDistance distance(lattice, arm, goal, 3);
      for (const LatticeConfig& c : asked) {
        LatticeConfig cell = c;
        cell[3] = 0;
        const auto it = expected.find(cell);
        const int want = it == expected.end() ? PrefixDistance::kUnreachable : it->second;
        ASSERT_EQ(distance.distance(c.data()), want) << "trial " << trial << " order " << order;
        reached += it != expected.end();
      }
    }
    EXPECT_GT(reached, 0);
  }
}

// Stopped, a query answers kStopped, and the search towards the first cell waits between
// two cells: asked again, every distance is the breadth-first one, and no cell is checked
// twice (the very checks of a distance never stopped).
TEST(PrefixDistance, AStoppedQueryGoesOnWhereItStopped) {
  std::mt19937 rng(5);
  const Lattice lattice(12, test::toyJointRanges(4));
  const std::vector<LatticeConfig> configs = test::allConfigs(lattice);
  unsigned stops = 0;
  for (int trial = 0; trial < 4; ++trial) {
    ToyArm arm({0.55, 0.5, 0.5, 0.45}, ToyArm::randomDiscs(rng, 6, 2.0, 0.15, 0.35));
    const LatticeConfig goal = randomFree(rng, lattice, arm);
    const std::map<LatticeConfig, int> expected = prefixBreadthFirst(lattice, arm, goal);
    std::vector<LatticeConfig> asked = configs;
    std::shuffle(asked.begin(), asked.end(), rng);
    const unsigned stops_before = stops;
    PrefixDistance stopped(lattice, arm, goal, 3), never(lattice, arm, goal, 3);
    unsigned polls = 0;
    const std::function<bool()> every_other = [&polls] { return ++polls % 2 == 0; };
    for (const LatticeConfig& c : asked) {
      LatticeConfig cell = c;
      cell[3] = 0;
      const auto it = expected.find(cell);
      const int want = it == expected.end() ? PrefixDistance::kUnreachable : it->second;
      int d = stopped.distance(c.data(), every_other);
      for (int again = 0; d == PrefixDistance::kStopped; ++again) {
        ASSERT_LT(again, 100);
        ++stops;
        d = stopped.distance(c.data(), every_other);
      }
      ASSERT_EQ(d, want) << "trial " << trial;
      ASSERT_EQ(never.distance(c.data()), want);
    }
    EXPECT_EQ(stopped.prefixChecks(), never.prefixChecks()) << "trial " << trial;
    // Polled once per kCellsPerStopPoll cells (of the 2028), and first thing when asked
    // again after a stop.
    EXPECT_LE(polls, 2028u / PrefixDistance::kCellsPerStopPoll + (stops - stops_before));
  }
  EXPECT_GT(stops, 4u) << "never stopped: a useless test";
}

// The first query aims the search: on an open lattice it checks the cells on the way to
// the asked one, not every cell nearer the goal (a breadth-first search checks most of
// the 4624 cells here before it reaches the one asked).
TEST(PrefixDistance, FirstQueryChecksOnlyCellsOnTheWay) {
  const Lattice lattice(16, test::toyJointRanges(4));
  ToyArm arm({0.5, 0.5, 0.5, 0.5}, {});
  PrefixDistance distance(lattice, arm, {0, 0, 0, 0}, 3);
  const LatticeConfig far = {-8, 4, -4, 0};  // 8 + 4 + 4 moves, none folding the arm
  EXPECT_EQ(distance.distance(far.data()), 16);
  // The cells closed lie on one shortest way (f = 16 throughout, the deepest first), and
  // each checks at most its six neighbours.
  EXPECT_LE(distance.prefixChecks(), 6u * 17u);
  EXPECT_EQ(distance.distance(std::vector<int>{0, 0, 0, 5}.data()), 0) << "the goal's cell";
}

TEST(PrefixDistance, RejectsMisuse) {
  const Lattice lattice(16, test::toyJointRanges(3));
  ToyArm arm({0.7, 0.7, 0.6}, {});
  EXPECT_THROW(PrefixDistance(lattice, arm, {0, 0, 0}, 0), std::invalid_argument);
  EXPECT_THROW(PrefixDistance(lattice, arm, {0, 0, 0}, 4), std::invalid_argument);
  EXPECT_THROW(PrefixDistance(lattice, arm, {0, 99, 0}, 2), std::invalid_argument);
  EXPECT_EQ(PrefixDistance::jointsFor(lattice, 16), 1u);
  EXPECT_EQ(PrefixDistance::jointsFor(lattice, 16 * 17), 2u);
  EXPECT_EQ(PrefixDistance::jointsFor(lattice, 1 << 30), 2u) << "never the whole arm";
  EXPECT_EQ(PrefixDistance::jointsFor(lattice, 8), 0u);
}

// Two distances sharing their checks (the two ends of a search both ways): every cell's
// distance as each alone gives it, the second checking only the cells the first has not.
TEST(PrefixDistance, SharedChecksGiveTheSameDistances) {
  std::mt19937 rng(8);
  const Lattice lattice(12, test::toyJointRanges(4));
  for (int trial = 0; trial < 4; ++trial) {
    ToyArm arm({0.55, 0.5, 0.5, 0.45}, ToyArm::randomDiscs(rng, 6, 2.0, 0.15, 0.35));
    const LatticeConfig a = randomFree(rng, lattice, arm), b = randomFree(rng, lattice, arm);
    const std::vector<LatticeConfig> configs = test::allConfigs(lattice);
    PrefixDistance alone_a(lattice, arm, a, 3), alone_b(lattice, arm, b, 3);
    auto shared_b = std::make_unique<PrefixDistance>(lattice, arm, b, 3);
    {
      PrefixDistance shared_a(lattice, arm, a, 3);
      shared_a.shareChecks(*shared_b);
      // Half the cells asked of one, then all of both, in turns.
      for (std::size_t i = 0; i < configs.size(); i += 2) {
        EXPECT_EQ(shared_a.distance(configs[i].data()), alone_a.distance(configs[i].data()));
      }
      for (const LatticeConfig& c : configs) {
        EXPECT_EQ(shared_b->distance(c.data()), alone_b.distance(c.data()));
        EXPECT_EQ(shared_a.distance(c.data()), alone_a.distance(c.data()));
      }
      EXPECT_LT(shared_b->prefixChecks(), alone_b.prefixChecks()) << "trial " << trial;
      EXPECT_LE(shared_a.prefixChecks() + shared_b->prefixChecks(),
                alone_a.prefixChecks() + alone_b.prefixChecks());
    }
    // The first destroyed, the second goes on alone (its own distances all known by now).
    for (const LatticeConfig& c : configs) {
      EXPECT_EQ(shared_b->distance(c.data()), alone_b.distance(c.data()));
    }
  }
}

TEST(PrefixDistance, SharesChecksOnlyOfTheSameCells) {
  const Lattice lattice(16, test::toyJointRanges(3)), other(16, test::toyJointRanges(3));
  ToyArm arm({0.7, 0.7, 0.6}, {}), arm2({0.7, 0.7, 0.6}, {});
  PrefixDistance two(lattice, arm, {0, 0, 0}, 2), one(lattice, arm, {0, 0, 0}, 1);
  PrefixDistance elsewhere(other, arm, {0, 0, 0}, 2), checker2(lattice, arm2, {0, 0, 0}, 2);
  EXPECT_THROW(two.shareChecks(one), std::invalid_argument);
  EXPECT_THROW(two.shareChecks(elsewhere), std::invalid_argument);
  EXPECT_THROW(two.shareChecks(checker2), std::invalid_argument);
  EXPECT_NO_THROW(two.shareChecks(two));
}

}  // namespace
}  // namespace mpm
