#include "mpm/bridge/lattice_planner.h"

#include <ompl/base/OptimizationObjective.h>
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
#include "mpm/bridge/motion_validator.h"
#include "mpm/bridge/spatial_goal_region.h"
#include "mpm/bridge/state_space.h"
#include "mpm/bridge/state_validity_checker.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/checker_pool.h"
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
  specs_.approximateSolutions = false;
  specs_.provingSolutionNonExistence = false;  // only on the lattice, see the header
  specs_.multithreaded = false;
  updateSpecs();

  declareParam<double>("weight", this, &LatticePlanner::setWeight, &LatticePlanner::getWeight,
                       "1.:0.1:10.");
  declareParam<bool>("lazy", this, &LatticePlanner::setLazy, &LatticePlanner::getLazy, "0,1");
  declareParam<int>("units", this, &LatticePlanner::setUnits, &LatticePlanner::getUnits,
                    "0:2:4096");
  declareParam<int>("checks_per_step", this, &LatticePlanner::setChecksPerStep,
                    &LatticePlanner::getChecksPerStep, "0:1:64");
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
  declareParam<bool>("anytime", this, &LatticePlanner::setAnytime, &LatticePlanner::getAnytime,
                     "0,1");
  declareParam<double>("initial_weight", this, &LatticePlanner::setInitialWeight,
                       &LatticePlanner::getInitialWeight, "1.:0.5:10.");
  declareParam<double>("weight_step", this, &LatticePlanner::setWeightStep,
                       &LatticePlanner::getWeightStep, "0.1:0.1:5.");

  addPlannerProgressProperty("expansions INTEGER",
                             [this] { return std::to_string(expansions_.load()); });
  addPlannerProgressProperty("edge_evaluations INTEGER",
                             [this] { return std::to_string(edge_evaluations_.load()); });
  addPlannerProgressProperty("best cost REAL",
                             [this] { return ompl::toString(best_cost_.load()); });
  addPlannerProgressProperty("current weight REAL",
                             [this] { return ompl::toString(current_weight_.load()); });
}

void LatticePlanner::updateSpecs() {
  // Optimal on the lattice at w = 1; ARA* ends there, improving its path on the way.
  specs_.optimizingPaths = anytime_ || weight_ == 1.0;
  specs_.canReportIntermediateSolutions = anytime_;
}

LatticePlanner::~LatticePlanner() { clear(); }

void LatticePlanner::setWeight(double weight) {
  if (!std::isfinite(weight) || !(weight >= 1.0)) {
    throw std::invalid_argument("weight must be a finite number >= 1, got " +
                                ompl::toString(weight));
  }
  weight_ = weight;
  updateSpecs();
}

void LatticePlanner::setAnytime(bool on) {
  anytime_ = on;
  updateSpecs();
}

void LatticePlanner::setInitialWeight(double weight) {
  if (!std::isfinite(weight) || !(weight >= 1.0)) {
    throw std::invalid_argument("initial_weight must be a finite number >= 1, got " +
                                ompl::toString(weight));
  }
  initial_weight_ = weight;
}

void LatticePlanner::setWeightStep(double step) {
  if (!std::isfinite(step) || !(step > 0.0)) {
    throw std::invalid_argument("weight_step must be a finite number > 0, got " +
                                ompl::toString(step));
  }
  weight_step_ = step;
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
  if (units != 0 && (units < 4 || units % 2 != 0)) {
    throw std::invalid_argument("units must be an even number >= 4 (or 0: the space's), got " +
                                std::to_string(units));
  }
  units_ = units;
}

int LatticePlanner::getUnits() const { return units_ > 0 ? units_ : resolutionOf(*si_).units; }

void LatticePlanner::setChecksPerStep(int checks) {
  if (checks < 0) {
    throw std::invalid_argument("checks_per_step must be >= 1 (or 0: the space's), got " +
                                std::to_string(checks));
  }
  checks_per_step_ = checks;
}

int LatticePlanner::getChecksPerStep() const {
  return checks_per_step_ > 0 ? checks_per_step_ : resolutionOf(*si_).checks_per_step;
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
  plan_ = LatticePlan{};
  checker_name_.clear();
  expansions_ = 0;
  edge_evaluations_ = 0;
  best_cost_ = std::numeric_limits<double>::infinity();
  current_weight_ = anytime_ ? initial_weight_ : weight_;
}

ob::PlannerStatus LatticePlanner::fail(ob::PlannerStatus status, SearchStatus search_status,
                                       const std::string& message) {
  plan_.search.status = search_status;
  plan_.message = message;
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
  lattice_ = std::make_unique<Lattice>(getUnits(), jointRanges(space));
  const Lattice& lattice = *lattice_;

  const ob::State* start = pis_.nextStart();
  if (start == nullptr) {
    return fail(ob::PlannerStatus::INVALID_START, SearchStatus::kInvalidStart,
                "no valid start state: every start state is out of bounds or in collision");
  }
  const ob::Goal* goal = pdef_->getGoal().get();
  const auto* xy = dynamic_cast<const EndEffectorGoalRegion*>(goal);
  const auto* spatial = dynamic_cast<const SpatialGoalRegion*>(goal);
  const auto* goal_state = dynamic_cast<const ob::GoalState*>(goal);

  // The checker every planner on the space asks: a lease of the space's own pool, or
  // si->isValid for validity checkers the bridge does not know.
  const auto* ours =
      dynamic_cast<const MujocoStateValidityChecker*>(si_->getStateValidityChecker().get());
  std::optional<mujoco::CheckerPool::Lease> lease;
  std::unique_ptr<ArmChecker> space_checker;
  ArmChecker* checker = nullptr;
  if (ours != nullptr) {
    checker = &*lease.emplace(ours->pool());
    checker_name_ = ours->checker().describe();
  } else {
    SpaceArmChecker::Kinematics kinematics;
    SpaceArmChecker::PoseKinematics pose;
    if (xy != nullptr) kinematics = [xy](const double* q) { return xy->endEffector(q); };
    if (spatial != nullptr) {
      kinematics = [spatial](const double* q) { return spatial->pose(q).position; };
      pose = [spatial](const double* q) { return spatial->pose(q); };
    }
    space_checker = std::make_unique<SpaceArmChecker>(si_, std::move(kinematics), std::move(pose));
    checker = space_checker.get();
    checker_name_ = "space validity checker";
  }
  ArmReach reach;
  if (xy != nullptr) {
    reach = xy->scene().reach();
  } else if (spatial != nullptr) {
    reach = spatial->scene().reach();
  } else if (ours != nullptr) {
    reach = ours->scene().reach();
  }

  ScratchState scratch(*si_);
  auto toState = [&](const LatticeConfig& config, ob::State* out) {
    copyFromJoints(space, lattice.toRadians(config), out);
  };

  LatticeTask task;
  double start_snap = 0.0;
  task.start = lattice.nearest(toJoints(space, start), &start_snap);
  LatticePlanHooks hooks;
  if (start_snap > kOnLattice) {
    hooks.join_start = [&] {
      toState(task.start, scratch.get());
      return si_->checkMotion(start, scratch.get());
    };
  }

  const ob::State* exact_goal = nullptr;
  std::vector<double> goal_q;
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
  const CostModel cost = CostModel::fromName(cost_model_, smoothness_);
  if (xy != nullptr) {
    task.goal = xy->goal();
  } else if (spatial != nullptr) {
    task.goal = spatial->goal();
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
      const LatticeConfig goal_config = lattice.nearest(goal_q);
      task.goal = ConfigurationGoal{goal_config};
      if (jointGaps(lattice, goal_config, goal_q).max > kOnLattice) {
        hooks.join_goal = [&, goal_config] {
          toState(goal_config, scratch.get());
          return si_->checkMotion(scratch.get(), exact_goal);
        };
      }
    } else {
      auto distance = [&](StateKey key) {
        lattice.decode(key, config.data());
        return jointGaps(lattice, config, goal_q).sum;
      };
      // Within the tolerance (L1 in radians, as si->distance measures it) and joined to the
      // exact goal by a valid straight motion.
      hooks.is_goal = [&, distance](StateKey key) {
        if (distance(key) > goal_tolerance_) return false;
        return cached(key, [&](const ob::State* s) { return si_->checkMotion(s, exact_goal); });
      };
      // A unit move changes the L1 distance by at most delta: admissible and consistent.
      hooks.heuristic = [&, distance](StateKey key) {
        return cost.minActionCost() * std::max(0.0, distance(key) - goal_tolerance_) /
               lattice.delta();
      };
    }
  } else {
    hooks.is_goal = [&](StateKey key) {
      return cached(key, [goal](const ob::State* s) { return goal->isSatisfied(s); });
    };
    hooks.heuristic = [](StateKey) { return 0.0; };
  }
  if (hooks.is_goal) task.goal = ConfigurationGoal{task.start};  // a placeholder
  hooks.expansions = &expansions_;
  hooks.edge_evaluations = &edge_evaluations_;
  hooks.record_tree = export_tree_;

  LatticePlannerOptions options;
  options.problem.checks_per_step = getChecksPerStep();
  options.problem.cost = cost;
  options.problem.prefix_heuristic = prefix_heuristic_;
  options.search.weight = weight_;
  options.search.lazy = lazy_;
  if (max_expansions_ > 0) options.search.max_expansions = max_expansions_;
  if (max_memory_mb_ > 0.0) {
    options.search.max_memory_bytes = static_cast<std::uint64_t>(max_memory_mb_ * kBytesPerMb);
  }
  // The condition at every expansion, as OMPL planners evaluate theirs once per iteration
  // (an IterationTerminationCondition counts on that); the own limit as the search's
  // deadline, which it keeps across large reallocations too.
  options.search.stop = [&ptc] { return ptc(); };
  if (time_limit_ > 0.0) options.search.deadline = deadlineIn(time_limit_, begin);
  options.escalation.after = escalate_after_;
  options.escalation.both_directions = both_ways_;
  options.shortcut = shortcut_;

  // The path of lattice configurations from the exact start (joined to the lattice when off
  // it, otherwise in place of the lattice point: they differ by rounding only) to the exact
  // goal state, if the goal is one.
  auto makePath = [&](const std::vector<LatticeConfig>& configs) {
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    for (const LatticeConfig& c : configs) {
      toState(c, scratch.get());
      path->append(scratch.get());
    }
    if (hooks.join_start) {
      path->prepend(start);
    } else {
      si_->copyState(path->getState(0), start);
    }
    if (exact_goal != nullptr) {
      const bool join_goal = jointGaps(lattice, configs.back(), goal_q).max > kOnLattice;
      // A one-state lattice path already holds the start: never overwrite it.
      if (join_goal || (configs.size() == 1 && !hooks.join_start)) {
        path->append(exact_goal);
      } else {
        si_->copyState(path->getState(path->getStateCount() - 1), exact_goal);
      }
    }
    return path;
  };

  // ARA*: every cheaper path is published as soon as it is found, and one that satisfies the
  // problem's objective ends the search.
  const ob::OptimizationObjectivePtr& objective = pdef_->getOptimizationObjective();
  bool satisfied = false;
  if (anytime_) {
    options.anytime.enabled = true;
    options.anytime.initial_weight = initial_weight_;
    options.anytime.weight_step = weight_step_;
    options.search.stop = [&ptc, &satisfied] { return satisfied || ptc(); };
    hooks.on_solution = [&](const AnytimeSolution& solution,
                            const std::vector<LatticeConfig>& configs) {
      current_weight_ =
          solution.proven_optimal ? solution.weight : nextAnytimeWeight(solution, weight_step_);
      if (!(solution.cost < best_cost_.load())) return;  // no better than the last one
      auto path = makePath(configs);
      best_cost_ = solution.cost;
      pdef_->addSolutionPath(path, false, 0.0, getName());
      const ob::Cost path_cost = objective ? path->cost(objective) : ob::Cost(path->length());
      if (const auto& report = pdef_->getIntermediateSolutionCallback()) {
        const std::vector<ob::State*>& states = path->getStates();
        report(this, std::vector<const ob::State*>(states.begin(), states.end()), path_cost);
      }
      OMPL_INFORM("%s: lattice cost %g at weight %g (bound %g), %llu expansions", getName().c_str(),
                  solution.cost, solution.weight, solution.bound,
                  static_cast<unsigned long long>(solution.expansions));
      satisfied = objective && objective->isSatisfied(path_cost);
    };
  }

  plan_ = planOnLattice(lattice, *checker, reach, task, options, hooks);
  // The join to an off-lattice start is part of every searched tree, solved or not.
  if (hooks.join_start && plan_.search.status != SearchStatus::kInvalidStart) {
    exact_start_ = si_->cloneState(start);
  }
  switch (plan_.search.status) {
    case SearchStatus::kSolved:
      break;
    case SearchStatus::kInvalidStart:
      return fail(ob::PlannerStatus::INVALID_START, plan_.search.status, plan_.message);
    case SearchStatus::kInvalidGoal:
      return fail(ob::PlannerStatus::INVALID_GOAL, plan_.search.status, plan_.message);
    case SearchStatus::kNoPath:
      return fail(kExhausted, plan_.search.status, plan_.message);
    default:  // the time limit or the termination condition, max_expansions, max_memory_mb
      return fail(ob::PlannerStatus::TIMEOUT, plan_.search.status, plan_.message);
  }
  if (exact_goal != nullptr && jointGaps(lattice, plan_.path.back(), goal_q).max > kOnLattice) {
    exact_goal_ = si_->cloneState(exact_goal);
  }
  // The anytime search has published its best path already.
  if (!anytime_) {
    pdef_->addSolutionPath(makePath(plan_.path), false, 0.0, getName());
    best_cost_ = plan_.search.cost;
  }
  const SearchStats& stats = plan_.search.stats;
  OMPL_INFORM(
      "%s: solved, lattice cost %g (search %g)%s at weight %g, %llu expansions, %llu collision "
      "checks",
      getName().c_str(), plan_.search.cost, plan_.search_cost,
      plan_.proven_optimal ? ", proven optimal" : "", plan_.weight,
      static_cast<unsigned long long>(stats.expansions),
      static_cast<unsigned long long>(stats.collision_checks));
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void LatticePlanner::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  if (!has_run_) return;
  const SearchStats& stats = plan_.search.stats;
  const SearchStatus status = plan_.search.status;
  data.properties["checker VARCHAR"] = checker_name_;
  data.properties["checks_per_step INTEGER"] = std::to_string(getChecksPerStep());
  data.properties["expansions INTEGER"] = std::to_string(stats.expansions);
  data.properties["generated INTEGER"] = std::to_string(stats.generated);
  data.properties["edge_evaluations INTEGER"] = std::to_string(stats.edge_evaluations);
  data.properties["collision_checks INTEGER"] = std::to_string(stats.collision_checks);
  data.properties["lattice_exhausted BOOLEAN"] = status == SearchStatus::kNoPath ? "1" : "0";
  data.properties["search_status VARCHAR"] = toString(status);
  data.properties["proven_optimal BOOLEAN"] = plan_.proven_optimal ? "1" : "0";
  data.properties["final_weight REAL"] = ompl::toString(plan_.weight);
  data.properties["solutions INTEGER"] = std::to_string(anytime_ ? plan_.solutions.size()
                                                        : status == SearchStatus::kSolved ? 1
                                                                                          : 0);
  if (status == SearchStatus::kSolved) {
    data.properties["lattice_cost REAL"] = ompl::toString(best_cost_.load());
    data.properties["search_cost REAL"] = ompl::toString(plan_.search_cost);
  }
  if (const auto& shortcut = plan_.shortcut) {
    data.properties["shortcut_edge_checks INTEGER"] = std::to_string(shortcut->edges_checked);
    data.properties["shortcut_collision_checks INTEGER"] =
        std::to_string(shortcut->collision_checks);
    data.properties["shortcut_time REAL"] = ompl::toString(shortcut->time_ms / 1000.0);
  }
  // Nothing was searched when the start or the goal was rejected.
  if (status == SearchStatus::kInvalidStart || status == SearchStatus::kInvalidGoal) return;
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
    parent_of.reserve(plan_.tree.size());
    for (const auto& [child, parent] : plan_.tree) parent_of[child] = parent;
    for (const auto& [child, parent] : parent_of) data.addEdge(vertexOf(parent), vertexOf(child));
  }
  // The path, start to goal, whichever way it was found (addEdge skips the tree's own).
  const std::vector<StateKey>& keys = plan_.search.path;
  for (std::size_t k = 1; k < keys.size(); ++k) {
    data.addEdge(vertexOf(keys[k - 1]), vertexOf(keys[k]));
  }
  const StateKey start_key = plan_.start_key;
  if (exact_start_ != nullptr) {
    data.addStartVertex(ob::PlannerDataVertex(exact_start_));
    data.addEdge(ob::PlannerDataVertex(exact_start_), vertexOf(start_key));
  } else {
    data.addStartVertex(vertexOf(start_key));
  }
  if (!keys.empty()) {
    if (exact_goal_ != nullptr) {
      data.addGoalVertex(ob::PlannerDataVertex(exact_goal_));
      data.addEdge(vertexOf(keys.back()), ob::PlannerDataVertex(exact_goal_));
    } else {
      data.addGoalVertex(vertexOf(keys.back()));
    }
  }
}

}  // namespace mpm::bridge
