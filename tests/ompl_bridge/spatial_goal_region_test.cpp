// Position and pose goal regions on small spatial arms: the region test is the lattice
// layer's, inverse-kinematics samples are valid, in bounds, in the region and the same
// for the same seed, and RRTConnect, PRM, BIT* and the lattice planner solve the same task
// (the last state's site checked by a fresh mjData, the path replayed free).
#include "mpm/bridge/spatial_goal_region.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cmath>

#include "bridge_test.h"
#include "mpm/bridge/any_space_path_length.h"
#include "mpm/bridge/lattice_planner.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/plan_replay.h"
#include "spatial_arm.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// MuJoCo's site position and rotation matrix at q, from an mjData of its own.
struct RawSite {
  std::array<double, 3> pos;
  std::array<double, 9> mat;
};
RawSite rawSite(const mujoco::Scene& scene, const std::vector<double>& q) {
  mjData* d = mj_makeData(&scene.model());
  for (std::size_t i = 0; i < q.size(); ++i) d->qpos[scene.joints()[i].qpos_address] = q[i];
  mj_kinematics(&scene.model(), d);
  RawSite s;
  for (int k = 0; k < 3; ++k) s.pos[k] = d->site_xpos[3 * scene.siteId() + k];
  for (int k = 0; k < 9; ++k) s.mat[k] = d->site_xmat[9 * scene.siteId() + k];
  mj_deleteData(d);
  return s;
}

double matrixAngle(const std::array<double, 9>& a, const std::array<double, 4>& quat) {
  std::array<double, 9> b{};
  mju_quat2Mat(b.data(), quat.data());
  double trace = 0.0;
  for (int k = 0; k < 9; ++k) trace += a[k] * b[k];
  return std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0));
}

std::string obstacles() {
  return mpm::test::spatialSphere("ball", 0.25, 0.2, 0.35, 0.08) +
         mpm::test::spatialSphere("ball2", -0.2, -0.25, 0.2, 0.1);
}

// A reachable pose: the site at a valid configuration.
PoseGoal poseAt(const mujoco::Scene& scene, const std::vector<double>& q, double tolerance,
                double angle) {
  const RawSite raw = rawSite(scene, q);
  PoseGoal goal;
  goal.x = raw.pos[0];
  goal.y = raw.pos[1];
  goal.z = raw.pos[2];
  goal.tolerance = tolerance;
  mju_mat2Quat(goal.orientation.data(), raw.mat.data());
  goal.orientation_tolerance = angle;
  return goal;
}

class SpatialGoalRegionTest : public test::BridgeTest {
 protected:
  static std::vector<std::vector<double>> sampleValid(const ob::SpaceInformationPtr& si,
                                                      const SpatialGoalRegion& region, int count) {
    std::vector<std::vector<double>> samples;
    ob::ScopedState<> s(si);
    for (int k = 0; k < count; ++k) {
      region.sampleGoal(s.get());
      EXPECT_TRUE(si->satisfiesBounds(s.get())) << k;
      EXPECT_TRUE(si->isValid(s.get())) << k;
      EXPECT_TRUE(region.isSatisfied(s.get())) << k;
      EXPECT_EQ(region.distanceGoal(s.get()), 0.0) << k;
      samples.push_back(toJoints(*si->getStateSpace(), s.get()));
    }
    return samples;
  }
};

TEST_F(SpatialGoalRegionTest, TheRegionTestIsMujocosSiteAgainstTheGoal) {
  const auto scene = inlineScene(mpm::test::goalArm5());
  const auto si = makeSpaceInformation(scene);
  const PoseGoal goal = poseAt(*scene, {0.3, 0.4, -0.8, 0.5, 0.6}, 0.05, 0.2);
  SpatialGoalRegion pose(si, scene, goal);
  SpatialGoalRegion position(si, scene, PositionGoal{goal.x, goal.y, goal.z, goal.tolerance});
  ompl::RNG rng(7);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Near the goal configuration, so that both answers occur.
    std::vector<double> q = {0.3, 0.4, -0.8, 0.5, 0.6};
    for (double& v : q) v += rng.gaussian(0.0, 0.15);
    const auto s = state(si, q);
    const RawSite raw = rawSite(*scene, q);
    const double d = pointDistance(raw.pos, goal.x, goal.y, goal.z);
    const double angle = matrixAngle(raw.mat, goal.orientation);
    if (std::abs(d - goal.tolerance) < 1e-9 || std::abs(angle - goal.orientation_tolerance) < 1e-6)
      continue;  // too close to the boundary for two formulas to agree
    const bool in = d <= goal.tolerance && angle <= goal.orientation_tolerance;
    EXPECT_EQ(pose.isSatisfied(s.get()), in) << trial;
    EXPECT_EQ(pose.distanceGoal(s.get()) == 0.0, in) << trial;
    EXPECT_EQ(position.isSatisfied(s.get()), d <= goal.tolerance) << trial;
    if (!(d <= goal.tolerance)) {
      EXPECT_NEAR(position.distanceGoal(s.get()), d - goal.tolerance, 1e-12);
    }
    (in ? inside : outside)++;
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
}

TEST_F(SpatialGoalRegionTest, SamplesAreValidInBoundsInTheRegionAndFollowTheSeed) {
  const auto scene = inlineScene(mpm::test::goalArm5(obstacles()));
  const auto si = makeSpaceInformation(scene);
  const PoseGoal goal = poseAt(*scene, {1.0, 0.5, -1.0, 0.3, 0.8}, 0.02, 0.1);
  auto draw = [&](bool with_orientation) {
    ompl::RNG::setSeed(kSeed);
    std::shared_ptr<SpatialGoalRegion> region =
        with_orientation ? std::make_shared<SpatialGoalRegion>(si, scene, goal)
                         : std::make_shared<SpatialGoalRegion>(
                               si, scene, PositionGoal{goal.x, goal.y, goal.z, goal.tolerance});
    EXPECT_TRUE(region->canSample());
    return sampleValid(si, *region, 20);
  };
  for (bool with_orientation : {false, true}) {
    const auto first = draw(with_orientation);
    EXPECT_EQ(draw(with_orientation), first);
    // Not one solution over and over: the restarts spread them.
    EXPECT_NE(first.front(), first.back());
  }
}

TEST_F(SpatialGoalRegionTest, OutOfReachCannotSampleAndBadGoalsThrow) {
  const auto scene = inlineScene(mpm::test::goalArm3());
  const auto si = makeSpaceInformation(scene);
  SpatialGoalRegion far(si, scene, PositionGoal{0.0, 0.0, 3.0, 0.05});
  EXPECT_FALSE(far.isReachable());
  EXPECT_FALSE(far.canSample());
  ob::ScopedState<> s(si);
  far.sampleGoal(s.get());
  EXPECT_FALSE(si->satisfiesBounds(s.get()));
  EXPECT_THROW(SpatialGoalRegion(si, scene, PositionGoal{NAN, 0, 0, 0.05}), std::invalid_argument);
  EXPECT_THROW(SpatialGoalRegion(si, scene, PositionGoal{0, 0, 0, -0.1}), std::invalid_argument);
  PoseGoal zero;
  zero.orientation = {0, 0, 0, 0};
  EXPECT_THROW(SpatialGoalRegion(si, scene, zero), std::invalid_argument);
  EXPECT_THROW(SpatialGoalRegion(si, nullptr, PositionGoal{}), std::invalid_argument);
  // A cfg goal is a GoalState, not a region.
  EXPECT_THROW(makeEndEffectorGoal(si, scene, ConfigurationGoal{{0, 0, 0}}), std::invalid_argument);
}

struct PlannerCase {
  const char* name;
  bool pose;
};

class SpatialPlanning : public SpatialGoalRegionTest,
                        public ::testing::WithParamInterface<PlannerCase> {};

TEST_P(SpatialPlanning, ReachesTheGoalAndReplaysFree) {
  const PlannerCase c = GetParam();
  const auto scene = inlineScene(mpm::test::goalArm3(obstacles()));
  const auto si = makeSpaceInformation(scene, 8, 64);
  const std::vector<double> start = {0.0, 0.3, 0.3};
  const PoseGoal goal = poseAt(*scene, {2.0, -0.6, 1.2}, 0.05, 0.2);
  og::SimpleSetup ss(si);
  ss.setStartState(state(si, start));
  if (c.pose) {
    ss.setGoal(makeEndEffectorGoal(si, scene, goal));
  } else {
    ss.setGoal(
        makeEndEffectorGoal(si, scene, PositionGoal{goal.x, goal.y, goal.z, goal.tolerance}));
  }
  const std::string name = c.name;
  if (name == "RRTConnect") ss.setPlanner(std::make_shared<og::RRTConnect>(si));
  if (name == "PRM") ss.setPlanner(std::make_shared<og::PRM>(si));
  if (name == "BITstar") {
    ss.setOptimizationObjective(std::make_shared<AnySpacePathLength>(si));
    ss.setPlanner(std::make_shared<og::BITstar>(si));
  }
  if (name == "lattice") {
    auto lattice = std::make_shared<LatticePlanner>(si);
    lattice->params().setParam("weight", "2");
    ss.setPlanner(lattice);
  }
  // BIT* and PRM keep improving until the time is up: a short limit, their first path.
  const double limit = name == "BITstar" || name == "PRM" ? 2.0 : 30.0;
  ASSERT_EQ(ss.solve(limit), ob::PlannerStatus::EXACT_SOLUTION) << console_.all();
  const og::PathGeometric& path = ss.getSolutionPath();
  const std::vector<double> end =
      toJoints(*si->getStateSpace(), path.getState(path.getStateCount() - 1));
  const RawSite raw = rawSite(*scene, end);
  EXPECT_LE(pointDistance(raw.pos, goal.x, goal.y, goal.z), goal.tolerance);
  if (c.pose) {
    EXPECT_LE(matrixAngle(raw.mat, goal.orientation), goal.orientation_tolerance + 1e-9);
  }
  mujoco::CollisionChecker checker(scene);
  std::vector<std::vector<double>> q;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    q.push_back(toJoints(*si->getStateSpace(), path.getState(k)));
  }
  EXPECT_TRUE(mujoco::replayPlan(checker, q, 64).clean());
}

INSTANTIATE_TEST_SUITE_P(
    Planners, SpatialPlanning,
    ::testing::Values(PlannerCase{"RRTConnect", false}, PlannerCase{"RRTConnect", true},
                      PlannerCase{"PRM", false}, PlannerCase{"BITstar", false},
                      PlannerCase{"lattice", false}, PlannerCase{"lattice", true}),
    [](const auto& p) { return std::string(p.param.name) + (p.param.pose ? "_pose" : "_xyz"); });

}  // namespace
}  // namespace mpm::bridge
