#pragma once
// What the lattice layer needs from a robot model: collision of a configuration and the
// end-effector position (and, for pose goals, its orientation). The MuJoCo layer implements it;
// tests implement it on toy worlds.
//
// Optionally, a checker can also tell collisions of the links nearest the base alone
// (isPrefixColliding), and bound how far the arm is from contact (clearance() and
// sweepBound(), or the finer jointClearance()): the lattice then certifies a whole move as
// free from its start alone instead of sampling it (conservative advancement: no point of
// a link rotated by theta about an axis at distance <= rho moves farther than rho theta).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "mpm/lattice/spatial_goal.h"

namespace mpm {

/// One instance per thread: implementations may keep mutable scratch data (MuJoCo's
/// mjData) and are not required to be thread-safe.
class ArmChecker {
 public:
  /// clearance() of a checker that cannot bound distances: the trivial lower bound.
  static constexpr double kUnknownClearance = -std::numeric_limits<double>::infinity();

  virtual ~ArmChecker() = default;

  virtual std::size_t dof() const = 0;

  /// `q` holds dof() joint values in radians, in model order.
  virtual bool isColliding(const double* q) = 0;

  /// World position of the end effector at `q`.
  virtual std::array<double, 3> endEffector(const double* q) = 0;

  /// World position and orientation of the end effector at `q`, for pose goals. Checkers
  /// that know positions only (toy arms) throw std::logic_error: a pose goal on them is
  /// misuse, and a made-up orientation would be a wrong answer.
  virtual EndEffectorPose endEffectorPose(const double* /*q*/) {
    throw std::logic_error("this arm checker gives end-effector positions only, not poses");
  }

  /// A lower bound on the distance between the two geometries of every pair isColliding()
  /// tests (obstacle-link, non-adjacent links) at `q`, less the checker's own numerical
  /// safety margin: if it is c > 0, every configuration in which no point of the arm has
  /// moved c or more from where it is at `q` is free by isColliding(). Values <= 0 certify
  /// nothing (kUnknownClearance by default).
  virtual double clearance(const double* /*q*/) { return kUnknownClearance; }

  /// An upper bound on how far any point of the arm's collision geometry moves per radian
  /// of joint `joint` (its largest distance from that joint's axis), over all
  /// configurations. Infinity when unknown.
  virtual double sweepBound(std::size_t /*joint*/) const {
    return std::numeric_limits<double>::infinity();
  }

  /// Fills `radians[j]`, j < dof(), with how far joint j alone may turn either way from `q`
  /// with isColliding() false all along: every turn by less than radians[j] is free. Values
  /// <= 0 certify nothing. Values are lower bounds, not necessarily tight at or above
  /// `horizon` (a caller that only asks "is it more than horizon?" lets the checker skip
  /// work). The default derives them from clearance() and sweepBound(); checkers can do
  /// better, since a pair whose two geometries a joint moves together never limits it.
  virtual void jointClearance(const double* q, double horizon, double* radians);

  /// Whether the links that only the first `joints` joints move (those no later joint
  /// moves) collide, with the world or with each other, at `q`; reads q[0, joints) only.
  /// True means every configuration with those first values collides, which is what lets
  /// the lattice bound the cost to go on the first joints alone (PrefixDistance). False
  /// certifies nothing: the default, for checkers that cannot tell (checksPrefixes()).
  virtual bool isPrefixColliding(const double* /*q*/, std::size_t /*joints*/) { return false; }
  virtual bool checksPrefixes() const { return false; }

  /// Configurations checked by isColliding so far.
  std::uint64_t collisionChecks() const { return collision_checks_; }

 protected:
  std::uint64_t collision_checks_ = 0;
};

inline void ArmChecker::jointClearance(const double* q, double /*horizon*/, double* radians) {
  const double c = clearance(q);
  for (std::size_t j = 0; j < dof(); ++j) {
    const double sweep = sweepBound(j);
    if (!(c > 0.0)) {
      radians[j] = 0.0;
    } else if (sweep > 0.0) {
      radians[j] = c / sweep;  // infinite sweep: 0, no certificate
    } else {
      radians[j] = std::numeric_limits<double>::infinity();  // the joint moves nothing
    }
  }
}

}  // namespace mpm
