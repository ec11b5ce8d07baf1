#pragma once
// The default projection of the joint space: the values of its first joints. OMPL's
// projection-based planners (KPIECE1 and its bidirectional forms, SBL, pSBL, STRIDE) need
// one, and a CompoundStateSpace registers none of its own. The base joints move the whole
// arm, so their angles spread the states of a serial arm the most; two of them give the 2-D
// grid that OMPL's own defaults use for low-dimensional spaces.

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSpace.h>

namespace mpm::bridge {

class JointProjection : public ompl::base::ProjectionEvaluator {
 public:
  /// Projects states of `space` (a joint space: see requireJointSpace) onto its first
  /// `dimension` joints; 0 means min(2, joints). Throws std::invalid_argument if the space
  /// is not a joint space or has fewer joints than `dimension`.
  explicit JointProjection(const ompl::base::StateSpace* space, unsigned int dimension = 0);

  unsigned int getDimension() const override { return dimension_; }
  void project(const ompl::base::State* state,
               Eigen::Ref<Eigen::VectorXd> projection) const override;
  /// A twentieth of each joint's range (2 pi for wrapping joints), as OMPL's real-vector
  /// projections do.
  void defaultCellSizes() override;

 private:
  unsigned int dimension_;
};

}  // namespace mpm::bridge
