#pragma once
// The sampling loop the end-effector goal regions share: draw joint values by inverse
// kinematics until a state passes the region's test, else give a state the planners reject.

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cmath>
#include <vector>

#include "mpm/bridge/state_space.h"
#include "mpm/lattice/lattice.h"

namespace mpm::bridge::detail {

/// Up to `attempts` draws (`draw(q)`: joint values, false if it found none); the first whose
/// state `accept`s is the sample. If none does, the sample lies outside the first joint's
/// range (2 pi on a wrapping one, past the upper limit otherwise), which the planners' input
/// checks reject: a GoalSampleableRegion has no way to say "no sample".
template <class Draw, class Accept>
void sampleJointGoal(const ompl::base::StateSpace& space, const std::vector<JointRange>& ranges,
                     int attempts, Draw draw, Accept accept, ompl::base::State* st) {
  std::vector<double> q(ranges.size(), 0.0);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (!draw(q)) continue;
    copyFromJoints(space, q, st);
    if (accept(st)) return;
  }
  copyFromJoints(space, q, st);
  auto* first = st->as<ompl::base::CompoundState>()->components[0];
  if (ranges[0].wraps) {
    first->as<ompl::base::SO2StateSpace::StateType>()->value = 2.0 * M_PI;
  } else {
    first->as<ompl::base::RealVectorStateSpace::StateType>()->values[0] = ranges[0].upper + 1.0;
  }
}

}  // namespace mpm::bridge::detail
