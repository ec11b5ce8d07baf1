// OMPL's Benchmark reads a planner's progress properties from a second thread while solve()
// runs. The planners `mpm bench` offers must survive that: here a reader asks for all of
// them without pause while the planner solves the default scene's configuration task. OMPL
// 1.5.2's BIT* segfaulted (under ASan, in CI) when its "current graph vertices" walked a
// nearest-neighbour tree that solve() was rebuilding; planner_specs.cpp removes the two
// properties that walk trees, which the first test pins exactly.
#include <gtest/gtest.h>
#include <ompl/geometric/SimpleSetup.h>

#include <atomic>
#include <cctype>
#include <string>
#include <thread>
#include <vector>

#include "bench/planner_specs.h"
#include "bridge_test.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

class ProgressPropertiesTest : public test::BridgeTest,
                               public ::testing::WithParamInterface<const char*> {};

ob::PlannerPtr planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  return apps::makePlanner(apps::parsePlannerList(name).front(), si);
}

TEST_F(ProgressPropertiesTest, BitStarKeepsOnlyTheProgressThatReadsCounters) {
  const auto si = makeSpaceInformation(defaultScene());
  const ob::PlannerPtr bitstar = planner("bitstar", si);
  std::vector<std::string> names;
  for (const auto& property : bitstar->getPlannerProgressProperties()) {
    names.push_back(property.first);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"best cost DOUBLE", "edge collision checks INTEGER",
                                             "nearest neighbour calls INTEGER",
                                             "number of segments in solution path INTEGER",
                                             "state collision checks INTEGER"}));
}

// The roadmap planners lose "milestone count", which reads the roadmap's vertex vector
// unsynchronised (apps/bench/planner_specs.cpp); their counters stay.
TEST_F(ProgressPropertiesTest, RoadmapPlannersKeepOnlyTheProgressThatReadsCounters) {
  const auto si = makeSpaceInformation(defaultScene());
  for (const char* name : {"prm", "prmstar", "lazyprm", "lazyprmstar"}) {
    const ob::PlannerPtr roadmap = planner(name, si);
    std::vector<std::string> names;
    for (const auto& property : roadmap->getPlannerProgressProperties()) {
      names.push_back(property.first);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"best cost REAL", "edge count INTEGER",
                                               "iterations INTEGER"}))
        << name;
  }
}

TEST_P(ProgressPropertiesTest, CanBeReadWhileThePlannerSolves) {
  const auto si = makeSpaceInformation(defaultScene());
  og::SimpleSetup ss(si);
  ss.setStartAndGoalStates(state(si, test::kStart), state(si, test::kCfgGoal));
  ss.setPlanner(planner(GetParam(), si));
  ss.setup();
  const auto properties = ss.getPlanner()->getPlannerProgressProperties();
  ASSERT_FALSE(properties.empty());

  std::atomic<bool> done{false};
  std::size_t reads = 0;
  std::thread reader([&] {
    while (!done.load()) {
      for (const auto& [name, read] : properties) reads += read().empty() ? 0 : 1;
    }
  });
  // Optimizing planners use the whole second; the others stop at their first solution.
  const ob::PlannerStatus status = ss.solve(1.0);
  done = true;
  reader.join();
  EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION ||
              status == ob::PlannerStatus::APPROXIMATE_SOLUTION ||
              status == ob::PlannerStatus::TIMEOUT)
      << status.asString();
  EXPECT_GT(reads, 0u);
}

// The planners with progress properties that grow containers while they solve. Not BIT*:
// with its two tree walks gone it still segfaults in OMPL 1.5.2's BITstar::publishSolution
// (bestPathFromGoalToStart) within 1 to 40 one-second solves of this task whenever a second
// thread reads any of its properties, even a plain counter, and never in 60 solves without
// one: a fault of its own, which no choice of properties avoids (docs/RELIABILITY.md). Not
// LazyPRM*: it frees a query's states only in clear() (LeakSanitizer reports them if a test
// ends without it; bench_tests runs it with clear()); its properties are PRM's, which prm
// and prmstar cover.
INSTANTIATE_TEST_SUITE_P(Planners, ProgressPropertiesTest,
                         ::testing::Values("rrtstar", "informedrrtstar", "prm", "prmstar",
                                           "lattice-astar"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string name = p.param;
                           for (char& c : name) c = std::isalnum(c) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace mpm::bridge
