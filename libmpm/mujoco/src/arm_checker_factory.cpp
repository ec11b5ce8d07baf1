#include "mpm/mujoco/arm_checker_factory.h"

#include <stdexcept>

#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"

namespace mpm::mujoco {

const char* toString(CheckerKind kind) {
  return kind == CheckerKind::kNative ? "native" : "mujoco";
}

CheckerKind checkerKindFromName(const std::string& name) {
  if (name == "native") return CheckerKind::kNative;
  if (name == "mujoco") return CheckerKind::kMujoco;
  throw std::invalid_argument("unknown collision checker '" + name + "' (known: native, mujoco)");
}

std::string CheckerChoice::describe() const {
  std::string text = toString(used);
  if (!refused.empty()) text += " (native refused: " + refused + ")";
  return text;
}

CheckerChoice chooseChecker(const Scene& scene, CheckerKind requested) {
  CheckerChoice choice;
  choice.requested = requested;
  choice.used = requested;
  if (requested == CheckerKind::kNative && !PlanarArmChecker::supports(scene, &choice.refused)) {
    choice.used = CheckerKind::kMujoco;
  }
  return choice;
}

std::unique_ptr<ArmChecker> makeArmChecker(std::shared_ptr<const Scene> scene,
                                           CheckerKind requested) {
  if (chooseChecker(*scene, requested).used == CheckerKind::kNative) {
    return std::make_unique<PlanarArmChecker>(scene);
  }
  return std::make_unique<CollisionChecker>(std::move(scene));
}

}  // namespace mpm::mujoco
