#include "mpm/lattice/spatial_goal.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mpm {
namespace {

void requireFinitePoint(double x, double y, double z, const std::string& what) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    std::ostringstream msg;
    msg << what << ": the goal point (" << x << ", " << y << ", " << z << ") must be finite";
    throw std::invalid_argument(msg.str());
  }
}

void requireTolerance(double tolerance, const std::string& what, const char* name) {
  if (!std::isfinite(tolerance) || tolerance < 0.0) {
    std::ostringstream msg;
    msg << what << ": the " << name << " must be a finite number >= 0, got " << tolerance;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

std::array<double, 4> normalizedQuaternion(const std::array<double, 4>& q,
                                           const std::string& what) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const bool finite = std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
  if (!finite || !(norm > 0.0) || !std::isfinite(norm)) {
    std::ostringstream msg;
    msg << what << ": the orientation quaternion (" << q[0] << ", " << q[1] << ", " << q[2] << ", "
        << q[3] << ") is " << (finite ? "zero" : "not finite")
        << "; give qw,qx,qy,qz of a rotation (e.g. 1,0,0,0)";
    throw std::invalid_argument(msg.str());
  }
  return {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
}

double rotationAngle(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  // r = conj(a) b, the rotation from a to b in a's frame; its angle is 2 atan2(|v|, |w|),
  // well conditioned near 0 where 2 acos(|w|) is not.
  const double w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const double x = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
  const double y = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
  const double z = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
  return 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), std::abs(w));
}

double pointDistance(const std::array<double, 3>& p, double x, double y, double z) {
  const double dx = p[0] - x, dy = p[1] - y, dz = p[2] - z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

PositionGoal validated(const PositionGoal& goal, const std::string& what) {
  requireFinitePoint(goal.x, goal.y, goal.z, what);
  requireTolerance(goal.tolerance, what, "goal tolerance");
  return goal;
}

PoseGoal validated(const PoseGoal& goal, const std::string& what) {
  requireFinitePoint(goal.x, goal.y, goal.z, what);
  requireTolerance(goal.tolerance, what, "goal tolerance");
  requireTolerance(goal.orientation_tolerance, what, "orientation tolerance");
  PoseGoal out = goal;
  out.orientation = normalizedQuaternion(goal.orientation, what);
  return out;
}

std::optional<std::array<double, 3>> spatialGoalPoint(const Goal& goal) {
  if (const auto* xyz = std::get_if<PositionGoal>(&goal)) {
    return std::array<double, 3>{xyz->x, xyz->y, xyz->z};
  }
  if (const auto* pose = std::get_if<PoseGoal>(&goal)) {
    return std::array<double, 3>{pose->x, pose->y, pose->z};
  }
  return std::nullopt;
}

bool isReached(const EndEffectorPose& pose, const PoseGoal& goal) {
  return pointDistance(pose.position, goal.x, goal.y, goal.z) <= goal.tolerance &&
         rotationAngle(pose.orientation, goal.orientation) <= goal.orientation_tolerance;
}

}  // namespace mpm
