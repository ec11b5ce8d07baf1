#include "mpm/bridge/state_validity_checker.h"

#include <stdexcept>
#include <string>

#include "mpm/bridge/state_space.h"
#include "scratch_state.h"

namespace mpm::bridge {
namespace {

std::shared_ptr<const mujoco::Scene> requireScene(std::shared_ptr<const mujoco::Scene> scene) {
  if (!scene) throw std::invalid_argument("MujocoStateValidityChecker: no scene");
  return scene;
}

}  // namespace

MujocoStateValidityChecker::MujocoStateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                       std::shared_ptr<const mujoco::Scene> scene,
                                                       mujoco::CheckerKind checker)
    : ompl::base::StateValidityChecker(si), pool_(requireScene(std::move(scene)), checker) {
  requireJointSpace(*si->getStateSpace());
  if (jointRanges(*si->getStateSpace()).size() != pool_.scene().dof()) {
    throw std::invalid_argument("the state space has " +
                                std::to_string(jointRanges(*si->getStateSpace()).size()) +
                                " joints, the arm of " + pool_.scene().source().describe() +
                                " has " + std::to_string(pool_.scene().dof()));
  }
}

bool MujocoStateValidityChecker::isValid(const ompl::base::State* state) const {
  ScratchJoints q(pool_.scene().dof());
  copyToJoints(*si_->getStateSpace(), state, q.data());
  return !pool_.isColliding(q.data());
}

}  // namespace mpm::bridge
