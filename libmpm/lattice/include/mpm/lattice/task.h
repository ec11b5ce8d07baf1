#pragma once
// The task kinds: reach a goal configuration exactly (cfg); bring the end effector within a
// tolerance of a point in the plane (xy, the source paper's planar tasks) or in space (xyz);
// or bring it within a tolerance of a point and, at once, within an angle of an orientation
// (pose). Validation and the distances the goal tests use: spatial_goal.h.

#include <array>
#include <variant>

#include "mpm/lattice/lattice.h"

namespace mpm {

struct ConfigurationGoal {
  LatticeConfig config;
};

struct EndEffectorGoal {
  static constexpr double kDefaultTolerance = 0.05;
  double x = 0.0;
  double y = 0.0;
  /// Reached when the end effector's distance to (x, y) in the plane is <= tolerance.
  double tolerance = kDefaultTolerance;
};

struct PositionGoal {
  static constexpr double kDefaultTolerance = EndEffectorGoal::kDefaultTolerance;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  /// Reached when the end effector's distance to (x, y, z) is <= tolerance.
  double tolerance = kDefaultTolerance;
};

struct PoseGoal {
  static constexpr double kDefaultTolerance = EndEffectorGoal::kDefaultTolerance;
  static constexpr double kDefaultOrientationTolerance = 0.1;  ///< radians
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double tolerance = kDefaultTolerance;
  /// The site's target orientation in the world, a unit quaternion (w, x, y, z), MuJoCo's
  /// order. Reached when the position is, and the angle of the rotation from the site's
  /// orientation to this one is <= orientation_tolerance.
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  double orientation_tolerance = kDefaultOrientationTolerance;
};

using Goal = std::variant<ConfigurationGoal, EndEffectorGoal, PositionGoal, PoseGoal>;

struct LatticeTask {
  LatticeConfig start;
  Goal goal;
};

}  // namespace mpm
