#pragma once
// One call from a task to a plan: validates the task, builds the LatticeProblem, runs the
// best-first search, shortcuts a Weighted A* path and turns keys back into configurations.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_problem.h"
#include "mpm/lattice/path_shortcut.h"
#include "mpm/lattice/task.h"
#include "mpm/search/best_first_search.h"

namespace mpm {

struct LatticePlannerOptions {
  LatticeProblemOptions problem;
  SearchOptions search;
  /// Shortcut the path of a Weighted A* search (search.weight > 1), which detours where the
  /// weighted heuristic drew the search on (path_shortcut.h). At w = 1 (A*, Lazy A*) the
  /// path is optimal already: nothing could be gained, so nothing is done.
  bool shortcut = true;
  /// The shortcut's limits; the search's stop callback stops it too.
  PathShortcutOptions shortcut_limits;
};

struct LatticePlan {
  /// Status and statistics of the search; path keys and cost of the plan (after the
  /// shortcut, when there was one).
  SearchResult search;
  std::vector<LatticeConfig> path;            ///< start first; empty unless solved
  std::string message;                        ///< why, for every status but kSolved
  std::optional<PathShortcutStats> shortcut;  ///< when the path was shortcut
};

/// What the planner needs to know of the arm's geometry besides collisions.
struct ArmReach {
  /// Upper bound on the distance between joint i's axis and the end effector.
  std::vector<double> from_joint;
  /// Where the first joint's axis meets the plane of the arm.
  std::array<double, 2> base{0.0, 0.0};
  double total() const { return from_joint.empty() ? 0.0 : from_joint.front(); }
};

/// Throws std::invalid_argument for misuse: a start or goal configuration with the wrong
/// joint count or off the lattice's ranges, bad options (shortcut limits included). A start or goal
/// in collision, or an xy goal out of reach, is an outcome (kInvalidStart / kInvalidGoal) with a
/// message.
LatticePlan planOnLattice(const Lattice& lattice, ArmChecker& checker, const ArmReach& reach,
                          const LatticeTask& task, const LatticePlannerOptions& options);

/// "0 0" -> "(0, 0)": how configurations appear in messages.
std::string formatConfig(const LatticeConfig& config);

}  // namespace mpm
