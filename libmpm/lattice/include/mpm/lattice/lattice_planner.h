#pragma once
// One call from a task to a plan: validates the task, builds the LatticeProblem, runs the
// best-first search (PrefixEscalation) or ARA* (LatticeAnytime), shortcuts a Weighted A* path
// and turns keys back into configurations. `mpm plan` calls it as it is; the OMPL planner
// (mpm::bridge:: LatticePlanner) calls it with LatticePlanHooks for what only it has (goals the
// lattice does not know, off-lattice start and goal states, progress counters, the search tree), so
// both run the same steps with the same messages.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_problem.h"
#include "mpm/lattice/path_shortcut.h"
#include "mpm/lattice/task.h"
#include "mpm/search/anytime_search.h"
#include "mpm/search/best_first_search.h"
#include "mpm/search/recording_problem.h"

namespace mpm {

/// When a cfg search starts over with a stronger prefix heuristic. The prefix distance over
/// three joints of a 4-link arm cuts the expansions of hard tasks several times, but its
/// breadth-first search costs up to a second before the first query is answered, which an
/// easy task, solved in milliseconds with two joints, should not pay. So a search runs with
/// problem.prefix_cells first; if it has not ended after `after` expansions, it starts over
/// with a prefix over as many joints as `cells` allows (if that is more). Both runs are
/// complete A* (or WA*) searches with admissible, consistent heuristics, so costs stay
/// optimal (within w); a count of expansions, not time, keeps the plans reproducible.
///
/// Where the problem allows it (LatticeProblem::isReversible), the second run also searches
/// from the goal back to the start, in turns with the forward search on the same thread.
/// Why: a hard task is usually hard one way only. Of the 100 `arm4_cfg` tasks, A* in 10 s
/// solved 91 forward, 92 backward and 94 either way (730bbea; PERFORMANCE.md): the search
/// from the end inside a cul-de-sac climbs out of it, the one from outside fills it. Both
/// searches bound the same optimal cost from below by the f value they have closed
/// (ResumableSearch::lastF), so the next turn goes to the one whose bound is higher (nearer
/// the end), the other getting at least one turn in `fair_share` so that a bound stuck on a
/// plateau cannot starve it (16: on `arm4_cfg` the higher bound was the better way so often
/// that 8 cost more than it saved, see PERFORMANCE.md). WA*'s f bounds nothing: with w > 1
/// the two take turns alike.
/// The first to end gives the answer: costs are the same either way at w = 1 (optimal),
/// within w of the optimum with w > 1; paths may differ.
struct PrefixEscalation {
  std::uint64_t after = std::uint64_t{1} << 18;  ///< 0: never start over
  std::size_t cells = std::size_t{1} << 25;      ///< 3 joints at 256 units (16.9 M cells)
  bool both_directions = true;                   ///< search back from the goal too
  std::uint64_t turn = std::uint64_t{1} << 16;   ///< expansions per turn
  unsigned fair_share = 16;                      ///< >= 1: see above
};

/// ARA* (mpm/search/anytime_search.h) in place of one search: a first path at
/// `initial_weight`, then better ones at weights `weight_step` lower, down to the optimum at
/// 1, each reported as found (LatticePlanHooks::on_solution). Under PrefixEscalation the
/// iterations get the first run's `after` expansions; a task they have not ended by then
/// goes on as A*'s second run (wider prefix heuristic, both ways), whose optimum is the last
/// solution, after a Weighted A* at `initial_weight` in the same way if the iterations had
/// no path yet. ARA*'s iterations share one open list and one state table, which a restart
/// with another heuristic would throw away, so a restarted ARA* would pay its weighted
/// iterations again before the proof that A* gives at once. No shortcut: the iterations improve the
/// path themselves, and a shortcut of one iteration's path could come out cheaper than the next
/// iteration's, so that the reported costs would no longer fall monotonically.
struct LatticeAnytime {
  bool enabled = false;
  double initial_weight = AnytimeOptions::kDefaultInitialWeight;
  double weight_step = AnytimeOptions::kDefaultWeightStep;
};

struct LatticePlannerOptions {
  LatticeProblemOptions problem;
  /// The search's weight (ignored by ARA*), lazy evaluation and limits.
  SearchOptions search;
  PrefixEscalation escalation;
  LatticeAnytime anytime;
  /// Shortcut the path of a Weighted A* search (search.weight > 1), which detours where the
  /// weighted heuristic drew the search on (path_shortcut.h). At w = 1 (A*, Lazy A*) the
  /// path is optimal already: nothing could be gained, so nothing is done.
  bool shortcut = true;
  /// The shortcut's limits; the search's stop callback stops it too.
  PathShortcutOptions shortcut_limits;
};

/// What a caller adds to planOnLattice's pipeline. Every hook is optional.
struct LatticePlanHooks {
  /// A goal test and its heuristic in place of the task's goal, for goals the lattice layer
  /// does not know (the task's goal is then a placeholder, and its configuration unused).
  /// The heuristic must be admissible and consistent for optimal (within w) costs. Such a
  /// search neither starts over nor searches from the goal.
  std::function<bool(StateKey)> is_goal;
  std::function<double(StateKey)> heuristic;
  /// The joins of off-lattice ends: whether the straight motion from the exact start to
  /// task.start is free, and from a cfg goal's configuration to the exact goal. Asked after
  /// that end was found free, before the search; false fails the plan (kInvalidStart,
  /// kInvalidGoal) with a message that says so.
  std::function<bool()> join_start;
  std::function<bool()> join_goal;
  /// Counters of every direction's expansions and edge evaluations while the search runs
  /// (another thread may read them).
  std::atomic<std::uint64_t>* expansions = nullptr;
  std::atomic<std::uint64_t>* edge_evaluations = nullptr;
  /// Record the tree of the search from the start into LatticePlan::tree (the last run's,
  /// when it started over).
  bool record_tree = false;
  /// ARA* (LatticeAnytime): called with every iteration's solution and its path, start
  /// first, as soon as the iteration ends (from the search's thread, the search waiting).
  std::function<void(const AnytimeSolution&, const std::vector<LatticeConfig>& path)> on_solution;

  bool watches() const { return is_goal || expansions || edge_evaluations || record_tree; }
};

struct LatticePlan {
  /// Status and statistics of the search; path keys and cost of the plan (after the
  /// shortcut, when there was one).
  SearchResult search;
  /// The path's cost before the shortcut (the search's), when solved.
  double search_cost = 0.0;
  /// The start's search state (its key: the configuration, and the cost model's move).
  StateKey start_key = 0;
  /// LatticePlanHooks::record_tree: the forward search's tree, (child, parent) for every
  /// valid edge checked (RecordingProblem). When the search from the goal answered, the
  /// path need not be in it.
  RecordingProblem::TreeEdges tree;
  std::vector<LatticeConfig> path;            ///< start first; empty unless solved
  std::string message;                        ///< why, for every status but kSolved
  std::optional<PathShortcutStats> shortcut;  ///< when the path was shortcut
  /// Whether the search started over with a wider prefix heuristic (PrefixEscalation); its
  /// statistics then add up both runs (and both directions).
  bool escalated = false;
  /// Whether the plan was found by the search from the goal (PrefixEscalation); its path is
  /// given start first all the same.
  bool backward = false;
  /// Whether the plan's cost is the lattice's optimum, proven: A* or Lazy A* (w = 1) solved,
  /// or ARA* whose last iteration proved its bound 1 (not one stopped before).
  bool proven_optimal = false;
  /// The weight searched at: the search's, or that of ARA*'s iteration last run.
  double weight = 1.0;
  /// ARA*: every iteration's solution, in order (paths as keys); the plan is the last.
  std::vector<AnytimeSolution> solutions;
};

/// What the planner needs to know of the arm's geometry besides collisions.
struct ArmReach {
  /// Upper bound on the distance between joint i's axis and the end effector.
  std::vector<double> from_joint;
  /// The first joint's anchor (for planar arms, where its axis meets the plane of the arm):
  /// the end effector is never farther from it than total().
  std::array<double, 3> base{0.0, 0.0, 0.0};
  double total() const { return from_joint.empty() ? 0.0 : from_joint.front(); }
};

/// Throws std::invalid_argument for misuse: a start or goal configuration with the wrong
/// joint count or off the lattice's ranges, bad options (shortcut limits included). A start
/// or goal in collision, a join in collision, or an xy, position or pose goal out of reach, is an
/// outcome (kInvalidStart / kInvalidGoal) with a message. `reach` may be empty (no joints) for cfg
/// goals and custom goals: then nothing is known of the arm's reach.
LatticePlan planOnLattice(const Lattice& lattice, ArmChecker& checker, const ArmReach& reach,
                          const LatticeTask& task, const LatticePlannerOptions& options,
                          const LatticePlanHooks& hooks = {});

/// One direction's search: the lattice problem, the SearchProblem searched (`problem` or a
/// wrapper of it: the OMPL planner records the tree and counts), and the start's key.
struct SearchDirection {
  LatticeProblem& problem;
  SearchProblem& searched;
  StateKey start;
};

/// Makes the search from the goal back to the start when it is first needed: a problem
/// whose goal is the forward start, on the same lattice, checker and options. The caller
/// owns what it makes, until searchWithEscalation returns.
using BackwardFactory = std::function<SearchDirection()>;

/// Which ways searchWithEscalation searched.
struct EscalationOutcome {
  bool escalated = false;  ///< started over with the wider prefix heuristic
  bool backward = false;   ///< the result is the backward search's (path given start first)
};

/// bestFirstSearch(forward.searched, forward.start, options) under `escalation`:
/// `on_restart` runs before the second run, `backward` (if given, and the problem is
/// reversible) makes the search from the goal. Limits (expansions, memory, deadline, stop)
/// hold for all runs together; the result's statistics add up all runs (peaks: the larger,
/// memory: the sum of what both directions held). The stop and the deadline also stop the
/// heuristics' own searches (LatticeProblem::setStop, lent to both directions' problems
/// until the call returns): a search they stop ends with kTimeout.
SearchResult searchWithEscalation(const SearchDirection& forward, const SearchOptions& options,
                                  const PrefixEscalation& escalation,
                                  EscalationOutcome* outcome = nullptr,
                                  const std::function<void()>& on_restart = {},
                                  const BackwardFactory& backward = {});

/// "0 0" -> "(0, 0)": how configurations appear in messages.
std::string formatConfig(const LatticeConfig& config);

}  // namespace mpm
