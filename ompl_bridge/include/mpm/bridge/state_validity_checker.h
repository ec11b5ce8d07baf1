#pragma once
// Collision checking as an OMPL StateValidityChecker: a state is valid iff the arm in that
// configuration has no contact, decided by the scene's checker of the requested kind
// (mujoco::CheckerKind): by default the native planar checker where the model fits it
// (its answers are MuJoCo's) and MuJoCo's mj_kinematics + mj_collision (with
// CollisionChecker's exact capsule-box test) otherwise. The lattice planner plans with the
// checkers of this same pool, so every planner on the space asks the same checker. Bounds
// are the state space's business (SpaceInformation::satisfiesBounds), as for every OMPL
// validity checker.

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "mpm/mujoco/checker_pool.h"
#include "mpm/mujoco/scene.h"

namespace mpm::bridge {

class MujocoStateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// `si` must be a joint space of `scene`'s arm (see makeStateSpace); throws
  /// std::invalid_argument if it is not one or its joint count differs.
  MujocoStateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const mujoco::Scene> scene,
                             mujoco::CheckerKind checker = mujoco::CheckerKind::kNative);

  /// Thread-safe, without a lock: every call leases its own checker from the pool, as
  /// OMPL's multi-threaded planners require.
  bool isValid(const ompl::base::State* state) const override;

  /// Thread-safe collision and forward-kinematics queries on joint arrays, and leases of
  /// the checkers themselves (the lattice planner and the motion validator hold one for a
  /// whole search or motion).
  const mujoco::CheckerPool& pool() const { return pool_; }
  /// The checker that runs, and why the native one was refused, if it was.
  const mujoco::CheckerChoice& checker() const { return pool_.choice(); }
  const mujoco::Scene& scene() const { return pool_.scene(); }
  std::shared_ptr<const mujoco::Scene> scenePtr() const { return pool_.scenePtr(); }

 private:
  mujoco::CheckerPool pool_;
};

}  // namespace mpm::bridge
