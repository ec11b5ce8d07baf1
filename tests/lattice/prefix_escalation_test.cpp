// Starting a cfg search over with a wider prefix heuristic (PrefixEscalation): the optimum
// of a brute-force Dijkstra still, the second run exactly the search that the wider
// heuristic alone makes, the statistics the sum of both runs, and the limits those of the
// whole.

#include <gtest/gtest.h>

#include <random>

#include "brute_force.h"
#include "mpm/lattice/lattice_planner.h"
#include "toy_arm.h"

namespace mpm {
namespace {

using test::randomFree;
using test::ToyArm;

// A 4-link toy arm on a lattice of 12 units: 12 x 13 x 13 x 13 configurations. The first
// run's prefix covers two joints (12 x 13 cells), the escalated one three (12 x 13 x 13).
constexpr int kUnits = 12;
constexpr std::size_t kTwoJoints = 12 * 13;
constexpr std::size_t kThreeJoints = 12 * 13 * 13;
constexpr std::uint64_t kAfter = 20;

LatticePlannerOptions twoThenThree() {
  LatticePlannerOptions options;
  options.problem.checks_per_step = 4;
  options.problem.prefix_cells = kTwoJoints;
  options.escalation.after = kAfter;
  options.escalation.cells = kThreeJoints;
  return options;
}

struct World {
  Lattice lattice{kUnits, test::toyJointRanges(4)};
  ToyArm arm;
  ArmReach reach;
  explicit World(std::mt19937& rng)
      : arm({0.55, 0.5, 0.5, 0.45}, ToyArm::randomDiscs(rng, 6, 2.0, 0.15, 0.35)),
        reach{arm.reachFromJoint(), {0, 0}} {}
};

TEST(PrefixEscalation, KeepsTheOptimumOfABruteForceDijkstra) {
  std::mt19937 rng(5);
  int escalated = 0, solved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    World world(rng);
    const LatticeTask task{randomFree(rng, world.lattice, world.arm),
                           ConfigurationGoal{randomFree(rng, world.lattice, world.arm)}};
    for (double weight : {1.0, 2.0}) {
      LatticePlannerOptions options = twoThenThree();
      options.search.weight = weight;
      options.shortcut = false;
      const LatticePlan plan = planOnLattice(world.lattice, world.arm, world.reach, task, options);
      const test::BruteForceWorld w = test::worldOf(world.lattice, 4, CostModel::unit());
      const LatticeConfig goal = std::get<ConfigurationGoal>(task.goal).config;
      const auto optimum = test::bruteForceCost(
          world.arm, w, task.start, [&](const std::vector<int>& c) { return c == goal; });
      escalated += plan.escalated;
      if (!optimum) {
        EXPECT_EQ(plan.search.status, SearchStatus::kNoPath);
        continue;
      }
      ASSERT_EQ(plan.search.status, SearchStatus::kSolved);
      ++solved;
      const double cost =
          test::verifiedCost(plan, world.arm, w, [&](const LatticeConfig& c) { return c == goal; });
      EXPECT_DOUBLE_EQ(cost, plan.search.cost);
      if (weight == 1.0) {
        EXPECT_DOUBLE_EQ(plan.search.cost, *optimum) << "trial " << trial;
      } else {
        EXPECT_LE(plan.search.cost, weight * *optimum + 1e-9) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(escalated, 4) << "the tasks were too easy to start over: a useless test";
  EXPECT_GT(solved, 4);
}

TEST(PrefixEscalation, TheSecondRunIsTheWiderSearchAndTheCountsAddUp) {
  std::mt19937 rng(5);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    World world(rng);
    const LatticeTask task{randomFree(rng, world.lattice, world.arm),
                           ConfigurationGoal{randomFree(rng, world.lattice, world.arm)}};
    const LatticePlan both =
        planOnLattice(world.lattice, world.arm, world.reach, task, twoThenThree());
    if (!both.escalated) continue;
    ++compared;
    LatticePlannerOptions first = twoThenThree();
    first.escalation.after = 0;
    first.search.max_expansions = kAfter;
    const LatticePlan a = planOnLattice(world.lattice, world.arm, world.reach, task, first);
    LatticePlannerOptions wide = twoThenThree();
    wide.problem.prefix_cells = kThreeJoints;
    const LatticePlan b = planOnLattice(world.lattice, world.arm, world.reach, task, wide);
    EXPECT_FALSE(a.escalated);
    EXPECT_FALSE(b.escalated) << "nothing wider than three joints to start over with";
    EXPECT_EQ(a.search.status, SearchStatus::kExpansionLimit);
    EXPECT_EQ(both.search.status, b.search.status);
    EXPECT_EQ(both.path, b.path);
    EXPECT_EQ(both.search.cost, b.search.cost);
    const SearchStats &s = both.search.stats, &sa = a.search.stats, &sb = b.search.stats;
    EXPECT_EQ(s.expansions, kAfter + sb.expansions);
    EXPECT_EQ(s.expansions, sa.expansions + sb.expansions);
    EXPECT_EQ(s.generated, sa.generated + sb.generated);
    EXPECT_EQ(s.edge_evaluations, sa.edge_evaluations + sb.edge_evaluations);
    EXPECT_EQ(s.max_closed, sb.max_closed);
    EXPECT_EQ(s.max_open, std::max(sa.max_open, sb.max_open));
  }
  EXPECT_GT(compared, 3);
}

TEST(PrefixEscalation, LimitsHoldForBothRunsTogether) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    World world(rng);
    const LatticeTask task{randomFree(rng, world.lattice, world.arm),
                           ConfigurationGoal{randomFree(rng, world.lattice, world.arm)}};
    LatticePlannerOptions options = twoThenThree();
    options.search.max_expansions = kAfter + 5;
    const LatticePlan plan = planOnLattice(world.lattice, world.arm, world.reach, task, options);
    EXPECT_LE(plan.search.stats.expansions, kAfter + 5);
    if (plan.escalated && plan.search.status != SearchStatus::kSolved &&
        plan.search.status != SearchStatus::kNoPath) {
      EXPECT_EQ(plan.search.status, SearchStatus::kExpansionLimit);
      EXPECT_EQ(plan.search.stats.expansions, kAfter + 5);
    }
    // A limit at or below the first run's never starts over.
    options.search.max_expansions = kAfter;
    EXPECT_FALSE(planOnLattice(world.lattice, world.arm, world.reach, task, options).escalated);
  }
}

TEST(PrefixEscalation, OnlyWhereAWiderPrefixExists) {
  std::mt19937 rng(3);
  // Three links: the prefix covers two joints already, the most it ever covers.
  const Lattice lattice(16, test::toyJointRanges(3));
  ToyArm arm({0.7, 0.7, 0.6}, ToyArm::randomDiscs(rng, 7, 2.1, 0.15, 0.35));
  const ArmReach reach{arm.reachFromJoint(), {0, 0}};
  LatticePlannerOptions options;
  options.escalation.after = 1;
  for (int trial = 0; trial < 5; ++trial) {
    const LatticeTask task{randomFree(rng, lattice, arm),
                           ConfigurationGoal{randomFree(rng, lattice, arm)}};
    const LatticePlan plan = planOnLattice(lattice, arm, reach, task, options);
    EXPECT_FALSE(plan.escalated);
    LatticePlannerOptions never = options;
    never.escalation.after = 0;
    EXPECT_EQ(plan.search.stats.expansions,
              planOnLattice(lattice, arm, reach, task, never).search.stats.expansions);
  }
  // An xy goal has no prefix distance to widen.
  World world(rng);
  LatticePlannerOptions xy = twoThenThree();
  xy.escalation.after = 1;
  const LatticePlan plan = planOnLattice(
      world.lattice, world.arm, world.reach,
      {randomFree(rng, world.lattice, world.arm), EndEffectorGoal{1.2, 0.9, 0.2}}, xy);
  EXPECT_FALSE(plan.escalated);
}

}  // namespace
}  // namespace mpm
