// Starting a cfg search over with a wider prefix heuristic (PrefixEscalation): the optimum
// of a brute-force Dijkstra still, the second run exactly the search that the wider
// heuristic alone makes (or, searching both ways, the answer of exactly that search forward
// or backward), the statistics the sum of all runs, and the limits those of the whole.

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <optional>
#include <random>

#include "brute_force.h"
#include "mpm/lattice/lattice_planner.h"
#include "same_search.h"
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
  // Turns short enough that both ways get several on these small searches.
  options.escalation.turn = 5;
  options.escalation.fair_share = 2;
  return options;
}

LatticePlannerOptions forwardOnly() {
  LatticePlannerOptions options = twoThenThree();
  options.escalation.both_directions = false;
  return options;
}

struct World {
  Lattice lattice{kUnits, test::toyJointRanges(4)};
  ToyArm arm;
  ArmReach reach;
  explicit World(std::mt19937& rng)
      : arm({0.55, 0.5, 0.5, 0.45}, ToyArm::randomDiscs(rng, 6, 2.0, 0.15, 0.35)),
        reach{arm.reachFromJoint(), {0, 0}} {}
  /// A cfg task between two free configurations (maybe with no path between them).
  LatticeTask randomTask(std::mt19937& rng) {
    LatticeConfig start = randomFree(rng, lattice, arm);
    return {std::move(start), ConfigurationGoal{randomFree(rng, lattice, arm)}};
  }
};

/// Calls check(world, task, trial) on `trials` random worlds, a random task in each.
template <class Check>
void forRandomTasks(unsigned seed, int trials, Check check) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    World world(rng);
    const LatticeTask task = world.randomTask(rng);
    check(world, task, trial);
  }
}

TEST(PrefixEscalation, KeepsTheOptimumOfABruteForceDijkstra) {
  int escalated = 0, solved = 0;
  forRandomTasks(5, 10, [&](World& world, const LatticeTask& task, int trial) {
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
        return;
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
  });
  EXPECT_GT(escalated, 4) << "the tasks were too easy to start over: a useless test";
  EXPECT_GT(solved, 4);
}

TEST(PrefixEscalation, TheSecondRunIsTheWiderSearchAndTheCountsAddUp) {
  int compared = 0;
  forRandomTasks(5, 20, [&](World& world, const LatticeTask& task, int /*trial*/) {
    const LatticePlan both =
        planOnLattice(world.lattice, world.arm, world.reach, task, forwardOnly());
    if (!both.escalated) return;
    ++compared;
    EXPECT_FALSE(both.backward);
    LatticePlannerOptions first = forwardOnly();
    first.escalation.after = 0;
    first.search.max_expansions = kAfter;
    const LatticePlan a = planOnLattice(world.lattice, world.arm, world.reach, task, first);
    LatticePlannerOptions wide = forwardOnly();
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
  });
  EXPECT_GT(compared, 3);
}

TEST(PrefixEscalation, BothWaysAnswerAsTheSearchOfTheWayThatEndedFirst) {
  std::mt19937 rng(5);
  int forward = 0, backward = 0;
  for (int trial = 0; trial < 40; ++trial) {
    World world(rng);
    const LatticeConfig start = randomFree(rng, world.lattice, world.arm);
    const LatticeConfig goal = randomFree(rng, world.lattice, world.arm);
    const LatticePlan plan = planOnLattice(world.lattice, world.arm, world.reach,
                                           {start, ConfigurationGoal{goal}}, twoThenThree());
    if (!plan.escalated || plan.search.status != SearchStatus::kSolved) continue;
    // Each way alone, with the wide prefix from the start: what the two turns resumed.
    LatticePlannerOptions wide = forwardOnly();
    wide.problem.prefix_cells = kThreeJoints;
    const LatticePlan there = planOnLattice(world.lattice, world.arm, world.reach,
                                            {start, ConfigurationGoal{goal}}, wide);
    const LatticePlan back = planOnLattice(world.lattice, world.arm, world.reach,
                                           {goal, ConfigurationGoal{start}}, wide);
    ASSERT_EQ(there.search.status, SearchStatus::kSolved);
    ASSERT_EQ(back.search.status, SearchStatus::kSolved);
    EXPECT_EQ(there.search.cost, back.search.cost) << "the same optimum both ways";
    EXPECT_EQ(plan.search.cost, there.search.cost);
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.front(), start);
    EXPECT_EQ(plan.path.back(), goal);
    // The counts cover the first run and both ways' turns, the winner's whole search.
    const LatticePlan& own = plan.backward ? back : there;
    EXPECT_GE(plan.search.stats.expansions, kAfter + own.search.stats.expansions);
    if (plan.backward) {
      ++backward;
      std::vector<LatticeConfig> reversed(back.path.rbegin(), back.path.rend());
      EXPECT_EQ(plan.path, reversed) << "trial " << trial;
    } else {
      ++forward;
      EXPECT_EQ(plan.path, there.path) << "trial " << trial;
    }
  }
  EXPECT_GT(forward, 0);
  EXPECT_GT(backward, 0) << "no task solved backward: the test does not reach that way";
}

TEST(PrefixEscalation, BothWaysOnlyWhereTheProblemIsReversible) {
  int escalated = 0;
  forRandomTasks(5, 20, [&](World& world, const LatticeTask& task, int /*trial*/) {
    // Turn costs depend on the way a path is walked: forward only, the same search as
    // without the option.
    LatticePlannerOptions smooth = twoThenThree();
    smooth.problem.cost = CostModel::smooth(1.0);
    LatticePlannerOptions smooth_forward = smooth;
    smooth_forward.escalation.both_directions = false;
    const LatticePlan a = planOnLattice(world.lattice, world.arm, world.reach, task, smooth);
    const LatticePlan b =
        planOnLattice(world.lattice, world.arm, world.reach, task, smooth_forward);
    escalated += a.escalated;
    EXPECT_FALSE(a.backward);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.search.stats.expansions, b.search.stats.expansions);
  });
  EXPECT_GT(escalated, 3);
}

// ARA* under the escalation: a task its iterations end within the first run's expansions
// is ARA*'s alone; a harder one goes on as A*'s second run, which is then the very search A*
// makes after its own first run (same expansions in all, if the iterations had a path; else
// a Weighted A* finds one first), and its optimum, proven, is the last solution. Every
// solution before it lies within its weight of the optimum, none dearer than the one before.
TEST(PrefixEscalation, AnytimeHandsAHardTaskToTheSecondRunOfAStar) {
  int alone = 0, handed_with_a_path = 0, handed_without = 0;
  forRandomTasks(5, 200, [&](World& world, const LatticeTask& task, int trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    LatticePlannerOptions options = twoThenThree();
    options.anytime.enabled = true;
    options.anytime.initial_weight = 2.0;
    options.anytime.weight_step = 1.0;
    std::vector<AnytimeSolution> seen;
    LatticePlanHooks hooks;
    hooks.on_solution = [&](const AnytimeSolution& s, const std::vector<LatticeConfig>& path) {
      seen.push_back(s);
      EXPECT_EQ(path.front(), task.start);
      EXPECT_EQ(path.back(), std::get<ConfigurationGoal>(task.goal).config);
    };
    const LatticePlan plan =
        planOnLattice(world.lattice, world.arm, world.reach, task, options, hooks);
    const LatticePlan astar =
        planOnLattice(world.lattice, world.arm, world.reach, task, twoThenThree());
    if (astar.search.status != SearchStatus::kSolved) {
      EXPECT_EQ(plan.search.status, astar.search.status);
      EXPECT_TRUE(seen.empty());
      return;
    }
    ASSERT_EQ(plan.search.status, SearchStatus::kSolved);
    EXPECT_TRUE(plan.proven_optimal);
    EXPECT_DOUBLE_EQ(plan.search.cost, astar.search.cost);
    ASSERT_EQ(seen.size(), plan.solutions.size());
    ASSERT_FALSE(seen.empty());
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_LE(seen[i].cost, seen[i].weight * astar.search.cost + 1e-9);
      if (i > 0) {
        EXPECT_LE(seen[i].cost, seen[i - 1].cost);
      }
      EXPECT_EQ(seen[i].proven_optimal, i + 1 == seen.size());
    }
    if (!plan.escalated) {
      ++alone;
      return;
    }
    // A* may end within the first run where ARA*'s iterations take longer: nothing to compare.
    if (!astar.escalated) return;
    if (seen.front().expansions <= kAfter) {
      ++handed_with_a_path;
      EXPECT_EQ(plan.search.stats.expansions, astar.search.stats.expansions);
    } else {
      ++handed_without;
      EXPECT_EQ(seen.front().weight, options.anytime.initial_weight);
      EXPECT_GT(plan.search.stats.expansions, kAfter);
    }
    EXPECT_EQ(plan.weight, 1.0) << "the second run is A*";
    // A* answered with a path cheaper than the last one kept (else that one stays).
    if (seen.size() == 1 || seen[seen.size() - 2].cost > astar.search.cost) {
      EXPECT_EQ(plan.path, astar.path);
      EXPECT_EQ(plan.backward, astar.backward);
    }
  });
  EXPECT_GT(handed_with_a_path, 3) << "no task was hard enough to go on as A*: a useless test";
  EXPECT_GT(handed_without, 3) << "no task went on as WA* first: that way untested";
  EXPECT_GT(alone, 0);
}

TEST(PrefixEscalation, BothWaysRejectsAZeroTurn) {
  // Checked before the first run, whatever the task.
  std::mt19937 rng(5);
  World world(rng);
  const LatticeTask task = world.randomTask(rng);
  LatticePlannerOptions options = twoThenThree();
  options.escalation.turn = 0;
  EXPECT_THROW(planOnLattice(world.lattice, world.arm, world.reach, task, options),
               std::invalid_argument);
  options.escalation.turn = 5;
  options.escalation.fair_share = 0;
  EXPECT_THROW(planOnLattice(world.lattice, world.arm, world.reach, task, options),
               std::invalid_argument);
}

TEST(PrefixEscalation, LimitsHoldForBothRunsTogether) {
  forRandomTasks(11, 10, [&](World& world, const LatticeTask& task, int /*trial*/) {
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
  });
}

// The stop and the deadline reach into the heuristic: the wider prefix distance's first
// query, which no expansion interrupts, is stopped by its own polls of the caller's stop,
// and the search ends with kTimeout at once. The table is left exact: the same problem,
// searched again without a stop, makes the very search of a fresh one.
struct Stoppable {
  static constexpr int kUnits = 24;  // 3 joints: 24 x 25 x 25 cells, first queries of 100s
  Lattice lattice{kUnits, test::toyJointRanges(4)};
  ToyArm arm;
  double step;
  explicit Stoppable(std::mt19937& rng)
      : arm({0.55, 0.5, 0.5, 0.45}, ToyArm::randomDiscs(rng, 6, 2.0, 0.15, 0.35)),
        step(maxEndEffectorStep(arm.reachFromJoint(), lattice.delta())) {}
  LatticeProblemOptions problemOptions(std::size_t cells) const {
    LatticeProblemOptions options;
    options.checks_per_step = 4;
    options.prefix_cells = cells;
    return options;
  }
  static PrefixEscalation escalation() {
    PrefixEscalation e;
    e.after = kAfter;
    e.cells = std::size_t{kUnits} * 25 * 25;
    e.turn = 5;
    e.fair_share = 2;
    return e;
  }
  /// Polls of a stop that the wider prefix distance's first query from `from` makes.
  unsigned firstQueryPolls(const LatticeConfig& goal, const LatticeConfig& from) {
    PrefixDistance wide(lattice, arm, goal, 3);
    unsigned polls = 0;
    wide.distance(from.data(), [&polls] { return ++polls, false; });
    return polls;
  }
};

TEST(PrefixEscalation, TheStopEndsTheWiderPrefixDistancesFirstQuery) {
  std::mt19937 rng(7);
  int stopped = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Stoppable world(rng);
    const LatticeConfig start = randomFree(rng, world.lattice, world.arm);
    const LatticeConfig goal = randomFree(rng, world.lattice, world.arm);
    const std::size_t two = std::size_t{Stoppable::kUnits} * 25;
    LatticeProblem p(world.lattice, world.arm, ConfigurationGoal{goal}, world.problemOptions(two),
                     world.step);
    PrefixEscalation escalation = Stoppable::escalation();
    escalation.both_directions = false;
    EscalationOutcome outcome;
    SearchOptions options;
    const SearchResult whole =
        searchWithEscalation({p, p, p.startKey(start)}, options, escalation, &outcome);
    if (!outcome.escalated || world.firstQueryPolls(goal, start) < 2) continue;
    ++stopped;

    // A stop polled everywhere that never fires changes nothing.
    LatticeProblem polled(world.lattice, world.arm, ConfigurationGoal{goal},
                          world.problemOptions(two), world.step);
    std::uint64_t calls = 0;
    options.stop = [&calls] { return ++calls, false; };
    test::expectSameSearch(
        searchWithEscalation({polled, polled, polled.startKey(start)}, options, escalation), whole);
    EXPECT_GT(calls, whole.stats.expansions) << "the heuristic polled the stop too";

    // Fires once the wider distance exists: only its own polls can see that before the
    // second run's first expansion.
    LatticeProblem q(world.lattice, world.arm, ConfigurationGoal{goal}, world.problemOptions(two),
                     world.step);
    options.stop = [&q] { return q.prefixDistance()->joints() == 3; };
    const SearchResult r =
        searchWithEscalation({q, q, q.startKey(start)}, options, escalation, &outcome);
    EXPECT_TRUE(outcome.escalated);
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << "trial " << trial;
    EXPECT_EQ(r.stats.expansions, kAfter) << "stopped in the second run's start heuristic";
    EXPECT_FALSE(q.prefixDistance()->known(start.data())) << "stopped before it knew";
    EXPECT_FALSE(q.stop()) << "the stop is lent for the call only";

    // The same problem, now with the wider table half-built, searched without a stop.
    LatticeProblem wide(world.lattice, world.arm, ConfigurationGoal{goal},
                        world.problemOptions(escalation.cells), world.step);
    test::expectSameSearch(bestFirstSearch(q, q.startKey(start), SearchOptions{}),
                           bestFirstSearch(wide, wide.startKey(start), SearchOptions{}));
  }
  RecordProperty("stopped", stopped);
  EXPECT_GT(stopped, 5) << "too few tasks whose first wide query polls: a useless test";
}

TEST(PrefixEscalation, TheStopEndsTheBackwardPrefixDistancesFirstQuery) {
  std::mt19937 rng(7);
  int stopped = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Stoppable world(rng);
    const LatticeConfig start = randomFree(rng, world.lattice, world.arm);
    const LatticeConfig goal = randomFree(rng, world.lattice, world.arm);
    const std::size_t two = std::size_t{Stoppable::kUnits} * 25;
    if (world.firstQueryPolls(start, goal) < 2) continue;
    LatticeProblem p(world.lattice, world.arm, ConfigurationGoal{goal}, world.problemOptions(two),
                     world.step);
    std::optional<LatticeProblem> back;
    const BackwardFactory backward = [&] {
      back.emplace(world.lattice, world.arm, ConfigurationGoal{start}, world.problemOptions(two),
                   world.step);
      return SearchDirection{*back, *back, back->startKey(goal)};
    };
    // Fires once the backward search's wider distance has checked cells of its own: in its
    // first query, the backward search's start heuristic.
    SearchOptions options;
    options.stop = [&back] {
      return back && back->prefixDistance()->joints() == 3 &&
             back->prefixDistance()->prefixChecks() > 0;
    };
    EscalationOutcome outcome;
    const SearchResult r = searchWithEscalation({p, p, p.startKey(start)}, options,
                                                Stoppable::escalation(), &outcome, {}, backward);
    if (!outcome.escalated || r.status == SearchStatus::kSolved) continue;
    ++stopped;
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << "trial " << trial;
    EXPECT_FALSE(outcome.backward);
    ASSERT_TRUE(back.has_value());
    EXPECT_FALSE(back->stop()) << "the stop is lent for the call only";
    EXPECT_FALSE(back->prefixDistance()->known(goal.data())) << "stopped before it knew";
  }
  RecordProperty("stopped", stopped);
  EXPECT_GT(stopped, 5) << "too few tasks stopped in the backward query: a useless test";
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
