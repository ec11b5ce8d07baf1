#include "mpm/mujoco/plan_replay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mjcf.h"
#include "mujoco_fixture.h"
#include "raw_mujoco.h"

namespace mpm::mujoco {
namespace {

// A thin plate standing radially at 11.25 degrees, out where link 2 sweeps: the lattice
// values 0 and 22.5 degrees of joint 1 (16 units a turn) are clear of it, the move between
// them is not.
std::shared_ptr<const Scene> plateScene() {
  const double a = M_PI / 16;
  std::ostringstream plate;
  plate << "<geom name=\"plate\" type=\"box\" size=\"0.2 0.01 0.3\" pos=\"" << 1.7 * std::cos(a)
        << " " << 1.7 * std::sin(a) << " 0\" euler=\"0 0 11.25\"/>";
  return Scene::load(SceneSource::fromString(test::planarArm(2, 1.0, plate.str())));
}

class PlanReplayTest : public test::MujocoTest {};

TEST_F(PlanReplayTest, FindsTheContactBetweenLatticeSteps) {
  CollisionChecker checker(plateScene());
  const double step = M_PI / 8;
  const std::vector<std::vector<double>> path = {{0.0, 0.0}, {step, 0.0}, {2 * step, 0.0}};
  for (const auto& q : path) EXPECT_FALSE(checker.isColliding(q.data()));
  const ReplayReport report = replayPlan(checker, path, 64);
  EXPECT_EQ(report.configurations, 2u * 64u + 1u);
  ASSERT_FALSE(report.clean());
  for (const ReplayContact& c : report.contacts) {
    EXPECT_EQ(c.step, 0u);
    EXPECT_GT(c.substep, 0);
    // MuJoCo orders a pair by geom type: the capsule before the box.
    EXPECT_EQ(c.contact.geom1, "link2_geom");
    EXPECT_EQ(c.contact.geom2, "plate");
    EXPECT_GE(c.contact.depth, 0.0);
    EXPECT_FALSE(c.contact.exact);  // MuJoCo sees the plate
  }
  // Half way through the move the link runs through the plate's middle.
  bool middle = false;
  for (const ReplayContact& c : report.contacts) middle |= c.substep == 32;
  EXPECT_TRUE(middle);
}

// Link 2 swept through the `table` map's table, both ends outside it all the way (joint 1
// from -0.2 to 0.2 rad, the arm straight): raw MuJoCo 2.2.2 misses every configuration, the
// replay reports each, found by the exact test, at the depth of the radius.
TEST_F(PlanReplayTest, ReportsTheCapsulesThroughABoxThatMujocoMisses) {
  const auto scene = Scene::load(
      SceneSource::fromString(test::planarArm(2, 1.0, test::box("table", 1.35, 0.0, 0.2, 0.8))));
  CollisionChecker checker(scene);
  test::RawMujoco raw(scene);
  const std::vector<std::vector<double>> path = {{-0.2, 0.0}, {0.2, 0.0}};
  const ReplayReport report = replayPlan(checker, path, 8);
  ASSERT_EQ(report.configurations, 9u);
  ASSERT_EQ(report.contacts.size(), 9u);
  for (std::size_t i = 0; i < report.contacts.size(); ++i) {
    const ReplayContact& c = report.contacts[i];
    EXPECT_EQ(c.step, i < 8 ? 0u : 1u);
    EXPECT_EQ(c.substep, i < 8 ? static_cast<int>(i) : 0);
    EXPECT_EQ(c.contact.geom1, "link2_geom");
    EXPECT_EQ(c.contact.geom2, "table");
    EXPECT_EQ(c.contact.depth, 0.05);
    EXPECT_TRUE(c.contact.exact);
    const double q[2] = {-0.2 + 0.05 * static_cast<double>(i), 0.0};
    EXPECT_FALSE(raw.isColliding(q)) << q[0];
  }
}

TEST_F(PlanReplayTest, CleanPathAndTheShortWayRound) {
  CollisionChecker checker(plateScene());
  // From just below +pi to just above -pi: the short way is 0.2 rad across pi, on the side
  // away from the plate; the long way would sweep through it.
  const std::vector<std::vector<double>> path = {{M_PI - 0.1, 0.0}, {-M_PI + 0.1, 0.0}};
  const ReplayReport report = replayPlan(checker, path, 16);
  EXPECT_TRUE(report.clean());
  EXPECT_EQ(report.configurations, 17u);
  EXPECT_EQ(replayPlan(checker, {{0.0, 0.0}}, 8).configurations, 1u);
  EXPECT_THROW(replayPlan(checker, path, 0), std::invalid_argument);
  EXPECT_THROW(replayPlan(checker, {{0.0}}, 8), std::invalid_argument);
}

}  // namespace
}  // namespace mpm::mujoco
