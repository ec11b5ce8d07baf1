#pragma once
// Motion checking at the lattice's resolution, for every OMPL planner. A motion s1 -> s2 is
// checked at the n states s(i / n), i = 1..n, of the space's interpolation (the short way
// round on SO2 joints), where
//
//   n = max(1, ceil(max over joints of |s2_j - s1_j| / step)) * validSegmentCountFactor
//
// and `step` is the largest joint step between checks. The step is one setting seen two
// ways: in radians, or as C "checks per lattice step" of a lattice of U units per turn,
// step = (2 pi / U) / C. A unit move of that lattice is then checked at exactly the C
// configurations the lattice layer checks (t / C, t = 1..C), so a lattice path passes this
// validator at the planner's resolution. Validity of each state is si->isValid, whatever
// validity checker the space has. s1 is assumed valid, as OMPL's contract says.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <mutex>
#include <utility>

#include "mpm/lattice/lattice.h"

namespace mpm::bridge {

class MujocoMotionValidator : public ompl::base::MotionValidator {
 public:
  /// Default resolution: 8 checks per step of a 256-unit lattice. Throws
  /// std::invalid_argument unless the space is a joint space (see requireJointSpace).
  explicit MujocoMotionValidator(const ompl::base::SpaceInformationPtr& si);
  explicit MujocoMotionValidator(ompl::base::SpaceInformation* si);

  /// step = (2 pi / units) / checks. Throws std::invalid_argument if either is < 1.
  void setChecksPerStep(int checks, int units = Lattice::kDefaultUnits);
  /// (2 pi / units) / step: the checks per step of a lattice of `units` (not necessarily
  /// an integer when the step was set in radians).
  double getChecksPerStep(int units = Lattice::kDefaultUnits) const;
  /// Throws std::invalid_argument unless radians is finite and > 0.
  void setMaxStep(double radians);
  double getMaxStep() const { return max_step_; }

  /// n above: how many states checkMotion(s1, s2) checks.
  unsigned int stateCount(const ompl::base::State* s1, const ompl::base::State* s2) const;

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// On failure: lastValid.second = (k - 1) / n for the first invalid state k, and
  /// lastValid.first (if not null) receives the state there, s1 itself when k = 1. On
  /// success lastValid is left untouched.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  // OMPL's multi-threaded planners call checkMotion from several threads at once, and the
  // counters it keeps (valid_, invalid_, plain unsigned ints of ompl::base::MotionValidator)
  // would race: every update goes through here.
  bool count(bool valid) const;

  double max_step_;
  mutable std::mutex count_mutex_;
};

}  // namespace mpm::bridge
