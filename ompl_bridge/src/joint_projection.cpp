#include "mpm/bridge/joint_projection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpm/bridge/state_space.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

// OMPL's magic::PROJECTION_DIMENSION_SPLITS: cells per projected dimension.
constexpr double kCellsPerDimension = 20.0;

unsigned int checkedDimension(const ob::StateSpace* space, unsigned int dimension) {
  if (space == nullptr) throw std::invalid_argument("JointProjection: no state space");
  requireJointSpace(*space);
  const unsigned int joints = space->as<ob::CompoundStateSpace>()->getSubspaceCount();
  if (dimension == 0) return std::min(2u, joints);
  if (dimension > joints) {
    throw std::invalid_argument("JointProjection: dimension " + std::to_string(dimension) +
                                " exceeds the " + std::to_string(joints) + " joints of '" +
                                space->getName() + "'");
  }
  return dimension;
}

}  // namespace

JointProjection::JointProjection(const ob::StateSpace* space, unsigned int dimension)
    : ob::ProjectionEvaluator(space), dimension_(checkedDimension(space, dimension)) {}

void JointProjection::project(const ob::State* state,
                              Eigen::Ref<Eigen::VectorXd> projection) const {
  for (unsigned int i = 0; i < dimension_; ++i) projection[i] = jointValue(*space_, state, i);
}

void JointProjection::defaultCellSizes() {
  const std::vector<JointRange> ranges = jointRanges(*space_);
  cellSizes_.resize(dimension_);
  for (unsigned int i = 0; i < dimension_; ++i) {
    const double extent = ranges[i].wraps ? 2.0 * M_PI : ranges[i].upper - ranges[i].lower;
    cellSizes_[i] = extent / kCellsPerDimension;
  }
}

}  // namespace mpm::bridge
