#include "mpm/lattice/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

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

}  // namespace

SearchResult searchWithEscalation(LatticeProblem& problem, SearchProblem& searched, StateKey start,
                                  const SearchOptions& options, const PrefixEscalation& escalation,
                                  bool* escalated, const std::function<void()>& on_restart) {
  if (escalated) *escalated = false;
  const std::size_t joints = problem.prefixDistance() ? problem.prefixDistance()->joints() : 0;
  const bool can_widen = escalation.after > 0 && escalation.after < options.max_expansions &&
                         problem.prefixDistance() &&
                         PrefixDistance::jointsFor(problem.lattice(), escalation.cells) > joints;
  if (!can_widen) return bestFirstSearch(searched, start, options);

  SearchOptions first = options;
  first.max_expansions = escalation.after;
  SearchResult result = bestFirstSearch(searched, start, first);
  if (result.status != SearchStatus::kExpansionLimit) return result;
  if (!problem.widenPrefixHeuristic(escalation.cells)) return result;
  if (escalated) *escalated = true;
  if (on_restart) on_restart();
  SearchOptions second = options;
  second.max_expansions = options.max_expansions - result.stats.expansions;
  const SearchStats before = result.stats;
  result = bestFirstSearch(searched, start, second);
  SearchStats& s = result.stats;
  s.expansions += before.expansions;
  s.generated += before.generated;
  s.edge_evaluations += before.edge_evaluations;
  s.max_open = std::max(s.max_open, before.max_open);
  s.memory_bytes = std::max(s.memory_bytes, before.memory_bytes);
  s.time_total_ms += before.time_total_ms;
  s.time_edge_checks_ms += before.time_edge_checks_ms;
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
                          const LatticeTask& task, const LatticePlannerOptions& options) {
  requireOnLattice(lattice, task.start, "start");
  if (const auto* cfg = std::get_if<ConfigurationGoal>(&task.goal)) {
    requireOnLattice(lattice, cfg->config, "goal");
  }
  requireValid(options.shortcut_limits);
  const double step = maxEndEffectorStep(reach.from_joint, lattice.delta());
  LatticeProblem problem(lattice, checker, task.goal, options.problem, step);
  const std::uint64_t checks_before = checker.collisionChecks();

  LatticePlan plan;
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
  if (const auto* cfg = std::get_if<ConfigurationGoal>(&task.goal)) {
    if (!problem.isFree(cfg->config)) {
      return invalid(SearchStatus::kInvalidGoal,
                     "goal " + formatConfig(cfg->config) + " is in collision");
    }
  } else {
    const auto& xy = std::get<EndEffectorGoal>(task.goal);
    // The end effector never gets farther from the base than the arm's total reach.
    const double d = std::hypot(xy.x - reach.base[0], xy.y - reach.base[1]);
    if (reach.total() > 0.0 && d > reach.total() + xy.tolerance) {
      std::ostringstream msg;
      msg << "goal point (" << xy.x << ", " << xy.y << ") is " << d << " from the base at ("
          << reach.base[0] << ", " << reach.base[1] << "), beyond the arm's reach " << reach.total()
          << " plus tolerance " << xy.tolerance;
      return invalid(SearchStatus::kInvalidGoal, msg.str());
    }
  }

  plan.search = searchWithEscalation(problem, problem, problem.startKey(task.start), options.search,
                                     options.escalation, &plan.escalated);
  plan.search.stats.collision_checks = checker.collisionChecks() - checks_before;
  if (options.shortcut && options.search.weight > 1.0 &&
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
          "goal could still be reached was explored at this resolution";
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
