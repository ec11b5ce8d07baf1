#pragma once
// Scratch space borrowed for the length of a scope: one OMPL state, or one configuration's
// joint values, freed however the scope ends.

#include <array>
#include <cstddef>
#include <vector>

#include <ompl/base/SpaceInformation.h>

namespace mpm::bridge {

class ScratchState {
 public:
  explicit ScratchState(const ompl::base::SpaceInformation& si)
      : si_(si), state_(si.allocState()) {}
  ~ScratchState() { si_.freeState(state_); }
  ScratchState(const ScratchState&) = delete;
  ScratchState& operator=(const ScratchState&) = delete;
  ompl::base::State* get() { return state_; }

 private:
  const ompl::base::SpaceInformation& si_;
  ompl::base::State* state_;
};

/// Joint values of one configuration: on the stack for the arms of a validity checker's hot
/// path, which then allocates nothing; on the heap for longer chains.
class ScratchJoints {
 public:
  explicit ScratchJoints(std::size_t dof) {
    if (dof > kStackJoints) heap_.resize(dof);
  }
  double* data() { return heap_.empty() ? stack_.data() : heap_.data(); }

 private:
  static constexpr std::size_t kStackJoints = 32;
  std::array<double, kStackJoints> stack_;
  std::vector<double> heap_;
};

}  // namespace mpm::bridge
