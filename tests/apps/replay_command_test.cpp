// `mpm replay` end to end: a plan checked once per move passes through a thin plate that
// the replay's sub-steps find; the plan checked 8 times per move is clean.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.h"

namespace mpm::test {
namespace {

// A plate 2 cm thick standing radially at 11.25 degrees, 1.5 to 1.9 from the base: at 16
// units a turn, joint 1 = 0 and 22.5 degrees are clear of it, the move between them is not.
const char kObstacles[] =
    "<geom name=\"plate\" type=\"box\" size=\"0.2 0.01 0.3\" pos=\"1.66733 0.331653 0\" "
    "euler=\"0 0 11.25\"/>";

class ReplayCommand : public SceneFileTest {
 protected:
  ReplayCommand() : SceneFileTest(kObstacles) {}
  // Joint 1 from 0 to 45 degrees, straight arm, checked `checks` times per move.
  std::string plan(int checks) {
    const std::string out = file("plan" + std::to_string(checks) + ".json");
    const auto r = runMpm("plan --scene " + scene_ + " --units 16 --checks-per-step " +
                          std::to_string(checks) +
                          " --start 0,0 --goal 0.78539816339744828,0 --path-out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    return out;
  }
};

TEST_F(ReplayCommand, FindsTheContactOfAPlanCheckedOncePerMove) {
  const std::string one = plan(1);
  std::ifstream in(one);
  EXPECT_EQ(nlohmann::json::parse(in)["path_units"].size(), 3u);  // straight through
  auto r = runMpm("replay --scene " + scene_ + " --path " + one);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("contact at step 0 sub-step 32: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plate"), std::string::npos);
  EXPECT_NE(r.out.find("collides: "), std::string::npos);
  EXPECT_NE(r.out.find("of 129 configurations (2 steps x 64 sub-steps, and the goal)"),
            std::string::npos)
      << r.out;

  r = runMpm("replay --scene " + scene_ + " --path " + one + " --substeps 8 --json");
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["clean"], false);
  EXPECT_EQ(j["configurations"], 17);
  ASSERT_FALSE(j["contacts"].empty());
  for (const auto& c : j["contacts"]) {
    EXPECT_EQ(c["step"], 0);
    EXPECT_TRUE(c["geom1"] == "plate" || c["geom2"] == "plate") << c;
    EXPECT_GE(c["depth"].get<double>(), 0.0);
    EXPECT_EQ(c["exact"], false);  // MuJoCo's
  }
}

TEST_F(ReplayCommand, APlanCheckedEightTimesPerMoveIsClean) {
  const std::string eight = plan(8);
  const auto r = runMpm("replay --scene " + scene_ + " --path " + eight);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("clean: no contact in "), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // the plan's scene is this one: no note
}

// Link 2 swept through a table with both ends outside (joint 1 from -8 to 8 units of 256,
// the arm straight), where MuJoCo 2.2.2 reports no contact: every configuration has one,
// found by the exact capsule-box test, and the report says so.
class ReplayThroughATable : public SceneFileTest {
 protected:
  ReplayThroughATable()
      : SceneFileTest("<geom name=\"table\" type=\"box\" size=\"0.2 0.8 0.3\" pos=\"1.35 0 0\"/>") {
  }
};

TEST_F(ReplayThroughATable, ReportsWhatOnlyTheExactTestFinds) {
  const std::string plan = file("through.json");
  std::ofstream(plan) << R"({"status": "solved", "cost": 16,
    "path": [[-0.19634954084936207, 0], [0.19634954084936207, 0]],
    "path_units": [[-8, 0], [8, 0]], "request": {"scene": ")"
                      << scene_ << R"(", "units": 256, "start_units": [-8, 0],
    "goal_units": [8, 0]}})";
  auto r = runMpm("replay --scene " + scene_ + " --path " + plan + " --substeps 8");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("contact at step 0 sub-step 4: link2_geom - table, depth 0.05 m (exact "
                       "capsule-box test)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("collides: 9 contacts in 9 of 9 configurations"), std::string::npos)
      << r.out;
  r = runMpm("replay --scene " + scene_ + " --path " + plan + " --substeps 8 --json");
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["contacts"].size(), 9u);
  for (const auto& c : j["contacts"]) {
    EXPECT_EQ(c["geom1"], "link2_geom");
    EXPECT_EQ(c["geom2"], "table");
    EXPECT_EQ(c["depth"], 0.05);
    EXPECT_EQ(c["exact"], true);
  }
}

TEST_F(ReplayCommand, InputErrorsHaveTheirOwnCode) {
  const std::string one = plan(1);
  const std::string unsolved = file("unsolved.json");
  std::ofstream(unsolved) << R"({"status": "no_path", "cost": null, "path": [],
    "path_units": [], "request": {"scene": "x", "units": 16, "start_units": [0, 0],
    "goal_units": [1, 0]}})";
  const std::string not_json = file("text.json");
  std::ofstream(not_json) << "steps: 3";
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const Case cases[] = {
      {"--path " + tempPath("missing.json"), 9, "cannot be read"},
      {"--path " + not_json, 9, "is not JSON"},
      {"--path " + unsolved, 9, "has no path (status no_path)"},
      {"--scene " + tempPath("none.xml") + " --path " + one, 9, "does not exist"},
      {"--path " + one + " --substeps 0", 2, "--substeps: 0 is outside"},
      {"", 2, "--path is required"},
  };
  for (const Case& c : cases) {
    const std::string scene = c.args.find("--scene") == 0 ? "" : "--scene " + scene_ + " ";
    const auto r = runMpm("replay " + scene + c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  // On another scene (the default one) the plan is replayed, with a note.
  const auto r = runMpm("replay --path " + one);
  EXPECT_NE(r.err.find("note: plan file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mpm::test
