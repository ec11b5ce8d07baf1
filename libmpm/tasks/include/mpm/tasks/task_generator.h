#pragma once
// Random task sets, reproducible from a seed on any machine: the random numbers come from
// std::mt19937_64 (fully specified by the standard) through our own integer and real
// mappings (the standard's distributions differ between library implementations).

#include <cstdint>
#include <functional>
#include <string>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/tasks/task_set.h"

namespace mpm {

/// What the goals of generated tasks are: configurations (cfg), points in the plane the
/// end effector reaches (xy), or the site's position (xyz) or pose (pose) at random
/// collision-free configurations, drawn in the continuous joint space (so a continuous
/// path to the goal exists wherever the start's component reaches that configuration).
enum class GoalKind { kCfg, kXy, kXyz, kPose };

/// "cfg", "xy", "xyz" or "pose"; parseGoalKind throws std::invalid_argument for others.
const char* goalKindName(GoalKind kind);
GoalKind parseGoalKind(const std::string& name);

struct TaskGeneratorOptions {
  GoalKind kind = GoalKind::kCfg;
  int count = 100;
  std::uint64_t seed = 1;
  /// Keep only tasks that A* (w = 1) solves by exhausting the lattice: never decided by a
  /// time limit.
  bool solvable = false;
  /// If > 0: draw this many solvable tasks and keep the `count` whose optimal solution took
  /// A* the most expansions (deterministic, unlike time). Implies solvable.
  int hardest_of = 0;
  double tolerance = EndEffectorGoal::kDefaultTolerance;
  double orientation_tolerance = PoseGoal::kDefaultOrientationTolerance;  ///< pose goals
  /// Heuristic weight of the search that decides solvability. 1 (A*) also records each
  /// task's optimal cost and A* expansions; a larger weight decides the same question
  /// (a found path proves a task solvable, an exhausted component proves it is not) much
  /// faster on 4-link lattices, but records neither. hardest_of needs 1.
  double search_weight = 1.0;
  int checks_per_step = Lattice::kDefaultChecksPerStep;
  /// Called after every task drawn that is kept, with (kept, wanted): progress for the app.
  std::function<void(int, int)> progress;
};

/// Throws std::invalid_argument for counts < 1, hardest_of in (0, count), tolerances < 0.
std::vector<TaskRecord> generateTasks(const Lattice& lattice, ArmChecker& checker,
                                      const ArmReach& reach, const TaskGeneratorOptions& options);

}  // namespace mpm
