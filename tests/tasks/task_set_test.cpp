#include "mpm/tasks/task_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace mpm {
namespace {

TaskSet sample() {
  TaskSet set;
  set.scene = {"robot 'r.xml' + map 'm.xml'", "r.xml", "m.xml", "", 2, 256};
  set.generator.kind = "cfg";
  set.generator.count = 2;
  set.generator.seed = 7;
  set.generator.solvable = true;
  set.generator.checks_per_step = 8;
  TaskRecord a;
  a.id = 0;
  a.task = {{0, 0}, ConfigurationGoal{{-57, 21}}};
  a.optimal_cost = 570;
  a.astar_expansions = 31000;
  TaskRecord b;
  b.id = 1;
  b.task = {{27, 102}, EndEffectorGoal{-1.455884, -1.031097, 0.05}};
  set.tasks = {a, b};
  return set;
}

std::string errorOf(const std::string& text) {
  try {
    parseTaskSet(text, "t.json");
  } catch (const TaskFileError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TaskSet, RoundTripsExactly) {
  const std::string text = toJson(sample());
  const TaskSet back = parseTaskSet(text, "t.json");
  EXPECT_EQ(toJson(back), text);
  ASSERT_EQ(back.tasks.size(), 2u);
  EXPECT_EQ(back.tasks[0].task.start, (LatticeConfig{0, 0}));
  EXPECT_EQ(std::get<ConfigurationGoal>(back.tasks[0].task.goal).config, (LatticeConfig{-57, 21}));
  EXPECT_EQ(*back.tasks[0].optimal_cost, 570.0);
  EXPECT_EQ(*back.tasks[0].astar_expansions, 31000u);
  const auto& xy = std::get<EndEffectorGoal>(back.tasks[1].task.goal);
  EXPECT_EQ(xy.x, -1.455884);
  EXPECT_EQ(xy.tolerance, 0.05);
  EXPECT_FALSE(back.tasks[1].optimal_cost.has_value());
  EXPECT_EQ(back.scene.joints, 2u);
  // One task a line: a diff of two task sets reads task by task.
  EXPECT_NE(text.find("\n    {\"id\":1,"), std::string::npos) << text;
}

TEST(TaskSet, ErrorsNameTheFieldAndValue) {
  const std::string good = toJson(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(errorOf("").find("t.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(good.substr(0, good.size() / 2)).find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("top level"), std::string::npos);
  EXPECT_NE(errorOf(with("mpm-task-set", "other")).find("format: expected \"mpm-task-set\""),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"version\": 1", "\"version\": 9"))
                .find("version: this mpm reads versions 1 to 2, got 9"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"joints\":2", "\"joints\":0")).find("scene.joints"), std::string::npos);
  EXPECT_NE(errorOf(with("\"units\":256", "\"units\":255"))
                .find("scene.units: expected an even integer >= 4, got 255"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"start\":[0,0]", "\"start\":[0]"))
                .find("tasks[0].start: expected 2 integers, got [0]"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"start\":[0,0]", "\"start\":[0,0.5]"))
                .find("tasks[0].start: expected integers"),
            std::string::npos);
  EXPECT_NE(
      errorOf(with("\"kind\":\"cfg\",\"start\"", "\"kind\":\"joint\",\"start\""))
          .find("tasks[0].kind: expected \"cfg\", \"xy\", \"xyz\" or \"pose\", got \"joint\""),
      std::string::npos);
  EXPECT_NE(errorOf(with("\"goal\":[-57,21],", "")).find("tasks[0].goal: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(with("-1.455884", "\"a\"")).find("tasks[1].goal_xy: expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"tolerance\":0.05", "\"tolerance\":-1"))
                .find("tasks[1].tolerance: must be >= 0"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"id\":1,", "")).find("tasks[1].id: missing"), std::string::npos);
}

// Found by fuzz/task_set_fuzzer.cpp: a number JSON cannot hold escaped as nlohmann's
// out_of_range instead of a TaskFileError, and integers past int's range were wrapped
// (units 4294967552 read as 256).
// OMPL's horn starts at pi / 10 a joint: 12.8 units at 256, written exactly beside the
// nearest lattice value 13; its goal's pi - 0.001 is 127.96 units, nearest -128 the short way.
TEST(TaskSet, ExactRadiansRoundTripBesideTheirLatticeValues) {
  TaskSet set = sample();
  set.tasks.pop_back();
  set.tasks[0].task = {{0, 13}, ConfigurationGoal{{-128, 0}}};
  set.tasks[0].start_radians = std::vector<double>{0.0, M_PI / 10};
  set.tasks[0].goal_radians = std::vector<double>{M_PI - 0.001, 0.0};
  const std::string text = toJson(set);
  const TaskSet back = parseTaskSet(text, "t.json");
  EXPECT_EQ(toJson(back), text);
  ASSERT_TRUE(back.tasks[0].start_radians.has_value());
  EXPECT_EQ(*back.tasks[0].start_radians, (std::vector<double>{0.0, M_PI / 10}));
  EXPECT_EQ(*back.tasks[0].goal_radians, (std::vector<double>{M_PI - 0.001, 0.0}));
  // Without them a task has none.
  EXPECT_FALSE(parseTaskSet(toJson(sample()), "t.json").tasks[0].start_radians.has_value());
}

TEST(TaskSet, ExactRadiansMustLieWithinHalfAUnitOfTheLatticeValue) {
  TaskSet set = sample();
  set.tasks.pop_back();
  set.tasks[0].start_radians = std::vector<double>{0.0, 0.0};
  const std::string good = toJson(set);
  auto with = [&](const std::string& to) {
    std::string text = good;
    const std::string from = "\"start_radians\":[0.0,0.0]";
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << text;
    return errorOf(text.replace(at, from.size(), to));
  };
  // 0.4 units is near enough, 0.6 is not (one unit is 2 pi / 256 = 0.0245 rad).
  EXPECT_EQ(with("\"start_radians\":[0.0,0.0098]"), "(no error)");
  EXPECT_NE(with("\"start_radians\":[0.0,0.0147]")
                .find("t.json: tasks[0].start_radians: joint 2 value 0.0147 rad is 0.5989"),
            std::string::npos);
  EXPECT_NE(with("\"start_radians\":[0.0]").find("expected 2 numbers, got [0.0]"),
            std::string::npos);
  EXPECT_NE(with("\"start_radians\":[0.0,\"x\"]").find("expected a finite number"),
            std::string::npos);
  // An xy task has no goal configuration to give exactly.
  TaskSet xy = sample();
  xy.tasks.erase(xy.tasks.begin());
  std::string text = toJson(xy);
  text.insert(text.find("\"tolerance\""), "\"goal_radians\":[0,0],");
  EXPECT_NE(errorOf(text).find("tasks[0].goal_radians: only a cfg task has a goal configuration"),
            std::string::npos)
      << errorOf(text);
}

TEST(TaskSet, OutOfRangeNumbersAreErrorsNotWrapped) {
  const std::string good = toJson(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    return t.replace(t.find(from), from.size(), to);
  };
  EXPECT_NE(errorOf(with("570.0", "1e400")).find("t.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(with("\"units\":256", "\"units\":4294967552")).find("scene.units"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"joints\":2", "\"joints\":4294967298")).find("scene.joints"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"version\": 1", "\"version\": 4294967297")).find("version"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"id\":1,", "\"id\":2147483648,")).find("tasks[1].id"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"start\":[0,0]", "\"start\":[0,-2147483649]"))
                .find("tasks[0].start: expected integers"),
            std::string::npos);
  EXPECT_EQ(parseTaskSet(with("\"start\":[0,0]", "\"start\":[0,-2147483648]"), "t.json")
                .tasks[0]
                .task.start[1],
            -2147483648);
}

TEST(TaskSet, RejectsASetForAnotherRobot) {
  const TaskSet set = sample();
  EXPECT_NO_THROW(requireCompatible(set, 2, 256, "t.json"));
  try {
    requireCompatible(set, 3, 256, "t.json");
    FAIL();
  } catch (const TaskFileError& e) {
    EXPECT_NE(
        std::string(e.what()).find("t.json: scene.joints: the tasks are for an arm of 2 joints"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(requireCompatible(set, 2, 128, "t.json"), TaskFileError);
  EXPECT_THROW(loadTaskSet("/nonexistent/tasks.json"), TaskFileError);
}

class PaperImport : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = (std::filesystem::temp_directory_path() /
             ("mpm_scen_" + std::to_string(getpid()) + ".scen"))
                .string();
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_;
};

TEST_F(PaperImport, ReadsBothKinds) {
  // The paper's files have no trailing newline.
  TaskSet cfg = importPaperTasks(
      write("2\n     0     0   -57    21    570.000000\n   23 -51 -95 23 434.0"), true);
  ASSERT_EQ(cfg.tasks.size(), 2u);
  EXPECT_EQ(cfg.scene.joints, 2u);
  EXPECT_EQ(std::get<ConfigurationGoal>(cfg.tasks[1].task.goal).config, (LatticeConfig{-95, 23}));
  EXPECT_EQ(*cfg.tasks[0].optimal_cost, 570.0);
  TaskSet xy =
      importPaperTasks(write("2\n    27   102     -1.455884     -1.031097    567.000000"), false);
  ASSERT_EQ(xy.tasks.size(), 1u);
  EXPECT_EQ(std::get<EndEffectorGoal>(xy.tasks[0].task.goal).y, -1.031097);
  EXPECT_FALSE(xy.tasks[0].optimal_cost.has_value());
  // And it survives a trip through our own format.
  EXPECT_EQ(toJson(parseTaskSet(toJson(xy), "x")), toJson(xy));
}

TEST_F(PaperImport, BadLinesNameTheLine) {
  auto errorOfFile = [&](const std::string& text) {
    try {
      importPaperTasks(write(text), true);
    } catch (const TaskFileError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(errorOfFile("two\n1 2 3 4 5").find("line 1: expected the joint count"),
            std::string::npos);
  EXPECT_NE(errorOfFile("3\n1 2 3 4 5 6 7\n1 2 3")
                .find("line 3: expected 7 (cfg) or 6 (xy) fields, got 3"),
            std::string::npos);
  EXPECT_NE(errorOfFile("2\n1 2 x 4 5").find("line 2: field 3: 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOfFile("2\n1 2.5 3 4 5").find("line 2: field 2: '2.5' is not an integer"),
            std::string::npos);
  EXPECT_NE(errorOfFile("2\n").find("no tasks"), std::string::npos);
  // Found by fuzz/paper_tasks_fuzzer.cpp: converting it to int was undefined behaviour.
  EXPECT_NE(
      errorOfFile("2\n9323599991 2 3 2 35").find("line 2: field 1: '9323599991' is out of range"),
      std::string::npos);
}

// The paper's own files, where the shared folder is beside the checkout.
TEST(PaperFiles, ImportWhenPresent) {
  const std::string dir = MPM_PAPER_DATA_DIR;
  if (!std::filesystem::exists(dir + "/4_hard.scen")) GTEST_SKIP() << "no " << dir;
  EXPECT_EQ(importPaperTasks(dir + "/4_hard.scen", true).tasks.size(), 202u);
  EXPECT_EQ(importPaperTasks(dir + "/4_2-dof_pos_hard.scen", true).tasks.size(), 64u);
  EXPECT_EQ(importPaperTasks(dir + "/3-dof_hard.scen", false).tasks.size(), 100u);
  EXPECT_EQ(importPaperTasks(dir + "/4-dof_hard.scen", false).scene.joints, 4u);
}

}  // namespace
}  // namespace mpm

namespace mpm {
namespace {

TaskSet spatialSample() {
  TaskSet set = sample();
  set.scene.joints = 2;
  TaskRecord c;
  c.id = 2;
  c.task = {{1, 2}, PositionGoal{0.3, -0.1, 0.4, 0.02}};
  TaskRecord d;
  d.id = 3;
  d.task = {{3, 4}, PoseGoal{0.3, -0.1, 0.4, 0.05, {0.5, 0.5, 0.5, 0.5}, 0.2}};
  set.tasks.push_back(c);
  set.tasks.push_back(d);
  return set;
}

TEST(TaskSet, PositionAndPoseTasksRoundTripAsVersion2) {
  // Sets of cfg and xy tasks stay version 1; with xyz or pose tasks they are version 2.
  EXPECT_NE(toJson(sample()).find("\"version\": 1,"), std::string::npos);
  const std::string text = toJson(spatialSample());
  EXPECT_NE(text.find("\"version\": 2,"), std::string::npos);
  const TaskSet back = parseTaskSet(text, "t.json");
  EXPECT_EQ(toJson(back), text);
  const auto& xyz = std::get<PositionGoal>(back.tasks[2].task.goal);
  EXPECT_EQ(xyz.z, 0.4);
  EXPECT_EQ(xyz.tolerance, 0.02);
  const auto& pose = std::get<PoseGoal>(back.tasks[3].task.goal);
  EXPECT_EQ(pose.orientation, (std::array<double, 4>{0.5, 0.5, 0.5, 0.5}));
  EXPECT_EQ(pose.orientation_tolerance, 0.2);
  EXPECT_STREQ(taskKind(back.tasks[2].task.goal), "xyz");
  EXPECT_STREQ(taskKind(back.tasks[3].task.goal), "pose");
  // A non-unit quaternion is read as its direction.
  const TaskSet scaled = parseTaskSet(
      [&] {
        std::string t = text;
        return t.replace(t.find("[0.5,0.5,0.5,0.5]"), 17, "[1,1,1,1]");
      }(),
      "t.json");
  EXPECT_EQ(std::get<PoseGoal>(scaled.tasks[3].task.goal).orientation,
            (std::array<double, 4>{0.5, 0.5, 0.5, 0.5}));
}

TEST(TaskSet, MalformedSpatialTasksNameTheField) {
  const std::string good = toJson(spatialSample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(errorOf(with("\"version\": 2", "\"version\": 1"))
                .find("tasks[2].kind: \"xyz\" tasks need version 2 of the format, the file is "
                      "version 1"),
            std::string::npos);
  EXPECT_NE(errorOf(with("[0.5,0.5,0.5,0.5]", "[0,0,0,0]"))
                .find("t.json: tasks[3].goal_quat: is zero, not an orientation: [0,0,0,0]"),
            std::string::npos)
      << errorOf(with("[0.5,0.5,0.5,0.5]", "[0,0,0,0]"));
  EXPECT_NE(errorOf(with("[0.5,0.5,0.5,0.5]", "[0.5,0.5,0.5]"))
                .find("tasks[3].goal_quat: expected [qw, qx, qy, qz], got [0.5,0.5,0.5]"),
            std::string::npos);
  EXPECT_NE(errorOf(with("[0.5,0.5,0.5,0.5]", "[0.5,\"nan\",0.5,0.5]"))
                .find("tasks[3].goal_quat: expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"goal_xyz\":[0.3,-0.1,0.4],\"tolerance\":0.02", "\"tolerance\":0.02"))
                .find("tasks[2].goal_xyz: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(with("[0.3,-0.1,0.4],\"tolerance\":0.02", "[0.3,-0.1],\"tolerance\":0.02"))
                .find("tasks[2].goal_xyz: expected [x, y, z], got [0.3,-0.1]"),
            std::string::npos);
  EXPECT_NE(errorOf(with("\"orientation_tolerance\":0.2", "\"orientation_tolerance\":-0.2"))
                .find("tasks[3].orientation_tolerance: must be >= 0, got -0.2"),
            std::string::npos);
}

}  // namespace
}  // namespace mpm
