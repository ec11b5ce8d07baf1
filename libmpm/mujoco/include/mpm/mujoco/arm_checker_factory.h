#pragma once
// The collision checker to plan with for a scene, one choice for every planner of a run:
// the native PlanarArmChecker where the model fits it (the same answers as MuJoCo's, far
// faster), else MuJoCo's CollisionChecker; or MuJoCo's, asked for by name.

#include <memory>
#include <string>

#include "mpm/lattice/arm_checker.h"
#include "mpm/mujoco/scene.h"

namespace mpm::mujoco {

enum class CheckerKind {
  kNative,  ///< PlanarArmChecker where the model fits it, else MuJoCo's
  kMujoco,  ///< CollisionChecker: mj_kinematics + mj_collision (and the exact capsule-box test)
};

/// "native" or "mujoco".
const char* toString(CheckerKind kind);
/// Throws std::invalid_argument naming the value unless it is "native" or "mujoco".
CheckerKind checkerKindFromName(const std::string& name);

/// Which checker a scene gets for a request: the one that runs, and why the native one was
/// refused (empty when it runs, or when MuJoCo's was asked for).
struct CheckerChoice {
  CheckerKind requested = CheckerKind::kNative;
  CheckerKind used = CheckerKind::kNative;
  std::string refused;
  /// "native", "mujoco", or "mujoco (native refused: <why>)".
  std::string describe() const;
};

CheckerChoice chooseChecker(const Scene& scene, CheckerKind requested = CheckerKind::kNative);

/// One checker for one thread, as CollisionChecker, of the kind chooseChecker says.
std::unique_ptr<ArmChecker> makeArmChecker(std::shared_ptr<const Scene> scene,
                                           CheckerKind requested = CheckerKind::kNative);

}  // namespace mpm::mujoco
