#include "mpm/bridge/spatial_goal_region.h"

#include <mujoco/mujoco.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "goal_sampling.h"
#include "mpm/bridge/end_effector_goal_region.h"
#include "mpm/bridge/state_space.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

std::shared_ptr<const mujoco::Scene> requireScene(std::shared_ptr<const mujoco::Scene> scene) {
  if (!scene) throw std::invalid_argument("SpatialGoalRegion: no scene");
  return scene;
}

double wrap(double angle) { return std::remainder(angle, 2.0 * M_PI); }

}  // namespace

// One mjData per concurrent query, kept for the next: planner threads ask the region at
// once, and a fresh mjData per query would cost more than the kinematics.
class SpatialGoalRegion::DataPool {
 public:
  explicit DataPool(const mjModel& model) : model_(model) {}
  ~DataPool() {
    for (mjData* d : spare_) mj_deleteData(d);
  }
  DataPool(const DataPool&) = delete;
  DataPool& operator=(const DataPool&) = delete;
  mjData* take() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!spare_.empty()) {
        mjData* d = spare_.back();
        spare_.pop_back();
        return d;
      }
    }
    return mj_makeData(&model_);
  }
  void give(mjData* d) {
    std::lock_guard<std::mutex> lock(mutex_);
    spare_.push_back(d);
  }

 private:
  const mjModel& model_;
  std::mutex mutex_;
  std::vector<mjData*> spare_;
};

class SpatialGoalRegion::DataLease {
 public:
  explicit DataLease(DataPool& pool) : pool_(pool), data_(pool.take()) {}
  ~DataLease() { pool_.give(data_); }
  DataLease(const DataLease&) = delete;
  DataLease& operator=(const DataLease&) = delete;
  mjData* get() const { return data_; }

 private:
  DataPool& pool_;
  mjData* data_;
};

SpatialGoalRegion::SpatialGoalRegion(const ob::SpaceInformationPtr& si,
                                     std::shared_ptr<const mujoco::Scene> scene,
                                     const PositionGoal& goal)
    : SpatialGoalRegion(si, std::move(scene), mpm::Goal{validated(goal, "SpatialGoalRegion")}) {}

SpatialGoalRegion::SpatialGoalRegion(const ob::SpaceInformationPtr& si,
                                     std::shared_ptr<const mujoco::Scene> scene,
                                     const PoseGoal& goal)
    : SpatialGoalRegion(si, std::move(scene), mpm::Goal{validated(goal, "SpatialGoalRegion")}) {}

SpatialGoalRegion::SpatialGoalRegion(const ob::SpaceInformationPtr& si,
                                     std::shared_ptr<const mujoco::Scene> scene, mpm::Goal goal)
    : ob::GoalSampleableRegion(si),
      goal_(std::move(goal)),
      point_(*spatialGoalPoint(goal_)),
      scene_(requireScene(std::move(scene))),
      dof_(scene_->dof()),
      ranges_(jointRanges(*si->getStateSpace())),
      data_(std::make_unique<DataPool>(scene_->model())) {
  if (ranges_.size() != dof_) {
    throw std::invalid_argument("SpatialGoalRegion: the state space has " +
                                std::to_string(ranges_.size()) + " joints, the arm of " +
                                scene_->source().describe() + " has " + std::to_string(dof_));
  }
  // The region test is exact; OMPL's threshold only applies to distanceGoal, which is 0 on
  // the whole region.
  setThreshold(0.0);
}

SpatialGoalRegion::~SpatialGoalRegion() = default;

EndEffectorPose SpatialGoalRegion::poseIn(mjData* d, const double* q, bool jacobian) const {
  const mjModel& m = scene_->model();
  for (std::size_t i = 0; i < dof_; ++i) d->qpos[scene_->joints()[i].qpos_address] = q[i];
  mj_kinematics(&m, d);
  if (jacobian) mj_comPos(&m, d);
  // As CollisionChecker::endEffectorPose reads it: the lattice tests the very same numbers.
  const int site = scene_->siteId();
  EndEffectorPose pose;
  for (int k = 0; k < 3; ++k) pose.position[k] = d->site_xpos[3 * site + k];
  mju_mat2Quat(pose.orientation.data(), d->site_xmat + 9 * site);
  return pose;
}

EndEffectorPose SpatialGoalRegion::pose(const double* q) const {
  const DataLease lease(*data_);
  return poseIn(lease.get(), q, false);
}

bool SpatialGoalRegion::reached(const EndEffectorPose& p) const {
  if (const auto* pose = std::get_if<PoseGoal>(&goal_)) return isReached(p, *pose);
  const auto& xyz = std::get<PositionGoal>(goal_);
  return pointDistance(p.position, xyz.x, xyz.y, xyz.z) <= xyz.tolerance;
}

double SpatialGoalRegion::distanceOf(const EndEffectorPose& p) const {
  if (reached(p)) return 0.0;  // the region test decides: zero exactly on it
  const double d = pointDistance(p.position, point_[0], point_[1], point_[2]);
  double out = 0.0;
  if (const auto* pose = std::get_if<PoseGoal>(&goal_)) {
    out = std::max(0.0, d - pose->tolerance) +
          scene_->reach().total() * std::max(0.0, rotationAngle(p.orientation, pose->orientation) -
                                                      pose->orientation_tolerance);
  } else {
    out = std::max(0.0, d - std::get<PositionGoal>(goal_).tolerance);
  }
  // Outside the region by rounding alone: still not a goal, so not zero.
  return std::max(out, std::numeric_limits<double>::min());
}

double SpatialGoalRegion::distanceGoal(const ob::State* st) const {
  const std::vector<double> q = toJoints(*si_->getStateSpace(), st);
  return distanceOf(pose(q.data()));
}

bool SpatialGoalRegion::isSatisfied(const ob::State* st) const { return isSatisfied(st, nullptr); }

bool SpatialGoalRegion::isSatisfied(const ob::State* st, double* distance) const {
  const std::vector<double> q = toJoints(*si_->getStateSpace(), st);
  const EndEffectorPose p = pose(q.data());
  if (distance != nullptr) *distance = distanceOf(p);
  return reached(p);
}

bool SpatialGoalRegion::isReachable() const {
  const ArmReach& reach = scene_->reach();
  const double tolerance = std::holds_alternative<PoseGoal>(goal_)
                               ? std::get<PoseGoal>(goal_).tolerance
                               : std::get<PositionGoal>(goal_).tolerance;
  return pointDistance(reach.base, point_[0], point_[1], point_[2]) <= reach.total() + tolerance;
}

unsigned int SpatialGoalRegion::maxSampleCount() const { return isReachable() ? max_samples_ : 0u; }

void SpatialGoalRegion::print(std::ostream& out) const {
  out << (hasOrientation() ? "Pose" : "Position") << " goal region: site '" << scene_->siteName()
      << "' within ";
  if (const auto* pose = std::get_if<PoseGoal>(&goal_)) {
    out << pose->tolerance << " of (" << point_[0] << ", " << point_[1] << ", " << point_[2]
        << ") and " << pose->orientation_tolerance << " rad of (" << pose->orientation[0] << ", "
        << pose->orientation[1] << ", " << pose->orientation[2] << ", " << pose->orientation[3]
        << ")" << std::endl;
  } else {
    out << std::get<PositionGoal>(goal_).tolerance << " of (" << point_[0] << ", " << point_[1]
        << ", " << point_[2] << ")" << std::endl;
  }
}

bool SpatialGoalRegion::solveFromDraw(std::vector<double>& q) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < dof_; ++i) {
      q[i] = ranges_[i].wraps ? rng_.uniformReal(-M_PI, M_PI)
                              : rng_.uniformReal(ranges_[i].lower, ranges_[i].upper);
    }
  }
  const DataLease lease(*data_);
  mjData* d = lease.get();
  const mjModel& m = scene_->model();
  const auto* pose_goal = std::get_if<PoseGoal>(&goal_);
  const int rows = pose_goal ? 6 : 3;
  const int n = static_cast<int>(dof_);
  std::vector<mjtNum> jacp(3 * m.nv), jacr(3 * m.nv);
  Eigen::MatrixXd jacobian(rows, n);
  Eigen::VectorXd error(rows);
  for (int step = 0; step <= kStepsPerRestart; ++step) {
    const EndEffectorPose p = poseIn(d, q.data(), true);
    if (reached(p)) return true;
    if (step == kStepsPerRestart) break;
    for (int k = 0; k < 3; ++k) error(k) = point_[k] - p.position[k];
    if (pose_goal) {
      // The rotation still to go, as a world-frame rotation vector (the Jacobian's rows
      // are world-frame angular velocities): goal * conj(current).
      mjtNum current_inverse[4], to_go[4], omega[3];
      mju_negQuat(current_inverse, p.orientation.data());
      mju_mulQuat(to_go, pose_goal->orientation.data(), current_inverse);
      mju_quat2Vel(omega, to_go, 1.0);
      for (int k = 0; k < 3; ++k) error(3 + k) = omega[k];
    }
    mj_jacSite(&m, d, jacp.data(), pose_goal ? jacr.data() : nullptr, scene_->siteId());
    for (int i = 0; i < n; ++i) {
      const int dof = m.jnt_dofadr[scene_->joints()[i].joint_id];
      for (int k = 0; k < 3; ++k) {
        jacobian(k, i) = jacp[k * m.nv + dof];
        if (pose_goal) jacobian(3 + k, i) = jacr[k * m.nv + dof];
      }
    }
    const Eigen::MatrixXd damped = jacobian * jacobian.transpose() +
                                   kDamping * kDamping * Eigen::MatrixXd::Identity(rows, rows);
    Eigen::VectorXd dq = jacobian.transpose() * damped.ldlt().solve(error);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest)) return false;
    if (largest < 1e-12) return false;  // stalled: a local minimum outside the region
    if (largest > kMaxJointStep) dq *= kMaxJointStep / largest;
    for (int i = 0; i < n; ++i) {
      q[i] += dq(i);
      q[i] = ranges_[i].wraps ? wrap(q[i]) : std::clamp(q[i], ranges_[i].lower, ranges_[i].upper);
    }
  }
  return false;
}

void SpatialGoalRegion::sampleGoal(ob::State* st) const {
  detail::sampleJointGoal(
      *si_->getStateSpace(), ranges_, maxSampleCount() > 0 ? kMaxRestarts : 0,
      [this](std::vector<double>& q) { return solveFromDraw(q); },
      [this](const ob::State* s) {
        return si_->satisfiesBounds(s) && isSatisfied(s) && si_->isValid(s);
      },
      st);
}

std::shared_ptr<ob::GoalSampleableRegion> makeEndEffectorGoal(
    const ob::SpaceInformationPtr& si, std::shared_ptr<const mujoco::Scene> scene,
    const mpm::Goal& goal) {
  if (const auto* xy = std::get_if<EndEffectorGoal>(&goal)) {
    return std::make_shared<EndEffectorGoalRegion>(si, std::move(scene), xy->x, xy->y,
                                                   xy->tolerance);
  }
  if (const auto* xyz = std::get_if<PositionGoal>(&goal)) {
    return std::make_shared<SpatialGoalRegion>(si, std::move(scene), *xyz);
  }
  if (const auto* pose = std::get_if<PoseGoal>(&goal)) {
    return std::make_shared<SpatialGoalRegion>(si, std::move(scene), *pose);
  }
  throw std::invalid_argument("makeEndEffectorGoal: a configuration goal is a GoalState");
}

}  // namespace mpm::bridge
