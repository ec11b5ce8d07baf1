// The same command prints the same bytes (docs/CLI.md), timing fields aside: `mpm plan
// --json` with cfg and xy goals, A*, Lazy A* and WA* (whose path is shortcut), and `mpm
// tasks`. The timing fields are stats.time_ms, stats.time_collision_ms, stats.time_other_ms
// and stats.shortcut.time_ms of a plan (wall clock); a task set has none.
#include <regex>

#include "bad_input.h"

namespace mpm::test {
namespace {

// Removes the wall-clock fields from plan JSON as mpm formats it (one "stats" object a line),
// leaving every other byte in place.
std::string withoutTimings(const std::string& json) {
  static const std::regex timing(R"re(,?"time_(ms|collision_ms|other_ms)":[-0-9.eE+]+)re");
  return std::regex_replace(json, timing, "");
}

TEST(Determinism, TimingsAreTheOnlyFieldsRemoved) {
  const std::string stats =
      R"("stats": {"expansions":3,"memory_bytes":9,"time_ms":0.25,"time_collision_ms":1e-05,)"
      R"("time_other_ms":0.2})";
  EXPECT_EQ(withoutTimings(stats), R"("stats": {"expansions":3,"memory_bytes":9})");
}

TEST(Determinism, PlanPrintsTheSameBytesTwice) {
  const std::string goals[] = {"--goal-xy -1,1.2", "--goal 1.0062913968529805,-0.4908738521234052"};
  for (const std::string& goal : goals) {
    for (const std::string planner : {"astar", "lazy-astar", "wastar"}) {
      const std::string args = "plan --start 0,0 " + goal + " --planner " + planner + " --json";
      const CommandResult a = runMpm(args), b = runMpm(args);
      SCOPED_TRACE(args);
      ASSERT_EQ(a.exit_code, 0) << a.err;
      ASSERT_EQ(b.exit_code, 0) << b.err;
      EXPECT_NE(a.out.find("\"time_ms\":"), std::string::npos);  // the fields were there
      EXPECT_EQ(withoutTimings(a.out).find("time_"), std::string::npos);
      EXPECT_EQ(withoutTimings(a.out), withoutTimings(b.out));
    }
  }
}

TEST(Determinism, TasksWritesTheSameBytesTwice) {
  const std::string a = tempPath("determinism_a.json"), b = tempPath("determinism_b.json");
  for (const std::string kind : {"cfg", "xy"}) {
    const std::string args = "tasks --kind " + kind + " --count 3 --seed 5 --solvable --out ";
    ASSERT_EQ(runMpm(args + a).exit_code, 0);
    ASSERT_EQ(runMpm(args + b).exit_code, 0);
    const std::string first = slurp(a);
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, slurp(b)) << kind;
  }
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

}  // namespace
}  // namespace mpm::test
