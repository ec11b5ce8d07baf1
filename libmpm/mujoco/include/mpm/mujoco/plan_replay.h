#pragma once
// The source paper's simulator check of a plan, without a window: drive the arm along the
// path at K sub-steps per step (far finer than any planning resolution) and collect every
// contact CollisionChecker reports (MuJoCo's, and the capsules through boxes that MuJoCo
// 2.2.2 misses, found by its exact test). Kinematic: qpos is set and mj_kinematics +
// mj_collision run at each sub-step (CollisionChecker::contacts); no dynamics, so the arm
// goes exactly where the plan says. This is how plans checked at 1 or 2 configurations per
// move are shown to graze obstacles that those checked at 8 miss.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mpm/mujoco/collision_checker.h"

namespace mpm::mujoco {

struct ReplayContact {
  std::size_t step = 0;  ///< the move from path[step] to path[step + 1]
  int substep = 0;       ///< 0 is path[step] itself
  Contact contact;
};

struct ReplayReport {
  int substeps = 0;
  std::uint64_t configurations = 0;  ///< how many were checked
  std::vector<ReplayContact> contacts;
  bool clean() const { return contacts.empty(); }
};

/// Checks path[s] + (t / substeps) (path[s + 1] - path[s]) for every step s and t in
/// [0, substeps), then the last configuration (reported as step path.size() - 1, sub-step 0).
/// A wrapping joint moves the short way round. Throws std::invalid_argument if substeps < 1
/// or a configuration does not have one value per joint.
ReplayReport replayPlan(CollisionChecker& checker, const std::vector<std::vector<double>>& path,
                        int substeps);

}  // namespace mpm::mujoco
