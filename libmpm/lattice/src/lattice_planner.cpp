#include "mpm/lattice/lattice_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "mpm/lattice/spatial_goal.h"

namespace mpm {
namespace {

void requireOnLattice(const Lattice& lattice, const LatticeConfig& config, const char* what) {
  if (config.size() != lattice.dof()) {
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(config.size()) +
                                " joint values, the arm has " + std::to_string(lattice.dof()));
  }
  for (std::size_t i = 0; i < config.size(); ++i) {
    if (config[i] < lattice.minIndex(i) || config[i] > lattice.maxIndex(i)) {
      std::ostringstream msg;
      msg << what << " " << formatConfig(config) << ": joint " << i;
      if (!lattice.joint(i).name.empty()) msg << " '" << lattice.joint(i).name << "'";
      msg << " value " << config[i] << " is outside [" << lattice.minIndex(i) << ", "
          << lattice.maxIndex(i) << "]";
      throw std::invalid_argument(msg.str());
    }
  }
}

void addRun(SearchStats& total, const SearchStats& run) {
  total.expansions += run.expansions;
  total.generated += run.generated;
  total.edge_evaluations += run.edge_evaluations;
  total.max_open = std::max(total.max_open, run.max_open);
  total.max_closed = std::max(total.max_closed, run.max_closed);
  total.memory_bytes = std::max(total.memory_bytes, run.memory_bytes);
  total.time_total_ms += run.time_total_ms;
  total.time_edge_checks_ms += run.time_edge_checks_ms;
}

/// Lends a problem's heuristic the search's limits (LatticeProblem::setStop) while it lives.
class HeuristicStop {
 public:
  HeuristicStop(LatticeProblem& problem, std::function<bool()> stop)
      : problem_(problem), before_(problem.stop()) {
    problem_.setStop(std::move(stop));
  }
  ~HeuristicStop() { problem_.setStop(std::move(before_)); }
  HeuristicStop(const HeuristicStop&) = delete;
  HeuristicStop& operator=(const HeuristicStop&) = delete;

 private:
  LatticeProblem& problem_;
  std::function<bool()> before_;
};

/// The second run of searchWithEscalation with a search from the goal beside the forward
/// one, in turns (PrefixEscalation).
SearchResult searchBothWays(const SearchDirection& forward, const SearchDirection& backward,
                            const SearchOptions& options, const PrefixEscalation& escalation,
                            std::uint64_t budget, EscalationOutcome* outcome) {
  struct Way {
    ResumableSearch search;
    SearchResult last;
    bool started = false;
  };
  Way ways[2] = {{ResumableSearch(forward.searched, forward.start, options), {}, false},
                 {ResumableSearch(backward.searched, backward.start, options), {}, false}};
  while (true) {
    // The way whose bound is higher, unless the other has had fewer than 1 / fair_share of
    // the turns (expansions) so far; ties (and the very first turns) alternate, forward first.
    // WA*'s f (g + w h) bounds nothing: it alternates throughout (on arm4_cfg at w = 5 the
    // f rule gave 9 s to a task that forward alone solves in 2.7 s).
    const std::uint64_t e0 = ways[0].last.stats.expansions, e1 = ways[1].last.stats.expansions;
    int next;
    if (!ways[0].started) {
      next = 0;
    } else if (!ways[1].started) {
      next = 1;
    } else if (options.weight > 1.0) {
      next = e1 < e0 ? 1 : 0;
    } else if (e0 > escalation.fair_share * e1) {
      next = 1;
    } else if (e1 > escalation.fair_share * e0) {
      next = 0;
    } else {
      const double f0 = ways[0].search.lastF(), f1 = ways[1].search.lastF();
      next = f0 != f1 ? (f1 > f0 ? 1 : 0) : (e1 < e0 ? 1 : 0);
    }
    Way& way = ways[next];
    way.started = true;
    const std::uint64_t spent = e0 + e1;  // both ways' expansions so far
    const std::uint64_t turn = std::min(escalation.turn, budget - spent);
    // The memory limit holds for both ways together: this turn may use what the other
    // does not hold. No limit stays none: a limited search sizes its containers at every
    // expansion.
    constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t other = ways[1 - next].search.bytes();
    const std::uint64_t memory = options.max_memory_bytes == kNoLimit ? kNoLimit
                                 : options.max_memory_bytes > other
                                     ? options.max_memory_bytes - other
                                     : 0;
    const std::uint64_t before = way.last.stats.expansions;
    way.last = way.search.run(before + turn, memory);
    const bool turn_over = way.last.status == SearchStatus::kExpansionLimit;
    if (turn_over && spent + (way.last.stats.expansions - before) < budget) continue;

    SearchResult result = way.last;
    const SearchStats own = result.stats;
    result.stats = ways[1 - next].last.stats;
    addRun(result.stats, own);
    result.stats.memory_bytes = own.memory_bytes + ways[1 - next].last.stats.memory_bytes;
    if (next == 1) {
      // Unit moves and their checks are the same both ways (isReversible): the backward
      // path read from its end is a forward path of the same cost.
      std::reverse(result.path.begin(), result.path.end());
      if (outcome) outcome->backward = result.status == SearchStatus::kSolved;
    }
    return result;
  }
}

/// Whether searchWithEscalation would start over with a wider prefix heuristic (and so
/// runs its first search to `escalation.after` expansions only).
bool canWiden(LatticeProblem& problem, const SearchOptions& options,
              const PrefixEscalation& escalation) {
  const std::size_t joints = problem.prefixDistance() ? problem.prefixDistance()->joints() : 0;
  return escalation.after > 0 && escalation.after < options.max_expansions &&
         problem.prefixDistance() &&
         PrefixDistance::jointsFor(problem.lattice(), escalation.cells) > joints;
}

bool searchesBothWays(LatticeProblem& problem, const PrefixEscalation& escalation,
                      const BackwardFactory& backward) {
  const bool both = escalation.both_directions && backward && problem.isReversible();
  if (both && (escalation.turn == 0 || escalation.fair_share == 0)) {
    throw std::invalid_argument("PrefixEscalation: turn and fair_share must be >= 1, got " +
                                std::to_string(escalation.turn) + " and " +
                                std::to_string(escalation.fair_share));
  }
  return both;
}

/// The run after the restart: the forward problem's prefix heuristic widened already, and
/// the search from the goal, if `backward` is given, made and widened here (and lent the
/// stop while this lives). Searches run one after another (ARA* asks for two) share them.
class WidenedSearch {
 public:
  WidenedSearch(const SearchDirection& forward, const PrefixEscalation& escalation,
                const std::function<bool()>& stop, const BackwardFactory& backward)
      : forward_(forward), escalation_(escalation) {
    if (!backward) return;
    back_.emplace(backward());
    back_stop_.emplace(back_->problem, stop);
    back_->problem.widenPrefixHeuristic(escalation.cells);
    // Its distance to the start covers the cells the distance to the goal has checked.
    forward.problem.sharePrefixChecks(back_->problem);
  }

  SearchResult run(const SearchOptions& options, std::uint64_t budget, EscalationOutcome* outcome) {
    if (back_) return searchBothWays(forward_, *back_, options, escalation_, budget, outcome);
    SearchOptions second = options;
    second.max_expansions = budget;
    return bestFirstSearch(forward_.searched, forward_.start, second);
  }

 private:
  const SearchDirection& forward_;
  const PrefixEscalation& escalation_;
  std::optional<SearchDirection> back_;
  std::optional<HeuristicStop> back_stop_;  // released before back_'s problem
};

/// ARA* under the escalation: the iterations run with the problem's prefix heuristic for
/// `escalation.after` expansions, as A*'s first run does. A task they have not ended by then
/// is hard, and goes on as A*'s second run (the wider prefix heuristic, both ways), whose
/// optimum, proven, is the last solution: ARA* started over at a weight would have to pay
/// its weighted iterations again before the proof. If the iterations had not found a path
/// yet, a Weighted A* at the initial weight with the wider heuristic, both ways, finds one
/// first, to keep while the proof runs.
AnytimeResult anytimeWithEscalation(const SearchDirection& forward, const AnytimeOptions& anytime,
                                    const PrefixEscalation& escalation,
                                    const AnytimeCallback& on_solution,
                                    const std::function<void()>& on_restart,
                                    const BackwardFactory& backward, EscalationOutcome* outcome) {
  const auto begin = std::chrono::steady_clock::now();
  LatticeProblem& problem = forward.problem;
  // As searchWithEscalation: the limits reach the heuristic's own searches too.
  const std::function<bool()> stop = stopOrDeadline(anytime.search, 1);
  const HeuristicStop forward_stop(problem, stop);
  const bool widen = canWiden(problem, anytime.search, escalation);
  const bool both = widen && searchesBothWays(problem, escalation, backward);
  AnytimeOptions first = anytime;
  if (widen) first.search.max_expansions = escalation.after;
  AnytimeResult result = anytimeSearch(forward.searched, forward.start, first, on_solution);
  if (!widen || result.ended != SearchStatus::kExpansionLimit) return result;
  if (stop()) {
    result.ended = SearchStatus::kTimeout;
    if (result.solutions.empty()) result.search.status = SearchStatus::kTimeout;
    return result;
  }
  if (!problem.widenPrefixHeuristic(escalation.cells)) return result;
  if (outcome) outcome->escalated = true;
  if (on_restart) on_restart();
  WidenedSearch widened(forward, escalation, stop, both ? backward : BackwardFactory{});

  std::uint64_t memory = result.search.stats.memory_bytes;
  bool answer_backward = false;
  auto run = [&](double weight) {
    SearchOptions options = anytime.search;
    options.weight = weight;
    EscalationOutcome way;
    const SearchResult searched =
        widened.run(options, anytime.search.max_expansions - result.search.stats.expansions, &way);
    memory = std::max(memory, searched.stats.memory_bytes);
    addRun(result.search.stats, searched.stats);
    result.search.stats.memory_bytes = memory;
    result.weight = weight;
    if (searched.status == SearchStatus::kSolved) {
      AnytimeSolution solution;
      solution.weight = weight;
      solution.bound = weight;
      solution.path = searched.path;
      solution.cost = searched.cost;
      // No dearer than the last: the optimum may equal it but for rounding, and a weighted
      // path need not undercut the iterations' (none here, but the rule is the same).
      if (!result.solutions.empty() && result.solutions.back().cost <= searched.cost) {
        solution.path = result.solutions.back().path;
        solution.cost = result.solutions.back().cost;
      } else {
        answer_backward = way.backward;
      }
      solution.proven_optimal = weight == 1.0;
      if (solution.proven_optimal) solution.bound = 1.0;
      solution.expansions = result.search.stats.expansions;
      solution.time_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
              .count();
      result.solutions.push_back(solution);
      if (on_solution) on_solution(result.solutions.back());
      result.proven_optimal = solution.proven_optimal;
      result.search.path = solution.path;
      result.search.cost = solution.cost;
    }
    return searched.status;
  };
  SearchStatus status = SearchStatus::kSolved;
  if (result.solutions.empty() && anytime.initial_weight > 1.0) {
    status = run(anytime.initial_weight);
    if (status == SearchStatus::kSolved && stop()) status = SearchStatus::kTimeout;
  }
  if (status == SearchStatus::kSolved) status = run(1.0);
  result.ended = status;
  result.search.status = result.solutions.empty() ? status : SearchStatus::kSolved;
  if (outcome) outcome->backward = answer_backward;
  return result;
}

}  // namespace

SearchResult searchWithEscalation(const SearchDirection& forward, const SearchOptions& options,
                                  const PrefixEscalation& escalation, EscalationOutcome* outcome,
                                  const std::function<void()>& on_restart,
                                  const BackwardFactory& backward) {
  if (outcome) *outcome = EscalationOutcome{};
  LatticeProblem& problem = forward.problem;
  // Every stage under the limits, not only the expansions: the heuristic's tables poll
  // them too (the prefix distance's first query, after the restart below, searched for
  // up to 0.4 s past a 0.3-s limit). They poll every few hundred cells, so the deadline
  // is read at every poll.
  const std::function<bool()> stop = stopOrDeadline(options, 1);
  const HeuristicStop forward_stop(problem, stop);
  if (!canWiden(problem, options, escalation)) {
    return bestFirstSearch(forward.searched, forward.start, options);
  }
  const bool both = searchesBothWays(problem, escalation, backward);

  SearchOptions first = options;
  first.max_expansions = escalation.after;
  SearchResult result = bestFirstSearch(forward.searched, forward.start, first);
  if (result.status != SearchStatus::kExpansionLimit) return result;
  // The first run's own limit, not the caller's: if the caller's time is up as well, the
  // answer is the time limit, before the wider tables and the search from the goal are set
  // up for nothing.
  if (stop()) {
    result.status = SearchStatus::kTimeout;
    return result;
  }
  if (!problem.widenPrefixHeuristic(escalation.cells)) return result;
  if (outcome) outcome->escalated = true;
  if (on_restart) on_restart();
  const std::uint64_t budget = options.max_expansions - result.stats.expansions;
  const SearchStats before = result.stats;
  WidenedSearch widened(forward, escalation, stop, both ? backward : BackwardFactory{});
  result = widened.run(options, budget, outcome);
  addRun(result.stats, before);
  return result;
}

std::string formatConfig(const LatticeConfig& config) {
  std::ostringstream out;
  out << "(";
  for (std::size_t i = 0; i < config.size(); ++i) out << (i ? ", " : "") << config[i];
  out << ")";
  return out.str();
}

LatticePlan planOnLattice(const Lattice& lattice, ArmChecker& checker, const ArmReach& reach,
                          const LatticeTask& task, const LatticePlannerOptions& options,
                          const LatticePlanHooks& hooks) {
  const bool custom_goal = static_cast<bool>(hooks.is_goal);
  if (custom_goal != static_cast<bool>(hooks.heuristic)) {
    throw std::invalid_argument("planOnLattice: a custom goal needs both a test and a heuristic");
  }
  requireOnLattice(lattice, task.start, "start");
  const auto* cfg = custom_goal ? nullptr : std::get_if<ConfigurationGoal>(&task.goal);
  if (cfg) requireOnLattice(lattice, cfg->config, "goal");
  requireValid(options.shortcut_limits);
  const double step = maxEndEffectorStep(reach.from_joint, lattice.delta());
  LatticeProblem problem(lattice, checker, task.goal, options.problem, step);
  const std::uint64_t checks_before = checker.collisionChecks();

  LatticePlan plan;
  plan.start_key = problem.startKey(task.start);
  auto invalid = [&](SearchStatus status, std::string message) {
    plan.search.status = status;
    plan.search.stats.collision_checks = checker.collisionChecks() - checks_before;
    plan.message = std::move(message);
    return plan;
  };
  if (!problem.isFree(task.start)) {
    return invalid(SearchStatus::kInvalidStart,
                   "start " + formatConfig(task.start) + " is in collision");
  }
  if (hooks.join_start && !hooks.join_start()) {
    return invalid(SearchStatus::kInvalidStart,
                   "the straight motion from the start state to its nearest lattice "
                   "configuration " +
                       formatConfig(task.start) + " is in collision");
  }
  if (cfg) {
    if (!problem.isFree(cfg->config)) {
      return invalid(SearchStatus::kInvalidGoal,
                     "goal " + formatConfig(cfg->config) + " is in collision");
    }
    if (hooks.join_goal && !hooks.join_goal()) {
      return invalid(SearchStatus::kInvalidGoal,
                     "the straight motion from the goal's nearest lattice configuration " +
                         formatConfig(cfg->config) + " to the goal state is in collision");
    }
  } else if (const auto* xy = custom_goal ? nullptr : std::get_if<EndEffectorGoal>(&task.goal)) {
    // The end effector never gets farther from the base than the arm's total reach.
    const double d = std::hypot(xy->x - reach.base[0], xy->y - reach.base[1]);
    if (reach.total() > 0.0 && d > reach.total() + xy->tolerance) {
      std::ostringstream msg;
      msg << "goal point (" << xy->x << ", " << xy->y << ") is " << d << " from the base at ("
          << reach.base[0] << ", " << reach.base[1] << "), beyond the arm's reach " << reach.total()
          << " plus tolerance " << xy->tolerance;
      return invalid(SearchStatus::kInvalidGoal, msg.str());
    }
  } else if (const auto point = custom_goal ? std::nullopt : spatialGoalPoint(problem.goal())) {
    // Position and pose goals: the site is never farther from the first joint's anchor.
    const double tolerance = problem.goalTolerance();
    const double d = pointDistance(reach.base, (*point)[0], (*point)[1], (*point)[2]);
    if (reach.total() > 0.0 && d > reach.total() + tolerance) {
      std::ostringstream msg;
      msg << "goal point (" << (*point)[0] << ", " << (*point)[1] << ", " << (*point)[2] << ") is "
          << d << " from the first joint at (" << reach.base[0] << ", " << reach.base[1] << ", "
          << reach.base[2] << "), beyond the arm's reach " << reach.total() << " plus tolerance "
          << tolerance;
      return invalid(SearchStatus::kInvalidGoal, msg.str());
    }
  }

  // What the hooks watch or replace, in a wrapper of each direction's problem; without
  // hooks the search asks the lattice problem itself (one virtual call less per query).
  std::atomic<std::uint64_t> no_expansions{0}, no_edge_evaluations{0};
  auto& expansions = hooks.expansions ? *hooks.expansions : no_expansions;
  auto& edge_evaluations = hooks.edge_evaluations ? *hooks.edge_evaluations : no_edge_evaluations;
  std::optional<RecordingProblem> recorder;
  SearchProblem* searched = &problem;
  if (hooks.watches()) {
    recorder.emplace(problem, hooks.record_tree, expansions, edge_evaluations);
    if (custom_goal) recorder->setGoal(hooks.is_goal, hooks.heuristic);
    searched = &*recorder;
  }

  // The search from the goal, if the escalation asks for it: the same problem, start and
  // goal swapped (only cfg goals are reversible). Its tree is not recorded.
  std::optional<LatticeProblem> backward_problem;
  std::optional<RecordingProblem> backward_recorder;
  BackwardFactory backward;
  if (cfg) {
    backward = [&, goal = cfg->config] {
      backward_problem.emplace(lattice, checker, ConfigurationGoal{task.start}, options.problem,
                               step);
      SearchProblem* back = &*backward_problem;
      if (hooks.watches()) {
        back = &backward_recorder.emplace(*backward_problem, false, expansions, edge_evaluations);
      }
      return SearchDirection{*backward_problem, *back, backward_problem->startKey(goal)};
    };
  }
  PrefixEscalation escalation = options.escalation;
  if (custom_goal) escalation.after = 0;  // a custom goal brings its own heuristic
  EscalationOutcome outcome;
  auto on_restart = [&recorder] {
    if (recorder) recorder->clearTree();
  };
  if (options.anytime.enabled) {
    AnytimeOptions anytime;
    anytime.initial_weight = options.anytime.initial_weight;
    anytime.weight_step = options.anytime.weight_step;
    anytime.search = options.search;
    AnytimeCallback on_solution;
    if (hooks.on_solution) {
      on_solution = [&](const AnytimeSolution& solution) {
        std::vector<LatticeConfig> path;
        for (StateKey key : solution.path) path.push_back(lattice.decode(key));
        hooks.on_solution(solution, path);
      };
    }
    AnytimeResult result =
        anytimeWithEscalation({problem, *searched, plan.start_key}, anytime, escalation,
                              on_solution, on_restart, backward, &outcome);
    plan.search = std::move(result.search);
    plan.solutions = std::move(result.solutions);
    plan.proven_optimal = result.proven_optimal;
    plan.weight = result.weight;
  } else {
    plan.search = searchWithEscalation({problem, *searched, plan.start_key}, options.search,
                                       escalation, &outcome, on_restart, backward);
    plan.weight = options.search.weight;
    plan.proven_optimal =
        plan.search.status == SearchStatus::kSolved && options.search.weight == 1.0;
  }
  plan.escalated = outcome.escalated;
  plan.backward = outcome.backward;
  plan.search.stats.collision_checks = checker.collisionChecks() - checks_before;
  if (recorder) plan.tree = recorder->takeTreeEdges();
  plan.search_cost = plan.search.cost;
  if (options.shortcut && !options.anytime.enabled && options.search.weight > 1.0 &&
      plan.search.status == SearchStatus::kSolved) {
    PathShortcutOptions limits = options.shortcut_limits;
    limits.stop = stopOrDeadline(options.search);
    plan.shortcut = shortcutPath(problem, plan.search.path, limits);
    plan.search.cost = plan.shortcut->cost_after;
  }
  for (StateKey key : plan.search.path) plan.path.push_back(lattice.decode(key));
  switch (plan.search.status) {
    case SearchStatus::kSolved:
      break;
    case SearchStatus::kNoPath:
      plan.message =
          "no path: every lattice configuration reachable from the start from which the "
          "goal could still be reached was explored at this resolution (" +
          std::to_string(lattice.units()) + " units per turn)";
      break;
    case SearchStatus::kTimeout:
      plan.message = "stopped by the time limit";
      break;
    case SearchStatus::kExpansionLimit:
      plan.message = "stopped by the expansion limit";
      break;
    case SearchStatus::kMemoryLimit:
      plan.message = "stopped by the memory limit";
      break;
    default:
      break;
  }
  return plan;
}

}  // namespace mpm
