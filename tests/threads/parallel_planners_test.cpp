// OMPL's multi-threaded pRRT, and PRM (which grows its roadmap in one thread while another
// looks for a solution in it), with our validity checker and motion validator, their threads
// sharing both, on the default scene's configuration task. The
// path they return is then checked by an independent, single-threaded MuJoCo checker
// (mpm::mujoco::replayPlan on its own CollisionChecker) at every state the motion
// validator checks: a race in the shared checking would show as a path through an obstacle.
//
// The independent check uses exactly the validator's states, not a finer resolution: a path
// valid at the planning resolution may graze an obstacle between two checked states, and a
// test that failed on that would fail by chance, not because of threads.
//
// Not pSBL: OMPL 1.5.2's pSBL unlocks its loopLock_ from another thread than the one that
// locked it, and deletes motions whose mutex another thread holds; ThreadSanitizer reports
// both from inside libompl whatever checker it runs with (docs/RELIABILITY.md).
#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/pRRT.h>

#include <limits>
#include <string>

#include "bridge_test.h"
#include "mpm/bridge/motion_validator.h"
#include "mpm/mujoco/plan_replay.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Far more than a 2-joint arm needs (well under a second); only a broken set-up uses it up.
constexpr double kTimeLimit = 30.0;

struct Case {
  const char* planner;
  unsigned threads;
};

class ParallelPlannersTest : public test::BridgeTest, public ::testing::WithParamInterface<Case> {
 protected:
  static ob::PlannerPtr make(const Case& c, const ob::SpaceInformationPtr& si) {
    if (std::string(c.planner) == "PRM") return std::make_shared<og::PRM>(si);
    auto p = std::make_shared<og::pRRT>(si);
    p->setThreadCount(c.threads);
    return p;
  }
};

// The states MujocoMotionValidator checks on each motion of `path` (its interpolation at
// i / n, i = 0..n), in joint values, and the path's last state.
std::vector<std::vector<double>> checkedStates(const ob::SpaceInformationPtr& si,
                                               const og::PathGeometric& path) {
  const auto& validator = dynamic_cast<const MujocoMotionValidator&>(*si->getMotionValidator());
  const ob::StateSpace& space = *si->getStateSpace();
  ob::ScopedState<> s(si);
  std::vector<std::vector<double>> out;
  for (std::size_t k = 1; k < path.getStateCount(); ++k) {
    const ob::State* a = path.getState(k - 1);
    const ob::State* b = path.getState(k);
    const unsigned n = validator.stateCount(a, b);
    for (unsigned i = 0; i < n; ++i) {
      space.interpolate(a, b, static_cast<double>(i) / n, s.get());
      out.push_back(toJoints(space, s.get()));
    }
  }
  out.push_back(toJoints(space, path.getState(path.getStateCount() - 1)));
  return out;
}

TEST_P(ParallelPlannersTest, FindsAPathThatASingleThreadedCheckFindsFree) {
  const Case c = GetParam();
  const auto si = makeSpaceInformation(defaultScene());
  og::SimpleSetup ss(si);
  ss.setStartAndGoalStates(state(si, test::kStart), state(si, test::kCfgGoal));
  ss.setPlanner(make(c, si));
  // The first solution will do: PRM would otherwise improve it until the time limit.
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ASSERT_TRUE(ss.getPlanner()->getSpecs().multithreaded);
  ASSERT_EQ(ss.solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << console_.all();
  const og::PathGeometric& path = ss.getSolutionPath();
  ASSERT_GE(path.getStateCount(), 2u);
  EXPECT_EQ(toJoints(*si->getStateSpace(), path.getState(0)), test::kStart);
  EXPECT_LT(si->distance(path.getState(path.getStateCount() - 1), state(si, test::kCfgGoal).get()),
            1e-9);
  // The straight motion start -> goal is blocked, so a path of any use goes round something.
  EXPECT_FALSE(si->checkMotion(state(si, test::kStart).get(), state(si, test::kCfgGoal).get()));

  mujoco::CollisionChecker independent(defaultScene());
  const auto states = checkedStates(si, path);
  const mujoco::ReplayReport report = mujoco::replayPlan(independent, states, 1);
  EXPECT_EQ(report.configurations, states.size());
  EXPECT_TRUE(report.clean()) << report.contacts.size() << " contacts, the first at state "
                              << report.contacts.front().step;
}

INSTANTIATE_TEST_SUITE_P(Planners, ParallelPlannersTest,
                         ::testing::Values(Case{"pRRT", 2}, Case{"pRRT", 8}, Case{"PRM", 2}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.planner) + std::to_string(p.param.threads);
                         });

}  // namespace
}  // namespace mpm::bridge
