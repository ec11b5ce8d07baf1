#include "mpm/bridge/end_effector_goal_region.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "goal_sampling.h"
#include "mpm/bridge/state_space.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

constexpr double kThird = 2.0 * M_PI / 3.0;
// Below this a probed circle is a point: the site sits on that joint's axis and the last
// two joints cannot place it.
constexpr double kMinRadius = 1e-9;

using Point = std::array<double, 2>;

double cross(const Point& a, const Point& b) { return a[0] * b[1] - a[1] * b[0]; }
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1]; }
Point minus(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1]}; }
Point rotate(const Point& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}
double wrap(double angle) { return std::remainder(angle, 2.0 * M_PI); }

// Where a joint's axis meets the plane, its radius to the site and its sense of rotation
// (+1 if a positive angle turns the site counter-clockwise), from three site positions a
// third of a turn apart: the centre of such three points is their centroid.
struct Circle {
  Point centre;
  double radius;
  double sense;
};

Circle circleOf(const Point& p0, const Point& p1, const Point& p2) {
  Circle c;
  c.centre = {(p0[0] + p1[0] + p2[0]) / 3.0, (p0[1] + p1[1] + p2[1]) / 3.0};
  c.radius = std::hypot(p0[0] - c.centre[0], p0[1] - c.centre[1]);
  c.sense = cross(minus(p0, c.centre), minus(p1, c.centre)) >= 0.0 ? 1.0 : -1.0;
  return c;
}

std::shared_ptr<const mujoco::Scene> requireScene(std::shared_ptr<const mujoco::Scene> scene) {
  if (!scene) throw std::invalid_argument("EndEffectorGoalRegion: no scene");
  return scene;
}

}  // namespace

EndEffectorGoalRegion::EndEffectorGoalRegion(const ob::SpaceInformationPtr& si,
                                             std::shared_ptr<const mujoco::Scene> scene, double x,
                                             double y, double tolerance)
    : ob::GoalSampleableRegion(si),
      goal_{x, y, tolerance},
      pool_(requireScene(std::move(scene))),
      dof_(pool_.scene().dof()),
      ranges_(jointRanges(*si->getStateSpace())) {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    throw std::invalid_argument("EndEffectorGoalRegion: the goal point must be finite");
  }
  if (!std::isfinite(tolerance) || tolerance < 0.0) {
    std::ostringstream msg;
    msg << "EndEffectorGoalRegion: the tolerance must be a finite number >= 0, got " << tolerance;
    throw std::invalid_argument(msg.str());
  }
  if (ranges_.size() != dof_) {
    throw std::invalid_argument("EndEffectorGoalRegion: the state space has " +
                                std::to_string(ranges_.size()) + " joints, the arm of " +
                                pool_.scene().source().describe() + " has " + std::to_string(dof_));
  }
  // The region test is exact (planarDistance <= tolerance); OMPL's threshold only applies
  // to distanceGoal, which is 0 on the whole region.
  setThreshold(0.0);
}

double EndEffectorGoalRegion::planarDistance(const ob::State* st) const {
  const std::vector<double> q = toJoints(*si_->getStateSpace(), st);
  const auto p = endEffector(q.data());
  return std::hypot(p[0] - goal_.x, p[1] - goal_.y);
}

double EndEffectorGoalRegion::distanceGoal(const ob::State* st) const {
  return std::max(0.0, planarDistance(st) - goal_.tolerance);
}

bool EndEffectorGoalRegion::isSatisfied(const ob::State* st) const {
  return isSatisfied(st, nullptr);
}

bool EndEffectorGoalRegion::isSatisfied(const ob::State* st, double* distance) const {
  const double d = planarDistance(st);
  if (distance != nullptr) *distance = std::max(0.0, d - goal_.tolerance);
  return d <= goal_.tolerance;
}

bool EndEffectorGoalRegion::isReachable() const {
  const ArmReach& reach = pool_.scene().reach();
  return std::hypot(goal_.x - reach.base[0], goal_.y - reach.base[1]) <=
         reach.total() + goal_.tolerance;
}

unsigned int EndEffectorGoalRegion::maxSampleCount() const {
  return dof_ >= 2 && isReachable() ? std::numeric_limits<unsigned int>::max() : 0u;
}

void EndEffectorGoalRegion::print(std::ostream& out) const {
  out << "End-effector goal region: site '" << pool_.scene().siteName() << "' within "
      << goal_.tolerance << " of (" << goal_.x << ", " << goal_.y << ")" << std::endl;
}

std::array<double, 2> EndEffectorGoalRegion::site(std::vector<double>& q, double at_shoulder,
                                                  double at_elbow) const {
  q[dof_ - 2] = at_shoulder;
  q[dof_ - 1] = at_elbow;
  const auto p = endEffector(q.data());
  return {p[0], p[1]};
}

bool EndEffectorGoalRegion::drawInverseKinematics(std::vector<double>& q) const {
  Point target;
  double elbow_sign;
  {
    std::lock_guard<std::mutex> lock(rng_mutex_);
    for (std::size_t i = 0; i + 2 < dof_; ++i) {
      q[i] = ranges_[i].wraps ? rng_.uniformReal(-M_PI, M_PI)
                              : rng_.uniformReal(ranges_[i].lower, ranges_[i].upper);
    }
    const double r = goal_.tolerance * std::sqrt(rng_.uniform01());
    const double phi = rng_.uniformReal(-M_PI, M_PI);
    target = {goal_.x + r * std::cos(phi), goal_.y + r * std::sin(phi)};
    elbow_sign = rng_.uniformBool() ? 1.0 : -1.0;
  }

  const Point s = site(q, 0.0, 0.0);
  const Circle elbow = circleOf(s, site(q, 0.0, kThird), site(q, 0.0, -kThird));
  const Circle shoulder = circleOf(s, site(q, kThird, 0.0), site(q, -kThird, 0.0));
  const Point u = minus(elbow.centre, shoulder.centre);  // shoulder axis -> elbow axis
  const Point v = minus(s, elbow.centre);                // elbow axis -> site
  const double a = std::hypot(u[0], u[1]), b = elbow.radius;
  if (a < kMinRadius || b < kMinRadius) return false;

  // Law of cosines: the angle beta from u to v that puts the site at the target.
  const Point to_target = minus(target, shoulder.centre);
  const double cos_beta = (dot(to_target, to_target) - a * a - b * b) / (2.0 * a * b);
  if (cos_beta < -1.0 || cos_beta > 1.0) return false;
  const double beta = elbow_sign * std::acos(cos_beta);
  const double turn_elbow = beta - std::atan2(cross(u, v), dot(u, v));  // counter-clockwise
  const Point v_turned = rotate(v, turn_elbow);
  const Point w = {u[0] + v_turned[0], u[1] + v_turned[1]};  // shoulder axis -> site
  const double turn_shoulder = std::atan2(to_target[1], to_target[0]) - std::atan2(w[1], w[0]);

  const double angles[2] = {wrap(shoulder.sense * turn_shoulder), wrap(elbow.sense * turn_elbow)};
  for (int k = 0; k < 2; ++k) {
    const JointRange& range = ranges_[dof_ - 2 + k];
    if (!range.wraps && (angles[k] < range.lower || angles[k] > range.upper)) return false;
  }
  q[dof_ - 2] = angles[0];
  q[dof_ - 1] = angles[1];
  return true;
}

void EndEffectorGoalRegion::sampleGoal(ob::State* st) const {
  // The closed form is exact up to rounding; the region test is the word that counts.
  detail::sampleJointGoal(
      *si_->getStateSpace(), ranges_, maxSampleCount() > 0 ? kMaxAttempts : 0,
      [this](std::vector<double>& q) { return drawInverseKinematics(q); },
      [this](const ob::State* s) { return isSatisfied(s) && si_->isValid(s); }, st);
}

}  // namespace mpm::bridge
