#pragma once
// The joint space of a MuJoCo arm as OMPL sees it: a compound of one subspace per joint, in
// model order, named after the joints. A wrapping (unlimited) joint is an SO2StateSpace,
// range [-pi, pi), distance and interpolation the short way round -- the lattice's wrapping
// joints; a limited joint is a RealVectorStateSpace(1) bounded by the joint's range. The
// compound distance is then the sum of the joints' distances: the lattice's L1 metric in
// radians.
//
// Everything in the bridge that reads states (the planner, the validators, the goal region)
// accepts any compound of SO2 and one-dimensional real subspaces, not only one made here.

#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>

#include "mpm/bridge/motion_validator.h"
#include "mpm/lattice/lattice.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/scene.h"

namespace mpm::bridge {

/// The compound joint space of `scene`'s arm.
ompl::base::StateSpacePtr makeStateSpace(const mujoco::Scene& scene);

/// One setting for every planner on a space: the collision checker, the resolution motions
/// are checked at (which the lattice planner plans at, resolutionOf), and whether motions
/// skip states that clearance certifies free.
struct SpaceOptions {
  int checks_per_step = Lattice::kDefaultChecksPerStep;
  int units = Lattice::kDefaultUnits;
  mujoco::CheckerKind checker = mujoco::CheckerKind::kNative;
  MotionCheck motion_check = MotionCheck::kCertified;
};

/// A SpaceInformation on makeStateSpace(scene) with a MujocoStateValidityChecker and a
/// MujocoMotionValidator as `options` say, already set up. Throws std::invalid_argument if
/// checks_per_step < 1 or units < 1.
ompl::base::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const mujoco::Scene> scene,
                                                     const SpaceOptions& options = {});
/// The same with the given resolution and the other options' defaults.
ompl::base::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const mujoco::Scene> scene,
                                                     int checks_per_step,
                                                     int units = Lattice::kDefaultUnits);

/// Throws std::invalid_argument naming the subspace unless `space` is a compound whose
/// subspaces are all SO2 or one-dimensional real vector spaces.
void requireJointSpace(const ompl::base::StateSpace& space);

/// The joints as a lattice sees them: SO2 subspaces wrap, real ones carry their bounds.
std::vector<JointRange> jointRanges(const ompl::base::StateSpace& space);

/// The value of joint i of `state` (radians).
double jointValue(const ompl::base::StateSpace& space, const ompl::base::State* state,
                  unsigned int i);

/// Joint values of `state` in model order (radians) into q[0 .. dof).
void copyToJoints(const ompl::base::StateSpace& space, const ompl::base::State* state, double* q);
std::vector<double> toJoints(const ompl::base::StateSpace& space, const ompl::base::State* state);

/// Sets `state` from q[0 .. dof), then enforces the space's bounds (wraps SO2 values into
/// [-pi, pi), clamps limited joints), so lattice values just past a bound stay inside.
void copyFromJoints(const ompl::base::StateSpace& space, const double* q, ompl::base::State* state);
void copyFromJoints(const ompl::base::StateSpace& space, const std::vector<double>& q,
                    ompl::base::State* state);

/// Distance of joint i between two states: the short way round on SO2 joints.
double jointDistance(const ompl::base::StateSpace& space, const ompl::base::State* a,
                     const ompl::base::State* b, unsigned int i);

/// The largest jointDistance() over all joints.
double maxJointDistance(const ompl::base::StateSpace& space, const ompl::base::State* a,
                        const ompl::base::State* b);

}  // namespace mpm::bridge
