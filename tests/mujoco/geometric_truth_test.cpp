// Where MuJoCo 2.2.2's answer is the geometry's, and where mpm's checkers make it so.
// Raw mj_collision misses some capsules that cross a box with both ends outside
// (mjc_CapsuleBox; docs/RELIABILITY.md): on `table` and `random_boxes` a capsule arm can
// pass a link through a box with no contact reported. mpm's checkers (CollisionChecker,
// hence `mpm replay` and the OMPL bridge, and PlanarArmChecker) add the exact capsule-box
// test, so none of them calls such a configuration free; and they add nothing else: where
// the geometry and raw MuJoCo both say free, so do they. A test also counts raw MuJoCo's
// misses, so that a MuJoCo upgrade that stops missing them is noticed.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/mujoco/scene.h"
#include "mujoco_fixture.h"
#include "raw_mujoco.h"

namespace mpm::mujoco {
namespace {

// Exact distances (PlanarArmChecker::distance, no band) below this count as penetrating,
// above its negative as apart; in between, rounding decides and nothing is asserted.
constexpr double kRounding = 1e-9;

std::shared_ptr<const Scene> shipped(const std::string& robot, const std::string& map) {
  const std::string dir = MPM_SCENES_DIR;
  return Scene::load(
      SceneSource::fromParts(dir + "/robots/" + robot + ".xml", dir + "/maps/" + map + ".xml"));
}

struct Counts {
  int penetrating = 0;  // by the geometry
  int raw_misses = 0;   // of those, free by raw mj_collision
  int raw_apart = 0;    // contacts of raw MuJoCo's where the geometry is apart
  int wrong = 0;        // answers of mpm's checkers other than raw MuJoCo or the geometry
  std::string first_wrong;
};

// `samples` uniform configurations: the geometry (PlanarArmChecker::distance, exact for
// these pairs) against raw mj_collision and, with `answers`, against each of mpm's answers
// (CollisionChecker: isColliding, isPrefixColliding of every joint, contacts;
// PlanarArmChecker: isColliding), which must be "raw MuJoCo or the geometry".
Counts compare(const std::string& robot, const std::string& map, int samples, bool answers = true) {
  const auto scene = shipped(robot, map);
  test::RawMujoco raw(scene);
  CollisionChecker mujoco(scene);
  PlanarArmChecker native(scene);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<double> q(scene->dof());
  Counts n;
  for (int i = 0; i < samples; ++i) {
    for (double& v : q) v = angle(rng);
    const double distance = native.distance(q.data());
    const bool raw_contact = raw.isColliding(q.data());
    const bool penetrating = distance < -kRounding;
    n.penetrating += penetrating;
    n.raw_misses += penetrating && !raw_contact;
    n.raw_apart += raw_contact && distance > kRounding;
    if (!answers) continue;
    if (!penetrating && distance <= kRounding && !raw_contact) continue;  // rounding decides
    const bool expected = raw_contact || penetrating;
    const bool got[4] = {mujoco.isColliding(q.data()),
                         mujoco.isPrefixColliding(q.data(), scene->dof()),
                         !mujoco.contacts(q.data()).empty(), native.isColliding(q.data())};
    for (int k = 0; k < 4; ++k) {
      if (got[k] != expected && n.wrong++ == 0) {
        n.first_wrong = "answer " + std::to_string(k) + " at sample " + std::to_string(i);
      }
    }
  }
  return n;
}

class GeometricTruth : public test::MujocoTest {};

TEST_F(GeometricTruth, NoCheckerMissesAPenetrationOnBoxMaps) {
  for (const char* robot : {"arm2", "arm3", "arm4"}) {
    for (const char* map : {"table", "random_boxes", "experiment"}) {
      const Counts n = compare(robot, map, 20000);
      EXPECT_EQ(n.wrong, 0) << robot << " on " << map << ": first " << n.first_wrong;
      // Raw MuJoCo never reports a contact the geometry does not have: its spheres are
      // centred on the capsule's axis. So the checkers' answer is the geometry's.
      EXPECT_EQ(n.raw_apart, 0) << robot << " on " << map;
      EXPECT_GT(n.penetrating, 1000) << robot << " on " << map;
    }
  }
}

// Raw mj_collision still misses capsules through boxes on the two box maps: about 6 % of
// arm2's free configurations on `table` cross the table (docs/RELIABILITY.md). If this fails
// after a MuJoCo upgrade, the exact test in CollisionChecker may no longer be needed.
TEST_F(GeometricTruth, RawMujocoMissesCapsulesThroughBoxes) {
  EXPECT_GT(compare("arm2", "table", 20000, false).raw_misses, 200);
  EXPECT_GT(compare("arm2", "random_boxes", 20000, false).raw_misses, 50);
}

// On the experiment maps (the default scene and every committed task set) raw MuJoCo has no
// such miss in 100,000 configurations per arm: plans made and replayed there before the
// exact test was added are free by the geometry too.
TEST_F(GeometricTruth, RawMujocoMissesNothingOnTheExperimentMaps) {
  for (const char* robot : {"arm2", "arm3", "arm4"}) {
    for (const char* map : {"experiment", "experiment_first"}) {
      EXPECT_EQ(compare(robot, map, 100000, false).raw_misses, 0) << robot << " on " << map;
    }
  }
}

}  // namespace
}  // namespace mpm::mujoco
