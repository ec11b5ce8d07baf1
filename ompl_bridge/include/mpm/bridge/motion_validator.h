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
// validator at the planner's resolution, and the lattice planner on this space plans at
// this resolution (resolutionOf). s1 is assumed valid, as OMPL's contract says.
//
// Where the space's validity checker is a MujocoStateValidityChecker, a motion leases one
// of its checkers for all its states (no lock, no lease per state). In the certified mode
// (MotionCheck::kCertified) it then also skips the states that the checker's clearance
// proves free, as the lattice certifies its edges (conservative advancement): if the arm
// is at least c from contact at a valid state q (ArmChecker::clearance) and joint j moves
// no point of the arm more than r_j per radian (ArmChecker::sweepBound), every state q' of
// the straight motion with sum_j r_j |q'_j - q_j| < c is free, since no point has moved c.
// The answer and lastValid are then those of plain sampling: only free states are skipped.
// Checkers that bound no distances (MuJoCo's) certify nothing, and every state is checked.
// Any other validity checker: every state through si->isValid.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <string>
#include <utility>

#include "mpm/lattice/lattice.h"

namespace mpm::bridge {

enum class MotionCheck {
  kSampled,    ///< every state of the motion checked
  kCertified,  ///< states proven free by clearance skipped (same answers)
};

/// "sampled" or "certified".
const char* toString(MotionCheck mode);
/// Throws std::invalid_argument naming the value unless it is "sampled" or "certified".
MotionCheck motionCheckFromName(const std::string& name);

/// The lattice resolution a space checks motions at.
struct Resolution {
  int units = Lattice::kDefaultUnits;
  int checks_per_step = Lattice::kDefaultChecksPerStep;
};

class MujocoMotionValidator : public ompl::base::MotionValidator {
 public:
  /// Default resolution: Lattice::kDefaultChecksPerStep checks per step of a lattice of
  /// Lattice::kDefaultUnits; certified. Throws std::invalid_argument unless the space is a
  /// joint space (see requireJointSpace).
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
  /// The lattice of the last setChecksPerStep; after setMaxStep, the default units and the
  /// fewest whole checks per step that are at least as fine as the step.
  Resolution resolution() const;

  void setMotionCheck(MotionCheck mode) { mode_ = mode; }
  MotionCheck getMotionCheck() const { return mode_; }

  /// n above: how many states checkMotion(s1, s2) checks (at most, when certified).
  unsigned int stateCount(const ompl::base::State* s1, const ompl::base::State* s2) const;

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// On failure: lastValid.second = (k - 1) / n for the first invalid state k, and
  /// lastValid.first (if not null) receives the state there, s1 itself when k = 1. On
  /// success lastValid is left untouched.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  // The first invalid state k in 1..n of the motion, 0 if none; `end_first`: s2 (k = n)
  // is checked before the others (planners extend towards states often invalid themselves).
  unsigned int firstInvalid(const ompl::base::State* s1, const ompl::base::State* s2,
                            unsigned int n, bool end_first) const;
  // Counts into valid_ / invalid_ (plain unsigned ints of ompl::base::MotionValidator)
  // atomically: OMPL's multi-threaded planners check motions from several threads at once.
  bool count(bool valid) const;

  double max_step_;
  Resolution resolution_;
  bool by_checks_ = true;  // the step was set by setChecksPerStep
  MotionCheck mode_ = MotionCheck::kCertified;
};

/// The resolution the lattice planner plans at on `si`: its MujocoMotionValidator's, else
/// the defaults.
Resolution resolutionOf(const ompl::base::SpaceInformation& si);

}  // namespace mpm::bridge
