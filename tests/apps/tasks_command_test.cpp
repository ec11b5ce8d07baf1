// `mpm tasks` end to end: the same seed writes the same bytes; bad input fails clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.h"

namespace mpm::test {
namespace {

TEST(TasksCommand, SameSeedSameBytes) {
  const std::string a = tempPath("a.json"), b = tempPath("b.json");
  for (const std::string kind : {"cfg", "xy"}) {
    const std::string args =
        "tasks --kind " + kind + " --count 4 --seed 11 --solvable --checks-per-step 2 --out ";
    ASSERT_EQ(runMpm(args + a).exit_code, 0);
    ASSERT_EQ(runMpm(args + b).exit_code, 0);
    EXPECT_EQ(slurp(a), slurp(b));
    const auto j = nlohmann::json::parse(slurp(a));
    EXPECT_EQ(j["format"], "mpm-task-set");
    EXPECT_EQ(j["scene"]["scene"], "scenes/default.xml");  // portable, not this checkout's path
    EXPECT_EQ(j["scene"]["joints"], 2);
    ASSERT_EQ(j["tasks"].size(), 4u);
    for (const auto& t : j["tasks"]) {
      EXPECT_EQ(t["kind"], kind);
      EXPECT_TRUE(t.contains("optimal_cost"));
    }
  }
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(TasksCommand, BadInputFailsWithoutWriting) {
  const std::string out = tempPath("bad.json");
  struct Bad {
    std::string args;
    int code;
    std::string message;
  };
  for (const Bad& b : std::vector<Bad>{
           {"--kind joint --count 3", 2, "--kind: expected cfg, xy, xyz or pose, got 'joint'"},
           {"--kind cfg", 2, "--count is required"},
           {"--kind cfg --count 0", 2, "--count: 0 is outside"},
           {"--kind cfg --count 5 --hardest-of 3", 2, "--hardest-of 3 is smaller than --count 5"},
           {"--kind xy --count 2 --goal-tolerance -1", 2, "--goal-tolerance: -1"},
           {"--kind cfg --count 2 --units 7", 2, "--units: 7 is not even"},
           {"--kind cfg --count 2 --scene /nonexistent.xml", 1, "does not exist"}}) {
    const auto r = runMpm("tasks " + b.args + " --out " + out);
    EXPECT_EQ(r.exit_code, b.code) << b.args << ": " << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << b.args;
  }
  const auto r = runMpm("tasks --kind cfg --count 2 --out /nonexistent/dir/t.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write '/nonexistent/dir/t.json'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mpm::test
