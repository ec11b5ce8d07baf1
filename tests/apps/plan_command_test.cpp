// `mpm plan` end to end: JSON shape, exit codes and the message of every bad input.
#include <gtest/gtest.h>
#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_command.h"

namespace mpm::test {
namespace {

const std::string kScenes = MPM_SCENES_DIR;
// Start and goal of the first task of the paper's 2-link hard set, in radians.
const std::string kTask = "--start 0,0 --goal -1.3989904785517048,0.5154175447295755";
const std::string kFirstMap = "--robot " + kScenes + "/robots/arm2_cylinder.xml --map " + kScenes +
                              "/maps/experiment_first.xml";

TEST(PlanCommand, JsonHasTheDocumentedShape) {
  const auto r = runMpm("plan " + kFirstMap + " " + kTask + " --checks-per-step 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  // The paper's code found this optimum on the same task and geometry.
  EXPECT_EQ(j["cost"], 570.0);
  ASSERT_EQ(j["path_units"].size(), 571u);
  EXPECT_EQ(j["path_units"].front(), nlohmann::json::array({0, 0}));
  EXPECT_EQ(j["path_units"].back(), nlohmann::json::array({-57, 21}));
  ASSERT_EQ(j["path"].size(), 571u);
  EXPECT_NEAR(j["path"].back()[0].get<double>(), -57 * M_PI / 128, 1e-12);
  for (const char* key :
       {"expansions", "generated", "edge_evaluations", "collision_checks", "max_open", "max_closed",
        "memory_bytes", "time_ms", "time_collision_ms", "time_other_ms"}) {
    EXPECT_TRUE(j["stats"].contains(key)) << key;
  }
  EXPECT_GT(j["stats"]["expansions"].get<int>(), 0);
  EXPECT_EQ(j["request"]["units"], 256);
}

// WA* paths are shortcut unless --no-shortcut; A* paths never are. The shortcut's statistics
// sit in stats.shortcut (null when there was none), the search's fields stay the search's.
// A 4-link task at 64 units that the search from the goal answers once the search starts
// over (the OMPL planner's test uses the same task): --one-way keeps it forward, at the
// same cost, and the JSON says which way answered.
TEST(PlanCommand, OneWayStartsOverForwardOnly) {
  auto radians = [](std::initializer_list<int> v) {
    std::ostringstream out;
    out.precision(17);
    for (int x : v) out << (out.tellp() > 0 ? "," : "") << x * 2 * M_PI / 64;
    return out.str();
  };
  const std::string task = "plan --scene " + kScenes + "/arm4_experiment.xml --units 64 " +
                           "--escalate-after 200 --json --start " + radians({17, 12, 20, -3}) +
                           " --goal " + radians({11, -29, 3, -12});
  const auto both = runMpm(task);
  const auto one = runMpm(task + " --one-way");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto b = nlohmann::json::parse(both.out), o = nlohmann::json::parse(one.out);
  EXPECT_TRUE(b["stats"]["escalated"]);
  EXPECT_TRUE(o["stats"]["escalated"]);
  EXPECT_TRUE(b["stats"]["backward"]);
  EXPECT_FALSE(o["stats"]["backward"]);
  EXPECT_TRUE(b["request"]["both_ways"]);
  EXPECT_FALSE(o["request"]["both_ways"]);
  EXPECT_EQ(b["cost"], o["cost"]);
  EXPECT_EQ(b["path_units"].front(), o["path_units"].front());
  EXPECT_EQ(b["path_units"].back(), o["path_units"].back());
}

TEST(PlanCommand, WeightedAStarPathsAreShortcut) {
  const std::string wastar = "plan " + kFirstMap + " " + kTask + " --checks-per-step 1 --json";
  const auto a = runMpm(wastar + " --planner wastar");
  const auto b = runMpm(wastar + " --planner wastar --no-shortcut");
  const auto c = runMpm(wastar);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto shortcut = nlohmann::json::parse(a.out), searched = nlohmann::json::parse(b.out),
             optimal = nlohmann::json::parse(c.out);
  const auto& stats = shortcut["stats"]["shortcut"];
  ASSERT_TRUE(stats.is_object()) << a.out;
  for (const char* key : {"cost_before", "cost_after", "shortcuts", "candidates", "edges_checked",
                          "collision_checks", "passes", "stopped", "time_ms"}) {
    EXPECT_TRUE(stats.contains(key)) << key;
  }
  EXPECT_EQ(stats["cost_before"], searched["cost"]);
  EXPECT_EQ(stats["cost_after"], shortcut["cost"]);
  EXPECT_LT(shortcut["cost"].get<double>(), searched["cost"].get<double>());
  EXPECT_GE(shortcut["cost"].get<double>(), optimal["cost"].get<double>());
  EXPECT_EQ(shortcut["path_units"].size(), shortcut["cost"].get<std::size_t>() + 1);
  EXPECT_EQ(shortcut["path_units"].front(), searched["path_units"].front());
  EXPECT_EQ(shortcut["path_units"].back(), searched["path_units"].back());
  EXPECT_EQ(shortcut["stats"]["expansions"], searched["stats"]["expansions"]);
  EXPECT_EQ(shortcut["stats"]["collision_checks"], searched["stats"]["collision_checks"]);
  EXPECT_TRUE(shortcut["request"]["shortcut"].get<bool>());
  EXPECT_TRUE(searched["stats"]["shortcut"].is_null());
  EXPECT_FALSE(searched["request"]["shortcut"].get<bool>());
  EXPECT_TRUE(optimal["stats"]["shortcut"].is_null());
  EXPECT_TRUE(optimal["request"]["shortcut"].get<bool>());
}

TEST(PlanCommand, SameCommandSameAnswer) {
  auto strip = [](std::string out) {
    auto j = nlohmann::json::parse(out);
    for (const char* t : {"time_ms", "time_collision_ms", "time_other_ms"}) j["stats"].erase(t);
    return j.dump();
  };
  for (const std::string task :
       {"--goal-xy -1,1.2", "--goal 1.0062913968529805,-0.4908738521234052"}) {
    const auto a = runMpm("plan --start 0,0 " + task + " --json");
    const auto b = runMpm("plan --start 0,0 " + task + " --json");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_TRUE(a.err.empty()) << a.err;  // lattice values: no snapping warning
    EXPECT_EQ(strip(a.out), strip(b.out));
  }
  const auto a = runMpm("plan --start 0,0 --goal-xy -1,1.2 --json");
  EXPECT_EQ(nlohmann::json::parse(a.out)["cost"], 209.0);
  // GNU's --name=value is the same option, and lets a value start with '-'.
  const auto c = runMpm("plan --start=0,0 --goal-xy=-1,1.2 --json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(strip(c.out), strip(a.out));
}

TEST(PlanCommand, PathOutWritesTheSameJson) {
  const auto file = std::filesystem::temp_directory_path() / "mpm_plan_test_path.json";
  const auto r = runMpm("plan --start 0,0 --goal-xy -1,1.2 --json --path-out " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(file);
  const auto written = nlohmann::json::parse(in);
  EXPECT_EQ(written["path_units"], nlohmann::json::parse(r.out)["path_units"]);
  std::filesystem::remove(file);
}

TEST(PlanCommand, OutcomesHaveTheirExitCodes) {
  // Default scene: the same task has no path with capsule links (their round ends do not
  // fit where the paper's cylinders pass): the lattice is exhausted.
  // The prefix heuristic proves it after one expansion (the first link is fenced in); the
  // L1 heuristic explores it, which is what the limits below need.
  auto r = runMpm("plan " + kTask + " --checks-per-step 1 --planner lazy-astar --json");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "no_path");
  EXPECT_EQ(nlohmann::json::parse(r.out)["stats"]["expansions"], 1);
  r = runMpm("plan " + kTask + " --checks-per-step 1 --heuristic l1 --json");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["stats"]["expansions"], 1000);
  const std::string explore = "plan " + kTask + " --heuristic l1";
  r = runMpm(explore + " --max-expansions 5");
  EXPECT_EQ(r.exit_code, 5) << r.out;
  r = runMpm(explore + " --memory-limit 1");
  EXPECT_EQ(r.exit_code, 6) << r.out;
  r = runMpm(explore + " --time-limit 0");
  EXPECT_EQ(r.exit_code, 4) << r.out;
  r = runMpm("plan --start -1.5707963267948966,0 --goal 0,1");  // straight down, into ball 1
  EXPECT_EQ(r.exit_code, 7) << r.out;
  EXPECT_NE(r.out.find("in collision"), std::string::npos);
  r = runMpm("plan --start 0,0 --goal -1.5707963267948966,0");
  EXPECT_EQ(r.exit_code, 8) << r.out;
  r = runMpm("plan --start 0,0 --goal-xy 5,0");
  EXPECT_EQ(r.exit_code, 8) << r.out;
  EXPECT_NE(r.out.find("reach"), std::string::npos);
}

struct BadInput {
  std::string args;
  int exit_code;
  std::string message;  // part of what stderr must say
};

class PlanBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(PlanBadInput, FailsClearly) {
  const BadInput& b = GetParam();
  const auto r = runMpm("plan " + b.args);
  EXPECT_EQ(r.exit_code, b.exit_code) << r.err;
  EXPECT_NE(r.err.find(b.message), std::string::npos) << "stderr: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, PlanBadInput,
    ::testing::Values(
        BadInput{"--goal 0,0", 2, "--start is required"},
        BadInput{"--start 0,0", 2, "exactly one of --goal, --goal-xy, --goal-xyz and --goal-pose"},
        BadInput{"--start 0,0 --goal 1,1 --goal-xy 1,1", 2, "exactly one"},
        BadInput{"--start 0,nan --goal 1,1", 2, "--start value 1: 'nan'"},
        BadInput{"--start 0,0 --goal 1,inf", 2, "--goal value 1: 'inf'"},
        BadInput{"--start 0,0,0 --goal 1,1", 2, "3 values given, the arm has 2"},
        BadInput{"--start 0,4 --goal 1,1", 2, "outside its range"},
        BadInput{"--start 0,0 --goal 1,1 --weight 0.5 --planner wastar", 2, "--weight: 0.5"},
        BadInput{"--start 0,0 --goal 1,1 --weight 2", 2, "use --planner wastar"},
        BadInput{"--start 0,0 --goal 1,1 --planner rrt", 2, "unknown planner 'rrt'"},
        BadInput{"--start 0,0 --goal 1,1 --planner arastar --weight 2", 2, "use --initial-weight"},
        BadInput{"--start 0,0 --goal 1,1 --planner arastar --initial-weight 0.5", 2,
                 "--initial-weight: 0.5"},
        BadInput{"--start 0,0 --goal 1,1 --planner arastar --weight-step 0", 2, "--weight-step: 0"},
        BadInput{"--start 0,0 --goal 1,1 --initial-weight 2", 2, "--planner arastar only"},
        BadInput{"--start 0,0 --goal 1,1 --units 3", 2, "--units: 3"},
        BadInput{"--start 0,0 --goal 1,1 --units 255", 2, "not even"},
        BadInput{"--start 0,0 --goal 1,1 --units abc", 2, "'abc' is not an integer"},
        BadInput{"--start 0,0 --goal 1,1 --checks-per-step 0", 2, "--checks-per-step: 0"},
        BadInput{"--start 0,0 --goal 1,1 --cost smooth --smoothness -1", 2, "--smoothness: -1"},
        BadInput{"--start 0,0 --goal 1,1 --cost fancy", 2, "unknown cost model 'fancy'"},
        BadInput{"--start 0,0 --goal 1,1 --smoothness 1", 2, "--cost smooth only"},
        BadInput{"--start 0,0 --goal-xy 1 --goal-tolerance 0.1", 2, "two numbers"},
        BadInput{"--start 0,0 --goal-xy 1,1 --goal-tolerance -0.1", 2, "--goal-tolerance: -0.1"},
        BadInput{"--start 0,0 --goal 1,1 --goal-tolerance 0.1", 2,
                 "applies to --goal-xy, --goal-xyz and --goal-pose only"},
        BadInput{"--start 0,0 --goal-xy 1,1 --orientation-tolerance 0.1", 2,
                 "--orientation-tolerance applies to --goal-pose only"},
        BadInput{"--start 0,0 --goal-xyz 1,1", 2, "--goal-xyz takes three numbers"},
        BadInput{"--start 0,0 --goal-xyz 1,nan,0", 2, "--goal-xyz value 1: 'nan'"},
        BadInput{"--start 0,0 --goal-pose 1,1,0,1,0,0", 2, "--goal-pose takes seven numbers"},
        BadInput{"--start 0,0 --goal-pose 1,1,0,0,0,0,0", 2,
                 "--goal-pose 1,1,0,0,0,0,0: the orientation quaternion (0, 0, 0, 0) is zero"},
        BadInput{"--start 0,0 --goal-pose 1,1,0,1,0,0,0 --orientation-tolerance -1", 2,
                 "--orientation-tolerance: -1"},
        BadInput{"--start 0,0 --goal 1,1 --time-limit -1", 2, "--time-limit: -1"},
        BadInput{"--start 0,0 --goal 1,1 --time-limit nan", 2, "'nan' is not a finite"},
        BadInput{"--start 0,0 --goal 1,1 --memory-limit 0", 2, "--memory-limit: 0"},
        BadInput{"--start 0,0 --goal 1,1 --frobnicate", 2, "unknown option '--frobnicate'"},
        BadInput{"--start 0,0 --goal 1,1 --start 1,1", 2, "given twice"},
        BadInput{"--start", 2, "needs a value"},
        BadInput{"--start=0,0 --goal 1,1 --json=yes", 2, "option --json takes no value"},
        BadInput{"--start=0,0 --goal=1,1 --speed=3", 2, "unknown option '--speed'"},
        BadInput{"--start=0,0 --goal 1,1 --start=1,1", 2, "given twice"},
        BadInput{"--start= --goal 1,1", 2, "--start: '' is not a comma-separated list"},
        BadInput{"--start 0,0 --goal 1,1 --scene /nonexistent.xml", 1,
                 "'/nonexistent.xml' does not exist"},
        BadInput{"--start 0,0 --goal 1,1 --map " + kScenes + "/maps/empty.xml", 2,
                 "--map needs --robot"},
        BadInput{"--start 0,0 --goal 1,1 --scene " + kScenes + "/maps/empty.xml", 1,
                 "no hinge joints"},
        BadInput{"--start 0,0 --goal 1,1 --site wrist", 1, "no site named 'wrist'"},
        BadInput{"--start 0,0 --goal 1,1 --path-out /nonexistent/dir/p.json", 1,
                 "cannot write '/nonexistent/dir/p.json'"}));

// ARA*: every iteration's solution in the JSON, its weight falling by the step, its cost
// never rising, the last the optimum A* finds (570, JsonHasTheDocumentedShape) and proven.
// Stopped by the expansion limit after its first solution, the plan is that solution,
// solved (exit 0) but not proven optimal.
TEST(PlanCommand, AnytimeListsEverySolution) {
  const std::string task = "plan " + kFirstMap + " " + kTask + " --checks-per-step 1 --json";
  for (const char* planner : {"arastar", "lazy-arastar"}) {
    SCOPED_TRACE(planner);
    const auto r = runMpm(task + " --planner " + planner + " --initial-weight 4 --weight-step 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["cost"], 570.0);
    EXPECT_EQ(j["proven_optimal"], true);
    EXPECT_EQ(j["weight"], 1.0);
    EXPECT_EQ(j["request"]["initial_weight"], 4.0);
    EXPECT_EQ(j["request"]["weight_step"], 1.0);
    const auto& solutions = j["solutions"];
    ASSERT_GE(solutions.size(), 2u);
    EXPECT_EQ(solutions.front()["weight"], 4.0);
    for (std::size_t i = 0; i < solutions.size(); ++i) {
      const auto& s = solutions[i];
      for (const char* key :
           {"weight", "bound", "cost", "expansions", "proven_optimal", "time_ms"}) {
        EXPECT_TRUE(s.contains(key)) << key;
      }
      if (i > 0) {  // a step below the last weight, or below its bound if that is lower
        const auto& last = solutions[i - 1];
        EXPECT_EQ(s["weight"], std::max(1.0, std::min(last["weight"].get<double>(),
                                                      last["bound"].get<double>()) -
                                                 1.0));
      }
      EXPECT_LE(s["cost"].get<double>(), s["weight"].get<double>() * 570.0);
      EXPECT_EQ(s["proven_optimal"], i + 1 == solutions.size());
      if (i > 0) {
        EXPECT_LE(s["cost"].get<double>(), solutions[i - 1]["cost"].get<double>());
        EXPECT_GE(s["expansions"].get<int>(), solutions[i - 1]["expansions"].get<int>());
      }
    }
    EXPECT_EQ(solutions.back()["cost"], 570.0);
    EXPECT_EQ(solutions.back()["expansions"], j["stats"]["expansions"]);

    const int first = solutions.front()["expansions"].get<int>();
    const auto stopped =
        runMpm(task + " --planner " + planner + " --initial-weight 4 --weight-step 1" +
               " --max-expansions " + std::to_string(first + 1));
    ASSERT_EQ(stopped.exit_code, 0) << stopped.err;
    const auto k = nlohmann::json::parse(stopped.out);
    EXPECT_EQ(k["status"], "solved");
    EXPECT_EQ(k["proven_optimal"], false);
    ASSERT_GE(k["solutions"].size(), 1u);
    EXPECT_EQ(k["cost"], k["solutions"].back()["cost"]);
    EXPECT_GT(k["cost"].get<double>(), 570.0);
  }
  // A* says it too: w = 1 is optimal, and it has no solutions list.
  const auto a = nlohmann::json::parse(runMpm(task).out);
  EXPECT_EQ(a["proven_optimal"], true);
  EXPECT_FALSE(a.contains("solutions"));
}

TEST(Mpm, UnknownCommandIsAUsageError) {
  const auto r = runMpm("fly");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'fly'"), std::string::npos);
  EXPECT_EQ(runMpm("plan --help").exit_code, 0);
}

}  // namespace
}  // namespace mpm::test
