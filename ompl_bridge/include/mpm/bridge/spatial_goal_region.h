#pragma once
// Position and pose tasks (mpm/lattice/task.h) as an OMPL goal: the end-effector site within
// `tolerance` of a point in space, and for a pose also within `orientation_tolerance`
// (radians, the angle of the relative rotation) of an orientation: the lattice layer's own
// test (isReached, pointDistance), so both planners agree on which states are goals.
//
// It is sampleable, so RRTConnect, PRM, BIT* and every planner that needs goal states solve
// the same tasks. A sample comes from numerical inverse kinematics: from a configuration
// drawn uniformly in the bounds, damped least squares steps (Wampler: dq = J^T (J J^T +
// lambda^2 I)^-1 e, which stays bounded near singularities where the pseudo-inverse does
// not) on MuJoCo's site Jacobian (mj_jacSite: 3 rows for a position, 6 for a pose) move the
// site toward the goal until the region test holds; a run that stalls, or whose end is in
// collision (si->isValid) restarts from a new draw. Limited joints are clamped to their
// ranges at every step, so samples are always inside the bounds. All draws come from an
// ompl::RNG made with the region, hence follow ompl::RNG::setSeed: the same seed, the same
// samples, for any planner.

#include <array>
#include <memory>
#include <mutex>
#include <ostream>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "mpm/lattice/spatial_goal.h"
#include "mpm/lattice/task.h"
#include "mpm/mujoco/scene.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace mpm::bridge {

class SpatialGoalRegion : public ompl::base::GoalSampleableRegion {
 public:
  /// Restarts (fresh draws) per sampleGoal() call before it gives up (see sampleGoal), and
  /// damped least squares steps per restart.
  static constexpr int kMaxRestarts = 200;
  static constexpr int kStepsPerRestart = 100;
  /// The damping lambda (metres, radians) and the largest joint change of one step.
  static constexpr double kDamping = 0.05;
  static constexpr double kMaxJointStep = 0.5;

  /// Throws std::invalid_argument (the message naming the field and value) for a
  /// non-finite point, a negative or non-finite tolerance, a zero or non-finite quaternion
  /// (a non-unit one is normalised), no scene, or a state space that is not a joint space of
  /// the scene's arm.
  SpatialGoalRegion(const ompl::base::SpaceInformationPtr& si,
                    std::shared_ptr<const mujoco::Scene> scene, const PositionGoal& goal);
  SpatialGoalRegion(const ompl::base::SpaceInformationPtr& si,
                    std::shared_ptr<const mujoco::Scene> scene, const PoseGoal& goal);
  ~SpatialGoalRegion() override;

  /// How far the state is from the region: the site's distance to the point beyond the
  /// tolerance, plus (pose goals) its angle to the orientation beyond the orientation
  /// tolerance times the arm's reach (how far that turn moves a point at the reach), so
  /// metres either way. Zero exactly on the region (isSatisfied), positive outside it.
  double distanceGoal(const ompl::base::State* st) const override;
  bool isSatisfied(const ompl::base::State* st) const override;
  bool isSatisfied(const ompl::base::State* st, double* distance) const override;

  /// A valid state in the region, inside the bounds. If kMaxRestarts restarts find none
  /// (the region is out of reach, or all in collision), writes a state outside the space's
  /// bounds, which OMPL's PlannerInputStates skips as "invalid bounds".
  void sampleGoal(ompl::base::State* st) const override;
  /// Goal states a planner may draw: maxSamples() when the point is within the arm's reach,
  /// 0 (canSample() false) otherwise. Finite, unlike the xy region's: BIT* draws every goal
  /// state a region offers when it sets up (while PlannerInputStates::haveMoreGoalStates),
  /// which an unlimited count makes a loop without end.
  unsigned int maxSampleCount() const override;
  static constexpr unsigned kDefaultMaxSamples = 64;
  unsigned maxSamples() const { return max_samples_; }
  void setMaxSamples(unsigned count) { max_samples_ = count; }

  void print(std::ostream& out = std::cout) const override;

  /// Whether the point is within the arm's reach (from the first joint's anchor) plus
  /// tolerance.
  bool isReachable() const;
  /// The site's pose at joint values q (model order), thread-safe.
  EndEffectorPose pose(const double* q) const;
  /// The task as the lattice layer states it (PositionGoal or PoseGoal, validated).
  const mpm::Goal& goal() const { return goal_; }
  bool hasOrientation() const { return std::holds_alternative<PoseGoal>(goal_); }
  const mujoco::Scene& scene() const { return *scene_; }

 private:
  SpatialGoalRegion(const ompl::base::SpaceInformationPtr& si,
                    std::shared_ptr<const mujoco::Scene> scene, mpm::Goal goal);
  /// The region's distance of a pose (distanceGoal's), and the region test.
  double distanceOf(const EndEffectorPose& pose) const;
  bool reached(const EndEffectorPose& pose) const;
  /// One restart from a fresh draw: true and `q` in the region (validity not yet checked).
  bool solveFromDraw(std::vector<double>& q) const;

  class DataPool;
  class DataLease;
  /// mjData for one query: the site's pose at q (mj_kinematics), and with `jacobian` also
  /// mj_comPos, which mj_jacSite needs.
  EndEffectorPose poseIn(mjData* d, const double* q, bool jacobian) const;

  mpm::Goal goal_;
  std::array<double, 3> point_;
  std::shared_ptr<const mujoco::Scene> scene_;
  std::size_t dof_;
  std::vector<JointRange> ranges_;
  unsigned max_samples_ = kDefaultMaxSamples;
  std::unique_ptr<DataPool> data_;
  mutable std::mutex mutex_;  // guards rng_
  mutable ompl::RNG rng_;
};

/// The OMPL goal of an end-effector task: EndEffectorGoalRegion for xy goals,
/// SpatialGoalRegion for position and pose goals. Throws std::invalid_argument for a cfg
/// goal (a GoalState of its configuration is its goal) and as the regions do.
std::shared_ptr<ompl::base::GoalSampleableRegion> makeEndEffectorGoal(
    const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const mujoco::Scene> scene,
    const mpm::Goal& goal);

}  // namespace mpm::bridge
