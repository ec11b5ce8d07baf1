#pragma once
// MuJoCo collision checking as an OMPL StateValidityChecker: a state is valid iff the arm
// in that configuration has no contact (the foundation's mj_kinematics + mj_collision
// check, with CollisionChecker's exact capsule-box test). Bounds are the state space's
// business (SpaceInformation::satisfiesBounds), as for every OMPL validity checker.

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
                             std::shared_ptr<const mujoco::Scene> scene);

  /// Thread-safe: every call borrows its own mjData from the pool, as OMPL's multi-threaded
  /// planners require.
  bool isValid(const ompl::base::State* state) const override;

  /// Thread-safe collision and forward-kinematics queries on joint arrays.
  const mujoco::CheckerPool& pool() const { return pool_; }
  const mujoco::Scene& scene() const { return pool_.scene(); }
  std::shared_ptr<const mujoco::Scene> scenePtr() const { return pool_.scenePtr(); }

 private:
  mujoco::CheckerPool pool_;
};

}  // namespace mpm::bridge
