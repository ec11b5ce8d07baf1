#pragma once
// The lattice layer's ArmChecker on top of an OMPL SpaceInformation: a configuration
// collides iff si->isValid says the state is invalid, so the lattice planner honours any
// validity checker a user sets. Forward kinematics (end-effector goals only) comes from a
// separate function, typically the goal region's.

#include <array>
#include <functional>

#include <ompl/base/SpaceInformation.h>

#include "mpm/lattice/arm_checker.h"

namespace mpm::bridge {

class SpaceArmChecker : public ArmChecker {
 public:
  using Kinematics = std::function<std::array<double, 3>(const double*)>;
  using PoseKinematics = std::function<EndEffectorPose(const double*)>;

  /// `kinematics` may be empty when the task needs no end-effector positions, `pose` when
  /// it needs no orientations.
  SpaceArmChecker(ompl::base::SpaceInformationPtr si, Kinematics kinematics,
                  PoseKinematics pose = {});
  ~SpaceArmChecker() override;
  SpaceArmChecker(const SpaceArmChecker&) = delete;
  SpaceArmChecker& operator=(const SpaceArmChecker&) = delete;

  std::size_t dof() const override { return dof_; }
  bool isColliding(const double* q) override;
  /// Throws std::logic_error if no kinematics function was given.
  std::array<double, 3> endEffector(const double* q) override;
  /// Throws std::logic_error if no pose function was given.
  EndEffectorPose endEffectorPose(const double* q) override;

 private:
  ompl::base::SpaceInformationPtr si_;
  Kinematics kinematics_;
  PoseKinematics pose_;
  std::size_t dof_;
  ompl::base::State* state_;  // scratch, reused by every check
};

}  // namespace mpm::bridge
