#pragma once
// What position and pose goals measure: the end effector's distance to the goal point and
// the angle between its orientation and the goal's, with the checks that make a goal one the
// lattice and the OMPL bridge can test (finite numbers, tolerances >= 0, a quaternion that
// is neither zero nor NaN). Shared by the goal tests of both, so they agree bit for bit.

#include <array>
#include <optional>
#include <string>

#include "mpm/lattice/task.h"

namespace mpm {

/// Where the end-effector site is and how it is turned, in the world frame.
struct EndEffectorPose {
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  ///< unit quaternion (w, x, y, z)
};

/// The quaternion scaled to unit length. Throws std::invalid_argument, naming `what` and the
/// four values, if one is not finite or all are zero (no orientation at all): a non-unit
/// quaternion is taken to mean its direction, as MuJoCo reads `quat` attributes.
std::array<double, 4> normalizedQuaternion(const std::array<double, 4>& q, const std::string& what);

/// Angle in [0, pi] of the rotation that takes orientation `a` to `b` (unit quaternions;
/// q and -q are the same orientation). A metric on rotations: it obeys the triangle
/// inequality and turning a frame by angle t about any axis changes it by at most t.
double rotationAngle(const std::array<double, 4>& a, const std::array<double, 4>& b);

/// Euclidean distance between a point and the goal's point.
double pointDistance(const std::array<double, 3>& p, double x, double y, double z);

/// The goal with its quaternion normalised; throws std::invalid_argument naming the field
/// and value for a non-finite point, a negative or non-finite tolerance, and a zero or
/// non-finite quaternion. `what` prefixes the messages ("--goal-pose", "task 3").
PositionGoal validated(const PositionGoal& goal, const std::string& what);
PoseGoal validated(const PoseGoal& goal, const std::string& what);

/// The point of a position or pose goal; nullopt for cfg and xy goals.
std::optional<std::array<double, 3>> spatialGoalPoint(const Goal& goal);

/// Whether a pose meets a (validated) goal: the very test the lattice and OMPL run.
bool isReached(const EndEffectorPose& pose, const PoseGoal& goal);

}  // namespace mpm
