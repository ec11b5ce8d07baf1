// The native planar checker against MuJoCo itself: the same answer on every configuration
// (random ones, lattice ones, and ones bisected to within 1e-13 of a contact boundary,
// then stepped away from it at growing distances), on every shipped capsule and cylinder
// scene and on random inline worlds that use every feature the checker models; the same
// end effector; clearances that are true lower bounds; identical plans; and, for the
// cylinder pairs MuJoCo tests with libccd, MuJoCo's boundary within its tolerance of the
// exact geometry's.
//
// Counts scale with the environment variable MPM_EQUALITY_SCALE (default 1); a one-off
// run with e.g. MPM_EQUALITY_SCALE=10 checks millions of configurations.
#include "mpm/mujoco/planar_arm_checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mjcf.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/lattice_problem.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/tasks/task_set.h"
#include "mujoco_fixture.h"
#include "planar_equality.h"
#include "raw_mujoco.h"

namespace mpm::mujoco {
namespace {

using test::compareAt;
using test::compareNearBoundaries;
using test::expectClearancesAreLowerBounds;
using test::expectEqual;
using test::expectSameAnswersAsMujoco;
using test::randomConfiguration;
using test::scaled;
using test::Tally;
using Verdict = PlanarArmChecker::Verdict;

const std::string kScenes = MPM_SCENES_DIR;

std::shared_ptr<const Scene> shippedScene(const std::string& robot, const std::string& map) {
  return Scene::load(SceneSource::fromParts(kScenes + "/robots/" + robot + ".xml",
                                            kScenes + "/maps/" + map + ".xml"));
}

// ---------------------------------------------------------------------------------------
// The shipped capsule arms on every map.

struct ShippedCase {
  std::string robot, map;
};

class ShippedScenes : public test::MujocoTest, public ::testing::WithParamInterface<ShippedCase> {};

TEST_P(ShippedScenes, SameAnswersAsMujoco) {
  const auto scene = shippedScene(GetParam().robot, GetParam().map);
  std::string why;
  ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  std::mt19937 rng(std::hash<std::string>{}(GetParam().robot + GetParam().map) & 0xffffff);
  Tally random, lattice, boundary;
  // MuJoCo's cylinders are slow (libccd): half as many of each, 100,000 in all.
  const bool cylinders = GetParam().robot.find("cylinder") != std::string::npos;
  const int n = scaled(cylinders ? 50000 : 100000);
  for (int i = 0; i < n; ++i) {
    compareAt(native, mujoco, randomConfiguration(rng, *scene), random);
    compareAt(native, mujoco, randomConfiguration(rng, *scene, true), lattice);
  }
  compareNearBoundaries(native, mujoco, rng, scaled(300), boundary);
  expectEqual(random, "random configurations");
  expectEqual(lattice, "lattice configurations");
  expectEqual(boundary, "near contact boundaries");
  // Both answers occur, and MuJoCo is rarely needed away from boundaries (speed, not
  // correctness: every verdict above was checked).
  if (GetParam().map != "empty") {
    EXPECT_GT(random.colliding, random.checked / 20);
  }
  EXPECT_LT(random.uncertain, random.checked / 1000 + 5);
  if (boundary.checked > 0) {
    EXPECT_GT(boundary.uncertain, 0);  // the hand-over to MuJoCo was exercised
  }
  RecordProperty("configurations",
                 std::to_string(random.checked + lattice.checked + boundary.checked));
}

// Along walks like the planner's (unit moves at 256 units, each sampled at 8 points, the
// joint values computed from integers as the lattice does, so that they repeat bit for bit
// and the memo answers; from random lattice points), with prefix checks in between (which
// move the first links and leave the later ones behind): the same answers as MuJoCo, full
// and prefix, and the same verdicts as every pair's own test.
TEST_P(ShippedScenes, SameAnswersAlongLatticeWalks) {
  const auto scene = shippedScene(GetParam().robot, GetParam().map);
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  std::mt19937 rng(std::hash<std::string>{}(GetParam().map + GetParam().robot) & 0xffffff);
  const std::size_t n = scene->dof();
  const double sample = 2 * M_PI / (256 * 8);
  std::vector<long> index(n, 0);  // in samples
  std::vector<double> q(n, 0.0);
  Tally walk;
  long prefix_checked = 0, prefix_colliding = 0, prefix_mismatches = 0;
  for (int move = 0; move < scaled(1000); ++move) {
    if (move % 100 == 0) {  // from a random lattice point, to meet some contacts
      const auto start = randomConfiguration(rng, *scene);
      for (std::size_t j = 0; j < n; ++j) {
        index[j] = 8 * std::lround(start[j] / (8 * sample));
        q[j] = index[j] * sample;
      }
    }
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    const ArmJoint& joint = scene->joints()[j];
    long sign = rng() % 2 ? 1 : -1;
    const double next = (index[j] + 8 * sign) * sample;
    if (!joint.wraps && (next < joint.lower || next > joint.upper)) sign = -sign;
    for (int t = 0; t < 8; ++t) {
      index[j] += sign;
      q[j] = index[j] * sample;
      // A prefix check first, now and then: the links it moves are where the next check
      // finds them, the later ones are not.
      if (n > 1 && rng() % 4 == 0) {
        const std::size_t k = std::uniform_int_distribution<std::size_t>(1, n - 1)(rng);
        const bool expected = mujoco.isPrefixColliding(q.data(), k);
        ++prefix_checked;
        prefix_colliding += expected;
        if (native.isPrefixColliding(q.data(), k) != expected && prefix_mismatches++ == 0) {
          ADD_FAILURE() << "prefix of " << k << " joints: MuJoCo " << expected << " at move "
                        << move;
        }
      }
      compareAt(native, mujoco, q, walk);
    }
  }
  expectEqual(walk, "lattice walk");
  EXPECT_EQ(prefix_mismatches, 0) << "of " << prefix_checked;
  if (GetParam().map != "empty") {
    EXPECT_GT(walk.colliding, 0);
  }
  RecordProperty("prefix_colliding", std::to_string(prefix_colliding));
}

TEST_P(ShippedScenes, SameEndEffectorAsMujoco) {
  const auto scene = shippedScene(GetParam().robot, GetParam().map);
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  std::mt19937 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const auto q = randomConfiguration(rng, *scene);
    const auto a = native.endEffector(q.data()), b = mujoco.endEffector(q.data());
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(a[k], b[k], 1e-12);
  }
}

std::vector<ShippedCase> shippedCases() {
  std::vector<ShippedCase> cases;
  for (const char* robot : {"arm2", "arm3", "arm4"}) {
    for (const char* map : {"balls_far", "balls_near", "empty", "experiment", "experiment_first",
                            "random_balls", "random_boxes", "table"}) {
      cases.push_back({robot, map});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Capsules, ShippedScenes, ::testing::ValuesIn(shippedCases()),
                         [](const auto& p) { return p.param.robot + "_" + p.param.map; });

// arm2_cylinder_rotated: arm2_cylinder written with rotated body frames.
const char* const kCylinderRobots[] = {"arm2_cylinder", "arm2_cylinder_rotated", "arm3_cylinder",
                                       "arm3_cylinder_paper", "arm4_cylinder"};

std::vector<ShippedCase> cylinderCases() {
  std::vector<ShippedCase> cases;
  for (const ShippedCase& c : shippedCases()) {
    if (c.robot != "arm2") continue;
    for (const char* robot : kCylinderRobots) cases.push_back({robot, c.map});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Cylinders, ShippedScenes, ::testing::ValuesIn(cylinderCases()),
                         [](const auto& p) { return p.param.robot + "_" + p.param.map; });

// ---------------------------------------------------------------------------------------
// Where MuJoCo's libccd answer for cylinders parts from the exact geometry: configurations
// bisected to MuJoCo's boundary (1e-14 apart), where the exact distance is measured. On its
// free side no pair is deeper than opt.mpr_tolerance; on its colliding side no pair is
// apart by more than sqrt(DBL_EPSILON) / (sum of inradii) (primitive_contacts.h), and the
// native checker's band covers both.

class CylinderBoundaries : public test::MujocoTest,
                           public ::testing::WithParamInterface<ShippedCase> {};

TEST_P(CylinderBoundaries, MujocoPartsFromTheGeometryOnlyWithinItsTolerance) {
  const auto scene = shippedScene(GetParam().robot, GetParam().map);
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  const double mpr_tolerance = scene->model().opt.mpr_tolerance;
  // The smallest inradius sum of the cylinder pairs here: two links of radius 0.05.
  const double apart_limit = std::sqrt(std::numeric_limits<double>::epsilon()) / 0.1;
  ASSERT_GT(native.band(), mpr_tolerance);
  ASSERT_GT(native.band(), apart_limit);
  std::mt19937 rng(31);
  double deepest_free = 0.0, farthest_colliding = 0.0;  // over MuJoCo's answers
  int found = 0;
  for (int tries = 0; found < scaled(400) && tries < 100 * scaled(400); ++tries) {
    const auto a = randomConfiguration(rng, *scene, tries % 2 == 1);
    const auto b = randomConfiguration(rng, *scene, tries % 2 == 1);
    const bool ca = mujoco.isColliding(a.data());
    if (ca == mujoco.isColliding(b.data())) continue;
    ++found;
    auto at = [&](double t) {
      std::vector<double> q(a.size());
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + t * (b[i] - a[i]);
      return q;
    };
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 50; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mujoco.isColliding(at(mid).data()) == ca ? lo : hi) = mid;
    }
    const auto free_q = at(ca ? hi : lo), colliding_q = at(ca ? lo : hi);
    ASSERT_FALSE(mujoco.isColliding(free_q.data()));
    ASSERT_TRUE(mujoco.isColliding(colliding_q.data()));
    deepest_free = std::min(deepest_free, native.distance(free_q.data()));
    farthest_colliding = std::max(farthest_colliding, native.distance(colliding_q.data()));
  }
  EXPECT_EQ(found, scaled(400));
  EXPECT_GE(deepest_free, -mpr_tolerance - 1e-12);
  EXPECT_LE(farthest_colliding, apart_limit + 1e-12);
  RecordProperty("deepest_free", std::to_string(deepest_free));
  RecordProperty("farthest_colliding", std::to_string(farthest_colliding));
  std::printf(
      "%s on %s: %d boundary points; MuJoCo free down to %.3g deep, colliding up to %.3g "
      "apart; band %.3g\n",
      GetParam().robot.c_str(), GetParam().map.c_str(), found, -deepest_free, farthest_colliding,
      native.band());
}

INSTANTIATE_TEST_SUITE_P(Cylinders, CylinderBoundaries,
                         ::testing::Values(ShippedCase{"arm2_cylinder", "experiment_first"},
                                           ShippedCase{"arm3_cylinder_paper", "experiment"},
                                           ShippedCase{"arm4_cylinder", "table"},
                                           ShippedCase{"arm4_cylinder", "random_balls"}),
                         [](const auto& p) { return p.param.robot + "_" + p.param.map; });

// ---------------------------------------------------------------------------------------
// Random inline worlds with every modelled feature: offset, rotated and z-shifted bodies,
// offset and negative hinge axes with a reference angle, several geoms per link (spheres,
// capsules tilted out of the plane, a visual cylinder), spheres, capsules, boxes rotated
// about z and about any axis, tilted planes, obstacles on a fixed child body, contype and
// conaffinity bits, <exclude>, <pair>, the three collision modes, the parent filter off.
// With `cylinders`, what the cylinder pairs support: cylinder links (all at one height),
// spheres on them, and spheres, boxes rotated about z spanning the links' height, planes.

std::string randomWorld(std::mt19937& rng, int seed_variant, bool cylinders = false) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  std::ostringstream x;
  x.precision(17);
  const int links = 2 + seed_variant % 3;
  const double length = 2.0 / links;
  const int mode = seed_variant % 5;  // 0-2 all, 3 predefined, 4 dynamic
  const bool parent_filter_off = seed_variant % 7 == 6;
  x << "<mujoco model=\"world" << seed_variant << "\"><compiler angle=\"radian\"/>"
    << "<size nconmax=\"2000\"/><option"
    << (mode == 3   ? " collision=\"predefined\""
        : mode == 4 ? " collision=\"dynamic\""
                    : "")
    << ">" << (parent_filter_off ? "<flag filterparent=\"disable\"/>" : "")
    << "</option><worldbody>";
  auto bits = [&] { return unit(rng) < 0.2 ? 2 : unit(rng) < 0.2 ? 3 : 1; };
  auto point = [&](double spread, double z) {
    std::ostringstream p;
    p.precision(17);
    p << spread * u(rng) << " " << spread * u(rng) << " " << z;
    return p.str();
  };
  std::vector<std::string> obstacle_names, link_geom_names;
  const int obstacles = 3 + static_cast<int>(unit(rng) * 6);
  for (int i = 0; i < obstacles; ++i) {
    const std::string name = "ob" + std::to_string(i);
    obstacle_names.push_back(name);
    x << "<geom name=\"" << name << "\" contype=\"" << bits() << "\" conaffinity=\"" << bits()
      << "\" ";
    double cx = 2.2 * u(rng), cy = 2.2 * u(rng);
    if (std::hypot(cx, cy) < 0.5) cx += cx < 0 ? -0.5 : 0.5;
    double kind = unit(rng);
    if (cylinders) kind = kind < 0.45 ? 0.0 : 0.5;  // spheres and boxes rotated about z
    if (kind < 0.25) {
      x << "type=\"sphere\" size=\"" << 0.05 + 0.3 * unit(rng) << "\" pos=\"" << cx << " " << cy
        << " " << 0.2 * u(rng) << "\"";
    } else if (kind < 0.45) {
      x << "type=\"capsule\" size=\"" << 0.03 + 0.1 * unit(rng) << "\" fromto=\"" << cx << " " << cy
        << " " << 0.3 * u(rng) << " " << cx + 0.5 * u(rng) << " " << cy + 0.5 * u(rng) << " "
        << 0.3 * u(rng) << "\"";
    } else if (kind < 0.75) {
      const double sx = 0.05 + 0.3 * unit(rng), sy = 0.05 + 0.3 * unit(rng);
      const double hz = cylinders ? 0.3 + 0.1 * unit(rng) : 0.1 + 0.3 * unit(rng);
      const double z = cylinders ? 0.05 * u(rng) : 0.1 * u(rng);
      x << "type=\"box\" size=\"" << sx << " " << sy << " " << hz << "\" pos=\"" << cx << " " << cy
        << " " << z << "\" euler=\"0 0 " << M_PI * u(rng) << "\"";
    } else {
      x << "type=\"box\" size=\"" << 0.05 + 0.3 * unit(rng) << " " << 0.05 + 0.3 * unit(rng) << " "
        << 0.05 + 0.3 * unit(rng) << "\" pos=\"" << cx << " " << cy << " " << 0.2 * u(rng)
        << "\" euler=\"" << M_PI * u(rng) << " " << M_PI * u(rng) << " " << M_PI * u(rng) << "\"";
    }
    x << "/>";
  }
  if (seed_variant % 4 == 1) {
    x << "<geom name=\"ground\" type=\"plane\" size=\"3 3 0.1\" pos=\"0 0 " << -0.1 + 0.1 * u(rng)
      << "\" euler=\"" << 0.15 * u(rng) << " " << 0.15 * u(rng) << " 0\"/>";
    obstacle_names.push_back("ground");
  }
  x << "<geom name=\"visual\" type=\"cylinder\" size=\"0.1 0.3\" pos=\"0 0 -0.3\" contype=\"0\" "
       "conaffinity=\"0\"/>";
  // Obstacles on a fixed child body, rotated about z.
  x << "<body name=\"shelf\" pos=\"" << point(0.5, 0.0) << "\" euler=\"0 0 " << u(rng) << "\">"
    << "<geom name=\"shelf_box\" type=\"box\" size=\"0.2 0.1 0.2\" pos=\"1.3 0 0\"/>"
    << "<geom name=\"shelf_ball\" type=\"sphere\" size=\"0.15\" pos=\"-1.2 0.6 0.05\"/></body>";
  obstacle_names.push_back("shelf_box");
  for (int i = 1; i <= links; ++i) {
    const double joint_x = 0.05 * u(rng), joint_y = 0.05 * u(rng);
    const double y = 0.02 * u(rng);
    const double z = i == 1 ? 0.1 : cylinders ? 0.0 : 0.03 * u(rng);
    x << "<body name=\"link" << i << "\" pos=\"" << (i == 1 ? 0.0 : length) << " " << y << " " << z
      << "\" euler=\"0 0 " << 0.3 * u(rng) << "\">"
      << "<joint name=\"joint" << i << "\" type=\"hinge\" axis=\"0 0 " << (unit(rng) < 0.3 ? -1 : 1)
      << "\" pos=\"" << joint_x << " " << joint_y << " " << 0.1 * u(rng) << "\" ref=\""
      << 0.5 * u(rng) << "\" "
      << (i == 1 ? "limited=\"false\"" : "limited=\"true\" range=\"-2.8 2.8\"") << "/>";
    const std::string geom = "link" + std::to_string(i) + "_geom";
    link_geom_names.push_back(geom);
    // With the parent filter off, adjacent links would always touch at the joint: shorten.
    const double from = parent_filter_off ? 0.12 : 0.0, to = parent_filter_off ? -0.12 : 0.0;
    x << "<geom name=\"" << geom << "\" type=\"" << (cylinders ? "cylinder" : "capsule")
      << "\" size=\"" << 0.03 + 0.04 * unit(rng) << "\" fromto=\"" << from << " 0 0 " << length + to
      << " 0 0\" contype=\"" << bits() << "\" conaffinity=\"" << bits() << "\"/>";
    if (unit(rng) < 0.4) {
      x << "<geom type=\"sphere\" size=\"" << 0.05 + 0.08 * unit(rng) << "\" pos=\""
        << length * unit(rng) << " " << 0.1 * u(rng) << " " << 0.05 * u(rng) << "\"/>";
    }
    if (unit(rng) < 0.3 && !cylinders) {
      x << "<geom type=\"capsule\" size=\"0.03\" fromto=\"" << 0.3 * length << " 0 -0.1 "
        << 0.7 * length << " " << 0.1 * u(rng) << " 0.15\"/>";
    }
    if (unit(rng) < 0.3) {
      x << "<geom type=\"cylinder\" size=\"0.04 0.1\" contype=\"0\" conaffinity=\"0\"/>";
    }
  }
  x << "<site name=\"ee\" pos=\"" << length << " 0 0\"/>";
  for (int i = 1; i <= links; ++i) x << "</body>";
  x << "</worldbody><contact>";
  if (unit(rng) < 0.5) x << "<exclude body1=\"link1\" body2=\"shelf\"/>";
  const int pairs = mode == 3 ? 6 : 2;
  for (int i = 0; i < pairs; ++i) {
    const std::string& a = link_geom_names[static_cast<std::size_t>(unit(rng) * links)];
    const std::string& b =
        obstacle_names[static_cast<std::size_t>(unit(rng) * obstacle_names.size())];
    x << "<pair geom1=\"" << a << "\" geom2=\"" << b << "\"/>";
  }
  if (mode == 3 && links > 2) x << "<pair geom1=\"link1_geom\" geom2=\"link3_geom\"/>";
  x << "</contact></mujoco>";
  return x.str();
}

class InlineWorlds : public test::MujocoTest, public ::testing::WithParamInterface<int> {};

// Parameters from 100 on: cylinder worlds.
TEST_P(InlineWorlds, SameAnswersAsMujoco) {
  std::mt19937 rng(1000 + GetParam());
  const std::string xml = randomWorld(rng, GetParam() % 100, GetParam() >= 100);
  SCOPED_TRACE(xml);
  const auto scene = Scene::load(SceneSource::fromString(xml));
  std::string why;
  ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
  expectSameAnswersAsMujoco(scene, rng, scaled(5000), scaled(100));
}

INSTANTIATE_TEST_SUITE_P(Random, InlineWorlds, ::testing::Range(0, 30));
INSTANTIATE_TEST_SUITE_P(RandomCylinders, InlineWorlds, ::testing::Range(100, 120));

// ---------------------------------------------------------------------------------------
// What the checker does not model falls back to MuJoCo.

class PlanarArmCheckerTest : public test::MujocoTest {
 protected:
  static std::shared_ptr<const Scene> inline_(const std::string& xml) {
    return Scene::load(SceneSource::fromString(xml));
  }
  // Why the scene is not supported; checks that the constructor refuses it and the factory
  // falls back to MuJoCo.
  static std::string reason(const std::shared_ptr<const Scene>& scene) {
    std::string why;
    EXPECT_FALSE(PlanarArmChecker::supports(*scene, &why));
    EXPECT_THROW(PlanarArmChecker{scene}, SceneError);
    EXPECT_NE(dynamic_cast<CollisionChecker*>(makeArmChecker(scene).get()), nullptr);
    return why;
  }
};

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST_F(PlanarArmCheckerTest, TheFactoryPicksTheNativeCheckerForCapsuleArms) {
  for (const char* robot : {"arm2", "arm3", "arm4"}) {
    const auto checker = makeArmChecker(shippedScene(robot, "experiment"));
    EXPECT_NE(dynamic_cast<PlanarArmChecker*>(checker.get()), nullptr) << robot;
  }
}

TEST_F(PlanarArmCheckerTest, TheFactoryPicksTheNativeCheckerForCylinderArms) {
  for (const ShippedCase& c : cylinderCases()) {
    const auto checker = makeArmChecker(shippedScene(c.robot, c.map));
    EXPECT_NE(dynamic_cast<PlanarArmChecker*>(checker.get()), nullptr) << c.robot << " " << c.map;
  }
}

// Cylinder pairs the exact 2D reductions do not cover, or that MuJoCo tests with libccd
// against a capsule, an ellipsoid, a mesh: the whole scene falls back to MuJoCo.
TEST_F(PlanarArmCheckerTest, RejectsCylinderPairsItDoesNotReduce) {
  auto arm = [](const std::string& obstacles) {
    return test::planarArm(3, 0.5, obstacles, "cylinder");
  };
  const std::string low_box =
      "<geom name=\"low\" type=\"box\" size=\"0.2 0.2 0.12\" pos=\"1 0.5 0\"/>";
  const std::string tilted_box =
      "<geom name=\"tilted\" type=\"box\" size=\"0.2 0.2 0.3\" pos=\"1 0.5 0\" euler=\"0.3 0 0\"/>";
  const std::string pole =
      "<geom name=\"pole\" type=\"capsule\" size=\"0.05\" fromto=\"1 0.5 -0.3 1 0.5 0.3\"/>";
  const std::string egg =
      "<geom name=\"egg\" type=\"ellipsoid\" size=\"0.1 0.2 0.3\" pos=\"1 0.5 0\"/>";
  EXPECT_TRUE(contains(reason(inline_(arm(low_box))), "span"));
  EXPECT_TRUE(contains(reason(inline_(arm(tilted_box))), "tilted"));
  EXPECT_TRUE(contains(reason(inline_(arm(pole))), "pole"));
  EXPECT_TRUE(contains(reason(inline_(arm(egg))), "libccd"));
  // A link tilted out of the plane, against a box and against the other links.
  std::string tilted_link = arm(test::box("crate", 1.5, 0.5, 0.2, 0.2));
  tilted_link.replace(tilted_link.find("fromto=\"0 0 0 "), 15, "fromto=\"0 0 0.05 ");
  EXPECT_TRUE(contains(reason(inline_(tilted_link)), "link1_geom"));
  // Links at different heights: the sections no longer decide.
  std::string stepped = arm("");
  stepped.replace(stepped.find("pos=\"0.5 0 0\""), 13, "pos=\"0.5 0 0.01\"");
  EXPECT_TRUE(contains(reason(inline_(stepped)), "cylinder"));
}

// The cylinder pairs it does reduce, each decided natively away from touching: a ball
// (3D), a box rotated about z (2D), the third link against the first (2D), a tilted plane.
TEST_F(PlanarArmCheckerTest, DecidesCylinderPairsNatively) {
  const std::string xml = test::planarArm(
      3, 0.66,
      test::sphere("ball", 1.2, 0.5, 0.2) +
          "<geom name=\"crate\" type=\"box\" size=\"0.2 0.1 0.3\" pos=\"-1 -0.5 0\" "
          "euler=\"0 0 -23\"/><geom name=\"slope\" type=\"plane\" size=\"3 3 0.1\" "
          "pos=\"0 0 0\" euler=\"1.7 0 0\"/>",
      "cylinder");
  const auto scene = inline_(xml);
  std::string why;
  ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  // Straight out along x: clear of everything (the plane rises towards +y, by 0.03 a metre;
  // planarArm's angles are in degrees).
  const double straight[3] = {0.0, 0.0, 0.0};
  // Folded back on itself: link 3 overlaps link 1.
  const double folded[3] = {0.0, M_PI, M_PI};
  // Links 2 and 3 through the ball (y below 1.03: above the plane); link 2 into the crate;
  // along +y into the slope (at y = 1.98 the axis is 0.1 - 0.059 above it, less than 0.05).
  const double into_ball[3] = {0.0, 0.9, 0.0};
  const double into_crate[3] = {0.45 - M_PI, 0.0, 0.0};
  const double up_slope[3] = {M_PI / 2, 0.0, 0.0};
  for (const double* q : {straight, folded, into_ball, into_crate, up_slope}) {
    const bool expected = mujoco.isColliding(q);
    EXPECT_EQ(native.classify(q), expected ? Verdict::kColliding : Verdict::kFree)
        << q[0] << " " << q[1] << " " << q[2];
  }
  EXPECT_FALSE(mujoco.isColliding(straight));
  EXPECT_TRUE(mujoco.isColliding(folded));
  EXPECT_TRUE(mujoco.isColliding(into_ball));
  EXPECT_TRUE(mujoco.isColliding(into_crate));
  EXPECT_TRUE(mujoco.isColliding(up_slope));
}

TEST_F(PlanarArmCheckerTest, RejectsATiltedHinge) {
  std::string xml = test::planarArm(2, 1.0, test::sphere("ball", 1.5, 0.5, 0.2));
  const auto at = xml.find("axis=\"0 0 1\"", xml.find("joint2"));
  xml.replace(at, 12, "axis=\"0 1 1\"");
  const std::string why = reason(inline_(xml));
  EXPECT_TRUE(contains(why, "not parallel"));
  EXPECT_TRUE(contains(why, "joint2"));
}

TEST_F(PlanarArmCheckerTest, RejectsAMeshObstacle) {
  std::string xml =
      test::planarArm(2, 1.0, "<geom name=\"rock\" type=\"mesh\" mesh=\"tetra\" pos=\"1.5 0 0\"/>");
  xml.replace(xml.find("<worldbody>"), 11,
              "<asset><mesh name=\"tetra\" vertex=\"0 0 0 0.3 0 0 0 0.3 0 0 0 0.3\"/></asset>"
              "<worldbody>");
  const std::string why = reason(inline_(xml));
  EXPECT_TRUE(contains(why, "mesh"));
  EXPECT_TRUE(contains(why, "rock"));
}

TEST_F(PlanarArmCheckerTest, RejectsANonzeroMargin) {
  const std::string xml = test::planarArm(
      2, 1.0, "<geom name=\"ball\" type=\"sphere\" size=\"0.2\" pos=\"1.5 0 0\" margin=\"0.01\"/>");
  EXPECT_TRUE(contains(reason(inline_(xml)), "margin"));
}

TEST_F(PlanarArmCheckerTest, RejectsAMovingBoxAgainstABox) {
  std::string xml = test::planarArm(2, 1.0, test::box("crate", 1.5, 0.5, 0.2, 0.2));
  xml.replace(xml.find("</body></body>"), 0,
              "<geom name=\"paddle\" type=\"box\" size=\"0.1 0.1 0.1\" pos=\"0.5 0 0\"/>");
  EXPECT_TRUE(contains(reason(inline_(xml)), "paddle"));
}

TEST_F(PlanarArmCheckerTest, IgnoresGeomsThatCannotCollide) {
  // A mesh and a cylinder nothing can touch (contype / conaffinity 0, or bits that never
  // meet) do not stop the native checker.
  std::string xml = test::planarArm(
      2, 1.0,
      "<geom name=\"rock\" type=\"mesh\" mesh=\"tetra\" pos=\"1.5 0 0\" contype=\"0\" "
      "conaffinity=\"0\"/><geom name=\"post\" type=\"cylinder\" size=\"0.1 0.3\" pos=\"0 1.5 0\" "
      "contype=\"4\" conaffinity=\"4\"/>");
  xml.replace(xml.find("<worldbody>"), 11,
              "<asset><mesh name=\"tetra\" vertex=\"0 0 0 0.3 0 0 0 0.3 0 0 0 0.3\"/></asset>"
              "<worldbody>");
  std::string why;
  EXPECT_TRUE(PlanarArmChecker::supports(*inline_(xml), &why)) << why;
}

// A <pair> of two geoms that never move: a group of pairs that no joint moves, its answer
// MuJoCo's at every configuration (colliding everywhere when they touch).
TEST_F(PlanarArmCheckerTest, DecidesPairsOfFixedGeoms) {
  for (const double apart : {0.3, 0.5}) {
    std::string xml = test::planarArm(2, 1.0,
                                      test::sphere("left", -0.2, 1.5, 0.2) +
                                          test::sphere("right", -0.2 + apart, 1.5, 0.2) +
                                          test::box("crate", 1.5, -0.5, 0.2, 0.2),
                                      "cylinder");
    xml.replace(xml.find("</mujoco>"), 9,
                "<contact><pair geom1=\"left\" geom2=\"right\"/></contact></mujoco>");
    const auto scene = inline_(xml);
    std::string why;
    ASSERT_TRUE(PlanarArmChecker::supports(*scene, &why)) << why;
    PlanarArmChecker native(scene);
    CollisionChecker mujoco(scene);
    std::mt19937 rng(11);
    for (int i = 0; i < 200; ++i) {
      const auto q = randomConfiguration(rng, *scene, i % 2 == 1);
      const bool expected = mujoco.isColliding(q.data());
      if (apart < 0.4) {
        EXPECT_TRUE(expected);  // the balls overlap
      }
      EXPECT_EQ(native.isColliding(q.data()), expected);
      EXPECT_EQ(native.classify(q.data()), native.classifyUnscreened(q.data()));
    }
  }
}

// A capsule that passes through a box with both ends outside it: MuJoCo 2.2.2's
// mjc_CapsuleBox picks the near end (over the box's face) as the capsule's point nearest to
// the box, finds it apart, and reports no contact. The native checker, as CollisionChecker,
// decides a capsule-box pair by the geometry: a contact, found without asking MuJoCo. A box
// whose face is 1e-6 beyond the capsule is free, also natively; one 1e-13 beyond it, within
// the band, is left to CollisionChecker (free).
TEST_F(PlanarArmCheckerTest, DecidesACapsuleThroughABoxByTheGeometry) {
  // Straight along x: link 2's axis runs from (1, 0, 0.1) to (2, 0, 0.1), through the box
  // [1.15, 1.55] x [-0.8, 0.8] x [-0.3, 0.3] (the `table` map's table).
  const double straight[2] = {0.0, 0.0};
  const auto through = inline_(test::planarArm(2, 1.0, test::box("table", 1.35, 0.0, 0.2, 0.8)));
  PlanarArmChecker native(through);
  CollisionChecker mujoco(through);
  test::RawMujoco raw(through);
  EXPECT_FALSE(raw.isColliding(straight));
  EXPECT_EQ(native.classify(straight), Verdict::kColliding);
  EXPECT_EQ(native.classifyUnscreened(straight), Verdict::kColliding);
  EXPECT_TRUE(native.isColliding(straight));
  EXPECT_TRUE(native.isPrefixColliding(straight, 2));
  EXPECT_FALSE(native.isPrefixColliding(straight, 1));  // link 1 ends 0.15 short of it
  EXPECT_TRUE(mujoco.isColliding(straight));
  EXPECT_EQ(native.fallbacks(), 0u);
  EXPECT_LE(native.clearance(straight), 0.0);
  // The box beside link 2, its face parallel to the axis at 0.05 + 1e-6 and 0.05 + 1e-13
  // from it: outside and inside the band of a world obstacle (1e-11 of the extent, ~3 here).
  for (const double beyond : {1e-6, 1e-13}) {
    const auto beside =
        inline_(test::planarArm(2, 1.0, test::box("table", 1.35, 0.85 + beyond, 0.2, 0.8)));
    PlanarArmChecker near(beside);
    CollisionChecker near_mujoco(beside);
    const bool inside_band = beyond < 1e-9;
    EXPECT_FALSE(test::RawMujoco(beside).isColliding(straight));
    EXPECT_FALSE(near_mujoco.isColliding(straight));
    EXPECT_EQ(near.classify(straight), inside_band ? Verdict::kUncertain : Verdict::kFree)
        << beyond;
    EXPECT_FALSE(near.isColliding(straight));
    EXPECT_EQ(near.fallbacks(), inside_band ? 1u : 0u);
  }
}

// ---------------------------------------------------------------------------------------
// Clearances.

TEST_F(PlanarArmCheckerTest, ClearanceIsTheDistance) {
  // A straight 2-link arm (radius 0.05, axis from (0, 0, 0.1) to (2, 0, 0.1)) and a ball of
  // radius 0.2 centred at (1.2, 0.5, 0).
  const auto scene = inline_(test::planarArm(2, 1.0, test::sphere("ball", 1.2, 0.5, 0.2)));
  PlanarArmChecker native(scene);
  const double q[2] = {0.0, 0.0};
  const double distance = std::hypot(0.5, 0.1) - 0.2 - 0.05;
  const double c = native.clearance(q);
  EXPECT_LT(c, distance);
  EXPECT_NEAR(c, distance, 1e-9);
  EXPECT_NEAR(native.sweepBound(0), 2.0 + 0.05, 1e-12);
  EXPECT_NEAR(native.sweepBound(1), 1.0 + 0.05, 1e-12);
  double radians[2];
  native.jointClearance(q, std::numeric_limits<double>::infinity(), radians);
  // Joint 1 swings link 2 (the one near the ball) within 2.05 of its axis; joint 2 swings
  // it within 1.05 of its own.
  EXPECT_NEAR(radians[0], c / 2.05, 1e-12);
  EXPECT_NEAR(radians[1], c / 1.05, 1e-12);
  // Link 1 is farther: it limits neither joint, and joint 2 does not move it at all.
  EXPECT_GT(radians[1], c / native.sweepBound(0));
}

// For random configurations the native checker calls free, turning one joint by less than
// its certified angle, or all joints so that no point moves as far as the clearance, never
// makes MuJoCo find a contact.
class ClearanceBounds : public test::MujocoTest,
                        public ::testing::WithParamInterface<ShippedCase> {};

TEST_P(ClearanceBounds, AreTrueLowerBounds) {
  expectClearancesAreLowerBounds(shippedScene(GetParam().robot, GetParam().map));
}

// A query a few lattice steps from the last computed one may be answered from it (every
// joint may turn past the horizon): then the computed answer is at least the horizon too,
// and MuJoCo finds no contact along those turns. Otherwise the answer is the computed one.
TEST_P(ClearanceBounds, FromTheLastComputedQueryAreTrueLowerBounds) {
  const auto scene = shippedScene(GetParam().robot, GetParam().map);
  PlanarArmChecker walker(scene);  // walks the lattice, answering from its anchor when it can
  PlanarArmChecker fresh(scene);   // computes every answer
  CollisionChecker mujoco(scene);
  const std::size_t dof = scene->dof();
  const double step = 2 * M_PI / 256;
  const double horizon = 1.01 * step;  // the lattice's
  std::mt19937 rng(23);
  std::uniform_int_distribution<std::size_t> joint(0, dof - 1);
  std::uniform_int_distribution<int> sign(0, 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uint64_t asked = 0;
  for (int walk = 0; walk < scaled(60); ++walk) {
    auto q = randomConfiguration(rng, *scene);
    for (int s = 0; s < 40; ++s) {
      auto next = q;
      next[joint(rng)] += sign(rng) ? step : -step;
      if (mujoco.isColliding(next.data())) continue;  // the lattice asks at free ones
      q = next;
      std::vector<double> got(dof), computed(dof);
      walker.jointClearance(q.data(), horizon, got.data());
      ++asked;
      fresh.jointClearance(q.data(), 2 * horizon, computed.data());  // no anchor at this
      fresh.jointClearance(q.data(), horizon, computed.data());      // horizon: computed
      for (std::size_t j = 0; j < dof; ++j) {
        if (got[j] != computed[j]) {
          ASSERT_EQ(got[j], horizon) << "joint " << j;
          ASSERT_GE(computed[j], horizon) << "joint " << j;
        }
        for (double f : {-1.0 + 1e-9, -unit(rng), unit(rng), 1.0 - 1e-9}) {
          auto moved = q;
          moved[j] += f * std::min(got[j], 4.0);
          ASSERT_FALSE(mujoco.isColliding(moved.data()))
              << "joint " << j << " turned by " << f << " x " << got[j];
        }
      }
    }
  }
  // Some answers came from the anchor, and some were computed.
  EXPECT_LT(walker.clearanceQueries(), asked);
  EXPECT_GT(walker.clearanceQueries(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Cylinders, ClearanceBounds,
                         ::testing::Values(ShippedCase{"arm2_cylinder", "experiment_first"},
                                           ShippedCase{"arm3_cylinder_paper", "experiment"},
                                           ShippedCase{"arm3_cylinder", "random_boxes"},
                                           ShippedCase{"arm4_cylinder", "table"}),
                         [](const auto& p) { return p.param.robot + "_" + p.param.map; });

INSTANTIATE_TEST_SUITE_P(Capsules, ClearanceBounds,
                         ::testing::Values(ShippedCase{"arm2", "experiment"},
                                           ShippedCase{"arm3", "random_boxes"},
                                           ShippedCase{"arm4", "table"},
                                           ShippedCase{"arm3", "balls_near"}),
                         [](const auto& p) { return p.param.robot + "_" + p.param.map; });

// ---------------------------------------------------------------------------------------
// Planning: the same edges and the same plans with either checker.

// Hides the clearance of the checker it wraps: the lattice then samples every move.
class WithoutClearance : public ArmChecker {
 public:
  explicit WithoutClearance(ArmChecker& inner) : inner_(inner) {}
  std::size_t dof() const override { return inner_.dof(); }
  bool isColliding(const double* q) override {
    ++collision_checks_;
    return inner_.isColliding(q);
  }
  std::array<double, 3> endEffector(const double* q) override { return inner_.endEffector(q); }
  // Prefix checks are not clearance: kept, so the heuristic and hence the plans are the same.
  bool isPrefixColliding(const double* q, std::size_t joints) override {
    return inner_.isPrefixColliding(q, joints);
  }
  bool checksPrefixes() const override { return inner_.checksPrefixes(); }

 private:
  ArmChecker& inner_;
};

TEST_F(PlanarArmCheckerTest, SameEdgesAsMujoco) {
  for (const char* robot : {"arm2", "arm3", "arm4"}) {
    for (const char* map : {"experiment", "random_boxes"}) {
      const auto scene = shippedScene(robot, map);
      PlanarArmChecker native(scene);
      CollisionChecker mujoco(scene);
      const Lattice lattice(Lattice::kDefaultUnits, scene->jointRanges());
      LatticeProblem with_mujoco(lattice, mujoco, ConfigurationGoal{LatticeConfig(lattice.dof())},
                                 {}, 1.0);
      LatticeProblem with_native(lattice, native, ConfigurationGoal{LatticeConfig(lattice.dof())},
                                 {}, 1.0);
      std::mt19937 rng(23);
      int free_edges = 0;
      for (int trial = 0; trial < scaled(1500); ++trial) {
        LatticeConfig c(lattice.dof());
        for (std::size_t i = 0; i < c.size(); ++i) {
          c[i] = std::uniform_int_distribution<int>(lattice.minIndex(i), lattice.maxIndex(i))(rng);
        }
        if (!with_mujoco.isFree(c)) continue;
        ASSERT_TRUE(with_native.isFree(c));
        for (int a = 0; a < lattice.numActions(); ++a) {
          const bool expected = with_mujoco.isMoveFree(c.data(), a);
          ASSERT_EQ(with_native.isMoveFree(c.data(), a), expected)
              << robot << " on " << map << " at " << formatConfig(c) << " action " << a;
          free_edges += expected;
        }
      }
      EXPECT_GT(free_edges, 100) << robot << " on " << map;
    }
  }
}

struct PlanCase {
  std::string robot, map;
  int units;
  int tasks;
};

class SamePlans : public test::MujocoTest, public ::testing::WithParamInterface<PlanCase> {};

TEST_P(SamePlans, AsWithMujoco) {
  const PlanCase& pc = GetParam();
  const auto scene = shippedScene(pc.robot, pc.map);
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  WithoutClearance sampled(native);
  const Lattice lattice(pc.units, scene->jointRanges());
  std::mt19937 rng(pc.units + static_cast<int>(pc.robot.size()));
  int solved = 0;
  for (int task_index = 0; task_index < pc.tasks; ++task_index) {
    LatticeTask task;
    auto randomConfig = [&] {
      LatticeConfig c(lattice.dof());
      for (std::size_t i = 0; i < c.size(); ++i) {
        c[i] = std::uniform_int_distribution<int>(lattice.minIndex(i), lattice.maxIndex(i))(rng);
      }
      return c;
    };
    auto randomFree = [&] {
      for (;;) {
        LatticeConfig c = randomConfig();
        const auto q = lattice.toRadians(c);
        if (!mujoco.isColliding(q.data())) return c;
      }
    };
    task.start = randomFree();
    task.goal = ConfigurationGoal{randomFree()};
    for (bool lazy : {false, true}) {
      LatticePlannerOptions options;
      options.problem.checks_per_step = 8;
      options.search.lazy = lazy;
      const LatticePlan expected = planOnLattice(lattice, mujoco, scene->reach(), task, options);
      for (ArmChecker* checker :
           {static_cast<ArmChecker*>(&native), static_cast<ArmChecker*>(&sampled)}) {
        const LatticePlan plan = planOnLattice(lattice, *checker, scene->reach(), task, options);
        SCOPED_TRACE("task " + std::to_string(task_index) + (lazy ? " lazy" : " eager") +
                     (checker == &native ? " native" : " native without clearance") + " from " +
                     formatConfig(task.start));
        EXPECT_EQ(plan.search.status, expected.search.status);
        EXPECT_EQ(plan.search.cost, expected.search.cost);
        EXPECT_EQ(plan.path, expected.path);
        EXPECT_EQ(plan.search.stats.expansions, expected.search.stats.expansions);
      }
      solved += expected.search.status == SearchStatus::kSolved;
    }
  }
  EXPECT_GT(solved, 0);
}

INSTANTIATE_TEST_SUITE_P(Capsules, SamePlans,
                         ::testing::Values(PlanCase{"arm2", "experiment", 128, 6},
                                           PlanCase{"arm2", "random_boxes", 128, 6},
                                           PlanCase{"arm2", "table", 96, 6},
                                           PlanCase{"arm3", "experiment", 32, 4},
                                           PlanCase{"arm3", "random_balls", 24, 4}),
                         [](const auto& p) {
                           return p.param.robot + "_" + p.param.map + "_" +
                                  std::to_string(p.param.units);
                         });

INSTANTIATE_TEST_SUITE_P(Cylinders, SamePlans,
                         ::testing::Values(PlanCase{"arm2_cylinder", "experiment_first", 128, 6},
                                           PlanCase{"arm3_cylinder_paper", "experiment", 32, 4}),
                         [](const auto& p) {
                           return p.param.robot + "_" + p.param.map + "_" +
                                  std::to_string(p.param.units);
                         });

// The paper's task on the default scene at full resolution.
TEST_F(PlanarArmCheckerTest, SamePlanAsMujocoOnTheDefaultTask) {
  const auto scene = Scene::load(SceneSource::fromFile(kScenes + "/default.xml"));
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  const Lattice lattice(Lattice::kDefaultUnits, scene->jointRanges());
  LatticeTask task;
  task.start = lattice.nearest({0.0, 0.0});
  task.goal = ConfigurationGoal{lattice.nearest({1.0062913968529805, -0.4908738521234052})};
  for (bool lazy : {false, true}) {
    LatticePlannerOptions options;
    options.search.lazy = lazy;
    const LatticePlan expected = planOnLattice(lattice, mujoco, scene->reach(), task, options);
    const LatticePlan plan = planOnLattice(lattice, native, scene->reach(), task, options);
    ASSERT_EQ(expected.search.status, SearchStatus::kSolved);
    EXPECT_EQ(plan.search.status, expected.search.status);
    EXPECT_EQ(plan.search.cost, expected.search.cost);
    EXPECT_EQ(plan.path, expected.path);
    // Certified moves need far fewer checks.
    EXPECT_LT(plan.search.stats.collision_checks * 10, expected.search.stats.collision_checks);
  }
}

// The paper's own tasks on the cylinder arms and the map they were made on (from the shared
// folder beside the checkout, or MPM_PAPER_DATA_DIR; skipped without it): A* finds the same plans
// with either checker, at 8 checks a step and at 1 (the paper's).
struct PaperCase {
  std::string robot, file;
  std::vector<std::size_t> tasks;  // indices into the file (quick ones: MuJoCo is slow)
};

class PaperTasks : public test::MujocoTest, public ::testing::WithParamInterface<PaperCase> {};

TEST_P(PaperTasks, SamePlansAsMujoco) {
  const char* dir = std::getenv("MPM_PAPER_DATA_DIR");  // else the shared folder beside
  const std::string path = std::string(dir ? dir : MPM_PAPER_DATA_DIR) + "/" + GetParam().file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const TaskSet set = importPaperTasks(path, false);
  const auto scene = shippedScene(GetParam().robot, "experiment_first");
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  const Lattice lattice(Lattice::kDefaultUnits, scene->jointRanges());
  int solved = 0;
  for (std::size_t index : GetParam().tasks) {
    ASSERT_LT(index, set.tasks.size());
    const LatticeTask& task = set.tasks[index].task;
    for (int checks : {8, 1}) {
      LatticePlannerOptions options;
      options.problem.checks_per_step = checks;
      const LatticePlan expected = planOnLattice(lattice, mujoco, scene->reach(), task, options);
      const LatticePlan plan = planOnLattice(lattice, native, scene->reach(), task, options);
      SCOPED_TRACE("task " + std::to_string(index) + ", " + std::to_string(checks) + " checks");
      EXPECT_EQ(plan.search.status, expected.search.status);
      EXPECT_EQ(plan.search.cost, expected.search.cost);
      EXPECT_EQ(plan.path, expected.path);
      EXPECT_EQ(plan.search.stats.expansions, expected.search.stats.expansions);
      solved += expected.search.status == SearchStatus::kSolved;
    }
  }
  EXPECT_GT(solved, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Cylinders, PaperTasks,
    ::testing::Values(PaperCase{"arm2_cylinder", "4_hard.scen", {0}},
                      PaperCase{"arm2_cylinder_rotated", "4_hard.scen", {0, 1}},
                      PaperCase{"arm2_cylinder", "4_2-dof_pos_hard.scen", {0}},
                      PaperCase{"arm3_cylinder_paper", "3-dof_hard.scen", {6, 21, 29}}),
    [](const auto& p) {
      std::string name = p.param.robot + "_" + p.param.file;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

// ---------------------------------------------------------------------------------------
// Not a test (disabled, no thresholds): the time of single checks, for docs/PERFORMANCE.md.
//   ./build/bin/mujoco_tests --gtest_also_run_disabled_tests --gtest_filter='*CheckTiming*'
// Uniform random configurations, and a walk like the planner's: unit lattice moves (256
// units) sampled at 8 points each.

double nanosecondsPerCall(const std::vector<std::vector<double>>& qs,
                          const std::function<void(const double*)>& call) {
  double best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto begin = std::chrono::steady_clock::now();
    for (const auto& q : qs) call(q.data());
    const auto end = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::nano>(end - begin).count());
  }
  return best / static_cast<double>(qs.size());
}

TEST_F(PlanarArmCheckerTest, DISABLED_CheckTiming) {
  for (const char* robot :
       {"arm2", "arm3", "arm4", "arm2_cylinder", "arm3_cylinder_paper", "arm4_cylinder"}) {
    const bool cylinder = std::string(robot).find("cylinder") != std::string::npos;
    const char* map = cylinder ? "experiment_first" : "experiment";
    const auto scene = shippedScene(robot, map);
    PlanarArmChecker native(scene);
    CollisionChecker mujoco(scene);
    std::mt19937 rng(99);
    std::vector<std::vector<double>> uniform, walk;
    for (int i = 0; i < 100000; ++i) uniform.push_back(randomConfiguration(rng, *scene));
    const double delta = 2 * M_PI / 256;
    auto q = std::vector<double>(scene->dof(), 0.0);
    while (walk.size() < 100000) {
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, q.size() - 1)(rng);
      const double sign = rng() % 2 ? 1.0 : -1.0;
      if (j > 0 && std::abs(q[j] + sign * delta) > M_PI) continue;
      for (int t = 1; t <= 8; ++t) {
        walk.push_back(q);
        walk.back()[j] += sign * delta * t / 8;
      }
      q[j] += sign * delta;
    }
    std::vector<double> radians(scene->dof());
    int sink = 0;
    for (const auto* set : {&uniform, &walk}) {
      const char* name = set == &uniform ? "uniform" : "walk";
      const double mj =
          nanosecondsPerCall(*set, [&](const double* c) { sink += mujoco.isColliding(c); });
      const double nat =
          nanosecondsPerCall(*set, [&](const double* c) { sink += native.isColliding(c); });
      const double clear = nanosecondsPerCall(
          *set, [&](const double* c) { native.jointClearance(c, 2 * delta, radians.data()); });
      std::printf(
          "%s on %s, %s configurations: MuJoCo %.0f ns, native %.0f ns (%.1fx), "
          "jointClearance %.0f ns\n",
          robot, map, name, mj, nat, mj / nat, clear);
    }
    EXPECT_GE(sink, 0);
  }
}

}  // namespace
}  // namespace mpm::mujoco
