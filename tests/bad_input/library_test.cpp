// Bad input the command line cannot give: MJCF strings, task-set text, out-of-range options
// of the search and the lattice planner called as libraries. Each is an exception naming the
// input and the value (docs/DESIGN.md: misuse and bad input throw, outcomes are values).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mjcf.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/scene.h"
#include "mpm/search/best_first_search.h"
#include "mpm/tasks/task_set.h"

namespace mpm::test {
namespace {

template <typename Error, typename F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return "";
}

TEST(BadInputLibrary, MjcfStringsThatAreNotArms) {
  using mujoco::Scene;
  using mujoco::SceneError;
  using mujoco::SceneSource;
  EXPECT_NE(messageOf<SceneError>([] { Scene::load(SceneSource::fromString("<mujoco><bad")); })
                .find("cannot load inline MJCF"),
            std::string::npos);
  EXPECT_NE(messageOf<SceneError>([] { Scene::load(SceneSource::fromString("")); })
                .find("no scene given"),
            std::string::npos);
  std::string slide = planarArm(2, 1.0, "");
  slide.replace(slide.find("type=\"hinge\" axis=\"0 0 1\" limited=\"true\""), 41,
                "type=\"slide\" axis=\"1 0 0\" limited=\"true\"");
  EXPECT_NE(messageOf<SceneError>([&] { Scene::load(SceneSource::fromString(slide)); })
                .find("inline MJCF: joint 'joint2' is a slide joint"),
            std::string::npos);
  SceneSource wrong_site = SceneSource::fromString(planarArm(2, 1.0, ""));
  wrong_site.site = "wrist";
  EXPECT_NE(messageOf<SceneError>([&] { Scene::load(wrong_site); })
                .find("no site named 'wrist' (sites: 'ee')"),
            std::string::npos);
}

TEST(BadInputLibrary, TaskSetTextNamesTheField) {
  const std::string head = R"({"format": "mpm-task-set", "version": 1, "scene": {"joints": 2, )";
  EXPECT_EQ(messageOf<TaskFileError>([&] { parseTaskSet(head + R"("units": 7}, "tasks": []})", "t"); }),
            "t: scene.units: expected an even integer >= 4, got 7");
  EXPECT_EQ(messageOf<TaskFileError>([&] {
              parseTaskSet(head + R"("units": 8}, "tasks": [{"id": 0, "kind": "xy", )"
                                  R"("start": [0, 0], "goal_xy": [1, 1], "tolerance": -1}]})",
                           "t");
            }),
            "t: tasks[0].tolerance: must be >= 0, got -1");
  EXPECT_EQ(messageOf<TaskFileError>([&] { parseTaskSet(head + R"("units": 8}})", "t"); }),
            "t: tasks: missing");
  EXPECT_EQ(messageOf<TaskFileError>([&] { loadTaskSet("/nonexistent/t.json"); }),
            "task file '/nonexistent/t.json' cannot be read");
}

TEST(BadInputLibrary, SearchAndPlannerOptionsOutOfRange) {
  const auto scene = mujoco::Scene::load(mujoco::SceneSource::fromString(planarArm(2, 1.0, "")));
  const Lattice lattice(16, scene->jointRanges());
  const auto checker = mujoco::makeArmChecker(scene);
  LatticeTask task{{0, 0}, ConfigurationGoal{{1, 1}}};
  LatticePlannerOptions options;
  options.search.weight = std::nan("");
  EXPECT_NE(messageOf<std::invalid_argument>([&] {
              planOnLattice(lattice, *checker, scene->reach(), task, options);
            }).find("weight must be a finite number >= 1, got nan"),
            std::string::npos);
  options.search.weight = 1.0;
  task.start = {0, 99};
  EXPECT_NE(messageOf<std::invalid_argument>([&] {
              planOnLattice(lattice, *checker, scene->reach(), task, options);
            }).find("start (0, 99): joint 1 'joint2' value 99 is outside [-8, 8]"),
            std::string::npos);
  EXPECT_EQ(messageOf<std::invalid_argument>([&] { Lattice(3, scene->jointRanges()); }),
            "units must be an even number >= 4, got 3");
}

}  // namespace
}  // namespace mpm::test
