// Every planner `mpm bench --planners` lists is usable on mpm's joint space: it sets up and
// solves the default scene's configuration task without an exception. KPIECE1, SBL and
// STRIDE stopped in setup() ("No projection evaluator specified") until the joint space had
// a default projection.
#include <gtest/gtest.h>
#include <ompl/geometric/SimpleSetup.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "bench/planner_specs.h"
#include "bridge_test.h"
#include "mpm/bridge/lattice_planner.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::vector<std::string> knownPlanners() {
  std::vector<std::string> names;
  std::stringstream list(apps::knownPlannerNames());
  for (std::string name; std::getline(list, name, ',');) {
    names.push_back(name.substr(name.find_first_not_of(' ')));
  }
  return names;
}

class KnownPlannersTest : public test::BridgeTest,
                          public ::testing::WithParamInterface<std::string> {};

// OMPL 1.5.2's BIT* segfaults in publishSolution (bestPathFromGoalToStart) when it stops
// at some points of its search (docs/RESULTS.md, experiment 6): with this task and seed,
// after 800-1825 or 2450-3200 evaluations of its termination condition, not after 1850-2425
// or 4000 and more, so whether 0.2 s of solving crashes depends on the machine's speed. Its
// graph pruning is what crashes (OMPL's issue 949; the fix, pull request 1070, came after
// 1.5.2): without it, none of those stops does. Off here, since this test is about the
// joint space, not about OMPL's bug; `mpm bench` keeps OMPL's defaults.
std::string withoutKnownCrash(const std::string& spec) {
  return spec == "bitstar" ? "bitstar:use_graph_pruning=0" : spec;
}

TEST_P(KnownPlannersTest, SetsUpAndSolvesOnTheJointSpace) {
  const auto si = makeSpaceInformation(defaultScene());
  og::SimpleSetup ss(si);
  ss.setStartAndGoalStates(state(si, test::kStart), state(si, test::kCfgGoal));
  ss.setPlanner(
      apps::makePlanner(apps::parsePlannerList(withoutKnownCrash(GetParam())).front(), si));
  ASSERT_NO_THROW(ss.setup());
  // Whether it solves in this time is the planner's business; that it runs is ours.
  ob::PlannerStatus status;
  ASSERT_NO_THROW(status = ss.solve(0.2));
  EXPECT_NE(status, ob::PlannerStatus::CRASH);
  EXPECT_NE(status, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
  EXPECT_NE(status, ob::PlannerStatus::INVALID_START);
  EXPECT_NE(status, ob::PlannerStatus::INVALID_GOAL);
  ss.clear();  // as Benchmark does after every run
}

// Every planner, LazyPRM and LazyPRM* included: they free the states of a query only in
// clear(), which the test calls as Benchmark does (without it LeakSanitizer reports them).
INSTANTIATE_TEST_SUITE_P(Bench, KnownPlannersTest, ::testing::ValuesIn(knownPlanners()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string id;
                           for (char c : p.param)
                             id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return id;
                         });

TEST(KnownPlanners, TheListIsNotEmpty) {
  const auto names = knownPlanners();
  EXPECT_GE(names.size(), 20u);
  EXPECT_NE(std::find(names.begin(), names.end(), "sbl"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "kpiece"), names.end());
}

class PlannerSpecsTest : public test::BridgeTest {};

// lattice-arastar is the lattice planner with ARA* on: it reports intermediate solutions, and
// its initial weight and step can be set from the list like any parameter.
TEST_F(PlannerSpecsTest, LatticeArastarIsTheAnytimeLatticePlanner) {
  const auto si = makeSpaceInformation(defaultScene());
  const auto planner =
      apps::makePlanner(apps::parsePlannerList("lattice-arastar:initial_weight=5").front(), si);
  const auto* lattice = dynamic_cast<const LatticePlanner*>(planner.get());
  ASSERT_NE(lattice, nullptr);
  EXPECT_TRUE(lattice->getAnytime());
  EXPECT_FALSE(lattice->getLazy());
  EXPECT_EQ(lattice->getInitialWeight(), 5.0);
  EXPECT_TRUE(planner->getSpecs().canReportIntermediateSolutions);
  EXPECT_TRUE(planner->getSpecs().optimizingPaths);
}

}  // namespace
}  // namespace mpm::bridge
