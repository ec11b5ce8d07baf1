#include "space_arm_checker.h"

#include <stdexcept>

#include "mpm/bridge/state_space.h"

namespace mpm::bridge {

SpaceArmChecker::SpaceArmChecker(ompl::base::SpaceInformationPtr si, Kinematics kinematics,
                                 PoseKinematics pose)
    : si_(std::move(si)),
      kinematics_(std::move(kinematics)),
      pose_(std::move(pose)),
      dof_(jointRanges(*si_->getStateSpace()).size()),
      state_(si_->allocState()) {}

SpaceArmChecker::~SpaceArmChecker() { si_->freeState(state_); }

bool SpaceArmChecker::isColliding(const double* q) {
  copyFromJoints(*si_->getStateSpace(), q, state_);
  ++collision_checks_;
  return !si_->isValid(state_);
}

std::array<double, 3> SpaceArmChecker::endEffector(const double* q) {
  if (!kinematics_) {
    throw std::logic_error("SpaceArmChecker: no forward kinematics for this task");
  }
  return kinematics_(q);
}

EndEffectorPose SpaceArmChecker::endEffectorPose(const double* q) {
  if (!pose_) throw std::logic_error("SpaceArmChecker: no end-effector poses for this task");
  return pose_(q);
}

}  // namespace mpm::bridge
