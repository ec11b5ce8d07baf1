// mpm_interned_memory_benchmark [JOINTS [EXPANSIONS]]: the memory per stored state of an
// interned lattice search, for docs/PERFORMANCE.md. A* on a lattice of JOINTS (default 20)
// wrapping joints at 256 units, from the zero configuration to the first joint's far side,
// with walls on the first joint both ways: there is no path, and the search floods the
// other joints' lattice until EXPANSIONS (default 100000). Prints the problem's state table
// (rows and hash slots), the problem in all and the search's own bytes per state.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mpm/lattice/lattice_problem.h"
#include "mpm/search/best_first_search.h"

namespace {

/// Collides iff the first joint's |value| lies in [0.5, 1.0] rad.
class WallArm : public mpm::ArmChecker {
 public:
  explicit WallArm(std::size_t dof) : dof_(dof) {}
  std::size_t dof() const override { return dof_; }
  bool isColliding(const double* q) override {
    ++collision_checks_;
    return std::abs(q[0]) >= 0.5 && std::abs(q[0]) <= 1.0;
  }
  std::array<double, 3> endEffector(const double* /*q*/) override { return {0.0, 0.0, 0.0}; }

 private:
  std::size_t dof_;
};

}  // namespace

int main(int argc, char** argv) {
  const long joints = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 20;
  const unsigned long long expansions = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100000;
  if (argc > 3 || joints < 2 || joints > static_cast<long>(mpm::Lattice::kMaxJoints) ||
      expansions == 0) {
    std::fprintf(stderr, "usage: %s [JOINTS (2..32)] [EXPANSIONS (> 0)]\n", argv[0]);
    return 2;
  }
  const auto dof = static_cast<std::size_t>(joints);
  const mpm::Lattice lattice(256, std::vector<mpm::JointRange>(dof, {"", true, 0.0, 0.0}));
  WallArm arm(dof);
  mpm::LatticeConfig goal(dof, 0);
  goal[0] = 127;
  mpm::LatticeProblem problem(lattice, arm, mpm::ConfigurationGoal{goal}, {}, 0.1);
  mpm::SearchOptions options;
  options.max_expansions = expansions;
  const mpm::SearchResult r =
      mpm::bestFirstSearch(problem, problem.startKey(mpm::LatticeConfig(dof, 0)), options);
  const double states = static_cast<double>(problem.states().size());
  std::printf("%ld joints, %s: %s, %llu expansions, %.0f states, %.1f MB (stats.memory_bytes)\n",
              joints, problem.interned() ? "interned" : "packed", mpm::toString(r.status),
              static_cast<unsigned long long>(r.stats.expansions), states,
              static_cast<double>(r.stats.memory_bytes) / 1e6);
  std::printf("bytes a state: state table %.1f, problem %.1f, search %.1f, all %.1f\n",
              static_cast<double>(problem.states().bytes()) / states,
              static_cast<double>(problem.memoryBytes()) / states,
              static_cast<double>(r.stats.memory_bytes - problem.memoryBytes()) / states,
              static_cast<double>(r.stats.memory_bytes) / states);
  return 0;
}
