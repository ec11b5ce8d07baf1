// The horn scenes (scenes/horn/hornN.xml) and their tasks (scenes/tasks/hornN.json) against
// OMPL 1.5.2's KinematicChain benchmark (demos/KinematicChain.h) as issue 23 states it. The
// formulas are worked out here in closed form, independently of scripts/generate_maps.py
// (which accumulates the walls segment by segment, as OMPL does), and the scenes are read
// through MuJoCo: a wall box's centre, orientation and half-length give its segment.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/mujoco/scene.h"
#include "mpm/tasks/task_set.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

constexpr double kExact = 1e-12;
constexpr double kLinkRadius = 0.002;
constexpr double kWallHalfThickness = 0.002;

struct Point {
  double x, y;
};

double eps(int n) { return std::log(static_cast<double>(n)) / n; }

// Vertex k (k = 0..n-1) of a wall: its start (1/n, y0) plus k segments of length `scale`
// at headings j pi / n, j = 1..k.
Point wallVertex(int n, int k, bool outer) {
  const double w = 1.0 / n;
  const double scale = w * (1.0 + (outer ? 1.0 : -1.0) * M_PI * eps(n));
  Point p{w, outer ? -eps(n) : eps(n)};
  for (int j = 1; j <= k; ++j) {
    p.x += scale * std::cos(j * M_PI / n);
    p.y += scale * std::sin(j * M_PI / n);
  }
  return p;
}

std::string hornFile(int n) {
  return std::string(MPM_SCENES_DIR) + "/horn/horn" + std::to_string(n) + ".xml";
}

std::string taskFile(int n) {
  return std::string(MPM_SCENES_DIR) + "/tasks/horn" + std::to_string(n) + ".json";
}

class HornTest : public test::MujocoTest, public ::testing::WithParamInterface<int> {
 protected:
  // The file as MuJoCo reads it, at every n (mpm's Scene takes at most Scene::kMaxJoints
  // hinges, for its lattice).
  void SetUp() override {
    test::MujocoTest::SetUp();
    std::array<char, 1024> error{};
    m_ = mj_loadXML(hornFile(GetParam()).c_str(), nullptr, error.data(),
                    static_cast<int>(error.size()));
    ASSERT_NE(m_, nullptr) << error.data();
    d_ = mj_makeData(m_);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
    test::MujocoTest::TearDown();
  }
  // The scene mpm plans on, or null where it refuses the chain (too many hinges today).
  static std::shared_ptr<const Scene> scene(int n) {
    if (static_cast<std::size_t>(n) > Scene::kMaxJoints) return nullptr;
    return Scene::load(SceneSource::fromFile(hornFile(n)));
  }
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

TEST_P(HornTest, WallsAreOmplsSegments) {
  const int n = GetParam();
  const mjModel& m = *m_;
  mjData* d = d_;
  int walls = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] == 0 && (m.geom_contype[g] || m.geom_conaffinity[g])) ++walls;
  }
  EXPECT_EQ(walls, 2 * (n - 1)) << "the horn's walls and nothing else in the world";
  mj_forward(&m, d);
  for (const bool outer : {true, false}) {
    for (int k = 1; k < n; ++k) {
      const std::string name =
          std::string(outer ? "outer" : "inner") + "_wall_" + std::to_string(k);
      SCOPED_TRACE(name);
      const int g = mj_name2id(&m, mjOBJ_GEOM, name.c_str());
      ASSERT_GE(g, 0);
      EXPECT_EQ(m.geom_type[g], mjGEOM_BOX);
      EXPECT_EQ(m.geom_size[3 * g + 1], kWallHalfThickness);
      const double* c = d->geom_xpos + 3 * g;
      const double* r = d->geom_xmat + 9 * g;
      // The box's x axis lies in the plane: its thickness and height axes are y and z.
      EXPECT_NEAR(r[6], 0.0, kExact);
      EXPECT_NEAR(r[8], 1.0, kExact);
      const double h = m.geom_size[3 * g];
      const Point a{c[0] - h * r[0], c[1] - h * r[3]}, b{c[0] + h * r[0], c[1] + h * r[3]};
      const Point p = wallVertex(n, k - 1, outer), q = wallVertex(n, k, outer);
      // A box has no direction; the inner wall's segments point backwards where
      // 1 - pi eps < 0 (n = 5).
      const double same = std::max(
          {std::abs(a.x - p.x), std::abs(a.y - p.y), std::abs(b.x - q.x), std::abs(b.y - q.y)});
      const double swapped = std::max(
          {std::abs(b.x - p.x), std::abs(b.y - p.y), std::abs(a.x - q.x), std::abs(a.y - q.y)});
      EXPECT_LE(std::min(same, swapped), kExact);
    }
  }
}

TEST_P(HornTest, ChainHasLinksOfLengthOneOverNAndUnlimitedHinges) {
  const int n = GetParam();
  const mjModel& m = *m_;
  mjData* d = d_;
  ASSERT_EQ(m.njnt, n);
  for (int j = 0; j < n; ++j) {
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE) << j;
    EXPECT_EQ(m.jnt_limited[j], 0) << j;
  }
  // Link ends at a seeded random configuration: the sums of headings, each link 1/n long.
  std::mt19937 rng(static_cast<unsigned>(n));
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < n; ++i) d->qpos[i] = angle(rng);
  mj_forward(&m, d);
  double theta = 0.0, x = 0.0, y = 0.0;
  for (int i = 1; i <= n; ++i) {
    const std::string name = "link" + std::to_string(i) + "_geom";
    const int g = mj_name2id(&m, mjOBJ_GEOM, name.c_str());
    ASSERT_GE(g, 0) << name;
    EXPECT_EQ(m.geom_type[g], mjGEOM_CAPSULE);
    EXPECT_EQ(m.geom_size[3 * g], kLinkRadius);
    EXPECT_NEAR(m.geom_size[3 * g + 1], 0.5 / n, kExact) << name;
    theta += d->qpos[i - 1];
    const double cx = x + 0.5 * std::cos(theta) / n, cy = y + 0.5 * std::sin(theta) / n;
    EXPECT_NEAR(d->geom_xpos[3 * g], cx, kExact) << name;
    EXPECT_NEAR(d->geom_xpos[3 * g + 1], cy, kExact) << name;
    x += std::cos(theta) / n;
    y += std::sin(theta) / n;
  }
  const int ee = mj_name2id(&m, mjOBJ_SITE, "ee");
  ASSERT_GE(ee, 0);
  EXPECT_NEAR(d->site_xpos[3 * ee], x, kExact);
  EXPECT_NEAR(d->site_xpos[3 * ee + 1], y, kExact);
}

TEST_P(HornTest, TaskIsOmplsStartAndGoalBesideTheirNearestLatticeValues) {
  const int n = GetParam();
  const TaskSet set = loadTaskSet(taskFile(n));
  ASSERT_EQ(set.scene.joints, static_cast<std::size_t>(n));
  ASSERT_EQ(set.tasks.size(), 1u);
  const TaskRecord& t = set.tasks[0];
  ASSERT_TRUE(t.start_radians && t.goal_radians);
  const double delta = 2.0 * M_PI / set.scene.units;
  const auto& goal = std::get<ConfigurationGoal>(t.task.goal).config;
  for (int i = 0; i < n; ++i) {
    const double start_q = i == 0 ? 0.0 : M_PI / n;
    const double goal_q = i == 0 ? M_PI - 0.001 : 0.0;
    EXPECT_NEAR((*t.start_radians)[i], start_q, kExact) << i;
    EXPECT_NEAR((*t.goal_radians)[i], goal_q, kExact) << i;
    // The nearest lattice values, the short way round, in [-units/2, units/2).
    EXPECT_LT(std::abs(std::remainder(t.task.start[i] * delta - start_q, 2 * M_PI)), delta / 2);
    EXPECT_LT(std::abs(std::remainder(goal[i] * delta - goal_q, 2 * M_PI)), delta / 2);
    EXPECT_GE(goal[i], -set.scene.units / 2);
    EXPECT_LT(goal[i], set.scene.units / 2);
  }
}

// MuJoCo's contacts at every n (mj_forward runs its collision detection; no contact is no
// collision, as CollisionChecker counts them), and CollisionChecker where mpm's Scene loads.
TEST_P(HornTest, StartAndGoalAreFree) {
  const int n = GetParam();
  const TaskSet set = loadTaskSet(taskFile(n));
  const TaskRecord& t = set.tasks.at(0);
  auto contacts = [&](const std::vector<double>& q) {
    for (int i = 0; i < n; ++i) d_->qpos[i] = q[i];
    mj_forward(m_, d_);
    return d_->ncon;
  };
  EXPECT_EQ(contacts(*t.start_radians), 0);
  EXPECT_EQ(contacts(*t.goal_radians), 0);
  // The lattice planners' ends: the nearest lattice configurations, and the straight joins
  // from the exact start and to the exact goal (sampled 64 times, finer than the motion
  // validator's 8 checks a lattice step), so a lattice that holds n joints can start.
  const double delta = 2.0 * M_PI / set.scene.units;
  const auto& goal = std::get<ConfigurationGoal>(t.task.goal).config;
  std::vector<double> q(n);
  for (int k = 0; k <= 64; ++k) {
    for (int i = 0; i < n; ++i) {
      q[i] = (*t.start_radians)[i] + (t.task.start[i] * delta - (*t.start_radians)[i]) * k / 64;
    }
    EXPECT_EQ(contacts(q), 0) << "start join, sample " << k;
    for (int i = 0; i < n; ++i) {
      const double gap = std::remainder((*t.goal_radians)[i] - goal[i] * delta, 2.0 * M_PI);
      q[i] = goal[i] * delta + gap * k / 64;
    }
    EXPECT_EQ(contacts(q), 0) << "goal join, sample " << k;
  }
  // Folded back onto itself the chain collides: MuJoCo sees the links.
  std::vector<double> folded(n, 0.0);
  folded[1] = M_PI - 0.05;
  folded[2] = M_PI - 0.05;
  EXPECT_GT(contacts(folded), 0);
  const auto planned = scene(n);
  if (!planned) GTEST_SKIP() << "mpm's Scene takes at most " << Scene::kMaxJoints << " hinges";
  CollisionChecker mujoco(planned);
  EXPECT_FALSE(mujoco.isColliding(t.start_radians->data()));
  EXPECT_FALSE(mujoco.isColliding(t.goal_radians->data()));
  EXPECT_TRUE(mujoco.isColliding(folded.data()));
}

// The native planar checker takes the horn (capsules in one plane, boxes turned about z);
// where it does, it must answer as MuJoCo does, on configurations near the start (mostly
// free, some touching the walls) and uniform ones (mostly self-colliding).
TEST_P(HornTest, NativeCheckerAgreesWithMujoco) {
  const int n = GetParam();
  const auto planned = scene(n);
  if (!planned) GTEST_SKIP() << "mpm's Scene takes at most " << Scene::kMaxJoints << " hinges";
  const CheckerChoice choice = chooseChecker(*planned);
  ASSERT_EQ(choice.used, CheckerKind::kNative) << choice.describe();
  const TaskRecord t = loadTaskSet(taskFile(n)).tasks[0];
  CollisionChecker mujoco(planned);
  PlanarArmChecker native(planned);
  std::mt19937 rng(static_cast<unsigned>(100 + n));
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), nudge(-0.15, 0.15);
  int free = 0, colliding = 0;
  std::vector<double> q(n);
  for (int k = 0; k < 400; ++k) {
    for (int i = 0; i < n; ++i) q[i] = k % 2 ? angle(rng) : (*t.start_radians)[i] + nudge(rng);
    const bool expected = mujoco.isColliding(q.data());
    EXPECT_EQ(native.isColliding(q.data()), expected) << "configuration " << k;
    ++(expected ? colliding : free);
  }
  EXPECT_GT(free, 20);
  EXPECT_GT(colliding, 20);
}

std::string linksName(const ::testing::TestParamInfo<int>& param) {
  return "links" + std::to_string(param.param);
}

INSTANTIATE_TEST_SUITE_P(Horn, HornTest, ::testing::Values(5, 10, 15, 20), linksName);

}  // namespace
}  // namespace mpm::mujoco
