#include "mpm/bridge/lattice_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/String.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mpm/bridge/end_effector_goal_region.h"
#include "mpm/bridge/state_space.h"
#include "mpm/bridge/state_validity_checker.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/lattice_problem.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/search/best_first_search.h"
#include "recording_problem.h"
#include "scratch_state.h"
#include "space_arm_checker.h"

namespace mpm::bridge {
namespace ob = ompl::base;

namespace {

// A start or goal state closer than this to its lattice point (in every joint) is taken as
// on the lattice: the path starts (ends) at the exact state, with no join.
constexpr double kOnLattice = 1e-9;

constexpr double kBytesPerMb = 1024.0 * 1024.0;

#if OMPL_VERSION_VALUE >= 1006000
constexpr auto kExhausted = ompl::base::PlannerStatus::INFEASIBLE;
#else
// OMPL 1.5 has no INFEASIBLE: ABORT ("did not find a solution for some other reason") is
// the one failure status that is not TIMEOUT and not about the start or goal.
constexpr auto kExhausted = ompl::base::PlannerStatus::ABORT;
#endif

// Distances between a lattice configuration and joint values q: the L1 sum and the largest
// one, the short way round on wrapping joints.
struct Gaps {
  double sum = 0.0;
  double max = 0.0;
};

Gaps jointGaps(const Lattice& lattice, const LatticeConfig& config, const std::vector<double>& q) {
  Gaps gaps;
  for (std::size_t i = 0; i < lattice.dof(); ++i) {
    const double d = lattice.toRadians(i, config[i]) - q[i];
    const double gap =
        lattice.joint(i).wraps ? std::abs(std::remainder(d, 2.0 * M_PI)) : std::abs(d);
    gaps.sum += gap;
    gaps.max = std::max(gaps.max, gap);
  }
  return gaps;
}

}  // namespace

LatticePlanner::LatticePlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "LatticeA*") {
  specs_.recognizedGoal = ob::GOAL_ANY;
  // Lattice edges are checked by sampling configurations along the move (a move and its
  // reverse sample the same ones, but for their two valid ends), and the joins are checked
  // from the start and towards the goal: no motion is assumed valid from its reverse.
  specs_.directed = true;
  specs_.optimizingPaths = true;  // A* and Lazy A* (w = 1): optimal on the lattice
  specs_.approximateSolutions = false;
  specs_.provingSolutionNonExistence = false;  // only on the lattice, see the header
  specs_.multithreaded = false;
  specs_.canReportIntermediateSolutions = false;

  declareParam<double>("weight", this, &LatticePlanner::setWeight, &LatticePlanner::getWeight,
                       "1.:0.1:10.");
  declareParam<bool>("lazy", this, &LatticePlanner::setLazy, &LatticePlanner::getLazy, "0,1");
  declareParam<int>("units", this, &LatticePlanner::setUnits, &LatticePlanner::getUnits,
                    "4:2:4096");
  declareParam<int>("checks_per_step", this, &LatticePlanner::setChecksPerStep,
                    &LatticePlanner::getChecksPerStep, "1:1:64");
  declareParam<std::string>("cost_model", this, &LatticePlanner::setCostModel,
                            &LatticePlanner::getCostModel, "unit,smooth");
  declareParam<double>("smoothness", this, &LatticePlanner::setSmoothness,
                       &LatticePlanner::getSmoothness, "0.:0.1:10.");
  declareParam<double>("goal_tolerance", this, &LatticePlanner::setGoalTolerance,
                       &LatticePlanner::getGoalTolerance, "0.:0.01:1.");
  declareParam<std::uint64_t>("max_expansions", this, &LatticePlanner::setMaxExpansions,
                              &LatticePlanner::getMaxExpansions, "0:1000:100000000");
  declareParam<std::uint64_t>("escalate_after", this, &LatticePlanner::setEscalateAfter,
                              &LatticePlanner::getEscalateAfter, "0:65536:100000000");
  declareParam<bool>("both_ways", this, &LatticePlanner::setBothWays, &LatticePlanner::getBothWays,
                     "0,1");
  declareParam<double>("max_memory_mb", this, &LatticePlanner::setMaxMemoryMb,
                       &LatticePlanner::getMaxMemoryMb, "0.:64.:65536.");
  declareParam<double>("time_limit", this, &LatticePlanner::setTimeLimit,
                       &LatticePlanner::getTimeLimit, "0.:1.:86400.");
  declareParam<bool>("prefix_heuristic", this, &LatticePlanner::setPrefixHeuristic,
                     &LatticePlanner::getPrefixHeuristic, "0,1");
  declareParam<bool>("shortcut", this, &LatticePlanner::setShortcut, &LatticePlanner::getShortcut,
                     "0,1");
  declareParam<bool>("export_tree", this, &LatticePlanner::setExportTree,
                     &LatticePlanner::getExportTree, "0,1");

  addPlannerProgressProperty("expansions INTEGER",
                             [this] { return std::to_string(expansions_.load()); });
  addPlannerProgressProperty("edge_evaluations INTEGER",
                             [this] { return std::to_string(edge_evaluations_.load()); });
  addPlannerProgressProperty("best cost REAL",
                             [this] { return ompl::toString(best_cost_.load()); });
}

LatticePlanner::~LatticePlanner() { clear(); }

void LatticePlanner::setWeight(double weight) {
  if (!std::isfinite(weight) || !(weight >= 1.0)) {
    throw std::invalid_argument("weight must be a finite number >= 1, got " +
                                ompl::toString(weight));
  }
  weight_ = weight;
  specs_.optimizingPaths = weight_ == 1.0;
}

void LatticePlanner::setLazy(bool lazy) { lazy_ = lazy; }

void LatticePlanner::setTimeLimit(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    throw std::invalid_argument("time_limit must be a finite number of seconds >= 0, got " +
                                ompl::toString(seconds));
  }
  time_limit_ = seconds;
}

void LatticePlanner::setUnits(int units) {
  if (units < 4 || units % 2 != 0) {
    throw std::invalid_argument("units must be an even number >= 4, got " + std::to_string(units));
  }
  units_ = units;
}

void LatticePlanner::setChecksPerStep(int checks) {
  if (checks < 1) {
    throw std::invalid_argument("checks_per_step must be >= 1, got " + std::to_string(checks));
  }
  checks_per_step_ = checks;
}

void LatticePlanner::setCostModel(const std::string& name) {
  CostModel::fromName(name, smoothness_);  // throws for an unknown name
  cost_model_ = name;
}

void LatticePlanner::setSmoothness(double c) {
  CostModel::smooth(c);  // throws unless finite and >= 0
  smoothness_ = c;
}

void LatticePlanner::setGoalTolerance(double radians) {
  if (!std::isfinite(radians) || radians < 0.0) {
    throw std::invalid_argument("goal_tolerance must be a finite number >= 0, got " +
                                ompl::toString(radians));
  }
  goal_tolerance_ = radians;
}

void LatticePlanner::setMaxExpansions(std::uint64_t n) { max_expansions_ = n; }

void LatticePlanner::setMaxMemoryMb(double mb) {
  if (!std::isfinite(mb) || mb < 0.0) {
    throw std::invalid_argument("max_memory_mb must be a finite number >= 0, got " +
                                ompl::toString(mb));
  }
  max_memory_mb_ = mb;
}

void LatticePlanner::setup() {
  Planner::setup();
  requireJointSpace(*si_->getStateSpace());
}

void LatticePlanner::freeTreeStates() const {
  for (auto& entry : tree_states_) si_->freeState(entry.second);
  tree_states_.clear();
}

void LatticePlanner::clear() {
  Planner::clear();
  freeTreeStates();
  if (exact_start_) si_->freeState(exact_start_);
  if (exact_goal_) si_->freeState(exact_goal_);
  exact_start_ = exact_goal_ = nullptr;
  lattice_.reset();
  has_run_ = false;
  tree_edges_.clear();
  path_keys_.clear();
  has_start_key_ = false;
  status_ = SearchStatus::kNoPath;
  stats_ = SearchStats{};
  escalated_ = false;
  backward_ = false;
  shortcut_stats_.reset();
  search_cost_ = 0.0;
  goal_key_ = 0;
  message_.clear();
  expansions_ = 0;
  edge_evaluations_ = 0;
  best_cost_ = std::numeric_limits<double>::infinity();
}

ob::PlannerStatus LatticePlanner::fail(ob::PlannerStatus status, SearchStatus search_status,
                                       const std::string& message) {
  status_ = search_status;
  message_ = message;
  switch (static_cast<ob::PlannerStatus::StatusType>(status)) {
    case ob::PlannerStatus::INVALID_START:
    case ob::PlannerStatus::INVALID_GOAL:
      OMPL_ERROR("%s: %s", getName().c_str(), message.c_str());
      break;
    case ob::PlannerStatus::TIMEOUT:
      OMPL_INFORM("%s: %s", getName().c_str(), message.c_str());
      break;
    default:
      OMPL_WARN("%s: %s", getName().c_str(), message.c_str());
  }
  return status;
}

ob::PlannerStatus LatticePlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  // The planner's own deadline: OMPL's Benchmark evaluates its time condition only every
  // 0.1 s, which lets a run overshoot its limit by that much.
  const auto begin = std::chrono::steady_clock::now();
  checkValidity();
  // Every solve plans from scratch (clear() also makes pis_ hand out the start again).
  clear();
  has_run_ = true;
  const ob::StateSpace& space = *si_->getStateSpace();
  lattice_ = std::make_unique<Lattice>(units_, jointRanges(space));
  const Lattice& lattice = *lattice_;

  const ob::State* start = pis_.nextStart();
  if (start == nullptr) {
    return fail(ob::PlannerStatus::INVALID_START, SearchStatus::kInvalidStart,
                "no valid start state: every start state is out of bounds or in collision");
  }
  const ob::Goal* goal = pdef_->getGoal().get();
  const auto* xy = dynamic_cast<const EndEffectorGoalRegion*>(goal);
  const auto* goal_state = dynamic_cast<const ob::GoalState*>(goal);

  // Collision checks of lattice configurations: when the space's checker is ours, the
  // scene's fastest exact checker (the same answers, no state conversions), else whatever
  // si->isValid says.
  std::unique_ptr<ArmChecker> checker;
  const auto* ours =
      dynamic_cast<const MujocoStateValidityChecker*>(si_->getStateValidityChecker().get());
  if (ours != nullptr) {
    checker = mujoco::makeArmChecker(ours->scenePtr());
  } else {
    SpaceArmChecker::Kinematics kinematics;
    if (xy != nullptr) kinematics = [xy](const double* q) { return xy->endEffector(q); };
    checker = std::make_unique<SpaceArmChecker>(si_, std::move(kinematics));
  }

  ScratchState scratch(*si_);
  auto toState = [&](const LatticeConfig& config, ob::State* out) {
    copyFromJoints(space, lattice.toRadians(config), out);
  };

  double start_snap = 0.0;
  const LatticeConfig start_config = lattice.nearest(toJoints(space, start), &start_snap);
  const bool join_start = start_snap > kOnLattice;

  // The lattice layer's goal; for goals it does not know, a placeholder that the recording
  // problem's goal test and heuristic replace.
  Goal lattice_goal = ConfigurationGoal{start_config};
  double max_ee_step = 0.0;
  bool custom_goal = true;
  const ob::State* exact_goal = nullptr;
  std::vector<double> goal_q;
  LatticeConfig goal_config;
  if (xy != nullptr) {
    if (!xy->isReachable()) {
      std::ostringstream msg;
      msg << "goal point (" << xy->x() << ", " << xy->y() << ") is beyond the arm's reach "
          << xy->scene().reach().total() << " plus tolerance " << xy->tolerance();
      return fail(ob::PlannerStatus::INVALID_GOAL, SearchStatus::kInvalidGoal, msg.str());
    }
    lattice_goal = xy->goal();
    max_ee_step = maxEndEffectorStep(xy->scene().reach().from_joint, lattice.delta());
    custom_goal = false;
  } else if (goal_state != nullptr) {
    exact_goal = goal_state->getState();
    if (!si_->satisfiesBounds(exact_goal)) {
      return fail(ob::PlannerStatus::INVALID_GOAL, SearchStatus::kInvalidGoal,
                  "the goal state is out of bounds");
    }
    if (!si_->isValid(exact_goal)) {
      return fail(ob::PlannerStatus::INVALID_GOAL, SearchStatus::kInvalidGoal,
                  "the goal state is in collision");
    }
    goal_q = toJoints(space, exact_goal);
    if (goal_tolerance_ == 0.0) {
      goal_config = lattice.nearest(goal_q);
      lattice_goal = ConfigurationGoal{goal_config};
      custom_goal = false;
    }
  }

  LatticeProblemOptions problem_options;
  problem_options.checks_per_step = checks_per_step_;
  problem_options.cost = CostModel::fromName(cost_model_, smoothness_);
  problem_options.prefix_heuristic = prefix_heuristic_;
  LatticeProblem problem(lattice, *checker, lattice_goal, problem_options, max_ee_step);
  RecordingProblem recorder(problem, export_tree_, expansions_, edge_evaluations_);

  if (!problem.isFree(start_config)) {
    return fail(ob::PlannerStatus::INVALID_START, SearchStatus::kInvalidStart,
                "the lattice configuration nearest to the start, " + formatConfig(start_config) +
                    ", is in collision");
  }
  if (join_start) {
    toState(start_config, scratch.get());
    if (!si_->checkMotion(start, scratch.get())) {
      return fail(ob::PlannerStatus::INVALID_START, SearchStatus::kInvalidStart,
                  "the straight motion from the start state to its nearest lattice "
                  "configuration " +
                      formatConfig(start_config) + " is in collision");
    }
    exact_start_ = si_->cloneState(start);
  }
  if (exact_goal != nullptr && !custom_goal) {
    if (!problem.isFree(goal_config)) {
      return fail(ob::PlannerStatus::INVALID_GOAL, SearchStatus::kInvalidGoal,
                  "the lattice configuration nearest to the goal, " + formatConfig(goal_config) +
                      ", is in collision");
    }
    if (jointGaps(lattice, goal_config, goal_q).max > kOnLattice) {
      toState(goal_config, scratch.get());
      if (!si_->checkMotion(scratch.get(), exact_goal)) {
        return fail(ob::PlannerStatus::INVALID_GOAL, SearchStatus::kInvalidGoal,
                    "the straight motion from the goal's nearest lattice configuration " +
                        formatConfig(goal_config) + " to the goal state is in collision");
      }
    }
  }

  // Goal tests the lattice layer does not have, cached per configuration (keys of the
  // smooth cost model also carry the previous move).
  std::unordered_map<StateKey, bool> goal_cache;
  LatticeConfig config(lattice.dof());
  auto cached = [&](StateKey key, auto&& test) {
    const StateKey at = lattice.configurationKey(key);
    auto found = goal_cache.find(at);
    if (found == goal_cache.end()) {
      lattice.decode(key, config.data());
      toState(config, scratch.get());
      found = goal_cache.emplace(at, test(scratch.get())).first;
    }
    return found->second;
  };
  if (custom_goal && exact_goal != nullptr) {
    auto distance = [&](StateKey key) {
      lattice.decode(key, config.data());
      return jointGaps(lattice, config, goal_q).sum;
    };
    // Within the tolerance (L1 in radians, as si->distance measures it) and joined to the
    // exact goal by a valid straight motion.
    recorder.setGoal(
        [&, distance](StateKey key) {
          if (distance(key) > goal_tolerance_) return false;
          return cached(key, [&](const ob::State* s) { return si_->checkMotion(s, exact_goal); });
        },
        // A unit move changes the L1 distance by at most delta: admissible and consistent.
        [&, distance](StateKey key) {
          return problem_options.cost.minActionCost() *
                 std::max(0.0, distance(key) - goal_tolerance_) / lattice.delta();
        });
  } else if (custom_goal) {
    recorder.setGoal(
        [&](StateKey key) {
          return cached(key, [goal](const ob::State* s) { return goal->isSatisfied(s); });
        },
        [](StateKey) { return 0.0; });
  }

  SearchOptions options;
  options.weight = weight_;
  options.lazy = lazy_;
  if (max_expansions_ > 0) options.max_expansions = max_expansions_;
  if (max_memory_mb_ > 0.0) {
    options.max_memory_bytes = static_cast<std::uint64_t>(max_memory_mb_ * kBytesPerMb);
  }
  // The condition at every expansion, as OMPL planners evaluate theirs once per iteration
  // (an IterationTerminationCondition counts on that); the own limit as the search's
  // deadline, which it keeps across large reallocations too.
  options.stop = [&ptc] { return ptc(); };
  if (time_limit_ > 0.0) {
    options.deadline = deadlineIn(time_limit_, begin);
  }

  start_key_ = problem.startKey(start_config);
  has_start_key_ = true;
  PrefixEscalation escalation;
  escalation.after = custom_goal ? 0 : escalate_after_;  // a custom goal has its own heuristic
  escalation.both_directions = both_ways_;
  // The search from the goal (PrefixEscalation): its tree is not exported, its expansions
  // count in the planner's progress properties all the same.
  std::optional<LatticeProblem> backward_problem;
  std::optional<RecordingProblem> backward_recorder;
  BackwardFactory backward;
  if (const auto* cfg = std::get_if<ConfigurationGoal>(&lattice_goal); cfg && !custom_goal) {
    backward = [&, goal = cfg->config] {
      backward_problem.emplace(lattice, *checker, ConfigurationGoal{start_config}, problem_options,
                               max_ee_step);
      backward_recorder.emplace(*backward_problem, false, expansions_, edge_evaluations_);
      return SearchDirection{*backward_problem, *backward_recorder,
                             backward_problem->startKey(goal)};
    };
  }
  EscalationOutcome outcome;
  const SearchResult result = searchWithEscalation(
      {problem, recorder, start_key_}, options, escalation, &outcome,
      [&recorder] { recorder.clearTree(); }, backward);
  escalated_ = outcome.escalated;
  backward_ = outcome.backward;
  tree_edges_ = recorder.takeTreeEdges();
  path_keys_ = result.path;
  status_ = result.status;
  stats_ = result.stats;
  stats_.collision_checks = checker->collisionChecks();

  switch (result.status) {
    case SearchStatus::kSolved:
      break;
    case SearchStatus::kTimeout:
      return fail(ob::PlannerStatus::TIMEOUT, result.status,
                  "stopped by the termination condition after " +
                      std::to_string(stats_.expansions) + " expansions");
    case SearchStatus::kExpansionLimit:
      return fail(ob::PlannerStatus::TIMEOUT, result.status,
                  "stopped by max_expansions = " + std::to_string(max_expansions_));
    case SearchStatus::kMemoryLimit:
      return fail(ob::PlannerStatus::TIMEOUT, result.status,
                  "stopped by max_memory_mb = " + ompl::toString(max_memory_mb_) + " after " +
                      std::to_string(stats_.expansions) + " expansions");
    default:
      return fail(kExhausted, SearchStatus::kNoPath,
                  "no path: every lattice configuration reachable from the start from which "
                  "the goal could still be reached was explored (" +
                      std::to_string(stats_.expansions) + " expansions at " +
                      std::to_string(units_) + " units per turn)");
  }

  search_cost_ = result.cost;
  goal_key_ = path_keys_.back();
  double cost = result.cost;
  if (shortcut_ && weight_ > 1.0) {
    PathShortcutOptions limits;
    limits.stop = stopOrDeadline(options);
    shortcut_stats_ = shortcutPath(problem, path_keys_, limits);
    cost = shortcut_stats_->cost_after;
  }

  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  for (StateKey key : path_keys_) {
    lattice.decode(key, config.data());
    toState(config, scratch.get());
    path->append(scratch.get());
  }
  // The path starts and ends at the exact states: joined to the lattice when off it,
  // otherwise in place of the lattice point (they differ by rounding only).
  if (join_start) {
    path->prepend(start);
  } else {
    si_->copyState(path->getState(0), start);
  }
  if (exact_goal != nullptr) {
    lattice.decode(path_keys_.back(), config.data());
    const bool join_goal = jointGaps(lattice, config, goal_q).max > kOnLattice;
    // A one-state lattice path already holds the start: never overwrite it.
    if (join_goal || (path_keys_.size() == 1 && !join_start)) {
      path->append(exact_goal);
    } else {
      si_->copyState(path->getState(path->getStateCount() - 1), exact_goal);
    }
    if (join_goal) exact_goal_ = si_->cloneState(exact_goal);
  }
  best_cost_ = cost;
  pdef_->addSolutionPath(path, false, 0.0, getName());
  OMPL_INFORM("%s: solved, lattice cost %g (search %g), %llu expansions, %llu collision checks",
              getName().c_str(), cost, result.cost,
              static_cast<unsigned long long>(stats_.expansions),
              static_cast<unsigned long long>(stats_.collision_checks));
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void LatticePlanner::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  if (!has_run_) return;
  data.properties["expansions INTEGER"] = std::to_string(stats_.expansions);
  data.properties["generated INTEGER"] = std::to_string(stats_.generated);
  data.properties["edge_evaluations INTEGER"] = std::to_string(stats_.edge_evaluations);
  data.properties["collision_checks INTEGER"] = std::to_string(stats_.collision_checks);
  data.properties["lattice_exhausted BOOLEAN"] = status_ == SearchStatus::kNoPath ? "1" : "0";
  data.properties["search_status VARCHAR"] = toString(status_);
  if (status_ == SearchStatus::kSolved) {
    data.properties["lattice_cost REAL"] = ompl::toString(best_cost_.load());
    data.properties["search_cost REAL"] = ompl::toString(search_cost_);
  }
  if (shortcut_stats_) {
    data.properties["shortcut_edge_checks INTEGER"] =
        std::to_string(shortcut_stats_->edges_checked);
    data.properties["shortcut_collision_checks INTEGER"] =
        std::to_string(shortcut_stats_->collision_checks);
    data.properties["shortcut_time REAL"] = ompl::toString(shortcut_stats_->time_ms / 1000.0);
  }
  if (!has_start_key_) return;
  const Lattice& lattice = *lattice_;
  const ob::StateSpace& space = *si_->getStateSpace();
  auto vertexOf = [&](StateKey key) {
    auto found = tree_states_.find(key);
    if (found == tree_states_.end()) {
      ob::State* state = si_->allocState();
      copyFromJoints(space, lattice.toRadians(lattice.decode(key)), state);
      found = tree_states_.emplace(key, state).first;
    }
    return ob::PlannerDataVertex(found->second);
  };

  if (export_tree_) {
    // A child's last recorded edge names its parent.
    std::unordered_map<StateKey, StateKey> parent_of;
    parent_of.reserve(tree_edges_.size());
    for (const auto& [child, parent] : tree_edges_) parent_of[child] = parent;
    for (const auto& [child, parent] : parent_of) data.addEdge(vertexOf(parent), vertexOf(child));
  } else {
    for (std::size_t k = 1; k < path_keys_.size(); ++k) {
      data.addEdge(vertexOf(path_keys_[k - 1]), vertexOf(path_keys_[k]));
    }
  }
  if (exact_start_ != nullptr) {
    data.addStartVertex(ob::PlannerDataVertex(exact_start_));
    data.addEdge(ob::PlannerDataVertex(exact_start_), vertexOf(start_key_));
  } else {
    data.addStartVertex(vertexOf(start_key_));
  }
  if (!path_keys_.empty()) {
    // The same configuration either way; with the smooth cost model the keys also hold the
    // move into it, which a shortcut may change.
    const StateKey goal = export_tree_ ? goal_key_ : path_keys_.back();
    if (exact_goal_ != nullptr) {
      data.addGoalVertex(ob::PlannerDataVertex(exact_goal_));
      data.addEdge(vertexOf(goal), ob::PlannerDataVertex(exact_goal_));
    } else {
      data.addGoalVertex(vertexOf(goal));
    }
  }
}

}  // namespace mpm::bridge
