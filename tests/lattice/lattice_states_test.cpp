#include "mpm/lattice/lattice_states.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "brute_force.h"
#include "mpm/lattice/lattice_planner.h"
#include "toy_arm.h"

namespace mpm {
namespace {

using test::randomFree;
using test::ToyArm;

std::vector<JointRange> wrapping(std::size_t joints) {
  return std::vector<JointRange>(joints, JointRange{"", true, 0, 0});
}

// Keys round-trip: one row per configuration, however often it is interned, and the
// previous action in the key's low bits.
TEST(LatticeStates, InternedKeysRoundTrip) {
  const Lattice lattice(256, wrapping(20));
  ASSERT_FALSE(lattice.packs());
  LatticeStates states(lattice, false);
  ASSERT_TRUE(states.interned());
  EXPECT_EQ(states.rowBytes(), 20u);  // 256 values a joint: a byte each
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> value(-128, 127), action(0, lattice.noAction());
  std::vector<LatticeConfig> configs;
  std::set<LatticeConfig> distinct;
  for (int k = 0; k < 5000; ++k) {
    LatticeConfig c(20);
    for (int& v : c) v = value(rng) % 3;  // few values: many repeats
    configs.push_back(c);
    distinct.insert(c);
  }
  std::vector<StateKey> keys;
  for (const LatticeConfig& c : configs) {
    const int a = action(rng);
    const StateKey key = states.key(c, a);
    EXPECT_EQ(states.configuration(key), c);
    EXPECT_EQ(states.previousAction(key), a);
    EXPECT_EQ(states.configurationKey(key), states.key(c, 0));
    keys.push_back(states.configurationKey(key));
  }
  EXPECT_EQ(states.size(), distinct.size());
  for (std::size_t k = 0; k < configs.size(); ++k) {
    EXPECT_EQ(states.key(configs[k], 0), keys[k]);  // no new row
    EXPECT_LT(LatticeStates::rowOf(keys[k]), distinct.size());
  }
  EXPECT_EQ(states.size(), distinct.size());
}

// A joint of more than 256 values takes 2 bytes a joint; the extreme values round-trip.
TEST(LatticeStates, WideRangesTakeTwoBytesAJoint) {
  std::vector<JointRange> joints = wrapping(9);
  joints[3] = JointRange{"", false, -3.0, 3.0};  // at 1024 units: -488 .. 488
  const Lattice lattice(1024, joints);
  LatticeStates states(lattice, false);
  EXPECT_EQ(states.rowBytes(), 18u);
  LatticeConfig low(9), high(9);
  for (std::size_t i = 0; i < 9; ++i) {
    low[i] = lattice.minIndex(i);
    high[i] = lattice.maxIndex(i);
  }
  EXPECT_EQ(states.configuration(states.key(low, 0)), low);
  EXPECT_EQ(states.configuration(states.key(high, 5)), high);
  EXPECT_NE(states.key(low, 0), states.key(high, 0));
}

// Packed (the lattice packs and interning is not asked for): the lattice's own keys.
TEST(LatticeStates, PackedKeysAreTheLatticesKeys) {
  const Lattice lattice(256, wrapping(3));
  LatticeStates states(lattice, false);
  ASSERT_FALSE(states.interned());
  const LatticeConfig c{5, -7, 100};
  EXPECT_EQ(states.key(c, 2), lattice.encode(c, 2));
  EXPECT_EQ(states.configuration(lattice.encode(c, 4)), c);
  EXPECT_EQ(states.size(), 0u);
  EXPECT_EQ(states.bytes(), 0u);
}

//---- interned and packed searches are the same searches ---------------------------------

struct Form {
  int links;
  int units;
};

struct Planner {
  const char* name;
  double weight;
  bool lazy;
  bool anytime;
};

const Planner kPlanners[] = {
    {"astar", 1.0, false, false},
    {"wastar2", 2.0, false, false},
    {"lazy_astar", 1.0, true, false},
    {"arastar", 1.0, false, true},
};

LatticePlan plan(const Lattice& lattice, ToyArm& arm, const LatticeTask& task,
                 const Planner& planner, const CostModel& cost, bool intern, bool escalate) {
  LatticePlannerOptions options;
  options.problem.checks_per_step = 4;
  options.problem.cost = cost;
  options.problem.intern_states = intern;
  options.search.weight = planner.weight;
  options.search.lazy = planner.lazy;
  options.anytime.enabled = planner.anytime;
  if (escalate) {
    // Start over early, with the search from the goal: its path comes back in that
    // problem's keys, which planOnLattice turns into the forward problem's.
    options.problem.prefix_cells = static_cast<std::size_t>(lattice.units());  // joint 1 alone
    options.escalation.after = 20;
    options.escalation.cells = std::size_t{1} << 16;
    options.escalation.turn = 7;
  }
  const ArmReach reach{arm.reachFromJoint(), {0.0, 0.0}};
  return planOnLattice(lattice, arm, reach, task, options);
}

void expectSamePlan(const LatticePlan& packed, const LatticePlan& interned) {
  ASSERT_FALSE(packed.states->interned());
  ASSERT_TRUE(interned.states->interned());
  EXPECT_EQ(packed.search.status, interned.search.status);
  EXPECT_EQ(packed.path, interned.path);
  EXPECT_EQ(packed.search.cost, interned.search.cost);
  EXPECT_EQ(packed.search_cost, interned.search_cost);
  EXPECT_EQ(packed.search.stats.expansions, interned.search.stats.expansions);
  EXPECT_EQ(packed.search.stats.generated, interned.search.stats.generated);
  EXPECT_EQ(packed.search.stats.edge_evaluations, interned.search.stats.edge_evaluations);
  EXPECT_EQ(packed.search.stats.collision_checks, interned.search.stats.collision_checks);
  EXPECT_EQ(packed.backward, interned.backward);
  ASSERT_EQ(packed.solutions.size(), interned.solutions.size());
  for (std::size_t k = 0; k < packed.solutions.size(); ++k) {
    EXPECT_EQ(packed.solutions[k].cost, interned.solutions[k].cost);
    EXPECT_EQ(packed.solutions[k].expansions, interned.solutions[k].expansions);
  }
  // The keys decode to the plan's path through the plan's table.
  ASSERT_EQ(interned.search.path.size(), interned.path.size());
  for (std::size_t k = 0; k < interned.path.size(); ++k) {
    EXPECT_EQ(interned.states->configuration(interned.search.path[k]), interned.path[k]);
  }
}

class InternedEqualsPacked : public ::testing::TestWithParam<Form> {};

// Random toy worlds (six discs), cfg and xy goals, unit and smooth costs (the keys keep
// the previous move): A*, WA*, Lazy A* and ARA* expand the same states in the same order
// either way, at the same costs, on the same paths.
TEST_P(InternedEqualsPacked, SameSearches) {
  const Form form = GetParam();
  const Lattice lattice(form.units, test::toyJointRanges(form.links));
  ASSERT_TRUE(lattice.packs());
  std::mt19937 rng(17 + form.links);
  int solved = 0;
  for (int trial = 0; trial < 4; ++trial) {
    ToyArm arm(std::vector<double>(form.links, 2.0 / form.links),
               ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4));
    LatticeTask task;
    task.start = randomFree(rng, lattice, arm);
    if (trial % 2 == 0) {
      task.goal = ConfigurationGoal{randomFree(rng, lattice, arm)};
    } else {
      task.goal = EndEffectorGoal{1.2, -0.9, 0.2};
    }
    for (const CostModel& cost : {CostModel::unit(), CostModel::smooth(0.5)}) {
      for (const Planner& planner : kPlanners) {
        for (bool escalate : {false, true}) {
          if (escalate && trial % 2 == 1) continue;
          SCOPED_TRACE(std::string(planner.name) + " trial " + std::to_string(trial) + " " +
                       cost.name() + (escalate ? " escalating" : ""));
          const LatticePlan packed = plan(lattice, arm, task, planner, cost, false, escalate);
          const LatticePlan interned = plan(lattice, arm, task, planner, cost, true, escalate);
          expectSamePlan(packed, interned);
          solved += packed.search.status == SearchStatus::kSolved;
        }
      }
    }
  }
  EXPECT_GT(solved, 0);  // the comparison covers paths, not only failures
}

INSTANTIATE_TEST_SUITE_P(Lattices, InternedEqualsPacked,
                         ::testing::Values(Form{2, 64}, Form{3, 32}, Form{4, 12}, Form{5, 8},
                                           Form{6, 6}),
                         [](const auto& param_info) {
                           return std::to_string(param_info.param.links) + "_links_" +
                                  std::to_string(param_info.param.units) + "_units";
                         });

// The search from the goal answers some of the escalating runs above: make sure one does,
// so that the backward keys' translation is exercised (A*'s, and ARA*'s proof run).
TEST(InternedEqualsPacked, BackwardAnswerIsTranslated) {
  const Lattice lattice(16, test::toyJointRanges(4));
  std::mt19937 rng(5);
  bool backward = false;
  for (int trial = 0; trial < 30 && !backward; ++trial) {
    ToyArm arm(std::vector<double>(4, 0.5), ToyArm::randomDiscs(rng, 6, 2.2, 0.1, 0.4));
    LatticeTask task;
    task.start = randomFree(rng, lattice, arm);
    task.goal = ConfigurationGoal{randomFree(rng, lattice, arm)};
    for (const Planner& planner : {kPlanners[0], kPlanners[3]}) {  // A*, ARA*
      SCOPED_TRACE(planner.name);
      const LatticePlan packed = plan(lattice, arm, task, planner, CostModel::unit(), false, true);
      const LatticePlan interned = plan(lattice, arm, task, planner, CostModel::unit(), true, true);
      expectSamePlan(packed, interned);
      backward |= interned.backward && interned.search.status == SearchStatus::kSolved;
    }
  }
  EXPECT_TRUE(backward);
}

//---- many joints -----------------------------------------------------------------------

// An arm of `dof` joints whose configurations collide iff the first joint's |value| lies in
// [wall_low, wall_high] (radians): two walls in configuration space, cheap to check at any
// joint count (the toy arm's self-collision test is quadratic in its links). No wall
// (low > high): an empty map.
class WallArm : public ArmChecker {
 public:
  WallArm(std::size_t dof, double wall_low, double wall_high)
      : dof_(dof), low_(wall_low), high_(wall_high) {}
  std::size_t dof() const override { return dof_; }
  bool isColliding(const double* q) override {
    ++collision_checks_;
    return std::abs(q[0]) >= low_ && std::abs(q[0]) <= high_;
  }
  std::array<double, 3> endEffector(const double* /*q*/) override { return {0.0, 0.0, 0.0}; }

 private:
  std::size_t dof_;
  double low_, high_;
};

// On an empty map every lattice path is free: A* finds the L1 distance, the known optimum.
class ManyJoints : public ::testing::TestWithParam<int> {};

TEST_P(ManyJoints, EmptyMapFindsTheL1Distance) {
  const int joints = GetParam();
  const Lattice lattice(256, wrapping(static_cast<std::size_t>(joints)));
  ASSERT_FALSE(lattice.packs());
  WallArm arm(static_cast<std::size_t>(joints), 1.0, 0.0);
  LatticeTask task;
  task.start.assign(joints, 0);
  LatticeConfig goal(joints);
  for (int i = 0; i < joints; ++i) goal[i] = (i % 2 ? -1 : 1) * (1 + i % 4);  // +1, -2, +3, -4
  task.start[joints - 1] = 127;  // the last joint wraps: 1 away
  goal[joints - 1] = -128;
  task.goal = ConfigurationGoal{goal};
  for (const Planner& planner : kPlanners) {
    SCOPED_TRACE(planner.name);
    LatticePlannerOptions options;
    options.search.weight = planner.weight;
    options.search.lazy = planner.lazy;
    options.anytime.enabled = planner.anytime;
    const LatticePlan plan = planOnLattice(lattice, arm, {}, task, options);
    ASSERT_EQ(plan.search.status, SearchStatus::kSolved) << plan.message;
    const int l1 = lattice.distance(task.start, goal);
    EXPECT_EQ(plan.search.cost, static_cast<double>(l1));
    ASSERT_EQ(plan.path.size(), static_cast<std::size_t>(l1) + 1);
    EXPECT_EQ(plan.path.front(), task.start);
    EXPECT_EQ(plan.path.back(), goal);
    for (std::size_t k = 1; k < plan.path.size(); ++k) {
      EXPECT_EQ(lattice.distance(plan.path[k - 1], plan.path[k]), 1) << k;
    }
    EXPECT_TRUE(plan.states->interned());
  }
}

INSTANTIATE_TEST_SUITE_P(Chains, ManyJoints, ::testing::Values(10, 20, 32),
                         [](const auto& param_info) {
                           return std::to_string(param_info.param) + "_joints";
                         });

// A memory limit stops an interned search, before it passes the limit, and the problem's
// tables count against it.
TEST(ManyJoints, MemoryLimitStopsTheSearch) {
  const Lattice lattice(256, wrapping(20));
  // The walls block the first joint's ways round to the goal both ways: no path, and A*
  // floods the other joints' lattice, without end.
  WallArm arm(20, 0.5, 1.0);
  LatticeTask task;
  task.start.assign(20, 0);
  LatticeConfig goal(20, 0);
  goal[0] = 127;
  task.goal = ConfigurationGoal{goal};
  LatticePlannerOptions options;
  options.search.max_memory_bytes = std::uint64_t{24} << 20;
  options.escalation.after = 0;
  const LatticePlan plan = planOnLattice(lattice, arm, {}, task, options);
  ASSERT_EQ(plan.search.status, SearchStatus::kMemoryLimit) << plan.message;
  EXPECT_LE(plan.search.stats.memory_bytes, options.search.max_memory_bytes);
  EXPECT_GT(plan.search.stats.memory_bytes, options.search.max_memory_bytes / 4);
}

}  // namespace
}  // namespace mpm
