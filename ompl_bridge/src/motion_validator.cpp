#include "mpm/bridge/motion_validator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mpm/bridge/state_space.h"
#include "scratch_state.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

// A lattice unit move measures delta up to rounding; without this slack ceil(delta / step)
// could give C + 1 checks instead of C.
constexpr double kStepSlack = 1e-9;

constexpr int kDefaultChecksPerStep = 8;

double stepOf(int checks, int units) {
  if (checks < 1 || units < 1) {
    std::ostringstream msg;
    msg << "checks per step and units must be >= 1, got " << checks << " and " << units;
    throw std::invalid_argument(msg.str());
  }
  return 2.0 * M_PI / units / checks;
}

}  // namespace

MujocoMotionValidator::MujocoMotionValidator(const ob::SpaceInformationPtr& si)
    : MujocoMotionValidator(si.get()) {}

MujocoMotionValidator::MujocoMotionValidator(ob::SpaceInformation* si)
    : ob::MotionValidator(si), max_step_(stepOf(kDefaultChecksPerStep, Lattice::kDefaultUnits)) {
  requireJointSpace(*si->getStateSpace());
}

void MujocoMotionValidator::setChecksPerStep(int checks, int units) {
  max_step_ = stepOf(checks, units);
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
}

unsigned int MujocoMotionValidator::stateCount(const ob::State* s1, const ob::State* s2) const {
  const ob::StateSpace& space = *si_->getStateSpace();
  const double steps = std::ceil(maxJointDistance(space, s1, s2) / max_step_ - kStepSlack);
  const unsigned int n = steps < 1.0 ? 1u : static_cast<unsigned int>(steps);
  return n * space.getValidSegmentCountFactor();
}

bool MujocoMotionValidator::count(bool valid) const {
  std::lock_guard<std::mutex> lock(count_mutex_);
  ++(valid ? valid_ : invalid_);
  return valid;
}

bool MujocoMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  // The end first: planners extend towards states that are often invalid themselves.
  if (!si_->isValid(s2)) return count(false);
  const unsigned int n = stateCount(s1, s2);
  ScratchState scratch(*si_);
  const ob::StateSpace& space = *si_->getStateSpace();
  for (unsigned int i = 1; i < n; ++i) {
    space.interpolate(s1, s2, static_cast<double>(i) / n, scratch.get());
    if (!si_->isValid(scratch.get())) return count(false);
  }
  return count(true);
}

bool MujocoMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>& lastValid) const {
  const unsigned int n = stateCount(s1, s2);
  ScratchState scratch(*si_);
  const ob::StateSpace& space = *si_->getStateSpace();
  // In order from s1, so that the first invalid state is found and the one before it is
  // the last valid one.
  for (unsigned int i = 1; i <= n; ++i) {
    const ob::State* state = s2;
    if (i < n) {
      space.interpolate(s1, s2, static_cast<double>(i) / n, scratch.get());
      state = scratch.get();
    }
    if (si_->isValid(state)) continue;
    lastValid.second = static_cast<double>(i - 1) / n;
    if (lastValid.first != nullptr) {
      if (i == 1) {
        space.copyState(lastValid.first, s1);
      } else {
        space.interpolate(s1, s2, lastValid.second, lastValid.first);
      }
    }
    return count(false);
  }
  return count(true);
}

}  // namespace mpm::bridge
