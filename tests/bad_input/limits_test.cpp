// The limits' deterministic parts (never their timing): each stops the search with its own
// status and exit code, and the plan file it leaves says so in full.
#include <nlohmann/json.hpp>

#include "bad_input.h"

namespace mpm::test {
namespace {

// The first task of the paper's 2-link hard set, which has no path with the default scene's
// capsule links: with the L1 heuristic A* explores tens of thousands of configurations
// before it knows (the prefix heuristic would prove it after one expansion).
const char kTask[] =
    "plan --start 0,0 --goal -1.3989904785517048,0.5154175447295755 --heuristic l1 --json";

nlohmann::json planWith(const std::string& limit, int exit_code) {
  const std::string out = tempPath("limits_plan.json");
  const auto r = runMpm(std::string(kTask) + " " + limit + " --path-out " + out);
  EXPECT_EQ(r.exit_code, exit_code) << limit << "\n" << r.err;
  const auto printed = nlohmann::json::parse(r.out);
  const auto written = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(printed, written) << "the file is the printed object";
  EXPECT_TRUE(written["path"].empty());
  EXPECT_TRUE(written["cost"].is_null());
  std::filesystem::remove(out);
  return written;
}

TEST(Limits, ExpansionLimitStopsAtExactlyN) {
  for (int n : {1, 100, 2500}) {
    const auto j = planWith("--max-expansions " + std::to_string(n), 5);
    EXPECT_EQ(j["status"], "expansion_limit");
    EXPECT_EQ(j["stats"]["expansions"], n);
    EXPECT_EQ(j["message"], "stopped by the expansion limit");
  }
}

TEST(Limits, TimeLimitGivesTimeout) {
  const auto j = planWith("--time-limit 0", 4);
  EXPECT_EQ(j["status"], "timeout");
  EXPECT_EQ(j["message"], "stopped by the time limit");
}

TEST(Limits, MemoryLimitGivesMemoryLimit) {
  for (const std::string planner : {"astar", "lazy-astar"}) {
    // The limit bounds the process, which alone holds more than 1 MB (MuJoCo, libraries):
    // the search stops before its first expansion.
    const auto j = planWith("--memory-limit 1 --planner " + planner, 6);
    EXPECT_EQ(j["status"], "memory_limit") << planner;
    EXPECT_EQ(j["message"], "stopped by the memory limit");
    EXPECT_EQ(j["stats"]["expansions"], 0);
  }
  // Above the start-up footprint: the search gets the rest and never passes it.
  const auto r = runMpm(
      "plan --scene " + std::string(MPM_SCENES_DIR) + "/arm4_experiment.xml --start 1.2,-1.5,0.2,-0.7 "
      "--goal -0.5,-1.4,-0.1,1.8 --memory-limit 30 --json");
  EXPECT_EQ(r.exit_code, 6) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "memory_limit");
  // (How far it gets depends on the start-up footprint, far larger under a sanitizer.)
  EXPECT_LE(j["stats"]["memory_bytes"].get<double>(), 30.0 * 1048576.0);
}

}  // namespace
}  // namespace mpm::test
