#include "mpm/bridge/motion_validator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mpm/bridge/state_space.h"
#include "mpm/bridge/state_validity_checker.h"
#include "scratch_state.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

// A lattice unit move measures delta up to rounding; without this slack ceil(delta / step)
// could give C + 1 checks instead of C.
constexpr double kStepSlack = 1e-9;

double stepOf(int checks, int units) {
  if (checks < 1 || units < 1) {
    std::ostringstream msg;
    msg << "checks per step and units must be >= 1, got " << checks << " and " << units;
    throw std::invalid_argument(msg.str());
  }
  return 2.0 * M_PI / units / checks;
}

// The motion's states through one leased checker, the certificate of the last state
// found free (its clearance) deciding which of the next ones need a check.
class CertifiedWalk {
 public:
  CertifiedWalk(const ob::StateSpace& space, ArmChecker& checker, bool certify)
      : space_(space),
        checker_(checker),
        dof_(checker.dof()),
        anchor_(dof_),
        q_(dof_),
        sweep_(dof_),
        wraps_(dof_),
        certify_(certify) {
    const auto& joints = *space.as<ob::CompoundStateSpace>();
    for (std::size_t j = 0; j < dof_ && certify_; ++j) {
      sweep_.data()[j] = checker.sweepBound(j);
      wraps_.data()[j] = joints.getSubspace(j)->getType() == ob::STATE_SPACE_SO2 ? 1.0 : 0.0;
      // A joint whose sweep is unknown makes every certificate worthless.
      if (!std::isfinite(sweep_.data()[j])) certify_ = false;
    }
  }

  /// Starts at a state known to be free (s1).
  void startAt(const ob::State* state) {
    copyToJoints(space_, state, anchor_.data());
    if (certify_) clearance_ = checker_.clearance(anchor_.data());
  }

  /// Whether the next state of the motion collides.
  bool collides(const ob::State* state) {
    double* q = q_.data();
    copyToJoints(space_, state, q);
    if (certify_ && certified()) return false;
    if (checker_.isColliding(q)) return true;
    if (certify_) {
      std::copy(q, q + dof_, anchor_.data());
      clearance_ = checker_.clearance(q);
    }
    return false;
  }

 private:
  // sum_j r_j |q_j - anchor_j| < c: no point of the arm has moved c from the anchor along
  // the straight motion between them (a part of the motion, the short way on SO2 joints).
  bool certified() {
    if (!(clearance_ > 0.0)) return false;
    const double *q = q_.data(), *a = anchor_.data(), *r = sweep_.data(), *w = wraps_.data();
    double moved = 0.0;
    for (std::size_t j = 0; j < dof_; ++j) {
      const double d = q[j] - a[j];
      moved += r[j] * (w[j] != 0.0 ? std::abs(std::remainder(d, 2.0 * M_PI)) : std::abs(d));
    }
    return moved < clearance_;
  }

  const ob::StateSpace& space_;
  ArmChecker& checker_;
  std::size_t dof_;
  ScratchJoints anchor_, q_, sweep_, wraps_;
  bool certify_;
  double clearance_ = 0.0;
};

}  // namespace

const char* toString(MotionCheck mode) {
  return mode == MotionCheck::kCertified ? "certified" : "sampled";
}

MotionCheck motionCheckFromName(const std::string& name) {
  if (name == "certified") return MotionCheck::kCertified;
  if (name == "sampled") return MotionCheck::kSampled;
  throw std::invalid_argument("unknown motion check '" + name + "' (known: certified, sampled)");
}

MujocoMotionValidator::MujocoMotionValidator(const ob::SpaceInformationPtr& si)
    : MujocoMotionValidator(si.get()) {}

MujocoMotionValidator::MujocoMotionValidator(ob::SpaceInformation* si)
    : ob::MotionValidator(si),
      max_step_(stepOf(Lattice::kDefaultChecksPerStep, Lattice::kDefaultUnits)) {
  requireJointSpace(*si->getStateSpace());
}

void MujocoMotionValidator::setChecksPerStep(int checks, int units) {
  max_step_ = stepOf(checks, units);
  resolution_ = Resolution{units, checks};
  by_checks_ = true;
}

double MujocoMotionValidator::getChecksPerStep(int units) const {
  return 2.0 * M_PI / units / max_step_;
}

void MujocoMotionValidator::setMaxStep(double radians) {
  if (!std::isfinite(radians) || !(radians > 0.0)) {
    std::ostringstream msg;
    msg << "the largest joint step between checks must be finite and > 0, got " << radians;
    throw std::invalid_argument(msg.str());
  }
  max_step_ = radians;
  by_checks_ = false;
}

Resolution MujocoMotionValidator::resolution() const {
  if (by_checks_) return resolution_;
  Resolution r;
  r.checks_per_step =
      std::max(1, static_cast<int>(std::ceil(getChecksPerStep(r.units) - kStepSlack)));
  return r;
}

unsigned int MujocoMotionValidator::stateCount(const ob::State* s1, const ob::State* s2) const {
  const ob::StateSpace& space = *si_->getStateSpace();
  const double steps = std::ceil(maxJointDistance(space, s1, s2) / max_step_ - kStepSlack);
  const unsigned int n = steps < 1.0 ? 1u : static_cast<unsigned int>(steps);
  return n * space.getValidSegmentCountFactor();
}

bool MujocoMotionValidator::count(bool valid) const {
  __atomic_fetch_add(valid ? &valid_ : &invalid_, 1u, __ATOMIC_RELAXED);
  return valid;
}

unsigned int MujocoMotionValidator::firstInvalid(const ob::State* s1, const ob::State* s2,
                                                 unsigned int n, bool end_first) const {
  const ob::StateSpace& space = *si_->getStateSpace();
  ScratchState scratch(*si_);
  auto stateAt = [&](unsigned int i) -> const ob::State* {
    if (i == n) return s2;
    space.interpolate(s1, s2, static_cast<double>(i) / n, scratch.get());
    return scratch.get();
  };
  const unsigned int last = end_first ? n - 1 : n;  // s2 is checked first or last
  const auto* ours =
      dynamic_cast<const MujocoStateValidityChecker*>(si_->getStateValidityChecker().get());
  if (ours == nullptr) {
    if (end_first && !si_->isValid(s2)) return n;
    for (unsigned int i = 1; i <= last; ++i) {
      if (!si_->isValid(stateAt(i))) return i;
    }
    return 0;
  }
  const auto lease = ours->pool().lease();
  if (end_first) {
    ScratchJoints q(lease->dof());
    copyToJoints(space, s2, q.data());
    if (lease->isColliding(q.data())) return n;
  }
  CertifiedWalk walk(space, *lease, mode_ == MotionCheck::kCertified);
  walk.startAt(s1);
  for (unsigned int i = 1; i <= last; ++i) {
    if (walk.collides(stateAt(i))) return i;
  }
  return 0;
}

bool MujocoMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  return count(firstInvalid(s1, s2, stateCount(s1, s2), true) == 0);
}

bool MujocoMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>& lastValid) const {
  const unsigned int n = stateCount(s1, s2);
  // In order from s1, so that the first invalid state is found and the one before it is
  // the last valid one.
  const unsigned int k = firstInvalid(s1, s2, n, false);
  if (k == 0) return count(true);
  lastValid.second = static_cast<double>(k - 1) / n;
  if (lastValid.first != nullptr) {
    if (k == 1) {
      si_->getStateSpace()->copyState(lastValid.first, s1);
    } else {
      si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
    }
  }
  return count(false);
}

Resolution resolutionOf(const ob::SpaceInformation& si) {
  const auto* ours = dynamic_cast<const MujocoMotionValidator*>(si.getMotionValidator().get());
  return ours != nullptr ? ours->resolution() : Resolution{};
}

}  // namespace mpm::bridge
