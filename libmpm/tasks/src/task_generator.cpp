#include "mpm/tasks/task_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "portable_random.h"

namespace mpm {
namespace {

/// Expansions of the search from the goal that tells a goal in a small pocket.
constexpr std::uint64_t kPocketExpansions = 200000;

/// Draws without a free configuration after which the arm is taken to collide everywhere.
constexpr int kMaxDraws = 1000000;

/// Unsolvable draws in a row after which no task is taken to be solvable (a goal tolerance
/// too small for any lattice configuration to meet, a start walled in everywhere). Healthy
/// scenes reject a few tasks in ten, so this never ends a run that would have finished.
constexpr int kMaxUnsolvableInARow = 1000;

[[noreturn]] void throwNoSolvableTask(GoalKind kind, double tolerance) {
  std::string why = "the scene may leave every start walled in";
  if (kind != GoalKind::kCfg) {
    why = "is the goal tolerance (" + std::to_string(tolerance) +
          " m) too small for any lattice configuration to reach?";
  }
  throw std::runtime_error(std::to_string(kMaxUnsolvableInARow) +
                           " random tasks in a row were unsolvable: " + why);
}

LatticeConfig randomFreeConfig(std::mt19937_64& rng, const Lattice& lattice,
                               LatticeProblem& problem) {
  LatticeConfig c(lattice.dof());
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      c[i] = detail::uniformInt(rng, lattice.minIndex(i), lattice.maxIndex(i));
    }
    if (problem.isFree(c)) return c;
  }
  throw std::runtime_error("no collision-free configuration in " + std::to_string(kMaxDraws) +
                           " random draws: the arm seems to be in contact everywhere (a link "
                           "touching the floor or a fixed geom, say)");
}

// A collision-free configuration drawn uniformly in the joints' continuous ranges.
std::vector<double> randomFreeRadians(std::mt19937_64& rng, const Lattice& lattice,
                                      ArmChecker& checker) {
  std::vector<double> q(lattice.dof());
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      const JointRange& j = lattice.joint(i);
      q[i] = j.wraps ? detail::uniformReal(rng, -M_PI, M_PI)
                     : detail::uniformReal(rng, j.lower, j.upper);
    }
    if (!checker.isColliding(q.data())) return q;
  }
  throw std::runtime_error("no collision-free configuration in " + std::to_string(kMaxDraws) +
                           " random draws: the arm seems to be in contact everywhere");
}

}  // namespace

const char* goalKindName(GoalKind kind) {
  switch (kind) {
    case GoalKind::kCfg:
      return "cfg";
    case GoalKind::kXy:
      return "xy";
    case GoalKind::kXyz:
      return "xyz";
    case GoalKind::kPose:
      return "pose";
  }
  return "?";
}

GoalKind parseGoalKind(const std::string& name) {
  for (GoalKind k : {GoalKind::kCfg, GoalKind::kXy, GoalKind::kXyz, GoalKind::kPose}) {
    if (name == goalKindName(k)) return k;
  }
  throw std::invalid_argument("expected cfg, xy, xyz or pose, got '" + name + "'");
}

std::vector<TaskRecord> generateTasks(const Lattice& lattice, ArmChecker& checker,
                                      const ArmReach& reach, const TaskGeneratorOptions& options) {
  if (options.count < 1) {
    throw std::invalid_argument("the task count must be >= 1, got " +
                                std::to_string(options.count));
  }
  if (options.hardest_of != 0 && options.hardest_of < options.count) {
    throw std::invalid_argument("hardest-of " + std::to_string(options.hardest_of) +
                                " must be >= the count " + std::to_string(options.count));
  }
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance)) {
    throw std::invalid_argument("the goal tolerance must be a finite number >= 0");
  }
  if (!(options.orientation_tolerance >= 0.0) || !std::isfinite(options.orientation_tolerance)) {
    throw std::invalid_argument("the orientation tolerance must be a finite number >= 0");
  }
  if (!(options.search_weight >= 1.0) || !std::isfinite(options.search_weight)) {
    throw std::invalid_argument("the search weight must be a finite number >= 1");
  }
  if (options.hardest_of > 0 && options.search_weight != 1.0) {
    throw std::invalid_argument("hardest-of ranks tasks by A* expansions: it needs weight 1");
  }
  const bool solvable = options.solvable || options.hardest_of > 0;
  const int wanted = options.hardest_of > 0 ? options.hardest_of : options.count;

  std::mt19937_64 rng(options.seed);
  LatticePlannerOptions planner;
  planner.problem.checks_per_step = options.checks_per_step;
  planner.search.weight = options.search_weight;
  // The L1 heuristic, as when the committed sets were made: "hardest" ranks tasks by its A*
  // expansions, the pocket check's budget is in its expansions, and the same options must
  // keep giving the same bytes.
  planner.problem.prefix_heuristic = false;
  // Only whether a path exists matters here, not how short a WA* path is.
  planner.shortcut = false;
  // A configuration-validity oracle that shares nothing with the searches below. Its goal
  // is never searched for, but must be on the lattice: zero, or the nearest value to it of
  // a joint whose range leaves zero out (the Panda's elbow).
  LatticeConfig anywhere(lattice.dof());
  for (std::size_t i = 0; i < anywhere.size(); ++i) {
    anywhere[i] = std::clamp(0, lattice.minIndex(i), lattice.maxIndex(i));
  }
  LatticeProblem oracle(lattice, checker, ConfigurationGoal{anywhere}, planner.problem, 1.0);
  const double radius = reach.total();

  std::vector<TaskRecord> tasks;
  int unsolvable_in_a_row = 0;
  while (static_cast<int>(tasks.size()) < wanted) {
    if (unsolvable_in_a_row == kMaxUnsolvableInARow) {
      throwNoSolvableTask(options.kind, options.tolerance);
    }
    ++unsolvable_in_a_row;  // until this draw is kept
    TaskRecord r;
    r.task.start = randomFreeConfig(rng, lattice, oracle);
    if (options.kind == GoalKind::kXy) {
      // Uniform in the disc the end effector can reach, by rejection from its square.
      double x, y;
      do {
        x = detail::uniformReal(rng, -radius, radius);
        y = detail::uniformReal(rng, -radius, radius);
      } while (std::hypot(x, y) > radius);
      r.task.goal = EndEffectorGoal{reach.base[0] + x, reach.base[1] + y, options.tolerance};
    } else if (options.kind == GoalKind::kCfg) {
      r.task.goal = ConfigurationGoal{randomFreeConfig(rng, lattice, oracle)};
    } else {
      // Where the site is at a free configuration: reachable, unlike a point drawn in the
      // ball of the arm's reach, most of which a spatial arm's links cannot put it at.
      const std::vector<double> q = randomFreeRadians(rng, lattice, checker);
      if (options.kind == GoalKind::kXyz) {
        const auto p = checker.endEffector(q.data());
        r.task.goal = PositionGoal{p[0], p[1], p[2], options.tolerance};
      } else {
        const EndEffectorPose pose = checker.endEffectorPose(q.data());
        const auto& p = pose.position;
        r.task.goal = PoseGoal{
            p[0], p[1], p[2], options.tolerance, pose.orientation, options.orientation_tolerance};
      }
    }
    if (solvable && options.kind == GoalKind::kCfg) {
      // Moves are undirected (an edge checks the same configurations both ways), so a
      // search from the goal that runs out of states proves the task unsolvable. Doing that
      // first, with a small budget, spares the forward search from exhausting the start's
      // whole component (billions of states for 4 links) when the goal sits in a pocket.
      LatticePlannerOptions reverse = planner;
      reverse.search.max_expansions = kPocketExpansions;
      const LatticeTask back{std::get<ConfigurationGoal>(r.task.goal).config,
                             ConfigurationGoal{r.task.start}};
      if (planOnLattice(lattice, checker, reach, back, reverse).search.status ==
          SearchStatus::kNoPath) {
        continue;
      }
    }
    if (solvable) {
      const LatticePlan plan = planOnLattice(lattice, checker, reach, r.task, planner);
      if (plan.search.status != SearchStatus::kSolved) continue;
      if (options.search_weight == 1.0) {
        r.optimal_cost = plan.search.cost;
        r.astar_expansions = plan.search.stats.expansions;
      }
    }
    unsolvable_in_a_row = 0;
    r.id = static_cast<int>(tasks.size());
    tasks.push_back(std::move(r));
    if (options.progress) options.progress(static_cast<int>(tasks.size()), wanted);
  }
  if (options.hardest_of > 0) {
    // Most expansions first; ties by draw order so the selection is deterministic.
    std::stable_sort(tasks.begin(), tasks.end(), [](const TaskRecord& a, const TaskRecord& b) {
      return *a.astar_expansions > *b.astar_expansions;
    });
    tasks.resize(options.count);
    for (std::size_t i = 0; i < tasks.size(); ++i) tasks[i].id = static_cast<int>(i);
  }
  return tasks;
}

}  // namespace mpm
