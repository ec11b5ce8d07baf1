// OMPL's sampling planners with our checker and validator solve the same tasks as the
// lattice planner, cfg and xy, on the experiment map.
#include <gtest/gtest.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <functional>

#include "bridge_test.h"
#include "mpm/bridge/end_effector_goal_region.h"
#include "mpm/bridge/lattice_path_cost.h"
#include "mpm/bridge/motion_validator.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Far more than these planners need on a 2-joint arm (well under a second); only a broken
// set-up would use it up.
constexpr double kTimeLimit = 30.0;

struct Case {
  const char* planner;
  bool xy;
};

class SamplingPlannersTest : public test::BridgeTest, public ::testing::WithParamInterface<Case> {
 protected:
  static ob::PlannerPtr make(const std::string& name, const ob::SpaceInformationPtr& si) {
    if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
    if (name == "RRT") return std::make_shared<og::RRT>(si);
    // The projection-based planners run on the joint space's default projection.
    if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
    if (name == "SBL") return std::make_shared<og::SBL>(si);
    if (name == "STRIDE") return std::make_shared<og::STRIDE>(si);
    return std::make_shared<og::PRM>(si);
  }
};

TEST_P(SamplingPlannersTest, SolvesTheTaskWithOurCheckerAndValidator) {
  const Case c = GetParam();
  const auto si = makeSpaceInformation(defaultScene());
  og::SimpleSetup ss(si);
  if (c.xy) {
    ss.setStartState(state(si, test::kStart));
    ss.setGoal(std::make_shared<EndEffectorGoalRegion>(si, defaultScene(), test::kXyGoalX,
                                                       test::kXyGoalY, test::kXyTolerance));
  } else {
    ss.setStartAndGoalStates(state(si, test::kStart), state(si, test::kCfgGoal));
  }
  ss.setPlanner(make(c.planner, si));
  ASSERT_EQ(ss.solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = ss.getSolutionPath();
  const auto& space = *si->getStateSpace();
  EXPECT_EQ(toJoints(space, path.getState(0)), test::kStart);
  const ob::State* end = path.getState(path.getStateCount() - 1);
  if (c.xy) {
    EXPECT_TRUE(ss.getGoal()->isSatisfied(end));
  } else {
    EXPECT_LT(si->distance(end, state(si, test::kCfgGoal).get()), 1e-9);
  }
  // Every motion passes a fresh validator at the lattice planner's resolution.
  MujocoMotionValidator validator(si);
  for (std::size_t k = 1; k < path.getStateCount(); ++k) {
    EXPECT_TRUE(validator.checkMotion(path.getState(k - 1), path.getState(k))) << k;
  }
  EXPECT_GT(si->getMotionValidator()->getCheckedMotionCount(), 0u);
  // Their travel in lattice units: never below the lattice optimum's lower bound, the
  // straight-line L1 distance.
  const double straight = latticeMotionCost(space, path.getState(0), end);
  EXPECT_GE(latticePathCost(path), straight - 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Planners, SamplingPlannersTest,
                         ::testing::Values(Case{"RRTConnect", false}, Case{"RRTConnect", true},
                                           Case{"RRT", false}, Case{"RRT", true},
                                           Case{"PRM", false}, Case{"PRM", true},
                                           Case{"KPIECE1", false}, Case{"KPIECE1", true},
                                           Case{"SBL", false}, Case{"STRIDE", false}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.planner) + (p.param.xy ? "Xy" : "Cfg");
                         });

}  // namespace
}  // namespace mpm::bridge
