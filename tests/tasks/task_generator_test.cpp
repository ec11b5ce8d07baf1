#include "mpm/tasks/task_generator.h"

#include <gtest/gtest.h>

#include <random>

#include "brute_force.h"
#include "toy_arm.h"

namespace mpm {
namespace {

// A toy world where many random tasks have no path: two discs on the first link's circle
// split the base joint's range into two halves that no motion connects.
test::ToyArm walledArm() {
  return test::ToyArm({1.0, 1.0}, {{0.5, 0.0, 0.1}, {-0.5, 0.0, 0.1}, {-0.3, 1.3, 0.3}});
}

TEST(TaskGenerator, SameSeedSameTasks) {
  const Lattice lattice(32, test::toyJointRanges(2));
  for (bool xy : {false, true}) {
    test::ToyArm a = walledArm(), b = walledArm();
    TaskGeneratorOptions options;
    options.kind = xy ? GoalKind::kXy : GoalKind::kCfg;
    options.count = 20;
    options.seed = 42;
    options.solvable = true;
    TaskSet x, y;
    x.scene.joints = y.scene.joints = 2;
    x.tasks = generateTasks(lattice, a, {a.reachFromJoint(), {0, 0}}, options);
    y.tasks = generateTasks(lattice, b, {b.reachFromJoint(), {0, 0}}, options);
    EXPECT_EQ(toJson(x), toJson(y));
    options.seed = 43;
    y.tasks = generateTasks(lattice, b, {b.reachFromJoint(), {0, 0}}, options);
    EXPECT_NE(toJson(x), toJson(y));
  }
}

// A joint whose range leaves zero out (like the Panda's elbow, [-3.07, -0.07]) still gets
// tasks, every start and goal inside the range.
TEST(TaskGenerator, RangesWithoutZeroGetTasks) {
  std::vector<JointRange> ranges = test::toyJointRanges(2);
  ranges[1].lower = -3.0;
  ranges[1].upper = -0.5;
  const Lattice lattice(32, ranges);
  ASSERT_GT(lattice.minIndex(1), -16);
  ASSERT_LT(lattice.maxIndex(1), 0);
  test::ToyArm arm({1.0, 1.0}, {});
  TaskGeneratorOptions options;
  options.count = 10;
  for (bool solvable : {false, true}) {
    options.solvable = solvable;
    const auto tasks = generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, options);
    ASSERT_EQ(tasks.size(), 10u);
    for (const TaskRecord& r : tasks) {
      EXPECT_TRUE(lattice.contains(r.task.start));
      EXPECT_TRUE(lattice.contains(std::get<ConfigurationGoal>(r.task.goal).config));
    }
  }
}

// An arm in contact everywhere (a disc over its base) is an error, not an endless loop.
TEST(TaskGenerator, ArmCollidingEverywhereIsAnError) {
  const Lattice lattice(16, test::toyJointRanges(2));
  test::ToyArm arm({1.0, 1.0}, {{0.0, 0.0, 0.3}});
  TaskGeneratorOptions options;
  options.count = 1;
  EXPECT_THROW(generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, options),
               std::runtime_error);
}

// Solvable xy tasks with a tolerance no lattice configuration meets (1e-9 m on a 16-unit
// lattice) are an error after a bounded number of draws, not an endless loop.
TEST(TaskGenerator, NoSolvableTaskIsAnError) {
  const Lattice lattice(16, test::toyJointRanges(2));
  test::ToyArm arm({1.0, 1.0}, {});
  TaskGeneratorOptions options;
  options.kind = GoalKind::kXy;
  options.solvable = true;
  options.tolerance = 1e-9;
  options.count = 1;
  try {
    generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, options);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("in a row were unsolvable"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("goal tolerance"), std::string::npos) << e.what();
  }
}

// --solvable keeps exactly the tasks an exhaustive brute-force search can solve, with their
// optimal cost.
TEST(TaskGenerator, SolvableKeepsOnlySolvableTasks) {
  const Lattice lattice(32, test::toyJointRanges(2));
  for (bool xy : {false, true}) {
    test::ToyArm arm = walledArm();
    TaskGeneratorOptions options;
    options.kind = xy ? GoalKind::kXy : GoalKind::kCfg;
    options.count = 30;
    options.checks_per_step = 4;
    options.solvable = true;
    const auto tasks = generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, options);
    ASSERT_EQ(tasks.size(), 30u);
    const test::BruteForceWorld w = test::worldOf(lattice, 4, CostModel::unit());
    for (const TaskRecord& r : tasks) {
      std::function<bool(const LatticeConfig&)> is_goal;
      if (const auto* cfg = std::get_if<ConfigurationGoal>(&r.task.goal)) {
        is_goal = [cfg](const LatticeConfig& q) { return q == cfg->config; };
      } else {
        const EndEffectorGoal g = std::get<EndEffectorGoal>(r.task.goal);
        is_goal = [&, g](const LatticeConfig& q) {
          auto rad = lattice.toRadians(q);
          auto e = arm.endEffector(rad.data());
          return std::hypot(e[0] - g.x, e[1] - g.y) <= g.tolerance;
        };
      }
      const auto optimal = test::bruteForceCost(arm, w, r.task.start, is_goal);
      ASSERT_TRUE(optimal.has_value()) << "task " << r.id;
      EXPECT_EQ(*optimal, *r.optimal_cost);
    }
  }
  // Unfiltered tasks do include unsolvable ones in this world (so the filter matters).
  test::ToyArm arm = walledArm();
  TaskGeneratorOptions raw;
  raw.count = 30;
  raw.checks_per_step = 4;
  int unsolvable = 0;
  const test::BruteForceWorld w = test::worldOf(lattice, 4, CostModel::unit());
  for (const TaskRecord& r : generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, raw)) {
    const auto goal = std::get<ConfigurationGoal>(r.task.goal).config;
    unsolvable += !test::bruteForceCost(arm, w, r.task.start,
                                        [&](const LatticeConfig& q) { return q == goal; });
  }
  EXPECT_GT(unsolvable, 0);
}

TEST(TaskGenerator, HardestOfKeepsTheMostExpensive) {
  const Lattice lattice(32, test::toyJointRanges(2));
  test::ToyArm arm = walledArm();
  TaskGeneratorOptions all;
  all.count = 40;
  all.solvable = true;
  const auto pool = generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, all);
  TaskGeneratorOptions hardest = all;
  hardest.count = 5;
  hardest.hardest_of = 40;
  const auto kept = generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, hardest);
  ASSERT_EQ(kept.size(), 5u);
  std::vector<std::uint64_t> expansions;
  for (const auto& r : pool) expansions.push_back(*r.astar_expansions);
  std::sort(expansions.rbegin(), expansions.rend());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(*kept[i].astar_expansions, expansions[i]);
    EXPECT_EQ(kept[i].id, static_cast<int>(i));
  }
  hardest.hardest_of = 3;
  EXPECT_THROW(generateTasks(lattice, arm, {arm.reachFromJoint(), {0, 0}}, hardest),
               std::invalid_argument);
}

}  // namespace
}  // namespace mpm

namespace mpm {
namespace {

// xyz goals are where the end effector is at a free configuration: on a planar toy arm
// z = 0 and the point within the reach; solvable ones are solved; the same seed gives the
// same set. Pose goals need a checker that knows orientations (the toy arm does not).
TEST(TaskGenerator, PositionGoalsAreReachableSitePositions) {
  const Lattice lattice(32, test::toyJointRanges(2));
  test::ToyArm arm = walledArm();
  const ArmReach reach{arm.reachFromJoint(), {0, 0}};
  TaskGeneratorOptions options;
  options.kind = GoalKind::kXyz;
  options.count = 10;
  options.seed = 3;
  options.solvable = true;
  options.tolerance = 0.1;
  const auto tasks = generateTasks(lattice, arm, reach, options);
  ASSERT_EQ(tasks.size(), 10u);
  for (const TaskRecord& r : tasks) {
    const auto& g = std::get<PositionGoal>(r.task.goal);
    EXPECT_EQ(g.z, 0.0);
    EXPECT_LE(std::hypot(g.x, g.y), reach.total() + 1e-12);
    EXPECT_EQ(g.tolerance, 0.1);
    EXPECT_TRUE(r.optimal_cost.has_value());
  }
  TaskSet a, b;
  a.scene.joints = b.scene.joints = 2;
  a.tasks = tasks;
  b.tasks = generateTasks(lattice, arm, reach, options);
  EXPECT_EQ(toJson(a), toJson(b));
  options.kind = GoalKind::kPose;
  options.solvable = false;
  EXPECT_THROW(generateTasks(lattice, arm, reach, options), std::logic_error);
  options.orientation_tolerance = -1.0;
  EXPECT_THROW(generateTasks(lattice, arm, reach, options), std::invalid_argument);
  EXPECT_EQ(parseGoalKind("pose"), GoalKind::kPose);
  EXPECT_THROW(parseGoalKind("joint"), std::invalid_argument);
}

}  // namespace
}  // namespace mpm
