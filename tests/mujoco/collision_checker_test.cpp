#include "mpm/mujoco/collision_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mjcf.h"
#include "mpm/lattice/lattice_problem.h"
#include "mujoco_fixture.h"
#include "raw_mujoco.h"

namespace mpm::mujoco {
namespace {

using test::box;
using test::planarArm;
using test::sphere;

class CollisionCheckerTest : public test::MujocoTest {
 protected:
  static std::shared_ptr<const Scene> arm(int links, const std::string& obstacles) {
    return Scene::load(SceneSource::fromString(planarArm(links, 2.0 / links, obstacles)));
  }
};

TEST_F(CollisionCheckerTest, StraightArmThroughASphere) {
  CollisionChecker checker(arm(2, sphere("ball", 1.5, 0.0, 0.2)));
  const double straight[2] = {0.0, 0.0};
  EXPECT_TRUE(checker.isColliding(straight));
  const auto contacts = checker.contacts(straight);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].geom1, "ball");
  EXPECT_EQ(contacts[0].geom2, "link2_geom");
  // The sphere's section at z = 0.1 has radius sqrt(0.2^2 - 0.1^2); the capsule's axis
  // runs through the centre at distance 0.1, so MuJoCo reports 0.2 + 0.05 - 0.1.
  EXPECT_NEAR(contacts[0].depth, 0.15, 1e-9);
  EXPECT_FALSE(contacts[0].exact);  // MuJoCo's own
  const double up[2] = {M_PI / 2, 0.0};
  EXPECT_FALSE(checker.isColliding(up));
  EXPECT_EQ(checker.collisionChecks(), 3u);
}

TEST_F(CollisionCheckerTest, ArmJustClearOfABox) {
  // The capsule's surface is 0.05 from the x axis; a box whose lower face is 0.051 (clear)
  // or 0.049 (touching) from it.
  const double straight[2] = {0.0, 0.0};
  CollisionChecker clear(arm(2, box("crate", 1.2, 0.051 + 0.1, 0.2, 0.1)));
  EXPECT_FALSE(clear.isColliding(straight));
  CollisionChecker touching(arm(2, box("crate", 1.2, 0.049 + 0.1, 0.2, 0.1)));
  EXPECT_TRUE(touching.isColliding(straight));
}

// Link 2 of the straight arm, its axis from (1, 0, 0.1) to (2, 0, 0.1), through the `table`
// map's table [1.15, 1.55] x [-0.8, 0.8] x [-0.3, 0.3] with both ends outside: raw MuJoCo
// 2.2.2 (mjc_CapsuleBox) reports no contact. The exact test does, naming both geoms in
// MuJoCo's order (capsule, box), at the depth of the radius: the axis enters the box.
TEST_F(CollisionCheckerTest, ACapsuleThroughABoxCollidesWhereMujocoMissesIt) {
  const auto scene = arm(2, box("table", 1.35, 0.0, 0.2, 0.8));
  test::RawMujoco raw(scene);
  CollisionChecker checker(scene);
  const double straight[2] = {0.0, 0.0};
  EXPECT_FALSE(raw.isColliding(straight));
  EXPECT_TRUE(checker.isColliding(straight));
  EXPECT_TRUE(checker.isPrefixColliding(straight, 2));
  EXPECT_FALSE(checker.isPrefixColliding(straight, 1));  // link 1 ends 0.15 short of it
  const auto contacts = checker.contacts(straight);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].geom1, "link2_geom");
  EXPECT_EQ(contacts[0].geom2, "table");
  EXPECT_EQ(contacts[0].depth, 0.05);
  EXPECT_TRUE(contacts[0].exact);
  // Link 2 turned up: from (1, 0) to (1, 1), 0.15 from the table's edge.
  const double up[2] = {0.0, M_PI / 2};
  EXPECT_FALSE(checker.isColliding(up));
  EXPECT_TRUE(checker.contacts(up).empty());
}

// The table just clear of link 2 (1e-6 beyond the capsule's surface) beside it and beyond
// its tip: free for MuJoCo and for the exact test. Just inside (1e-6), a contact.
TEST_F(CollisionCheckerTest, ACapsuleJustClearOfABoxIsFree) {
  const double straight[2] = {0.0, 0.0};
  for (const double beyond : {1e-6, -1e-6}) {
    // Its face parallel to link 2's axis at y = 0.05 + beyond; its face across the axis at
    // x = 2.05 + beyond.
    for (const auto& table : {box("table", 1.35, 0.85 + beyond, 0.2, 0.8),
                              box("table", 2.25 + beyond, 0.0, 0.2, 0.8)}) {
      const auto scene = arm(2, table);
      CollisionChecker checker(scene);
      SCOPED_TRACE(table);
      EXPECT_EQ(checker.isColliding(straight), beyond < 0);
      EXPECT_EQ(checker.isPrefixColliding(straight, 2), beyond < 0);
      const auto contacts = checker.contacts(straight);
      EXPECT_EQ(contacts.size(), beyond < 0 ? 1u : 0u);
      if (beyond > 0) {
        EXPECT_FALSE(test::RawMujoco(scene).isColliding(straight));
      }
      for (const Contact& c : contacts) {
        EXPECT_EQ(c.geom1, "link2_geom");
        EXPECT_EQ(c.geom2, "table");
      }
    }
  }
}

// The exact test goes through MuJoCo's filters, as mj_collision does (collision_pairs.h):
// a box no geom may touch (contype, conaffinity 0), a box on a body excluded from link 2's
// contacts, contacts disabled, or the predefined collision mode without a <pair> of the two:
// free; with the <pair>, a contact.
TEST_F(CollisionCheckerTest, TheExactTestKeepsMujocosFilters) {
  const double straight[2] = {0.0, 0.0};
  const std::string table = box("table", 1.35, 0.0, 0.2, 0.8);
  auto colliding = [&](std::string xml, const std::string& option, const std::string& contact) {
    xml.replace(xml.find("<worldbody>"), 0, option);
    xml.replace(xml.find("</mujoco>"), 0, contact);
    const auto scene = Scene::load(SceneSource::fromString(xml));
    EXPECT_FALSE(test::RawMujoco(scene).isColliding(straight)) << xml;
    CollisionChecker checker(scene);
    const bool answer = checker.isColliding(straight);
    EXPECT_EQ(checker.isPrefixColliding(straight, 2), answer) << xml;
    EXPECT_EQ(checker.contacts(straight).empty(), !answer) << xml;
    return answer;
  };
  const std::string plain = planarArm(2, 1.0, table);
  EXPECT_TRUE(colliding(plain, "", ""));
  std::string untouchable = planarArm(2, 1.0, table);
  untouchable.replace(untouchable.find("pos=\"1.35"), 0, "contype=\"0\" conaffinity=\"0\" ");
  EXPECT_FALSE(colliding(untouchable, "", ""));
  const std::string on_stand =
      planarArm(2, 1.0,
                "<body name=\"stand\" pos=\"1.35 0 0\"><geom name=\"table\" type=\"box\" "
                "size=\"0.2 0.8 0.3\"/></body>");
  EXPECT_TRUE(colliding(on_stand, "", ""));
  EXPECT_FALSE(
      colliding(on_stand, "", "<contact><exclude body1=\"stand\" body2=\"link2\"/></contact>"));
  EXPECT_FALSE(colliding(plain, "<option><flag contact=\"disable\"/></option>", ""));
  const std::string predefined = "<option collision=\"predefined\"/>";
  EXPECT_FALSE(colliding(plain, predefined, ""));
  EXPECT_TRUE(colliding(plain, predefined,
                        "<contact><pair geom1=\"link2_geom\" geom2=\"table\"/></contact>"));
}

TEST_F(CollisionCheckerTest, NonAdjacentLinksCollideAdjacentOnesDoNot) {
  CollisionChecker checker(arm(3, ""));
  const double folded[3] = {0.0, M_PI, M_PI};  // link 3 lies back on link 1
  const auto contacts = checker.contacts(folded);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_EQ(c.geom1, "link1_geom");
    EXPECT_EQ(c.geom2, "link3_geom");
  }
  // A sharp fold at one joint: links 1 and 2 overlap near the elbow, but they are adjacent,
  // and link 3 points away, 0.47 from link 1.
  const double elbow[3] = {0.0, 3 * M_PI / 4, 0.0};
  EXPECT_FALSE(checker.isColliding(elbow));
  const double straight[3] = {0.0, 0.0, 0.0};
  EXPECT_FALSE(checker.isColliding(straight));
}

TEST_F(CollisionCheckerTest, EndEffectorMatchesPlanarKinematics) {
  CollisionChecker checker(arm(4, ""));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    double q[4], x = 0, y = 0, sum = 0;
    for (double& v : q) {
      v = angle(rng);
      sum += v;
      x += 0.5 * std::cos(sum);
      y += 0.5 * std::sin(sum);
    }
    const auto p = checker.endEffector(q);
    EXPECT_NEAR(p[0], x, 1e-12);
    EXPECT_NEAR(p[1], y, 1e-12);
    EXPECT_NEAR(p[2], 0.1, 1e-12);
  }
}

// The number of checks per step decides whether a move past a thin obstacle passes: at 16
// units per turn the tip sweeps 0.75 between lattice values, and a small ball halfway is
// missed by checking the end only.
TEST_F(CollisionCheckerTest, ChecksPerStepDecideThinObstacles) {
  const double delta = 2 * M_PI / 16;
  const double r = 1.9, a = delta / 2;
  CollisionChecker checker(arm(2, sphere("pin", r * std::cos(a), r * std::sin(a), 0.12)));
  const Lattice lattice(16, checker.scene().jointRanges());
  auto moveFree = [&](int checks) {
    LatticeProblemOptions options;
    options.checks_per_step = checks;
    LatticeProblem problem(lattice, checker, ConfigurationGoal{{1, 0}}, options, 1.0);
    const int start[2] = {0, 0};
    EXPECT_TRUE(problem.isFree(start));
    return problem.isMoveFree(start, 0);
  };
  EXPECT_TRUE(moveFree(1));
  EXPECT_FALSE(moveFree(2));
  EXPECT_FALSE(moveFree(8));
  // A ball a quarter of the way is found at 4 and 8 checks, missed at 1 and 2.
  const double b = delta / 4;
  CollisionChecker quarter(arm(2, sphere("pin", r * std::cos(b), r * std::sin(b), 0.12)));
  const Lattice lattice2(16, quarter.scene().jointRanges());
  for (int checks : {1, 2, 4, 8}) {
    LatticeProblemOptions options;
    options.checks_per_step = checks;
    LatticeProblem problem(lattice2, quarter, ConfigurationGoal{{1, 0}}, options, 1.0);
    const int start[2] = {0, 0};
    EXPECT_EQ(problem.isMoveFree(start, 0), checks < 4) << checks << " checks";
  }
}

// The move from the top of a wrapping joint's range to its bottom goes the short way
// round: one step of delta, not almost a full turn.
TEST_F(CollisionCheckerTest, WrappingMovesGoTheShortWay) {
  // A ball at angle pi/2 that only a long way round would sweep through.
  CollisionChecker checker(arm(2, sphere("ball", 0.0, 1.5, 0.2)));
  const Lattice lattice(16, checker.scene().jointRanges());  // joint 1 in [-8, 7]
  LatticeProblem problem(lattice, checker, ConfigurationGoal{{-8, 0}}, {}, 1.0);
  const int top[2] = {7, 0};
  EXPECT_TRUE(problem.isMoveFree(top, 0));  // 7 -> -8: from 7 pi/8 to pi
  const int bottom[2] = {-8, 0};
  EXPECT_TRUE(problem.isMoveFree(bottom, 1));     // -8 -> 7 likewise
  EXPECT_EQ(checker.collisionChecks(), 7u + 1u);  // 7 intermediates and the end, then cached
}

}  // namespace
}  // namespace mpm::mujoco
