// Position and pose goals on small spatial arms: the end-effector pose against MuJoCo's own
// site_xpos / site_xmat, the lattice goal test against an independent computation, the
// straight-line heuristic admissible and consistent against a brute-force breadth-first
// search to the goal set, and a planned path that reaches the goal and replays free.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "brute_force.h"
#include "lattice_cost_to_go.h"
#include "mjcf.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/spatial_goal.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/plan_replay.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mujoco_fixture.h"
#include "spatial_arm.h"
#include "toy_arm.h"

namespace mpm::mujoco {
namespace {

// MuJoCo's answer at q, computed here from a fresh mjData: site position and rotation matrix.
struct RawSite {
  std::array<double, 3> pos;
  std::array<double, 9> mat;
};

// MuJoCo's site at q from an mjData of its own (one per scene: making one per query
// would cost far more than the kinematics).
class RawKinematics {
 public:
  explicit RawKinematics(std::shared_ptr<const Scene> scene)
      : scene_(std::move(scene)), data_(mj_makeData(&scene_->model())) {}
  ~RawKinematics() { mj_deleteData(data_); }
  RawKinematics(const RawKinematics&) = delete;
  RawKinematics& operator=(const RawKinematics&) = delete;
  RawSite at(const std::vector<double>& q) {
    for (std::size_t i = 0; i < q.size(); ++i) data_->qpos[scene_->joints()[i].qpos_address] = q[i];
    mj_kinematics(&scene_->model(), data_);
    RawSite s;
    const int site = scene_->siteId();
    for (int k = 0; k < 3; ++k) s.pos[k] = data_->site_xpos[3 * site + k];
    for (int k = 0; k < 9; ++k) s.mat[k] = data_->site_xmat[9 * site + k];
    return s;
  }

 private:
  std::shared_ptr<const Scene> scene_;
  mjData* data_;
};

// The angle between two rotation matrices, from the trace of A^T B (not from quaternions).
double matrixAngle(const std::array<double, 9>& a, const std::array<double, 9>& b) {
  double trace = 0.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) trace += a[3 * r + c] * b[3 * r + c];
  }
  return std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0));
}

std::array<double, 9> quaternionMatrix(const std::array<double, 4>& q) {
  std::array<double, 9> m{};
  mju_quat2Mat(m.data(), q.data());
  return m;
}

std::vector<double> randomQ(std::mt19937& rng, const Scene& scene) {
  std::vector<double> q;
  for (const ArmJoint& j : scene.joints()) {
    q.push_back(j.wraps ? std::uniform_real_distribution<double>(-M_PI, M_PI)(rng)
                        : std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  }
  return q;
}

class SpatialGoals : public test::MujocoTest {};

TEST_F(SpatialGoals, EndEffectorPoseIsMujocosSite) {
  std::mt19937 rng(5);
  for (const std::string& xml : {test::goalArm3(), test::goalArm5()}) {
    const auto scene = Scene::load(SceneSource::fromString(xml));
    CollisionChecker checker(scene);
    RawKinematics kinematics(scene);
    for (int trial = 0; trial < 50; ++trial) {
      const std::vector<double> q = randomQ(rng, *scene);
      const RawSite raw = kinematics.at(q);
      const EndEffectorPose pose = checker.endEffectorPose(q.data());
      const auto position = checker.endEffector(q.data());
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(pose.position[k], raw.pos[k]);
        EXPECT_EQ(position[k], raw.pos[k]);
      }
      const auto& o = pose.orientation;
      EXPECT_NEAR(o[0] * o[0] + o[1] * o[1] + o[2] * o[2] + o[3] * o[3], 1.0, 1e-12);
      const auto m = quaternionMatrix(o);
      for (int k = 0; k < 9; ++k) EXPECT_NEAR(m[k], raw.mat[k], 1e-9) << "trial " << trial;
    }
  }
}

TEST_F(SpatialGoals, PlanarCheckerGivesMujocosPoseToo) {
  const auto scene = Scene::load(SceneSource::fromString(test::planarArm(3, 0.5, "")));
  PlanarArmChecker native(scene);
  CollisionChecker mujoco(scene);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = randomQ(rng, *scene);
    const EndEffectorPose a = native.endEffectorPose(q.data()),
                          b = mujoco.endEffectorPose(q.data());
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.orientation, b.orientation);
  }
}

TEST(RotationAngle, IsTheMatrixAngleAndIgnoresTheSignOfTheQuaternion) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 100; ++trial) {
    const auto a = normalizedQuaternion({n(rng), n(rng), n(rng), n(rng)}, "a");
    const auto b = normalizedQuaternion({n(rng), n(rng), n(rng), n(rng)}, "b");
    const double angle = rotationAngle(a, b);
    EXPECT_NEAR(angle, matrixAngle(quaternionMatrix(a), quaternionMatrix(b)), 1e-7);
    EXPECT_NEAR(rotationAngle(a, {-b[0], -b[1], -b[2], -b[3]}), angle, 1e-12);
    EXPECT_GE(angle, 0.0);
    EXPECT_LE(angle, M_PI);
  }
  EXPECT_EQ(rotationAngle({1, 0, 0, 0}, {1, 0, 0, 0}), 0.0);
  // A quarter turn about z.
  EXPECT_NEAR(rotationAngle({1, 0, 0, 0}, {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}), M_PI / 2, 1e-12);
}

// ---------------------------------------------------------------------------------------
// The lattice goal test and the straight-line heuristic, by brute force.

struct SmallWorld {
  std::shared_ptr<const Scene> scene;
  Lattice lattice;
};

SmallWorld smallWorld(const std::string& xml, int units) {
  auto scene = Scene::load(SceneSource::fromString(xml));
  Lattice lattice(units, scene->jointRanges());
  return {scene, std::move(lattice)};
}

std::string someObstacles() {
  return test::spatialSphere("ball", 0.25, 0.2, 0.35, 0.08) +
         test::spatialSphere("ball2", -0.2, -0.25, 0.2, 0.1) +
         test::spatialSphere("ball3", 0.1, -0.3, 0.55, 0.07);
}

// The pose of a random free lattice configuration: a reachable goal.
EndEffectorPose reachablePose(std::mt19937& rng, const Lattice& lattice,
                              CollisionChecker& checker) {
  const LatticeConfig c = test::randomFree(rng, lattice, checker);
  return checker.endEffectorPose(lattice.toRadians(c).data());
}

// Checks, on every configuration of the lattice: the goal test against the raw site, and
// h <= exact cost to go (admissible), and h(a) <= 1 + h(b) on every free edge (consistent).
void expectAdmissibleAndConsistent(const SmallWorld& w, const Goal& goal, bool prefix_heuristic,
                                   int* goal_count) {
  CollisionChecker checker(w.scene);
  LatticeProblemOptions options;
  options.checks_per_step = 2;
  options.prefix_heuristic = prefix_heuristic;
  const double step = maxEndEffectorStep(w.scene->reach().from_joint, w.lattice.delta());
  LatticeProblem problem(w.lattice, checker, goal, options, step);
  const auto configs = test::allConfigs(w.lattice);
  std::vector<bool> is_goal(configs.size());
  *goal_count = 0;
  RawKinematics kinematics(w.scene);
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const RawSite raw = kinematics.at(w.lattice.toRadians(configs[i]));
    bool expected = false;
    if (const auto* xyz = std::get_if<PositionGoal>(&goal)) {
      expected = pointDistance(raw.pos, xyz->x, xyz->y, xyz->z) <= xyz->tolerance;
    } else {
      const auto& pose = std::get<PoseGoal>(goal);
      expected = pointDistance(raw.pos, pose.x, pose.y, pose.z) <= pose.tolerance &&
                 matrixAngle(raw.mat, quaternionMatrix(pose.orientation)) <=
                     pose.orientation_tolerance - 1e-9;
      // Away from the boundary of the angle test, where the two formulas may round apart.
      if (!expected && matrixAngle(raw.mat, quaternionMatrix(pose.orientation)) <=
                           pose.orientation_tolerance + 1e-9) {
        expected = problem.isGoal(w.lattice.encode(configs[i], 0));
      }
    }
    is_goal[i] = expected;
    ASSERT_EQ(problem.isGoal(w.lattice.encode(configs[i], 0)), expected)
        << formatConfig(configs[i]);
    if (expected && problem.isFree(configs[i])) ++*goal_count;
  }
  const auto exact = test::exactCostToGo(w.lattice, problem, configs, is_goal);
  int reachable = 0, tight = 0;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (!problem.isFree(configs[i])) continue;
    const double h = problem.heuristic(w.lattice.encode(configs[i], 0));
    ASSERT_LE(h, exact[i] + 1e-9) << formatConfig(configs[i]);
    if (std::isfinite(exact[i])) ++reachable;
    if (std::isfinite(exact[i]) && h > exact[i] - 1.0) ++tight;
    for (int a = 0; a < w.lattice.numActions(); ++a) {
      LatticeConfig to = configs[i];
      if (!w.lattice.applyAction(to.data(), a) || !problem.isFree(to)) continue;
      if (!problem.isMoveFree(configs[i].data(), a)) continue;
      ASSERT_LE(h, 1.0 + problem.heuristic(w.lattice.encode(to, 0)) + 1e-9)
          << formatConfig(configs[i]) << " -> " << formatConfig(to);
    }
  }
  EXPECT_GT(reachable, 0);
  EXPECT_GT(tight, 0);  // not the trivial bound 0 everywhere
}

TEST_F(SpatialGoals, PositionHeuristicsAreAdmissibleAndConsistent) {
  std::mt19937 rng(11);
  for (const auto& [xml, units] : {std::pair{test::goalArm3(someObstacles()), 32},
                                   std::pair{test::goalArm5(someObstacles()), 8}}) {
    const SmallWorld w = smallWorld(xml, units);
    CollisionChecker checker(w.scene);
    for (int trial = 0; trial < 2; ++trial) {
      const EndEffectorPose target = reachablePose(rng, w.lattice, checker);
      const PositionGoal goal{target.position[0], target.position[1], target.position[2], 0.05};
      for (bool prefix : {false, true}) {
        int goals = 0;
        expectAdmissibleAndConsistent(w, goal, prefix, &goals);
        EXPECT_GT(goals, 0);
      }
    }
  }
}

TEST_F(SpatialGoals, PoseHeuristicIsAdmissibleAndConsistent) {
  std::mt19937 rng(12);
  for (const auto& [xml, units] : {std::pair{test::goalArm3(someObstacles()), 32},
                                   std::pair{test::goalArm5(someObstacles()), 8}}) {
    const SmallWorld w = smallWorld(xml, units);
    CollisionChecker checker(w.scene);
    for (int trial = 0; trial < 2; ++trial) {
      const EndEffectorPose target = reachablePose(rng, w.lattice, checker);
      PoseGoal goal;
      goal.x = target.position[0];
      goal.y = target.position[1];
      goal.z = target.position[2];
      goal.tolerance = 0.08;
      goal.orientation = target.orientation;
      goal.orientation_tolerance = 0.3;
      int goals = 0;
      expectAdmissibleAndConsistent(w, goal, true, &goals);
      EXPECT_GT(goals, 0);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Plans: the last configuration's site (by a fresh mjData) meets the goal, and the path
// replays free at 64 sub-steps.

TEST_F(SpatialGoals, PlannedPathsReachTheGoalAndReplayFree) {
  // The 3-joint arm at 64 units, position and pose goals; the wrist arm at 16, positions.
  for (const auto& [xml, units] : {std::pair{test::goalArm3(someObstacles()), 64},
                                   std::pair{test::goalArm5(someObstacles()), 16}}) {
    const auto scene = Scene::load(SceneSource::fromString(xml));
    CollisionChecker checker(scene);
    RawKinematics kinematics(scene);
    const Lattice lattice(units, scene->jointRanges());
    std::mt19937 rng(21);
    const bool poses = scene->dof() == 3;
    for (int trial = 0; trial < 4; ++trial) {
      const EndEffectorPose target = reachablePose(rng, lattice, checker);
      LatticeTask task;
      task.start = test::randomFree(rng, lattice, checker);
      PoseGoal pose;
      pose.x = target.position[0];
      pose.y = target.position[1];
      pose.z = target.position[2];
      pose.tolerance = 0.05;
      pose.orientation = target.orientation;
      pose.orientation_tolerance = 0.25;
      const bool with_orientation = poses && trial % 2 == 1;
      if (with_orientation) {
        task.goal = pose;
      } else {
        task.goal = PositionGoal{pose.x, pose.y, pose.z, pose.tolerance};
      }
      LatticePlannerOptions options;
      options.search.weight = 2.0;
      options.search.max_expansions = 2000000;
      const LatticePlan plan = planOnLattice(lattice, checker, scene->reach(), task, options);
      ASSERT_EQ(plan.search.status, SearchStatus::kSolved) << plan.message;
      const RawSite end = kinematics.at(lattice.toRadians(plan.path.back()));
      EXPECT_LE(pointDistance(end.pos, pose.x, pose.y, pose.z), pose.tolerance);
      if (with_orientation) {
        EXPECT_LE(matrixAngle(end.mat, quaternionMatrix(pose.orientation)),
                  pose.orientation_tolerance + 1e-9);
      }
      std::vector<std::vector<double>> path;
      for (const LatticeConfig& c : plan.path) path.push_back(lattice.toRadians(c));
      EXPECT_TRUE(replayPlan(checker, path, 64).clean());
    }
  }
}

// ---------------------------------------------------------------------------------------
// Bad input.

TEST_F(SpatialGoals, GoalsOutOfReachAreAnOutcome) {
  const auto scene = Scene::load(SceneSource::fromString(test::goalArm3()));
  CollisionChecker checker(scene);
  const Lattice lattice(32, scene->jointRanges());
  LatticeTask task;
  task.start = lattice.nearest({0.0, 0.0, 0.0});
  task.goal = PositionGoal{0.0, 0.0, 2.0, 0.05};
  const LatticePlan plan = planOnLattice(lattice, checker, scene->reach(), task, {});
  EXPECT_EQ(plan.search.status, SearchStatus::kInvalidGoal);
  EXPECT_NE(plan.message.find("beyond the arm's reach"), std::string::npos) << plan.message;
}

TEST_F(SpatialGoals, MalformedGoalsThrowNamingTheField) {
  const auto scene = Scene::load(SceneSource::fromString(test::goalArm3()));
  CollisionChecker checker(scene);
  const Lattice lattice(32, scene->jointRanges());
  auto message = [&](const Goal& goal) {
    try {
      LatticeProblem problem(lattice, checker, goal, {}, 0.1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(PositionGoal{NAN, 0, 0, 0.05}).find("must be finite"), std::string::npos);
  EXPECT_NE(message(PositionGoal{0, 0, 0, -1.0}).find("goal tolerance must be a finite number"),
            std::string::npos);
  PoseGoal pose;
  pose.orientation = {0, 0, 0, 0};
  EXPECT_NE(message(pose).find("(0, 0, 0, 0) is zero"), std::string::npos) << message(pose);
  pose.orientation = {NAN, 0, 0, 1};
  EXPECT_NE(message(pose).find("is not finite"), std::string::npos) << message(pose);
  pose.orientation = {1, 0, 0, 0};
  pose.orientation_tolerance = -0.1;
  EXPECT_NE(message(pose).find("orientation tolerance must be"), std::string::npos);
  // A non-unit quaternion means its direction.
  EXPECT_EQ(validated(PoseGoal{0, 0, 0, 0.1, {2, 0, 0, 0}, 0.1}, "t").orientation,
            (std::array<double, 4>{1, 0, 0, 0}));
}

TEST(SpatialGoalsOnToyArms, PoseGoalsNeedACheckerThatKnowsOrientations) {
  test::ToyArm arm({1.0, 1.0}, {});
  const Lattice lattice(16, {{"a", true, 0, 0}, {"b", true, 0, 0}});
  PoseGoal pose;
  LatticeProblemOptions options;
  LatticeProblem problem(lattice, arm, pose, options, 0.5);
  EXPECT_THROW(problem.isGoal(lattice.encode(LatticeConfig{0, 0}, 0)), std::logic_error);
}

}  // namespace
}  // namespace mpm::mujoco
