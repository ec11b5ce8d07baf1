// Where MuJoCo 2.2.2's answer is the geometry's, and where it is not. mjc_CapsuleBox misses
// some capsules that cross a box with both ends outside (docs/PERFORMANCE.md), and the
// checkers reproduce MuJoCo, so a plan free by MuJoCo can pass a capsule link through a
// box. On the experiment maps (the default scene and every committed task set) this never
// happens on 200,000 random free configurations per arm; on `table` and `random_boxes` it
// does, which is what docs/RELIABILITY.md tells users.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/mujoco/scene.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

/// Free configurations by MuJoCo that the exact geometry (PlanarArmChecker::distance,
/// without any band) finds penetrating, out of `samples` uniform ones.
int missedPenetrations(const std::string& robot, const std::string& map, int samples) {
  const std::string dir = MPM_SCENES_DIR;
  const auto scene = Scene::load(
      SceneSource::fromParts(dir + "/robots/" + robot + ".xml", dir + "/maps/" + map + ".xml"));
  CollisionChecker mujoco(scene);
  PlanarArmChecker native(scene);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<double> q(scene->dof());
  int missed = 0;
  for (int i = 0; i < samples; ++i) {
    for (double& v : q) v = angle(rng);
    if (!mujoco.isColliding(q.data()) && native.distance(q.data()) < -1e-9) ++missed;
  }
  return missed;
}

class GeometricTruth : public test::MujocoTest {};

TEST_F(GeometricTruth, ExperimentMapsHaveNoMissedPenetration) {
  for (const char* robot : {"arm2", "arm3", "arm4"}) {
    for (const char* map : {"experiment", "experiment_first"}) {
      EXPECT_EQ(missedPenetrations(robot, map, 100000), 0) << robot << " on " << map;
    }
  }
}

TEST_F(GeometricTruth, MujocoMissesCapsulesThroughLowBoxes) {
  // Pinned so that a MuJoCo upgrade that fixes it (or a checker that stops following
  // MuJoCo) is noticed: about 6 % of arm2's free configurations on `table` cross the table.
  EXPECT_GT(missedPenetrations("arm2", "table", 20000), 200);
  EXPECT_GT(missedPenetrations("arm2", "random_boxes", 20000), 50);
}

}  // namespace
}  // namespace mpm::mujoco
