// Position and pose goals end to end: `mpm tasks` writes them (format version 2), `mpm plan`
// plans them from --goal-xyz and --goal-pose and writes them in its JSON, `mpm replay`
// reads that JSON back, `mpm bench` runs them with the lattice and sampling planners, and
// a goal out of reach is an outcome that names the option.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_command.h"
#include "spatial_arm.h"

namespace mpm::test {
namespace {

namespace fs = std::filesystem;

class SpatialGoalsCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mpm_spatial_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    std::ofstream(path("arm.xml")) << goalArm3(spatialSphere("ball", 0.25, 0.2, 0.35, 0.08));
    scene_ = "--scene " + path("arm.xml") + " --units 32";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static nlohmann::json readJson(const std::string& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
  }
  static std::string joined(const nlohmann::json& values, double scale = 1.0) {
    std::ostringstream out;
    out.precision(17);
    for (std::size_t i = 0; i < values.size(); ++i) {
      out << (i ? "," : "") << values[i].get<double>() * scale;
    }
    return out.str();
  }

  fs::path dir_;
  std::string scene_;
};

TEST_F(SpatialGoalsCommand, TasksPlanAndReplayRoundTrip) {
  auto r = runMpm("tasks " + scene_ + " --kind xyz --count 3 --seed 4 --solvable --out " +
                  path("xyz.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto set = readJson(path("xyz.json"));
  EXPECT_EQ(set["version"], 2);
  ASSERT_EQ(set["tasks"].size(), 3u);
  const auto& task = set["tasks"][0];
  EXPECT_EQ(task["kind"], "xyz");
  ASSERT_EQ(task["goal_xyz"].size(), 3u);
  // The same seed, the same bytes.
  r = runMpm("tasks " + scene_ + " --kind xyz --count 3 --seed 4 --solvable --out " +
             path("again.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream a(path("xyz.json")), b(path("again.json"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
            std::string(std::istreambuf_iterator<char>(b), {}));

  const std::string start = joined(task["start"], 2 * M_PI / 32);
  r = runMpm("plan " + scene_ + " --start " + start + " --goal-xyz " + joined(task["goal_xyz"]) +
             " --goal-tolerance 0.05 --planner wastar --json --path-out " + path("plan.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_EQ(plan["status"], "solved");
  EXPECT_EQ(plan["request"]["goal_xyz"], task["goal_xyz"]);
  EXPECT_EQ(plan["request"]["goal_tolerance"], 0.05);
  // mpm replay reads the plan back (plan_reader) and finds it free.
  r = runMpm("replay --scene " + path("arm.xml") + " --path " + path("plan.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;

  r = runMpm("tasks " + scene_ + " --kind pose --count 2 --seed 4 --orientation-tolerance 0.3 " +
             "--out " + path("pose.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto poses = readJson(path("pose.json"));
  const auto& pose = poses["tasks"][0];
  EXPECT_EQ(pose["kind"], "pose");
  EXPECT_EQ(pose["orientation_tolerance"], 0.3);
  ASSERT_EQ(pose["goal_quat"].size(), 4u);
  double norm = 0.0;
  for (const auto& v : pose["goal_quat"]) norm += v.get<double>() * v.get<double>();
  EXPECT_NEAR(norm, 1.0, 1e-12);
  // A pose goal with a non-unit quaternion means its direction: the JSON has it normalised.
  r = runMpm("plan " + scene_ + " --start " + joined(pose["start"], 2 * M_PI / 32) +
             " --goal-pose " + joined(pose["goal_xyz"]) + "," + joined(pose["goal_quat"], 2.0) +
             " --orientation-tolerance 0.3 --planner wastar --json --path-out " +
             path("pose_plan.json"));
  ASSERT_NE(r.out, "") << r.err;
  const auto pose_plan = nlohmann::json::parse(r.out);
  ASSERT_EQ(pose_plan["request"]["goal_pose"].size(), 7u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(pose_plan["request"]["goal_pose"][3 + k].get<double>(),
                pose["goal_quat"][k].get<double>(), 1e-12);
  }
  EXPECT_EQ(pose_plan["request"]["orientation_tolerance"], 0.3);
  r = runMpm("replay --scene " + path("arm.xml") + " --path " + path("pose_plan.json"));
  EXPECT_NE(r.exit_code, 9) << r.err;  // the file reads back, whatever the plan's status
}

TEST_F(SpatialGoalsCommand, BenchRunsLatticeAndSamplingPlannersOnTheSameTasks) {
  auto r = runMpm("tasks " + scene_ + " --kind xyz --count 2 --seed 2 --solvable --out " +
                  path("xyz.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runMpm("bench --scene " + path("arm.xml") + " --tasks " + path("xyz.json") +
             " --planners lattice-wastar,rrtconnect --time-limit 5 --checks-per-step 8 --out " +
             path("bench"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(fs::exists(path("bench/results.db"))) << r.out;
}

TEST_F(SpatialGoalsCommand, GoalsOutOfReachNameTheOption) {
  const auto r = runMpm("plan " + scene_ + " --start 0,0,0 --goal-xyz 0,0,5");
  EXPECT_EQ(r.exit_code, 8) << r.err;
  EXPECT_NE(r.err.find("--goal-xyz 0,0,5: goal point (0, 0, 5)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("beyond the arm's reach"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mpm::test
