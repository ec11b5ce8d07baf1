// Fuzz target: the MJCF front end (mpm::mujoco::Scene::load on inline MJCF), and what the
// planner does next with a scene: its lattice, the checker it plans with, and collision
// queries. Any text is either a Scene or a SceneError. Where the native
// PlanarArmChecker takes the scene, it must agree with MuJoCo's CollisionChecker.
//
// MuJoCo's mju_error ends the process. Its compiler catches its own errors, so
// Scene::load does not reach it; an mju_error anywhere else here means the front end let
// through a model that MuJoCo cannot handle, so this target turns it into a crash.

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpm/lattice/lattice.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/mujoco/scene.h"

namespace {

[[noreturn]] void onError(const char* message) {
  std::fprintf(stderr, "mju_error: %s\n", message);
  std::abort();
}

// Without a handler MuJoCo prints warnings and appends them to MUJOCO_LOG.TXT.
void onWarning(const char*) {}

const bool kHandlersInstalled = [] {
  mju_user_error = &onError;
  mju_user_warning = &onWarning;
  return true;
}();

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

// Configurations to ask about: all zero, each joint at its bounds (or at +-pi when it
// wraps), and one mixed.
std::vector<std::vector<double>> probes(const mpm::mujoco::Scene& scene) {
  const auto& joints = scene.joints();
  std::vector<std::vector<double>> out(4, std::vector<double>(joints.size(), 0.0));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const double lo = joints[j].wraps ? -M_PI : joints[j].lower;
    const double hi = joints[j].wraps ? M_PI : joints[j].upper;
    out[1][j] = lo;
    out[2][j] = hi;
    out[3][j] = j % 2 ? lo + 0.3 * (hi - lo) : lo + 0.7 * (hi - lo);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)kHandlersInstalled;
  std::shared_ptr<const mpm::mujoco::Scene> scene;
  try {
    scene = mpm::mujoco::Scene::load(mpm::mujoco::SceneSource::fromString(
        std::string(reinterpret_cast<const char*>(data), size)));
  } catch (const mpm::mujoco::SceneError&) {
    return 0;
  }
  if (scene->dof() == 0 || scene->jointRanges().size() != scene->dof()) {
    broken("a scene without its joints");
  }
  try {
    const mpm::Lattice lattice(mpm::Lattice::kDefaultUnits, scene->jointRanges());
  } catch (const std::invalid_argument&) {
    // A scene whose joints a lattice cannot hold (said with the joint and its range).
  }
  std::unique_ptr<mpm::ArmChecker> checker = mpm::mujoco::makeArmChecker(scene);
  mpm::mujoco::CollisionChecker reference(scene);
  const bool planar = mpm::mujoco::PlanarArmChecker::supports(*scene);
  for (const auto& q : probes(*scene)) {
    const bool colliding = checker->isColliding(q.data());
    if (planar && colliding != reference.isColliding(q.data())) {
      broken(std::string("PlanarArmChecker says ") + (colliding ? "colliding" : "free") +
             ", MuJoCo the opposite");
    }
    checker->endEffector(q.data());
  }
  return 0;
}
