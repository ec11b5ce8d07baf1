// No colliding plan: 5 tasks of every committed task set (scenes/tasks/*.json), planned at 8
// checks per step with the search that decided they are solvable, replay in MuJoCo at 64
// sub-steps per step without a contact. The 5 are the first the search solves within
// kExpansions (a deterministic budget: some 4-link tasks take WA* minutes), so the test
// stays fast. scripts/replay_all.sh does every task.
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bad_input.h"

namespace mpm::test {
namespace {

constexpr int kTasksPerSet = 5;
constexpr int kExpansions = 100000;

std::string radians(const nlohmann::json& config, int units) {
  std::ostringstream out;
  out.precision(17);
  for (std::size_t i = 0; i < config.size(); ++i) {
    out << (i ? "," : "") << config[i].get<int>() * 2.0 * M_PI / units;
  }
  return out.str();
}

class CommittedPlans : public ::testing::TestWithParam<std::string> {};

TEST_P(CommittedPlans, ReplayWithoutContact) {
  const std::string root = std::string(MPM_SCENES_DIR) + "/..";
  const auto set = nlohmann::json::parse(slurp(std::string(MPM_SCENES_DIR) + "/tasks/" + GetParam()));
  const int units = set["scene"]["units"];
  const std::string scene = "--scene " + root + "/" + set["scene"]["scene"].get<std::string>();
  const double weight = set["generator"].value("search_weight", 1.0);
  std::ostringstream planner;
  planner << (weight == 1.0 ? std::string("--planner astar") : "--planner wastar --weight ")
          << (weight == 1.0 ? "" : std::to_string(weight));
  const std::string plan = tempPath("committed_plan.json");
  int replayed = 0;
  for (std::size_t k = 0; k < set["tasks"].size() && replayed < kTasksPerSet; ++k) {
    const auto& t = set["tasks"][k];
    std::string goal;
    if (t["kind"] == "cfg") {
      goal = "--goal " + radians(t["goal"], units);
    } else {
      std::ostringstream xy;
      xy.precision(17);
      xy << "--goal-xy " << t["goal_xy"][0].get<double>() << "," << t["goal_xy"][1].get<double>()
         << " --goal-tolerance " << t.value("tolerance", 0.05);
      goal = xy.str();
    }
    SCOPED_TRACE(GetParam() + " task " + std::to_string(t["id"].get<int>()));
    const auto p = runMpm("plan " + scene + " --units " + std::to_string(units) +
                          " --checks-per-step 8 " + planner.str() + " --start " +
                          radians(t["start"], units) + " " + goal + " --max-expansions " +
                          std::to_string(kExpansions) + " --path-out " + plan);
    if (p.exit_code == 5) continue;               // beyond the budget
    ASSERT_EQ(p.exit_code, 0) << p.out << p.err;  // the set's tasks are known solvable
    ++replayed;
    const auto r = runMpm("replay " + scene + " --path " + plan + " --substeps 64");
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("clean: no contact"), std::string::npos) << r.out;
  }
  EXPECT_EQ(replayed, kTasksPerSet);
  std::filesystem::remove(plan);
}

INSTANTIATE_TEST_SUITE_P(TaskSets, CommittedPlans,
                         ::testing::Values("arm2_cfg_hard.json", "arm2_xy_hard.json",
                                           "arm3_cfg.json", "arm4_cfg.json"),
                         [](const ::testing::TestParamInfo<std::string>& set) {
                           return set.param.substr(0, set.param.find('.'));
                         });

}  // namespace
}  // namespace mpm::test
