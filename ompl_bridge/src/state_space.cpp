#include "mpm/bridge/state_space.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mpm/bridge/joint_projection.h"
#include "mpm/bridge/motion_validator.h"
#include "mpm/bridge/state_validity_checker.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

const ob::CompoundStateSpace& compound(const ob::StateSpace& space) {
  return *space.as<ob::CompoundStateSpace>();
}

bool isSO2(const ob::CompoundStateSpace& space, unsigned int i) {
  return space.getSubspace(i)->getType() == ob::STATE_SPACE_SO2;
}

// A wrapping joint. OMPL 1.5.2's SO2StateSpace::interpolate can return exactly pi (the
// short way from 3pi/4 to -3pi/4, half way), which its own satisfiesBounds() rejects
// ([-pi, pi) as enforceBounds() maps it), so that SO2StateSpace::distance() on the result
// fails its assertion and aborts: PathSimplifier::smoothBSpline did that on lattice paths,
// whose angles are exact binary fractions of pi. Interpolated values are wrapped here.
class WrappingJointSpace : public ob::SO2StateSpace {
 public:
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    ob::SO2StateSpace::interpolate(from, to, t, state);
    enforceBounds(state);
  }
};

}  // namespace

ob::StateSpacePtr makeStateSpace(const mujoco::Scene& scene) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->setName("arm");
  for (const mujoco::ArmJoint& joint : scene.joints()) {
    ob::StateSpacePtr sub;
    if (joint.wraps) {
      sub = std::make_shared<WrappingJointSpace>();
    } else {
      auto real = std::make_shared<ob::RealVectorStateSpace>(1);
      real->setBounds(joint.lower, joint.upper);
      sub = real;
    }
    sub->setName(joint.name);
    space->addSubspace(sub, 1.0);
  }
  space->lock();
  // Without a default projection KPIECE1, SBL and STRIDE stop in setup().
  space->registerDefaultProjection(std::make_shared<JointProjection>(space.get()));
  return space;
}

ob::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const mujoco::Scene> scene,
                                             const SpaceOptions& options) {
  if (!scene) throw std::invalid_argument("makeSpaceInformation: no scene");
  auto si = std::make_shared<ob::SpaceInformation>(makeStateSpace(*scene));
  si->setStateValidityChecker(
      std::make_shared<MujocoStateValidityChecker>(si, std::move(scene), options.checker));
  auto validator = std::make_shared<MujocoMotionValidator>(si);
  validator->setChecksPerStep(options.checks_per_step, options.units);
  validator->setMotionCheck(options.motion_check);
  si->setMotionValidator(validator);
  si->setup();
  return si;
}

ob::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const mujoco::Scene> scene,
                                             int checks_per_step, int units) {
  SpaceOptions options;
  options.checks_per_step = checks_per_step;
  options.units = units;
  return makeSpaceInformation(std::move(scene), options);
}

void requireJointSpace(const ob::StateSpace& space) {
  if (!space.isCompound()) {
    throw std::invalid_argument("state space '" + space.getName() +
                                "' is not a compound of one subspace per joint");
  }
  const auto& c = compound(space);
  if (c.getSubspaceCount() == 0) {
    throw std::invalid_argument("state space '" + space.getName() + "' has no subspaces");
  }
  for (unsigned int i = 0; i < c.getSubspaceCount(); ++i) {
    const ob::StateSpace& sub = *c.getSubspace(i);
    const bool ok = sub.getType() == ob::STATE_SPACE_SO2 ||
                    (sub.getType() == ob::STATE_SPACE_REAL_VECTOR && sub.getDimension() == 1);
    if (!ok) {
      throw std::invalid_argument("subspace " + std::to_string(i) + " '" + sub.getName() +
                                  "' of state space '" + space.getName() +
                                  "' is neither SO2 nor a one-dimensional real interval");
    }
  }
}

std::vector<JointRange> jointRanges(const ob::StateSpace& space) {
  requireJointSpace(space);
  const auto& c = compound(space);
  std::vector<JointRange> ranges;
  for (unsigned int i = 0; i < c.getSubspaceCount(); ++i) {
    JointRange range;
    range.name = c.getSubspace(i)->getName();
    range.wraps = isSO2(c, i);
    if (!range.wraps) {
      const auto& bounds = c.getSubspace(i)->as<ob::RealVectorStateSpace>()->getBounds();
      range.lower = bounds.low[0];
      range.upper = bounds.high[0];
    }
    ranges.push_back(range);
  }
  return ranges;
}

double jointValue(const ob::StateSpace& space, const ob::State* state, unsigned int i) {
  const auto* s = state->as<ob::CompoundState>();
  return isSO2(compound(space), i) ? s->as<ob::SO2StateSpace::StateType>(i)->value
                                   : s->as<ob::RealVectorStateSpace::StateType>(i)->values[0];
}

void copyToJoints(const ob::StateSpace& space, const ob::State* state, double* q) {
  const unsigned int n = compound(space).getSubspaceCount();
  for (unsigned int i = 0; i < n; ++i) q[i] = jointValue(space, state, i);
}

std::vector<double> toJoints(const ob::StateSpace& space, const ob::State* state) {
  std::vector<double> q(compound(space).getSubspaceCount());
  copyToJoints(space, state, q.data());
  return q;
}

void copyFromJoints(const ob::StateSpace& space, const double* q, ob::State* state) {
  const auto& c = compound(space);
  auto* s = state->as<ob::CompoundState>();
  for (unsigned int i = 0; i < c.getSubspaceCount(); ++i) {
    if (isSO2(c, i)) {
      s->as<ob::SO2StateSpace::StateType>(i)->value = q[i];
    } else {
      s->as<ob::RealVectorStateSpace::StateType>(i)->values[0] = q[i];
    }
  }
  space.enforceBounds(state);
}

void copyFromJoints(const ob::StateSpace& space, const std::vector<double>& q, ob::State* state) {
  if (q.size() != compound(space).getSubspaceCount()) {
    throw std::invalid_argument("expected " + std::to_string(compound(space).getSubspaceCount()) +
                                " joint values, got " + std::to_string(q.size()));
  }
  copyFromJoints(space, q.data(), state);
}

double jointDistance(const ob::StateSpace& space, const ob::State* a, const ob::State* b,
                     unsigned int i) {
  const auto& c = compound(space);
  if (isSO2(c, i)) {
    // Not SO2StateSpace::distance, which aborts on pi (see WrappingJointSpace): a space a
    // user built from plain SO2 subspaces may hand the validators such states.
    return std::abs(std::remainder(jointValue(space, a, i) - jointValue(space, b, i), 2.0 * M_PI));
  }
  return c.getSubspace(i)->distance(a->as<ob::CompoundState>()->components[i],
                                    b->as<ob::CompoundState>()->components[i]);
}

double maxJointDistance(const ob::StateSpace& space, const ob::State* a, const ob::State* b) {
  double d = 0.0;
  for (unsigned int i = 0; i < compound(space).getSubspaceCount(); ++i) {
    d = std::max(d, jointDistance(space, a, b, i));
  }
  return d;
}

}  // namespace mpm::bridge
