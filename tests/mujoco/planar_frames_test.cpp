// The native planar checker on planar arms written in any frame: hinges about any one world
// direction (z, y for an arm in a vertical plane, a tilted one), in either sense, on bodies
// rotated any way, with joint offsets, geoms by fromto or by size and quat. The same
// answers as MuJoCo, the same end effectors (in world coordinates), clearances that are
// true lower bounds; and arms that are not planar still refused, with the joint named.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mujoco_fixture.h"
#include "planar_equality.h"

namespace mpm::mujoco {
namespace {

using test::expectClearancesAreLowerBounds;
using test::expectSameAnswersAsMujoco;
using test::scaled;

std::shared_ptr<const Scene> inlineScene(const std::string& xml) {
  return Scene::load(SceneSource::fromString(xml));
}

// ---------------------------------------------------------------------------------------
// Vectors and quaternions (w, x, y, z), as MJCF writes them, to place bodies and geoms in
// rotated frames by construction.

using V3 = std::array<double, 3>;
using Quat = std::array<double, 4>;

V3 add(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 scale(double s, V3 a) { return {s * a[0], s * a[1], s * a[2]}; }
V3 cross(V3 a, V3 b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit(V3 a) { return scale(1.0 / std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), a); }

Quat mul(Quat a, Quat b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
Quat conj(Quat q) { return {q[0], -q[1], -q[2], -q[3]}; }
V3 rotate(Quat q, V3 v) {
  const Quat r = mul(mul(q, {0.0, v[0], v[1], v[2]}), conj(q));
  return {r[1], r[2], r[3]};
}
Quat axisAngle(V3 axis, double angle) {
  const V3 a = unit(axis);
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * a[0], s * a[1], s * a[2]};
}
// The frame whose x, y, z axes are the orthonormal a, b, a x b.
Quat frameOf(V3 a, V3 b) {
  const V3 c = cross(a, b);
  const double m[3][3] = {{a[0], b[0], c[0]}, {a[1], b[1], c[1]}, {a[2], b[2], c[2]}};
  const double t = m[0][0] + m[1][1] + m[2][2];
  if (t > 0) {
    const double s = 2 * std::sqrt(1 + t);
    return {s / 4, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  }
  int i = m[0][0] > m[1][1] ? (m[0][0] > m[2][2] ? 0 : 2) : (m[1][1] > m[2][2] ? 1 : 2);
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  const double s = 2 * std::sqrt(1 + m[i][i] - m[j][j] - m[k][k]);
  Quat q{};
  q[0] = (m[k][j] - m[j][k]) / s;
  q[1 + i] = s / 4;
  q[1 + j] = (m[j][i] + m[i][j]) / s;
  q[1 + k] = (m[k][i] + m[i][k]) / s;
  return q;
}

std::string str(V3 v) {
  std::ostringstream o;
  o.precision(17);
  o << v[0] << " " << v[1] << " " << v[2];
  return o.str();
}
std::string str(Quat q) {
  std::ostringstream o;
  o.precision(17);
  o << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
  return o.str();
}

// ---------------------------------------------------------------------------------------
// The shipped 2-link cylinder arm, written with rotated bodies: each body turned by 90
// degrees about y (its z axis is the link's, world x at q = 0), hinges about its -x axis
// (world z), cylinders by size along their z axes.

std::string rotatedArm2(const std::string& obstacles) {
  return "<mujoco model=\"arm2_rotated\"><compiler angle=\"degree\"/><worldbody>" + obstacles +
         "<body name=\"link1\" pos=\"0 0 0.1\" euler=\"0 90 0\">"
         "<joint name=\"joint1\" type=\"hinge\" axis=\"-1 0 0\" limited=\"false\"/>"
         "<geom name=\"link1_geom\" type=\"cylinder\" size=\"0.05 0.5\" pos=\"0 0 0.5\"/>"
         "<body name=\"link2\" pos=\"0 0 1\">"
         "<joint name=\"joint2\" type=\"hinge\" axis=\"-1 0 0\" limited=\"true\" "
         "range=\"-180 180\"/>"
         "<geom name=\"link2_geom\" type=\"cylinder\" size=\"0.05 0.5\" pos=\"0 0 0.5\"/>"
         "<site name=\"ee\" pos=\"0 0 1\"/></body></body></worldbody></mujoco>";
}

// Obstacles of the paper's first map (docs/PAPER.md), in the plane z = 0 as the maps are.
const char* const kFirstMap =
    "<geom name=\"b0\" type=\"box\" size=\"0.1 0.2 0.3\" pos=\"1.5 0.9 0\"/>"
    "<geom name=\"s1\" type=\"sphere\" size=\"0.2\" pos=\"0 -1.5 0\"/>"
    "<geom name=\"s2\" type=\"sphere\" size=\"0.4\" pos=\"-1.5 0 0\"/>"
    "<geom name=\"b4\" type=\"box\" size=\"0.1 0.2 0.3\" pos=\"1.3 0.7 0\"/>"
    "<geom name=\"b8\" type=\"box\" size=\"0.1 0.2 0.3\" pos=\"0.6 -0.6 0\"/>"
    "<geom name=\"s9\" type=\"sphere\" size=\"0.2\" pos=\"-1 -1 0\"/>"
    "<geom name=\"s10\" type=\"sphere\" size=\"0.4\" pos=\"-1.5 1 0\"/>"
    "<geom name=\"b11\" type=\"box\" size=\"0.2 0.1 0.3\" pos=\"1.5 0.5 0\"/>";

class PlanarFramesTest : public test::MujocoTest {};

TEST_F(PlanarFramesTest, RotatedBodiesGiveMujocosAnswers) {
  const auto scene = inlineScene(rotatedArm2(kFirstMap));
  std::string why;
  ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
  EXPECT_NE(dynamic_cast<PlanarArmChecker*>(makeArmChecker(scene).get()), nullptr);
  std::mt19937 rng(7);
  expectSameAnswersAsMujoco(scene, rng, scaled(20000), scaled(200));
  expectClearancesAreLowerBounds(scene);
}

// ---------------------------------------------------------------------------------------
// A 3-link arm in the xz plane (hinges about y, as MuJoCo's usual arms), among boxes and
// spheres: the paper's kind of map turned into that plane.

std::string verticalArm3(const std::string& link_type) {
  std::ostringstream x;
  x << "<mujoco model=\"arm3_xz\"><compiler angle=\"degree\"/><worldbody>"
    << "<geom name=\"b0\" type=\"box\" size=\"0.1 0.3 0.2\" pos=\"1.5 0 0.9\"/>"
    << "<geom name=\"s1\" type=\"sphere\" size=\"0.2\" pos=\"0 0 -1.5\"/>"
    << "<geom name=\"s2\" type=\"sphere\" size=\"0.4\" pos=\"-1.5 0.05 0\"/>"
    << "<geom name=\"b3\" type=\"box\" size=\"0.2 0.3 0.1\" pos=\"0.6 0 -0.6\" "
       "euler=\"0 30 0\"/>"
    << "<geom name=\"s4\" type=\"sphere\" size=\"0.3\" pos=\"-1 -0.1 1.1\"/>"
    << "<geom name=\"b5\" type=\"box\" size=\"0.15 0.3 0.25\" pos=\"1.2 0 -1\"/>";
  for (int i = 1; i <= 3; ++i) {
    x << "<body name=\"link" << i << "\" pos=\"" << (i == 1 ? "0 0.1 0" : "0.66 0 0") << "\">"
      << "<joint name=\"joint" << i << "\" type=\"hinge\" axis=\"0 1 0\" "
      << (i == 1 ? "limited=\"false\"" : "limited=\"true\" range=\"-170 170\"") << "/>"
      << "<geom name=\"link" << i << "_geom\" type=\"" << link_type
      << "\" size=\"0.05\" fromto=\"0 0 0 0.66 0 0\"/>";
  }
  x << "<site name=\"ee\" pos=\"0.66 0 0\"/></body></body></body></worldbody></mujoco>";
  return x.str();
}

TEST_F(PlanarFramesTest, AnArmInTheXzPlaneGivesMujocosAnswers) {
  for (const char* link_type : {"capsule", "cylinder"}) {
    SCOPED_TRACE(link_type);
    const auto scene = inlineScene(verticalArm3(link_type));
    std::string why;
    ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
    std::mt19937 rng(11);
    expectSameAnswersAsMujoco(scene, rng, scaled(10000), scaled(150));
    expectClearancesAreLowerBounds(scene);
  }
}

// ---------------------------------------------------------------------------------------
// Random planar arms in any frame: the hinges' direction n (z, -z, y, x, tilted), each
// hinge about +n or -n, every body rotated at random (its hinge axis, children, geoms and
// site written in its own frame), body origins off the links' lines and off the plane,
// joint anchors inside the bodies, link geoms by fromto or by size and quat along any
// direction in the plane, balls on links; spheres, boxes with an axis along n (spanning
// the links' height), and for capsule arms also tilted boxes, capsules and a wall (plane).

std::string randomFramedArm(std::mt19937& rng, int variant) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit01(0.0, 1.0);
  const std::vector<V3> normals = {{0, 0, 1}, {0, 1, 0},  {0, 1, 1},       {0, 0, -1},
                                   {1, 0, 0}, {1, -2, 2}, {-0.3, 0.5, 0.8}};
  const V3 n = unit(normals[variant % normals.size()]);
  const bool cylinders = variant % 2 == 1;
  const int links = 2 + variant % 4;  // 2 to 5
  const double length = 2.0 / links;
  // In-plane axes e1, e2 (e1 x e2 = n), and the plane's offset along n.
  const V3 e1 = unit(cross(std::abs(n[0]) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0}, n));
  const V3 e2 = cross(n, e1);
  const double h = 0.2 * u(rng);
  auto inPlane = [&](double x, double y, double along) {
    return add(add(scale(x, e1), scale(y, e2)), scale(along, n));
  };
  auto randomTurn = [&] { return axisAngle({u(rng), u(rng), u(rng) + 1e-3}, M_PI * u(rng)); };
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"framed" << variant << "\"><compiler angle=\"radian\"/>"
    << "<size nconmax=\"2000\"/><worldbody>";
  // Obstacles, away from the base.
  const int obstacles = 4 + static_cast<int>(unit01(rng) * 5);
  for (int i = 0; i < obstacles; ++i) {
    double cx = 2.0 * u(rng), cy = 2.0 * u(rng);
    if (std::hypot(cx, cy) < 0.6) cx += cx < 0 ? -0.6 : 0.6;
    const double kind = unit01(rng);
    x << "<geom name=\"ob" << i << "\" ";
    if (kind < 0.4) {
      x << "type=\"sphere\" size=\"" << 0.1 + 0.25 * unit01(rng) << "\" pos=\""
        << str(inPlane(cx, cy, h + 0.15 * u(rng))) << "\"";
    } else if (kind < 0.8 || cylinders) {
      // An axis along n, the box reaching 0.3 or more above and below the plane.
      const double turn = M_PI * u(rng);
      const V3 a = add(scale(std::cos(turn), e1), scale(std::sin(turn), e2));
      x << "type=\"box\" size=\"" << 0.05 + 0.25 * unit01(rng) << " " << 0.05 + 0.25 * unit01(rng)
        << " " << 0.3 + 0.1 * unit01(rng) << "\" pos=\"" << str(inPlane(cx, cy, h + 0.02 * u(rng)))
        << "\" quat=\"" << str(frameOf(a, cross(n, a))) << "\"";
    } else if (kind < 0.9) {
      x << "type=\"box\" size=\"" << 0.05 + 0.2 * unit01(rng) << " " << 0.05 + 0.2 * unit01(rng)
        << " " << 0.05 + 0.2 * unit01(rng) << "\" pos=\"" << str(inPlane(cx, cy, h)) << "\" quat=\""
        << str(randomTurn()) << "\"";
    } else {
      x << "type=\"capsule\" size=\"" << 0.03 + 0.08 * unit01(rng) << "\" fromto=\""
        << str(inPlane(cx, cy, h - 0.3 * unit01(rng))) << " "
        << str(inPlane(cx + 0.4 * u(rng), cy + 0.4 * u(rng), h + 0.3 * unit01(rng))) << "\"";
    }
    x << "/>";
  }
  if (!cylinders && variant % 3 == 0) {
    // A wall: its normal in the plane, towards the base, 1.8 from it.
    const double turn = M_PI * u(rng);
    const V3 wall = add(scale(std::cos(turn), e1), scale(std::sin(turn), e2));
    const V3 side = cross(wall, n);
    x << "<geom name=\"wall\" type=\"plane\" size=\"3 3 0.1\" pos=\"" << str(scale(-1.8, wall))
      << "\" quat=\"" << str(frameOf(n, side)) << "\"/>";
  }
  // The chain: at q = 0 it lies along e1. World orientation of each body, and its origin.
  Quat world{1, 0, 0, 0};
  V3 origin{0, 0, 0};
  for (int i = 1; i <= links; ++i) {
    // Where the link starts (its joint) and how its body sits.
    const V3 joint_at = inPlane((i - 1) * length, 0.0, h);
    const V3 body_at = add(joint_at, inPlane(0.05 * u(rng), 0.05 * u(rng), 0.1 * u(rng)));
    const Quat relative = randomTurn();
    const Quat body_world = mul(world, relative);
    const V3 pos = rotate(conj(world), add(body_at, scale(-1.0, origin)));  // in the parent
    auto local = [&](V3 w) { return rotate(conj(body_world), w); };         // world vector -> body
    auto localPoint = [&](V3 p) { return local(add(p, scale(-1.0, body_at))); };
    x << "<body name=\"link" << i << "\" pos=\"" << str(pos) << "\" quat=\"" << str(relative)
      << "\">";
    const double sign = unit01(rng) < 0.4 ? -1.0 : 1.0;
    x << "<joint name=\"joint" << i << "\" type=\"hinge\" axis=\"" << str(local(scale(sign, n)))
      << "\" pos=\"" << str(localPoint(add(joint_at, scale(0.1 * u(rng), n)))) << "\" ref=\""
      << 0.3 * u(rng) << "\" "
      << (i == 1 ? "limited=\"false\"" : "limited=\"true\" range=\"-2.8 2.8\"") << "/>";
    // The link: from the joint along e1, tilted in the plane a little; cylinders all at the
    // plane's height (the 2D reductions need that), capsules a little off it.
    const double tilt = 0.1 * u(rng);
    const V3 dir = add(scale(std::cos(tilt), e1), scale(std::sin(tilt), e2));
    const double off = cylinders ? 0.0 : 0.03 * u(rng);
    const V3 from = add(joint_at, scale(off, n));
    const V3 to = add(from, scale(length, dir));
    const double radius = 0.03 + 0.03 * unit01(rng);
    x << "<geom name=\"link" << i << "_geom\" type=\"" << (cylinders ? "cylinder" : "capsule")
      << "\" ";
    if (unit01(rng) < 0.5) {
      x << "size=\"" << radius << "\" fromto=\"" << str(localPoint(from)) << " "
        << str(localPoint(to)) << "\"";
    } else {
      // By size: its z axis along the link, its x axis anywhere around it.
      const V3 across = add(scale(std::cos(3 * tilt), n), scale(std::sin(3 * tilt), cross(dir, n)));
      x << "size=\"" << radius << " " << length / 2 << "\" pos=\""
        << str(localPoint(add(from, scale(length / 2, dir)))) << "\" quat=\""
        << str(mul(conj(body_world), frameOf(across, cross(dir, across)))) << "\"";
    }
    x << "/>";
    if (unit01(rng) < 0.4) {
      x << "<geom type=\"sphere\" size=\"" << 0.05 + 0.05 * unit01(rng) << "\" pos=\""
        << str(localPoint(add(joint_at, inPlane(length * unit01(rng), 0.08 * u(rng),
                                                cylinders ? 0.0 : 0.03 * u(rng)))))
        << "\"/>";
    }
    if (i == links) {
      x << "<site name=\"ee\" pos=\"" << str(localPoint(add(from, scale(length, dir)))) << "\"/>";
    }
    world = body_world;
    origin = body_at;
  }
  for (int i = 1; i <= links; ++i) x << "</body>";
  x << "</worldbody></mujoco>";
  return x.str();
}

class FramedArms : public test::MujocoTest, public ::testing::WithParamInterface<int> {};

TEST_P(FramedArms, SameAnswersAsMujoco) {
  std::mt19937 rng(2000 + GetParam());
  const std::string xml = randomFramedArm(rng, GetParam());
  SCOPED_TRACE(xml);
  const auto scene = inlineScene(xml);
  std::string why;
  ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
  expectSameAnswersAsMujoco(scene, rng, scaled(4000), scaled(80));
  expectClearancesAreLowerBounds(scene);
}

INSTANTIATE_TEST_SUITE_P(Random, FramedArms, ::testing::Range(0, 28));

// ---------------------------------------------------------------------------------------
// What is not planar is still refused, naming what.

class NotPlanarTest : public test::MujocoTest {
 protected:
  static std::string reason(const std::string& xml) {
    const auto scene = inlineScene(xml);
    std::string why;
    EXPECT_FALSE(PlanarArmChecker::supports(*scene, &why));
    EXPECT_NE(dynamic_cast<CollisionChecker*>(makeArmChecker(scene).get()), nullptr);
    return why;
  }
};

TEST_F(NotPlanarTest, RefusesHingesThatAreNotParallel) {
  // The rotated arm with joint 2 about an axis a little off the first one.
  std::string xml = rotatedArm2("");
  xml.replace(xml.rfind("axis=\"-1 0 0\""), 13, "axis=\"-1 0.01 0\"");
  const std::string why = reason(xml);
  EXPECT_NE(why.find("joint2"), std::string::npos) << why;
  EXPECT_NE(why.find("not parallel"), std::string::npos) << why;
  // The arm in the xz plane with its last hinge about z.
  std::string vertical = verticalArm3("capsule");
  vertical.replace(vertical.rfind("axis=\"0 1 0\""), 12, "axis=\"0 0 1\"");
  EXPECT_NE(reason(vertical).find("joint3"), std::string::npos);
}

TEST_F(NotPlanarTest, RefusesACylinderLinkOutOfThePlane) {
  // The rotated arm's second cylinder turned a little out of the plane (about the body's
  // y axis, world y): its pairs no longer reduce to 2D.
  std::string xml =
      rotatedArm2("<geom name=\"crate\" type=\"box\" size=\"0.2 0.2 0.3\" pos=\"1.5 0.5 0\"/>");
  const std::string link2 = "pos=\"0 0 0.5\"/><site";
  xml.replace(xml.find(link2), link2.size(), "pos=\"0 0 0.5\" euler=\"0 3 0\"/><site");
  EXPECT_NE(reason(xml).find("link2_geom"), std::string::npos);
}

}  // namespace
}  // namespace mpm::mujoco
