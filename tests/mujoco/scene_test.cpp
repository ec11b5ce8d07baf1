#include "mpm/mujoco/scene.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mjcf.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

using test::planarArm;

class SceneTest : public test::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    dir_ = std::filesystem::temp_directory_path() /
           ("mpm_scene_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    MujocoTest::TearDown();
  }
  std::string write(const std::string& name, const std::string& text) {
    const auto path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The message of the SceneError that loading `source` throws.
  static std::string errorOf(const SceneSource& source) {
    try {
      Scene::load(source);
    } catch (const SceneError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no SceneError for " << source.describe();
    return "";
  }
  std::filesystem::path dir_;
};

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST_F(SceneTest, FindsTheArm) {
  auto scene = Scene::load(SceneSource::fromString(planarArm(3, 2.0 / 3, "")));
  ASSERT_EQ(scene->dof(), 3u);
  EXPECT_EQ(scene->joints()[0].name, "joint1");
  EXPECT_TRUE(scene->joints()[0].wraps);
  for (int i = 1; i < 3; ++i) {
    EXPECT_FALSE(scene->joints()[i].wraps);
    EXPECT_NEAR(scene->joints()[i].lower, -M_PI, 1e-9);
    EXPECT_NEAR(scene->joints()[i].upper, M_PI, 1e-9);
    EXPECT_EQ(scene->joints()[i].qpos_address, i);
  }
  EXPECT_EQ(scene->siteName(), "ee");
  ASSERT_EQ(scene->reach().from_joint.size(), 3u);
  EXPECT_NEAR(scene->reach().from_joint[0], 2.0, 1e-12);
  EXPECT_NEAR(scene->reach().from_joint[1], 4.0 / 3, 1e-12);
  EXPECT_NEAR(scene->reach().from_joint[2], 2.0 / 3, 1e-12);
  EXPECT_NEAR(scene->reach().base[0], 0.0, 1e-12);
  const Lattice lattice(256, scene->jointRanges());
  EXPECT_EQ(lattice.minIndex(1), -128);
  EXPECT_EQ(lattice.maxIndex(1), 128);
  EXPECT_THROW(Lattice(3, scene->jointRanges()), std::invalid_argument);
  EXPECT_THROW(Lattice(10 + 1, scene->jointRanges()), std::invalid_argument);
}

TEST_F(SceneTest, ChoosesTheSite) {
  std::string xml = planarArm(2, 1.0, "");
  // A second site, on the first link.
  const std::string extra = "<site name=\"elbow\" pos=\"1 0 0\"/>";
  std::string two = xml;
  two.insert(two.find("<body name=\"link2\""), extra);
  EXPECT_EQ(Scene::load(SceneSource::fromString(two))->siteName(), "ee");

  SceneSource named = SceneSource::fromString(two);
  named.site = "ee";
  EXPECT_EQ(Scene::load(named)->siteName(), "ee");
  named.site = "wrist";
  const std::string unknown = errorOf(named);
  EXPECT_TRUE(contains(unknown, "'wrist'"));
  EXPECT_TRUE(contains(unknown, "'elbow', 'ee'"));
  named.site = "elbow";  // the elbow does not move with the last joint
  EXPECT_TRUE(contains(errorOf(named), "does not move with the last joint"));

  std::string only = xml;
  only.replace(only.find("name=\"ee\""), 9, "name=\"tip\"");
  EXPECT_EQ(Scene::load(SceneSource::fromString(only))->siteName(), "tip");

  std::string ambiguous = only;
  ambiguous.insert(ambiguous.find("<body name=\"link2\""), extra);
  const std::string message = errorOf(SceneSource::fromString(ambiguous));
  EXPECT_TRUE(contains(message, "'elbow', 'tip'"));

  std::string none = xml;
  none.erase(none.find("<site"), none.find("/>", none.find("<site")) + 2 - none.find("<site"));
  EXPECT_TRUE(contains(errorOf(SceneSource::fromString(none)), "no sites"));
}

TEST_F(SceneTest, RejectsWhatIsNotAnArm) {
  EXPECT_TRUE(contains(errorOf(SceneSource::fromString(
                           "<mujoco><worldbody><geom size=\"1\"/></worldbody></mujoco>")),
                       "no hinge joints"));
  std::string slide = planarArm(2, 1.0, "");
  slide.replace(slide.find("type=\"hinge\""), 12, "type=\"slide\"");
  EXPECT_TRUE(contains(errorOf(SceneSource::fromString(slide)), "joint 'joint1' is a slide joint"));
  std::string ball = planarArm(2, 1.0, "");
  const std::string hinge2 = "type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"-180 180\"";
  ball.replace(ball.find(hinge2), hinge2.size(), "type=\"ball\"");
  EXPECT_TRUE(contains(errorOf(SceneSource::fromString(ball)), "ball joint"));
  const std::string free_body = planarArm(
      2, 1.0, "<body name=\"crate\" pos=\"1 1 1\"><freejoint/><geom size=\"0.1\"/></body>");
  EXPECT_TRUE(contains(errorOf(SceneSource::fromString(free_body)), "'crate' is free-floating"));
  const std::string two_arms =
      "<mujoco><worldbody><body><joint name=\"a\" axis=\"0 0 1\"/><geom size=\"0.1\"/></body>"
      "<body><joint name=\"b\" axis=\"0 0 1\"/><geom size=\"0.1\"/><site name=\"ee\"/></body>"
      "</worldbody></mujoco>";
  EXPECT_TRUE(contains(errorOf(SceneSource::fromString(two_arms)), "one chain"));
}

// What couples joints or makes the chain too long for the lattice's key is refused, the
// element and what it couples named.
TEST_F(SceneTest, RejectsTendonsEqualitiesAndTooManyJoints) {
  const std::string arm = planarArm(3, 0.5, "");
  auto with = [&](const std::string& element) {
    std::string xml = arm;
    return xml.insert(xml.rfind("</mujoco>"), element);
  };
  const std::string tendon = errorOf(SceneSource::fromString(
      with("<tendon><fixed name=\"coupler\"><joint joint=\"joint2\" coef=\"1\"/>"
           "<joint joint=\"joint3\" coef=\"-1\"/></fixed></tendon>")));
  EXPECT_TRUE(
      contains(tendon, "inline MJCF: tendon 'coupler' couples joint 'joint2', joint 'joint3'"));
  const std::string joint_equality = errorOf(SceneSource::fromString(
      with("<equality><joint name=\"mimic\" joint1=\"joint3\" joint2=\"joint2\"/></equality>")));
  EXPECT_TRUE(contains(joint_equality,
                       "equality constraint 'mimic' ties joint 'joint3' to joint 'joint2'"));
  const std::string weld =
      errorOf(SceneSource::fromString(with("<equality><weld body1=\"link3\"/></equality>")));
  EXPECT_TRUE(contains(weld, "equality constraint '0' ties body 'link3' to body 'world'"));

  // Eight hinges: the eighth is named. Seven load.
  const std::string seven = planarArm(static_cast<int>(Scene::kMaxJoints), 0.25, "");
  EXPECT_EQ(Scene::load(SceneSource::fromString(seven))->dof(), Scene::kMaxJoints);
  const std::string eight = errorOf(SceneSource::fromString(planarArm(8, 0.25, "")));
  EXPECT_TRUE(contains(eight, "joint 'joint8' is hinge 8 of 8; mpm plans for up to 7 joints"));
}

TEST_F(SceneTest, BadFilesNameTheFile) {
  const std::string missing = (dir_ / "nope.xml").string();
  std::string m = errorOf(SceneSource::fromFile(missing));
  EXPECT_TRUE(contains(m, missing));
  EXPECT_TRUE(contains(m, "does not exist"));
  EXPECT_TRUE(contains(errorOf(SceneSource::fromFile(write("empty.xml", ""))), "is empty"));
  EXPECT_TRUE(contains(errorOf(SceneSource::fromFile(dir_.string())), "not a regular file"));
  const std::string broken = write("broken.xml", "<mujoco><worldbody><geom size=\"1\"</worldbody>");
  m = errorOf(SceneSource::fromFile(broken));
  EXPECT_TRUE(contains(m, broken));
  EXPECT_TRUE(contains(m, "XML"));
  const std::string robot = write("robot.xml", planarArm(2, 1.0, ""));
  m = errorOf(SceneSource::fromParts(robot, broken));
  EXPECT_TRUE(contains(m, broken));
  EXPECT_TRUE(contains(m, robot));
  EXPECT_TRUE(contains(errorOf(SceneSource::fromParts(robot, missing)), missing));
  EXPECT_TRUE(contains(errorOf(SceneSource{{}, {}, robot, {}, {}}), "without a robot"));
  EXPECT_TRUE(contains(errorOf(SceneSource{}), "no scene given"));
}

TEST_F(SceneTest, ComposesRobotAndMap) {
  const std::string robot = write("robot.xml", planarArm(2, 1.0, ""));
  const std::string map =
      write("map.xml", "<mujoco model=\"m\"><worldbody>" + test::sphere("ball", 1.5, 0, 0.2) +
                           test::box("crate", -1.5, 0, 0.1, 0.1) + "</worldbody></mujoco>");
  auto scene = Scene::load(SceneSource::fromParts(robot, map));
  EXPECT_EQ(scene->model().ngeom, 4);
  EXPECT_EQ(scene->dof(), 2u);
  EXPECT_GE(mj_name2id(&scene->model(), mjOBJ_GEOM, "ball"), 0);
  EXPECT_TRUE(contains(scene->source().describe(), "map '" + map + "'"));
  // A name in both files is MuJoCo's "repeated name" error, with both files named.
  const std::string clash = write("clash.xml",
                                  "<mujoco><worldbody><geom name=\"link1_geom\" size=\"0.1\" "
                                  "pos=\"0 3 0\"/></worldbody></mujoco>");
  const std::string m = errorOf(SceneSource::fromParts(robot, clash));
  EXPECT_TRUE(contains(m, "repeated name"));
  EXPECT_TRUE(contains(m, clash));
}

}  // namespace
}  // namespace mpm::mujoco
