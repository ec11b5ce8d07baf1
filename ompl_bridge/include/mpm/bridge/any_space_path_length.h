#pragma once
// OMPL 1.5.2's BIT* and Informed RRT* sample the informed set of the problem's objective,
// and the path-length objective's direct sampler knows only RealVector, SE2 and SE3 spaces:
// on the arm's joint space (SO2 x bounded reals) they throw before planning. The same
// objective with rejection sampling, which works on any space, lets them run.

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <memory>

namespace mpm::bridge {

class AnySpacePathLength : public ompl::base::PathLengthOptimizationObjective {
 public:
  using PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& pdef, unsigned int max_calls) const override {
    return std::make_shared<ompl::base::RejectionInfSampler>(pdef, max_calls);
  }
};

}  // namespace mpm::bridge
