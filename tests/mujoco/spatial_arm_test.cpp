// Spatial hinge chains: the shipped UR5e-like and Panda-like arms against an independent
// DH computation, their reach bounds against sampled configurations, their home poses
// free on every map, and the checker choice for arms that are not planar.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "brute_force.h"
#include "mjcf.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/plan_replay.h"
#include "mpm/mujoco/scene.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

std::string scenePath(const std::string& rel) { return std::string(MPM_SCENES_DIR) + "/" + rel; }

std::shared_ptr<const Scene> robot(const std::string& name) {
  return Scene::load(SceneSource::fromFile(scenePath("robots/" + name + ".xml")));
}

// ---------------------------------------------------------------------------------------
// Forward kinematics, written from the makers' DH tables (scripts/generate_spatial_scenes.py
// is not read: these are the published numbers, typed in again).

struct DhRow {
  double a, d, alpha;
};

const double kHalfPi = M_PI / 2;

// Universal Robots' UR5e, standard DH: T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
const std::vector<DhRow> kUr5e = {{0, 0.1625, kHalfPi}, {-0.425, 0, 0},        {-0.3922, 0, 0},
                                  {0, 0.1333, kHalfPi}, {0, 0.0997, -kHalfPi}, {0, 0.0996, 0}};
// Franka's Panda, modified DH: T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d), then the flange.
const std::vector<DhRow> kPanda = {
    {0, 0.333, 0},        {0, 0, -kHalfPi},           {0, 0.316, kHalfPi},
    {0.0825, 0, kHalfPi}, {-0.0825, 0.384, -kHalfPi}, {0, 0, kHalfPi},
    {0.088, 0, kHalfPi}};
const DhRow kPandaFlange = {0, 0.107, 0};

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Translation3d;
using Eigen::Vector3d;

Isometry3d standardDh(const DhRow& r, double theta) {
  return Isometry3d(AngleAxisd(theta, Vector3d::UnitZ())) * Translation3d(r.a, 0, r.d) *
         AngleAxisd(r.alpha, Vector3d::UnitX());
}

Isometry3d modifiedDh(const DhRow& r, double theta) {
  return Isometry3d(AngleAxisd(r.alpha, Vector3d::UnitX())) * Translation3d(r.a, 0, 0) *
         AngleAxisd(theta, Vector3d::UnitZ()) * Translation3d(0, 0, r.d);
}

Vector3d ur5eFlange(const std::vector<double>& q) {
  Isometry3d t = Isometry3d::Identity();
  for (std::size_t i = 0; i < kUr5e.size(); ++i) t = t * standardDh(kUr5e[i], q[i]);
  return t.translation();
}

Vector3d pandaFlange(const std::vector<double>& q) {
  Isometry3d t = Isometry3d::Identity();
  for (std::size_t i = 0; i < kPanda.size(); ++i) t = t * modifiedDh(kPanda[i], q[i]);
  return (t * modifiedDh(kPandaFlange, 0.0)).translation();
}

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// mj_kinematics at q: the data, to read site and joint frames from.
DataPtr kinematicsAt(const Scene& scene, const std::vector<double>& q) {
  DataPtr d(mj_makeData(&scene.model()));
  for (std::size_t i = 0; i < q.size(); ++i) d->qpos[scene.joints()[i].qpos_address] = q[i];
  mj_kinematics(&scene.model(), d.get());
  return d;
}

Vector3d site(const Scene& scene, const mjData& d) {
  const mjtNum* p = d.site_xpos + 3 * scene.siteId();
  return {p[0], p[1], p[2]};
}

std::vector<double> homeOf(const Scene& scene) {
  const mjModel& m = scene.model();
  const int key = mj_name2id(&m, mjOBJ_KEY, "home");
  EXPECT_GE(key, 0) << "no keyframe 'home'";
  std::vector<double> q;
  for (const ArmJoint& j : scene.joints()) {
    q.push_back(key >= 0 ? m.key_qpos[key * m.nq + j.qpos_address] : 0.0);
  }
  return q;
}

std::vector<double> draw(const Scene& scene, std::mt19937& rng) {
  std::vector<double> q;
  for (const ArmJoint& j : scene.joints()) {
    const double lo = j.wraps ? -M_PI : j.lower, hi = j.wraps ? M_PI : j.upper;
    q.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
  }
  return q;
}

class SpatialArmTest : public test::MujocoTest {};

void expectDh(const Scene& scene, Vector3d (*flange)(const std::vector<double>&)) {
  std::vector<std::vector<double>> configurations = {std::vector<double>(scene.dof(), 0.0),
                                                     homeOf(scene)};
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) configurations.push_back(draw(scene, rng));
  for (const auto& q : configurations) {
    const DataPtr d = kinematicsAt(scene, q);
    const Vector3d expected = flange(q), got = site(scene, *d);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-9) << "coordinate " << i;
  }
}

TEST_F(SpatialArmTest, Ur5eSiteIsTheDhFlange) {
  const auto scene = robot("ur5e");
  ASSERT_EQ(scene->dof(), 6u);
  expectDh(*scene, &ur5eFlange);
  // At q = 0 the arm lies along -x: x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
  const Vector3d zero = site(*scene, *kinematicsAt(*scene, std::vector<double>(6, 0.0)));
  EXPECT_NEAR(zero.x(), -0.8172, 1e-12);
  EXPECT_NEAR(zero.y(), -0.2329, 1e-12);
  EXPECT_NEAR(zero.z(), 0.0628, 1e-12);
  for (std::size_t j = 0; j < 6; ++j) {
    const double limit = j == 2 ? M_PI : 2 * M_PI;  // the elbow turns half as far
    EXPECT_FALSE(scene->joints()[j].wraps);
    EXPECT_NEAR(scene->joints()[j].lower, -limit, 1e-12) << scene->joints()[j].name;
    EXPECT_NEAR(scene->joints()[j].upper, limit, 1e-12) << scene->joints()[j].name;
  }
}

TEST_F(SpatialArmTest, PandaSiteIsTheDhFlange) {
  const auto scene = robot("panda");
  ASSERT_EQ(scene->dof(), 7u);
  expectDh(*scene, &pandaFlange);
  // Franka's "ready" pose puts the flange 0.307 in front of the base at 0.59 up.
  const Vector3d ready = site(*scene, *kinematicsAt(*scene, homeOf(*scene)));
  EXPECT_NEAR(ready.x(), 0.3069, 1e-4);
  EXPECT_NEAR(ready.y(), 0.0, 1e-12);
  EXPECT_NEAR(ready.z(), 0.5903, 1e-4);
  const double limits[7][2] = {{-2.8973, 2.8973},  {-1.7628, 1.7628}, {-2.8973, 2.8973},
                               {-3.0718, -0.0698}, {-2.8973, 2.8973}, {-0.0175, 3.7525},
                               {-2.8973, 2.8973}};
  for (std::size_t j = 0; j < 7; ++j) {
    EXPECT_EQ(scene->joints()[j].lower, limits[j][0]) << scene->joints()[j].name;
    EXPECT_EQ(scene->joints()[j].upper, limits[j][1]) << scene->joints()[j].name;
  }
}

// ---------------------------------------------------------------------------------------
// ArmReach: the site's distance to every joint axis, in every configuration, stays within
// the bound (admissible heuristics and certified motions rely on it).

// A chain with skew axes, limited and not, and offsets along the axes.
const char kSkewChain[] = R"(<mujoco><worldbody>
  <body name="b1" pos="0 0 0.2"><joint name="yaw" axis="0 0 1"/>
    <geom name="g1" type="capsule" fromto="0 0 0 0.1 0.2 0.3" size="0.03"/>
    <body name="b2" pos="0.1 0.2 0.3" euler="20 30 40"><joint name="tilt" axis="1 1 0" pos="0 0 0.05" range="-2 2" limited="true"/>
      <geom name="g2" type="capsule" fromto="0 0 0 0.4 0 0" size="0.03"/>
      <body name="b3" pos="0.4 0 0"><joint name="twist" axis="0.3 -0.5 1" pos="0.1 0 0"/>
        <geom name="g3" type="capsule" fromto="0 0 0 0 0.3 0.1" size="0.03"/>
        <site name="ee" pos="0.05 0.3 0.1"/>
      </body></body></body></worldbody></mujoco>)";

void expectReachBounds(const Scene& scene, int samples) {
  const ArmReach& reach = scene.reach();
  ASSERT_EQ(reach.from_joint.size(), scene.dof());
  std::mt19937 rng(11);
  std::vector<double> largest(scene.dof(), 0.0);
  for (int k = 0; k < samples; ++k) {
    const std::vector<double> q = draw(scene, rng);
    const DataPtr d = kinematicsAt(scene, q);
    const Vector3d p = site(scene, *d);
    for (std::size_t i = 0; i < scene.dof(); ++i) {
      const int j = scene.joints()[i].joint_id;
      const Vector3d anchor(d->xanchor + 3 * j), axis(d->xaxis + 3 * j);
      const double distance = (p - anchor).cross(axis.normalized()).norm();
      largest[i] = std::max(largest[i], distance);
      EXPECT_LE(distance, reach.from_joint[i] + 1e-12) << "joint " << i << " sample " << k;
    }
  }
  // The bounds stay useful: the sums of link lengths, not a loose constant.
  for (std::size_t i = 0; i < scene.dof(); ++i) EXPECT_GT(largest[i], 0.0) << "joint " << i;
}

TEST_F(SpatialArmTest, ReachBoundsTheSiteAroundEveryAxis) {
  expectReachBounds(*robot("ur5e"), 3000);
  expectReachBounds(*robot("panda"), 3000);
  expectReachBounds(*Scene::load(SceneSource::fromString(kSkewChain)), 3000);
}

TEST_F(SpatialArmTest, ReachIsTheSumOfTheLinkLengths) {
  // Each UR5e row offsets the next joint's anchor by one of a or d, so the anchors are
  // the DH offsets apart and the bound from joint i sums the offsets from row i + 1 on.
  const auto scene = robot("ur5e");  // the reach lives as long as its scene
  const ArmReach& reach = scene->reach();
  EXPECT_NEAR(reach.from_joint[5], 0.0996, 1e-12);
  EXPECT_NEAR(reach.from_joint[4], 0.0996 + 0.0997, 1e-12);
  EXPECT_NEAR(reach.from_joint[3], 0.0996 + 0.0997 + 0.1333, 1e-12);
  EXPECT_NEAR(reach.from_joint[2], 0.0996 + 0.0997 + 0.1333 + 0.3922, 1e-12);
}

// ---------------------------------------------------------------------------------------
// The home pose of every spatial scene is free, through the planner's own checker.

TEST_F(SpatialArmTest, HomeIsFreeOnEveryMap) {
  for (const char* arm : {"ur5e", "panda"}) {
    for (const char* map : {"table", "shelf", "cage", "box"}) {
      const std::string file = std::string(arm) + "_" + map + ".xml";
      SCOPED_TRACE(file);
      const auto scene = Scene::load(SceneSource::fromFile(scenePath(file)));
      CollisionChecker checker(scene);
      const std::vector<double> home = homeOf(*scene);
      EXPECT_FALSE(checker.isColliding(home.data()));
      EXPECT_TRUE(checker.contacts(home.data()).empty());
    }
  }
}

bool touches(const std::vector<Contact>& contacts, const std::string& a, const std::string& b) {
  for (const Contact& c : contacts) {
    if ((c.geom1 == a && c.geom2 == b) || (c.geom1 == b && c.geom2 == a)) return true;
  }
  return false;
}

TEST_F(SpatialArmTest, TheBaseCollidesWithTheOuterLinksOnly) {
  for (const char* arm : {"ur5e", "panda"}) {
    SCOPED_TRACE(arm);
    const auto scene = robot(arm);
    CollisionChecker checker(scene);
    // The base and the first link overlap in every configuration (the first link stands on
    // the base): the collision bits, not luck, keep q = 0 free.
    const std::vector<double> zero(scene->dof(), 0.0);
    EXPECT_TRUE(checker.contacts(zero.data()).empty());
  }
  // UR5e: shoulder lift -90 degrees raises the upper arm, the elbow at 180 folds the
  // forearm back down along it, its end just above the base.
  CollisionChecker ur5e(robot("ur5e"));
  const std::vector<double> folded = {0, -kHalfPi, M_PI, 0, 0, 0};
  EXPECT_TRUE(touches(ur5e.contacts(folded.data()), "base", "forearm_geom"));
  EXPECT_FALSE(touches(ur5e.contacts(folded.data()), "base", "shoulder_geom"));
}

// ---------------------------------------------------------------------------------------
// The native checker refuses arms that are not planar; MuJoCo's plans them.

TEST_F(SpatialArmTest, NativeIsRefusedWithAReason) {
  for (const auto& scene :
       {robot("ur5e"), robot("panda"), Scene::load(SceneSource::fromString(kSkewChain))}) {
    const CheckerChoice choice = chooseChecker(*scene);
    EXPECT_EQ(choice.used, CheckerKind::kMujoco);
    EXPECT_NE(choice.refused, "");
    EXPECT_EQ(choice.describe().rfind("mujoco (native refused: ", 0), 0u) << choice.describe();
    EXPECT_NE(dynamic_cast<CollisionChecker*>(makeArmChecker(scene).get()), nullptr);
    EXPECT_EQ(chooseChecker(*scene, CheckerKind::kMujoco).describe(), "mujoco");
  }
}

TEST_F(SpatialArmTest, TheLatticeKeyHoldsBothArms) {
  for (const char* arm : {"ur5e", "panda"}) {
    const auto scene = robot(arm);
    EXPECT_NO_THROW(Lattice(Lattice::kDefaultUnits, scene->jointRanges())) << arm;
  }
}

// ---------------------------------------------------------------------------------------
// Configuration goals plan through MuJoCo's checker.

// A* on the skew chain among two balls: the optimal cost of an independent Dijkstra over
// the whole lattice, WA* within its bound, every path free at 64 sub-steps a move.
TEST_F(SpatialArmTest, AStarIsOptimalOnASkewChain) {
  std::string xml = kSkewChain;
  xml.insert(xml.find("<body"),
             test::sphere("ball_a", 0.35, 0.3, 0.12) + test::sphere("ball_b", -0.3, -0.2, 0.15));
  const auto scene = Scene::load(SceneSource::fromString(xml));
  CollisionChecker checker(scene);
  const Lattice lattice(16, scene->jointRanges());
  const test::BruteForceWorld w = test::worldOf(lattice, 4, CostModel::unit());
  std::mt19937 rng(5);
  int solved = 0;
  for (int trial = 0; trial < 6; ++trial) {
    LatticeTask task;
    task.start = test::randomFree(rng, lattice, checker);
    const LatticeConfig goal = test::randomFree(rng, lattice, checker);
    task.goal = ConfigurationGoal{goal};
    const auto is_goal = [goal](const LatticeConfig& q) { return q == goal; };
    const auto optimal = test::bruteForceCost(checker, w, task.start, is_goal);
    for (double weight : {1.0, 2.0}) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " w " + std::to_string(weight));
      LatticePlannerOptions options;
      options.problem.checks_per_step = 4;
      options.search.weight = weight;
      const LatticePlan plan = planOnLattice(lattice, checker, scene->reach(), task, options);
      if (!optimal) {
        EXPECT_EQ(plan.search.status, SearchStatus::kNoPath);
        continue;
      }
      ASSERT_EQ(plan.search.status, SearchStatus::kSolved) << plan.message;
      EXPECT_NEAR(test::verifiedCost(plan, checker, w, is_goal), plan.search.cost, 1e-9);
      EXPECT_LE(plan.search.cost, weight * *optimal + 1e-9);
      if (weight == 1.0) {
        EXPECT_NEAR(plan.search.cost, *optimal, 1e-9);
      }
    }
    solved += optimal.has_value();
  }
  EXPECT_GT(solved, 0);
}

// The UR5e from home to a pose over the table, by WA* at the default resolution: a free
// path of unit moves from the start to the goal, free at 64 sub-steps a move.
TEST_F(SpatialArmTest, Ur5ePlansOverTheTable) {
  const auto scene = Scene::load(SceneSource::fromFile(scenePath("ur5e_table.xml")));
  const auto checker = makeArmChecker(scene);
  const Lattice lattice(Lattice::kDefaultUnits, scene->jointRanges());
  LatticeTask task;
  task.start = lattice.nearest(homeOf(*scene));
  const LatticeConfig goal = lattice.nearest({0.8, -0.6, 1.2, -2.2, -kHalfPi, 0.0});
  task.goal = ConfigurationGoal{goal};
  LatticePlannerOptions options;
  options.search.weight = 2.0;
  const LatticePlan plan = planOnLattice(lattice, *checker, scene->reach(), task, options);
  ASSERT_EQ(plan.search.status, SearchStatus::kSolved) << plan.message;
  ASSERT_GE(plan.path.size(), 2u);
  EXPECT_EQ(plan.path.front(), task.start);
  EXPECT_EQ(plan.path.back(), goal);
  std::vector<std::vector<double>> radians;
  for (std::size_t i = 0; i < plan.path.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(lattice.actionBetween(plan.path[i - 1].data(), plan.path[i].data()), 0) << i;
    }
    radians.push_back(lattice.toRadians(plan.path[i]));
  }
  CollisionChecker mujoco(scene);
  EXPECT_TRUE(replayPlan(mujoco, radians, 64).clean());
}

}  // namespace
}  // namespace mpm::mujoco
