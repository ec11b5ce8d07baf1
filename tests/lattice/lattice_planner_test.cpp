#include "mpm/lattice/lattice_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "brute_force.h"
#include "same_search.h"
#include "toy_arm.h"

namespace mpm {
namespace {

using test::BruteForceWorld;
using test::randomFree;
using test::ToyArm;
using test::verifiedCost;
using test::worldOf;

struct Case {
  int links;
  int units;
  bool xy;
  double smoothness;  // < 0: unit cost
  int trials;
  int checks = 4;  // per step; at 1 a move is free iff its end is (isEdgeValid's shortcut)
};

class MatchesBruteForce : public ::testing::TestWithParam<Case> {};

// One random task of a case on a toy world: the arm among six random discs, a free start,
// a goal (a free configuration, or a point within reach for xy), and the brute force's
// optimum (nullopt: no path). Made in place: is_goal refers to the arm.
struct ToyTask {
  ToyTask(std::mt19937& rng, const Lattice& lattice, const Case& c, const CostModel& cost)
      : arm(std::vector<double>(c.links, 2.0 / c.links),
            ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4)),
        reach{arm.reachFromJoint(), {0.0, 0.0}},
        w(worldOf(lattice, c.checks, cost)) {
    task.start = randomFree(rng, lattice, arm);
    if (c.xy) {
      // Within reach, so that "no path" is the only failure the brute force can confirm.
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const double rad = 1.95 * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
      EndEffectorGoal g{rad * std::cos(phi), rad * std::sin(phi), 0.1};
      task.goal = g;
      is_goal = [this, &lattice, g](const LatticeConfig& q) {
        auto r = lattice.toRadians(q);
        auto e = arm.endEffector(r.data());
        return std::hypot(e[0] - g.x, e[1] - g.y) <= g.tolerance;
      };
    } else {
      const LatticeConfig goal = randomFree(rng, lattice, arm);
      task.goal = ConfigurationGoal{goal};
      is_goal = [goal](const LatticeConfig& q) { return q == goal; };
    }
    optimal = test::bruteForceCost(arm, w, task.start, is_goal);
  }
  ToyTask(const ToyTask&) = delete;
  ToyTask& operator=(const ToyTask&) = delete;

  ToyArm arm;
  ArmReach reach;
  LatticeTask task;
  std::function<bool(const LatticeConfig&)> is_goal;
  BruteForceWorld w;
  std::optional<double> optimal;
};

// A* and Lazy A* find the optimal cost of an independent Dijkstra, WA* stays within w of
// it, and "no path" comes exactly when Dijkstra finds none.
TEST_P(MatchesBruteForce, OnRandomToyWorlds) {
  const Case c = GetParam();
  std::mt19937 rng(1000 * c.links + c.units + (c.xy ? 7 : 0) +
                   (c.checks == 4 ? 0 : 100 * c.checks));
  const CostModel cost = c.smoothness < 0 ? CostModel::unit() : CostModel::smooth(c.smoothness);
  const Lattice lattice(c.units, test::toyJointRanges(c.links));
  int solved = 0, unsolved = 0;
  for (int trial = 0; trial < c.trials; ++trial) {
    ToyTask t(rng, lattice, c, cost);
    auto& [arm, reach, task, is_goal, w, optimal] = t;

    for (double weight : {1.0, 1.5, 3.0}) {
      for (bool lazy : {false, true}) {
        LatticePlannerOptions options;
        options.problem.checks_per_step = c.checks;
        options.problem.cost = cost;
        options.search.weight = weight;
        options.search.lazy = lazy;
        const LatticePlan plan = planOnLattice(lattice, arm, reach, task, options);
        SCOPED_TRACE("trial " + std::to_string(trial) + " w " + std::to_string(weight) +
                     (lazy ? " lazy" : " eager"));
        if (!optimal) {
          EXPECT_EQ(plan.search.status, SearchStatus::kNoPath);
          continue;
        }
        ASSERT_EQ(plan.search.status, SearchStatus::kSolved);
        const double verified = verifiedCost(plan, arm, w, is_goal);
        EXPECT_NEAR(verified, plan.search.cost, 1e-9);
        if (weight == 1.0) {
          EXPECT_NEAR(plan.search.cost, *optimal, 1e-9);
        } else {
          EXPECT_LE(plan.search.cost, weight * *optimal + 1e-9);
        }
      }
    }
    (optimal ? solved : unsolved)++;
  }
  // The worlds must exercise both outcomes' code paths at least somewhat.
  EXPECT_GT(solved, 0);
}

// ARA*, eager and lazy: every iteration's path a chain of free moves to a goal at its
// reported cost, within its weight of the brute force's optimum, no dearer than the one
// before; the last the optimum, proven; the hook sees every solution, in order.
TEST_P(MatchesBruteForce, AnytimeOnRandomToyWorlds) {
  const Case c = GetParam();
  std::mt19937 rng(1000 * c.links + c.units + (c.xy ? 7 : 0) +
                   (c.checks == 4 ? 0 : 100 * c.checks));
  const CostModel cost = c.smoothness < 0 ? CostModel::unit() : CostModel::smooth(c.smoothness);
  const Lattice lattice(c.units, test::toyJointRanges(c.links));
  for (int trial = 0; trial < c.trials; ++trial) {
    ToyTask t(rng, lattice, c, cost);
    auto& [arm, reach, task, is_goal, w, optimal] = t;

    for (bool lazy : {false, true}) {
      SCOPED_TRACE("trial " + std::to_string(trial) + (lazy ? " lazy" : " eager"));
      LatticePlannerOptions options;
      options.problem.checks_per_step = c.checks;
      options.problem.cost = cost;
      options.search.lazy = lazy;
      options.anytime.enabled = true;
      options.anytime.initial_weight = 4.0;
      options.anytime.weight_step = 1.0;
      std::vector<std::pair<AnytimeSolution, std::vector<LatticeConfig>>> seen;
      LatticePlanHooks hooks;
      hooks.on_solution = [&](const AnytimeSolution& s, const std::vector<LatticeConfig>& path) {
        seen.emplace_back(s, path);
      };
      const LatticePlan plan = planOnLattice(lattice, arm, reach, task, options, hooks);
      if (!optimal) {
        EXPECT_EQ(plan.search.status, SearchStatus::kNoPath);
        EXPECT_TRUE(seen.empty());
        continue;
      }
      ASSERT_EQ(plan.search.status, SearchStatus::kSolved);
      ASSERT_EQ(seen.size(), plan.solutions.size());
      ASSERT_FALSE(seen.empty());
      double last = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < seen.size(); ++i) {
        const auto& [s, path] = seen[i];
        SCOPED_TRACE("solution " + std::to_string(i) + " at w " + std::to_string(s.weight));
        EXPECT_EQ(s.cost, plan.solutions[i].cost);
        EXPECT_EQ(s.weight, plan.solutions[i].weight);
        EXPECT_EQ(s.path, plan.solutions[i].path);
        LatticePlan one;
        one.path = path;
        EXPECT_NEAR(verifiedCost(one, arm, w, is_goal), s.cost, 1e-9);
        EXPECT_LE(s.cost, s.weight * *optimal + 1e-9);
        EXPECT_LE(s.cost, last);
        last = s.cost;
      }
      EXPECT_NEAR(plan.search.cost, *optimal, 1e-9);
      EXPECT_TRUE(plan.proven_optimal);
      EXPECT_EQ(plan.path, seen.back().second);
      EXPECT_FALSE(plan.shortcut);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Lattice, MatchesBruteForce,
                         ::testing::Values(Case{2, 64, false, -1, 12}, Case{2, 64, false, 0.5, 8},
                                           Case{2, 64, true, -1, 12}, Case{2, 32, true, 1.0, 8},
                                           Case{3, 16, false, -1, 6}, Case{3, 16, true, 0.5, 4},
                                           Case{2, 64, false, -1, 12, 1},
                                           Case{2, 32, true, 1.0, 8, 1},
                                           Case{3, 16, false, -1, 6, 1}));

/// The lattice problem with its state indices hidden: the search then keys its own table.
class KeyedOnly : public SearchProblem {
 public:
  explicit KeyedOnly(LatticeProblem& inner) : inner_(inner) {}
  void successors(StateKey state, std::vector<Successor>& out) override {
    inner_.successors(state, out);
    for (Successor& s : out) s.index = kNoStateIndex;
  }
  bool isEdgeValid(StateKey from, StateKey to) override { return inner_.isEdgeValid(from, to); }
  bool isGoal(StateKey state) override { return inner_.isGoal(state); }
  double heuristic(StateKey state) override { return inner_.heuristic(state); }
  std::uint64_t keyBound() const override { return inner_.keyBound(); }

 private:
  LatticeProblem& inner_;
};

// The search keeps its nodes by the collision cache's indices (SearchProblem::indexesStates)
// and searches exactly as with its own table of keys: the same path, expansions, pushes and
// edge checks, eager and lazy, weighted or not, at one and at several checks per step, also
// with a cost model whose states carry their action (no indices then).
TEST(LatticeProblem, SearchesAlikeByIndexAndByKey) {
  std::mt19937 rng(21);
  const Lattice lattice(16, test::toyJointRanges(3));
  int solved = 0;
  for (int trial = 0; trial < 6; ++trial) {
    ToyArm arm({0.7, 0.7, 0.6}, ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4));
    const LatticeConfig start = randomFree(rng, lattice, arm);
    const LatticeConfig goal = randomFree(rng, lattice, arm);
    for (int checks : {1, 4}) {
      for (bool smooth : {false, true}) {
        for (double weight : {1.0, 2.5}) {
          for (bool lazy : {false, true}) {
            LatticeProblemOptions po;
            po.checks_per_step = checks;
            po.cost = smooth ? CostModel::smooth(0.5) : CostModel::unit();
            const double step = maxEndEffectorStep(arm.reachFromJoint(), lattice.delta());
            LatticeProblem indexed(lattice, arm, ConfigurationGoal{goal}, po, step);
            LatticeProblem keyed_inner(lattice, arm, ConfigurationGoal{goal}, po, step);
            KeyedOnly keyed(keyed_inner);
            ASSERT_EQ(indexed.indexesStates(), !smooth);
            SearchOptions so;
            so.weight = weight;
            so.lazy = lazy;
            const SearchResult a = bestFirstSearch(indexed, indexed.startKey(start), so);
            const SearchResult b = bestFirstSearch(keyed, keyed_inner.startKey(start), so);
            SCOPED_TRACE("trial " + std::to_string(trial) + " checks " + std::to_string(checks) +
                         (smooth ? " smooth" : " unit") + " w " + std::to_string(weight) +
                         (lazy ? " lazy" : " eager"));
            test::expectSameSearch(a, b);
            solved += a.status == SearchStatus::kSolved;
          }
        }
      }
    }
  }
  EXPECT_GT(solved, 16);
}

// The heuristics are consistent on every edge of a whole lattice: h(s) <= c(s, s') + h(s').
TEST(LatticeProblem, HeuristicsAreConsistentEverywhere) {
  std::mt19937 rng(5);
  const Lattice lattice(32, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 4, 2.0, 0.1, 0.3));
  for (bool xy : {false, true}) {
    Goal goal = xy ? Goal{EndEffectorGoal{1.2, -0.7, 0.05}} : Goal{ConfigurationGoal{{5, -9}}};
    LatticeProblem problem(lattice, arm, goal, {},
                           maxEndEffectorStep(arm.reachFromJoint(), lattice.delta()));
    std::vector<Successor> succ;
    int edges = 0;
    for (int a = lattice.minIndex(0); a <= lattice.maxIndex(0); ++a) {
      for (int b = lattice.minIndex(1); b <= lattice.maxIndex(1); ++b) {
        const StateKey s = problem.startKey({a, b});
        succ.clear();
        problem.successors(s, succ);
        // On the edges A* can take: collision-free ones (the prefix distance of a cfg goal
        // is infinite where the first link collides, so only these edges matter).
        for (const Successor& t : succ) {
          ++edges;
          if (!problem.isFree({a, b}) || !problem.isEdgeValid(s, t.state)) continue;
          EXPECT_LE(problem.heuristic(s), t.cost + problem.heuristic(t.state) + 1e-12);
        }
        if (problem.isGoal(s)) {
          EXPECT_EQ(problem.heuristic(s), 0.0);
        }
      }
    }
    EXPECT_EQ(edges, 32 * 33 * 4 - 2 * 32);  // joint 2 cannot leave its range at the ends
  }
}

// A packed vertex keeps one bit per action in 30-bit masks: 15 joints keep packed keys
// (their lattice packs at 4 units), 16 are interned although the key would fit.
TEST(LatticeProblem, MoreThanFifteenJointsAreInterned) {
  for (std::size_t joints : {15u, 16u}) {
    const Lattice lattice(4, test::toyJointRanges(static_cast<int>(joints)));
    ASSERT_TRUE(lattice.packs());
    ToyArm arm(std::vector<double>(joints, 0.1), {});
    const LatticeConfig goal(joints, 0);
    LatticeProblem problem(lattice, arm, ConfigurationGoal{goal}, {},
                           maxEndEffectorStep(arm.reachFromJoint(), lattice.delta()));
    EXPECT_EQ(problem.interned(), joints == 16);
    LatticeConfig start(joints, 0);
    start[14] = 1;
    std::vector<Successor> succ;
    problem.successors(problem.startKey(start), succ);
    EXPECT_EQ(succ.size(), 2 * joints);
    for (const Successor& s : succ) {
      EXPECT_EQ(lattice.distance(problem.configuration(s.state), start), 1);
    }
  }
}

// The xy heuristic's step bound really bounds the tip's motion: no unit move anywhere
// moves the tip farther than maxEndEffectorStep.
TEST(LatticeProblem, EndEffectorStepBoundHolds) {
  const Lattice lattice(32, test::toyJointRanges(3));
  ToyArm arm({0.5, 0.8, 0.7}, {});
  const double bound = maxEndEffectorStep(arm.reachFromJoint(), lattice.delta());
  EXPECT_NEAR(bound, 2 * 2.0 * std::sin(M_PI / 32), 1e-12);
  double worst = 0.0;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    LatticeConfig c = randomFree(rng, lattice, arm);
    for (int action = 0; action < lattice.numActions(); ++action) {
      LatticeConfig d = c;
      if (!lattice.applyAction(d.data(), action)) continue;
      auto qa = lattice.toRadians(c), qb = lattice.toRadians(d);
      auto pa = arm.endEffector(qa.data()), pb = arm.endEffector(qb.data());
      worst = std::max(worst, std::hypot(pa[0] - pb[0], pa[1] - pb[1]));
    }
  }
  EXPECT_LE(worst, bound + 1e-12);
  EXPECT_GT(worst, 0.9 * bound);  // and it is nearly tight for the base joint
}

// Counts configurations checked more than once.
class CountingArm : public ToyArm {
 public:
  using ToyArm::ToyArm;
  bool isColliding(const double* q) override {
    std::vector<long> key;
    for (std::size_t i = 0; i < dof(); ++i) key.push_back(std::lround(q[i] * 1e9));
    if (!seen_.insert(key).second) ++repeats;
    return ToyArm::isColliding(q);
  }
  int repeats = 0;

 private:
  std::set<std::vector<long>> seen_;
};

TEST(LatticePlanner, LazyEvaluatesNoMoreEdgesThanEager) {
  std::mt19937 rng(11);
  const Lattice lattice(64, test::toyJointRanges(2));
  for (int trial = 0; trial < 10; ++trial) {
    ToyArm arm({1.0, 1.0}, ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4));
    LatticeTask task{randomFree(rng, lattice, arm),
                     ConfigurationGoal{randomFree(rng, lattice, arm)}};
    LatticePlannerOptions eager, lazy;
    lazy.search.lazy = true;
    const ArmReach reach{arm.reachFromJoint(), {0, 0}};
    const LatticePlan a = planOnLattice(lattice, arm, reach, task, eager);
    const LatticePlan b = planOnLattice(lattice, arm, reach, task, lazy);
    EXPECT_EQ(a.search.status, b.search.status);
    EXPECT_LE(b.search.stats.edge_evaluations, a.search.stats.edge_evaluations);
    EXPECT_LE(b.search.stats.collision_checks, a.search.stats.collision_checks);
    if (a.search.status == SearchStatus::kSolved) {
      EXPECT_NEAR(a.search.cost, b.search.cost, 1e-9);
    }
  }
}

TEST(LatticePlanner, ReportsInvalidStartAndGoal) {
  const Lattice lattice(64, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {{1.5, 0.0, 0.2}});  // the straight arm at q = 0 hits the disc
  const ArmReach reach{arm.reachFromJoint(), {0, 0}};
  LatticePlannerOptions options;
  LatticePlan p = planOnLattice(lattice, arm, reach, {{0, 0}, ConfigurationGoal{{16, 0}}}, options);
  EXPECT_EQ(p.search.status, SearchStatus::kInvalidStart);
  EXPECT_NE(p.message.find("(0, 0)"), std::string::npos) << p.message;
  p = planOnLattice(lattice, arm, reach, {{16, 0}, ConfigurationGoal{{0, 0}}}, options);
  EXPECT_EQ(p.search.status, SearchStatus::kInvalidGoal);
  p = planOnLattice(lattice, arm, reach, {{16, 0}, EndEffectorGoal{3.0, 0.0, 0.05}}, options);
  EXPECT_EQ(p.search.status, SearchStatus::kInvalidGoal);
  EXPECT_NE(p.message.find("reach"), std::string::npos) << p.message;
  // Misuse is an exception: a value off the lattice, the wrong joint count.
  EXPECT_THROW(planOnLattice(lattice, arm, reach, {{16, 40}, ConfigurationGoal{{0, 0}}}, options),
               std::invalid_argument);
  EXPECT_THROW(planOnLattice(lattice, arm, reach, {{16}, ConfigurationGoal{{0, 0}}}, options),
               std::invalid_argument);
  LatticePlannerOptions bad = options;
  bad.problem.checks_per_step = 0;
  EXPECT_THROW(planOnLattice(lattice, arm, reach, {{16, 0}, ConfigurationGoal{{20, 0}}}, bad),
               std::invalid_argument);
  EXPECT_THROW(planOnLattice(lattice, arm, reach,
                             {{16, 0}, EndEffectorGoal{std::nan(""), 0.0, 0.05}}, options),
               std::invalid_argument);
}

TEST(LatticePlanner, LimitsEndTheSearchWithTheirStatus) {
  const Lattice lattice(64, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {{0.0, 1.5, 0.3}, {0.0, -1.5, 0.3}});
  const ArmReach reach{arm.reachFromJoint(), {0, 0}};
  const LatticeTask task{{0, 0}, ConfigurationGoal{{-32, 10}}};
  LatticePlannerOptions options;
  options.search.max_expansions = 10;
  EXPECT_EQ(planOnLattice(lattice, arm, reach, task, options).search.status,
            SearchStatus::kExpansionLimit);
  options = {};
  options.search.stop = [] { return true; };
  EXPECT_EQ(planOnLattice(lattice, arm, reach, task, options).search.status,
            SearchStatus::kTimeout);
  options = {};
  options.search.max_memory_bytes = 1;
  EXPECT_EQ(planOnLattice(lattice, arm, reach, task, options).search.status,
            SearchStatus::kMemoryLimit);
}

TEST(LatticePlanner, NoConfigurationIsCheckedTwice) {
  // Each edge is checked at most once and vertices are shared between the edges that meet
  // there, even when the smooth cost gives each configuration several search states.
  for (bool lazy : {false, true}) {
    const Lattice lattice(32, test::toyJointRanges(2));
    CountingArm arm({1.0, 1.0}, {{0.0, 1.5, 0.3}, {-1.2, -0.5, 0.3}});
    const ArmReach reach{arm.reachFromJoint(), {0, 0}};
    LatticePlannerOptions options;
    options.problem.checks_per_step = 4;
    options.problem.cost = CostModel::smooth(1.0);
    options.search.lazy = lazy;
    const LatticePlan plan =
        planOnLattice(lattice, arm, reach, {{0, 0}, ConfigurationGoal{{-16, 3}}}, options);
    ASSERT_EQ(plan.search.status, SearchStatus::kSolved);
    EXPECT_GT(plan.search.stats.collision_checks, 100u);
    EXPECT_EQ(arm.repeats, 0);
  }
}

// Weighted A*'s paths are shortcut (by default) and no others, through the search's own
// cache: nothing the search checked is checked again.
TEST(LatticePlanner, ShortcutsWeightedAStarPathsOnly) {
  std::mt19937 rng(17);
  const Lattice lattice(64, test::toyJointRanges(2));
  int shortened = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const auto discs = ToyArm::randomDiscs(rng, 10, 2.2, 0.1, 0.4);
    ToyArm probe({1.0, 1.0}, discs);
    const LatticeTask task{randomFree(rng, lattice, probe),
                           ConfigurationGoal{randomFree(rng, lattice, probe)}};
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (const double weight : {1.0, 3.0}) {
      for (const bool shortcut : {false, true}) {
        CountingArm arm({1.0, 1.0}, discs);
        const ArmReach reach{arm.reachFromJoint(), {0, 0}};
        LatticePlannerOptions options;
        options.problem.checks_per_step = 4;
        options.search.weight = weight;
        options.shortcut = shortcut;
        const LatticePlan plan = planOnLattice(lattice, arm, reach, task, options);
        if (plan.search.status != SearchStatus::kSolved) continue;
        EXPECT_EQ(arm.repeats, 0);
        EXPECT_EQ(plan.path.size(), plan.search.path.size());
        for (std::size_t k = 0; k < plan.path.size(); ++k) {
          EXPECT_EQ(plan.path[k], lattice.decode(plan.search.path[k])) << k;
        }
        EXPECT_EQ(plan.search.cost, static_cast<double>(plan.path.size() - 1));
        if (!shortcut || weight == 1.0) {
          EXPECT_FALSE(plan.shortcut.has_value());
          EXPECT_EQ(arm.collisionChecks(), plan.search.stats.collision_checks);
          continue;
        }
        ASSERT_TRUE(plan.shortcut.has_value());
        EXPECT_EQ(plan.search.cost, plan.shortcut->cost_after);
        EXPECT_EQ(arm.collisionChecks(),
                  plan.search.stats.collision_checks + plan.shortcut->collision_checks);
        if (plan.shortcut->cost_after < plan.shortcut->cost_before) ++shortened;
      }
    }
  }
  EXPECT_GT(shortened, 0);
}

// Bad shortcut limits are misuse, refused before anything is searched.
TEST(LatticePlanner, RejectsBadShortcutLimitsBeforeSearching) {
  const Lattice lattice(32, test::toyJointRanges(2));
  ToyArm arm({1.0, 1.0}, {});
  const ArmReach reach{arm.reachFromJoint(), {0, 0}};
  LatticePlannerOptions options;
  options.shortcut_limits.max_window = 1;
  EXPECT_THROW(planOnLattice(lattice, arm, reach, {{0, 0}, ConfigurationGoal{{2, 0}}}, options),
               std::invalid_argument);
  options = {};
  options.shortcut_limits.max_passes = 0;
  options.shortcut = false;  // refused even when it would not run
  EXPECT_THROW(planOnLattice(lattice, arm, reach, {{0, 0}, ConfigurationGoal{{2, 0}}}, options),
               std::invalid_argument);
  EXPECT_EQ(arm.collisionChecks(), 0u);
}

}  // namespace
}  // namespace mpm
