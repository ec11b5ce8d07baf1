#pragma once
// mpm's lattice search (A*, Weighted A*, Lazy A*) as an OMPL planner:
//
//   ss.setPlanner(std::make_shared<mpm::bridge::LatticePlanner>(si));
//
// beside RRTConnect or PRM on the same space, checker and problem. It plans over any joint
// space (a compound of SO2 and one-dimensional real subspaces, see state_space.h) with the
// lattice layer's planOnLattice, the very pipeline `mpm plan` runs: this class translates
// OMPL's start, goal and termination condition into a lattice task and the plan back into a
// PathGeometric, nothing more.
//
// Like for like with the other planners on the space:
// - Resolution: the lattice's units and checks per step are the space's motion validator's
//   (resolutionOf: a MujocoMotionValidator's, else 256 and 8), unless the parameters units
//   or checks_per_step are set (0, the default, means the space's).
// - Collisions: with a MujocoStateValidityChecker, the planner leases a checker of its pool
//   for the search (the checker every planner on the space asks, the same answers, no
//   state conversions); with any other validity checker, si->isValid.
//
// Goals (specs_.recognizedGoal is GOAL_ANY):
// - GoalState: the lattice configuration nearest to it (or, with goal_tolerance > 0, any
//   lattice configuration within that joint-space distance of it), then a straight motion
//   to the exact goal.
// - EndEffectorGoalRegion: the lattice layer's xy goal, with its point, tolerance and
//   admissible heuristic; SpatialGoalRegion likewise its position or pose goal.
// - any other goal: its isSatisfied() as the goal test and heuristic 0 (Dijkstra).
// An off-lattice start is snapped to the nearest lattice point and joined to it by a straight
// motion; both joins are checked with si->checkMotion, and an invalid one fails the solve
// with INVALID_START / INVALID_GOAL and a message (OMPL_ERROR and message()).
//
// A Weighted A* path (weight > 1) is shortcut on the lattice before it is returned
// (mpm/lattice/path_shortcut.h: cheaper staircases between two of its configurations, every
// move checked as the search checks its edges), unless the parameter shortcut is 0; the
// time it takes is part of solve(). At weight 1 the path is optimal and stays as it is.
//
// Anytime (parameter anytime, ARA*: mpm/search/anytime_search.h): a first path at
// initial_weight, then the weight lowered by weight_step per iteration down to 1, every
// cheaper path handed to ProblemDefinition::addSolutionPath and to the intermediate-solution
// callback as soon as it is found (specs_.canReportIntermediateSolutions), until the lattice
// optimum is proven, the termination condition fires, or the problem's optimization
// objective is satisfied by a published path (OptimizationObjective::isSatisfied of the
// path's cost under that objective). A stopped anytime search with a path is EXACT_SOLUTION
// all the same; provenOptimal() says whether its cost was proven optimal.
//
// Statuses: EXACT_SOLUTION; TIMEOUT when the termination condition (polled before every
// expansion), max_expansions or max_memory_mb stopped the search; INVALID_START and
// INVALID_GOAL; and, when the reachable lattice was exhausted without reaching the goal,
// ABORT on OMPL 1.5 (which has no INFEASIBLE; the run property "lattice_exhausted BOOLEAN"
// tells it apart in Benchmark logs, where ABORT reads "Unknown status") or INFEASIBLE on
// OMPL >= 1.6. Exhaustion proves no path exists on the lattice at this resolution, not in
// the continuous space, so specs_.provingSolutionNonExistence stays false.

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>

#include "mpm/lattice/cost_model.h"
#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/path_shortcut.h"
#include "mpm/search/search_result.h"

namespace mpm::bridge {

class LatticePlanner : public ompl::base::Planner {
 public:
  explicit LatticePlanner(const ompl::base::SpaceInformationPtr& si);
  ~LatticePlanner() override;

  /// Checks that the space is a joint space (throws std::invalid_argument otherwise).
  void setup() override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  using ompl::base::Planner::solve;  // solve(seconds) and solve(fn, interval) as well
  /// Frees the last search's tree, path and statistics.
  void clear() override;
  /// The last search's tree (every state reached, an edge from its parent; the start and the
  /// goal marked, with the joins to off-lattice start and goal states) and its statistics as
  /// properties: "checker VARCHAR" (the collision checker the search asked, and why the
  /// native one was refused if it was), "checks_per_step INTEGER" (what it planned at),
  /// "expansions INTEGER", "generated INTEGER",
  /// "edge_evaluations INTEGER", "collision_checks INTEGER" (the search's), "lattice_cost REAL" and
  /// "search_cost REAL" (when solved: the path's cost and the search's, before the shortcut),
  /// "proven_optimal BOOLEAN", "final_weight REAL" (the last weight searched at), "solutions
  /// INTEGER" (paths found: ARA*'s iterations, 1 or 0 otherwise),
  /// "shortcut_edge_checks INTEGER", "shortcut_collision_checks INTEGER" and "shortcut_time REAL"
  /// (seconds; when the path was shortcut), "lattice_exhausted BOOLEAN" and "search_status
  /// VARCHAR". The graph is the search tree from the start and the solution path from start to goal
  /// (which need not be in that tree: a shortcut path, or one found by the search from the goal).
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // Parameters, declared with declareParam so Benchmark logs them. Setters throw
  // std::invalid_argument on a bad value, which ParamSet::setParam reports as false.
  void setWeight(double weight);  ///< heuristic weight w >= 1; 1 = A*
  double getWeight() const { return weight_; }
  void setLazy(bool lazy);  ///< Lazy (Weighted) A*: edges checked when popped
  bool getLazy() const { return lazy_; }
  /// Lattice steps per turn: even, >= 4; 0 (default): the space's (resolutionOf).
  void setUnits(int units);
  /// The units the planner plans at: the parameter, or the space's.
  int getUnits() const;
  /// Configurations checked per unit move, >= 1; 0 (default): the space's (resolutionOf).
  void setChecksPerStep(int checks);
  int getChecksPerStep() const;
  void setCostModel(const std::string& name);  ///< "unit" or "smooth"
  std::string getCostModel() const { return cost_model_; }
  void setSmoothness(double c);  ///< c >= 0 of the smooth cost model
  double getSmoothness() const { return smoothness_; }
  /// Cfg goals: the prefix-distance heuristic (default) or, off, the plain L1 distance;
  /// the same optimal costs either way (docs/DESIGN.md).
  void setPrefixHeuristic(bool on) { prefix_heuristic_ = on; }
  /// Seconds from solve()'s call after which the search stops (TIMEOUT), besides the
  /// termination condition; 0 (default): only the condition. `mpm bench` sets it to its
  /// --time-limit, because OMPL's Benchmark checks its clock only every 0.1 s.
  void setTimeLimit(double seconds);
  double getTimeLimit() const { return time_limit_; }
  bool getPrefixHeuristic() const { return prefix_heuristic_; }
  /// Shortcut Weighted A* paths (default; no effect at weight 1, whose paths are optimal).
  void setShortcut(bool on) { shortcut_ = on; }
  bool getShortcut() const { return shortcut_; }
  /// GoalState goals: a lattice configuration within this joint-space distance (radians,
  /// si->distance) of the goal ends the search; 0: the nearest lattice configuration.
  void setGoalTolerance(double radians);
  double getGoalTolerance() const { return goal_tolerance_; }
  /// Cfg goals on arms of 4+ joints: start the search over with the prefix heuristic over
  /// three joints after this many expansions (PrefixEscalation; default 2^18); 0: never.
  void setEscalateAfter(std::uint64_t n) { escalate_after_ = n; }
  std::uint64_t getEscalateAfter() const { return escalate_after_; }
  /// Whether the search that starts over runs from both ends in turns (default) or forward
  /// only (mpm::PrefixEscalation::both_directions).
  void setBothWays(bool both) { both_ways_ = both; }
  bool getBothWays() const { return both_ways_; }
  void setMaxExpansions(std::uint64_t n);  ///< 0: unlimited
  std::uint64_t getMaxExpansions() const { return max_expansions_; }
  void setMaxMemoryMb(double mb);  ///< search memory limit in MiB; 0: unlimited
  double getMaxMemoryMb() const { return max_memory_mb_; }
  /// ARA* instead of one search (see above); `weight` is then unused.
  void setAnytime(bool on);
  bool getAnytime() const { return anytime_; }
  void setInitialWeight(double weight);  ///< ARA*'s first weight, >= 1
  double getInitialWeight() const { return initial_weight_; }
  void setWeightStep(double step);  ///< how much ARA*'s weight falls per iteration, > 0
  double getWeightStep() const { return weight_step_; }
  /// Whether getPlannerData exports the whole search tree (true) or the path only; the tree
  /// costs memory while searching and time when exported.
  void setExportTree(bool on) { export_tree_ = on; }
  bool getExportTree() const { return export_tree_; }

  /// The last solve's search outcome, statistics and (for every failure) message.
  SearchStatus searchStatus() const { return plan_.search.status; }
  const SearchStats& searchStats() const { return plan_.search.stats; }
  /// Whether the last solve started over with a wider prefix heuristic (its statistics
  /// then add up both runs).
  bool escalated() const { return plan_.escalated; }
  /// Whether the last solve's path was found by the search from the goal (it started over,
  /// and searched both ways: mpm::PrefixEscalation).
  bool foundBackward() const { return plan_.backward; }
  /// The last solve's shortcut, if the path was shortcut.
  const std::optional<PathShortcutStats>& shortcutStats() const { return plan_.shortcut; }
  const std::string& message() const { return plan_.message; }
  /// The collision checker of the last solve: "native", "mujoco" (with why the native one
  /// was refused, if it was asked for), or "space validity checker".
  const std::string& checkerName() const { return checker_name_; }
  /// Lattice cost of the last solution (in units of the cost model), infinity if none.
  double latticeCost() const { return best_cost_.load(); }
  /// Whether the last solve's cost is the lattice optimum, proven: weight 1, or an anytime
  /// search that ran until its bound reached 1.
  bool provenOptimal() const { return plan_.proven_optimal; }
  /// The last anytime solve's solutions, one per iteration, in order (paths as lattice keys).
  const std::vector<AnytimeSolution>& anytimeSolutions() const { return plan_.solutions; }
  /// The weight being searched at (while solve() runs) or searched at last.
  double currentWeight() const { return current_weight_.load(); }

 private:
  ompl::base::PlannerStatus fail(ompl::base::PlannerStatus status, SearchStatus search_status,
                                 const std::string& message);
  void freeTreeStates() const;
  /// specs_.optimizingPaths and canReportIntermediateSolutions, from weight and anytime.
  void updateSpecs();

  double weight_ = 1.0;
  bool lazy_ = false;
  int units_ = 0;
  int checks_per_step_ = 0;
  std::string cost_model_ = "unit";
  double smoothness_ = 1.0;
  bool prefix_heuristic_ = true;
  bool shortcut_ = true;
  double time_limit_ = 0.0;
  double goal_tolerance_ = 0.0;
  std::uint64_t max_expansions_ = 0;
  std::uint64_t escalate_after_ = PrefixEscalation{}.after;
  bool both_ways_ = PrefixEscalation{}.both_directions;
  double max_memory_mb_ = 0.0;
  bool export_tree_ = true;
  bool anytime_ = false;
  double initial_weight_ = AnytimeOptions::kDefaultInitialWeight;
  double weight_step_ = AnytimeOptions::kDefaultWeightStep;

  // The last solve.
  bool has_run_ = false;
  LatticePlan plan_;  ///< its path keys after the shortcut, its tree as recorded
  std::string checker_name_;
  std::unique_ptr<Lattice> lattice_;
  /// The exact start and goal states when they are off the lattice (joined by a motion; the
  /// goal only once solved).
  ompl::base::State* exact_start_ = nullptr;
  ompl::base::State* exact_goal_ = nullptr;

  // Progress, read by Benchmark's sampling thread while solve() runs.
  std::atomic<std::uint64_t> expansions_{0};
  std::atomic<std::uint64_t> edge_evaluations_{0};
  std::atomic<double> best_cost_{std::numeric_limits<double>::infinity()};
  std::atomic<double> current_weight_{1.0};

  // States the exported PlannerData points to, made on demand and kept until clear().
  mutable std::unordered_map<StateKey, ompl::base::State*> tree_states_;
};

}  // namespace mpm::bridge
