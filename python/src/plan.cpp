// mpm.plan: one task with the lattice planner, as `mpm plan` runs it (apps/plan_command.cpp):
// the same options, defaults and checks, the same LatticeTask, LatticePlannerOptions and
// planOnLattice call, the same JSON (Plan.to_json), the GIL released while it plans.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "bindings.h"
#include "cli/joint_values.h"
#include "cli/resident_memory.h"
#include "mpm/lattice/lattice_planner.h"
#include "plan_json.h"
#include "signals.h"

namespace mpm::python {
namespace {

/// mpm.Plan: what `mpm plan --json` prints, as Python values.
struct PyPlan {
  std::string status;
  py::object cost;  // float, None unless solved
  py::array_t<double> path;
  py::array_t<std::int64_t> path_units;
  py::object stats;
  py::object request;
  py::object solutions;  // list of dicts: ARA*'s every solution, in order ([] otherwise)
  bool proven_optimal = false;
  std::string message;
  /// What the tool's JSON is made of, turned into its text only when asked for (to_json):
  /// the path's text costs a good part of a short plan.
  struct Record {
    Lattice lattice;
    LatticePlan plan;
    nlohmann::ordered_json request;
  };
  std::shared_ptr<const Record> record;
};

struct PlannerChoice {
  bool lazy = false;
  double weight = 1.0;  ///< ARA*'s initial weight
  std::string name;
  bool anytime = false;
  double weight_step = AnytimeOptions::kDefaultWeightStep;
};

PlannerChoice choosePlanner(const std::string& name, const py::object& weight,
                            const py::object& initial_weight, const py::object& weight_step) {
  PlannerChoice p{false, 1.0, name};
  auto weightOr = [&](double fallback) {
    return weight.is_none() ? fallback : numberArg("weight", weight, 1.0, 1e9);
  };
  if (name == "astar") {
    if (!weight.is_none()) {
      throw py::value_error("planner 'astar' is w = 1: use planner='wastar' for weight");
    }
  } else if (name == "wastar") {
    p.weight = weightOr(2.0);
  } else if (name == "lazy-astar") {
    p.lazy = true;
    p.weight = weightOr(1.0);
  } else if (name == "arastar" || name == "lazy-arastar") {
    if (!weight.is_none()) {
      throw py::value_error("planner '" + name + "' lowers its weight: use initial_weight");
    }
    p.lazy = name == "lazy-arastar";
    p.anytime = true;
    p.weight = initial_weight.is_none() ? AnytimeOptions::kDefaultInitialWeight
                                        : numberArg("initial_weight", initial_weight, 1.0, 1e9);
    p.weight_step = weight_step.is_none() ? AnytimeOptions::kDefaultWeightStep
                                          : numberArg("weight_step", weight_step, 1e-9, 1e9);
  } else {
    throw py::value_error("planner: unknown planner '" + name +
                          "' (expected astar, wastar, lazy-astar, arastar or lazy-arastar)");
  }
  if (!p.anytime && (!initial_weight.is_none() || !weight_step.is_none())) {
    throw py::value_error("initial_weight and weight_step apply to planner='arastar' only");
  }
  return p;
}

/// The lattice configuration nearest to `q`, warning (RuntimeWarning) when a joint moved by
/// more than kSnapWarning, as `mpm plan` does on stderr.
LatticeConfig snapped(const Lattice& lattice, const std::vector<double>& q, const char* what) {
  std::vector<cli::Snap> moved;
  LatticeConfig c;
  try {
    c = cli::snapToLattice(lattice, q, moved);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(what) + ": " + e.what());
  }
  for (const cli::Snap& m : moved) {
    std::ostringstream msg;
    msg << what << " joint " << m.joint << " snapped from " << m.from << " to " << m.to
        << " rad (lattice step " << lattice.delta() << ")";
    py::module_::import("warnings")
        .attr("warn")(msg.str(), py::module_::import("builtins").attr("RuntimeWarning"), 1);
  }
  return c;
}

long optionalInteger(const char* name, const py::object& v, long fallback, long lo, long hi) {
  return v.is_none() ? fallback : integerArg(name, v, lo, hi);
}

PyPlan plan(PyScene& self, const py::object& start, const py::object& goal,
            const py::object& goal_xy, const py::object& goal_xyz, const py::object& goal_pose,
            const py::object& goal_tolerance, const py::object& orientation_tolerance,
            const py::object& task, const std::string& planner_name, const py::object& weight,
            const py::object& initial_weight, const py::object& weight_step,
            const py::object& units_arg, int checks_per_step, const std::string& checker,
            const std::string& cost_name, const py::object& smoothness_arg,
            const std::string& heuristic, long escalate_after, bool one_way, bool shortcut,
            const py::object& time_limit, const py::object& max_expansions,
            const py::object& memory_limit) {
  const mujoco::Scene& scene = self.scene();
  const PlannerChoice planner = choosePlanner(planner_name, weight, initial_weight, weight_step);
  if (!task.is_none() && !py::isinstance<PyTask>(task)) {
    throw py::value_error("task: expected an mpm.Task, got " +
                          std::string(py::str(py::type::of(task).attr("__name__"))));
  }
  const PyTask* given = task.is_none() ? nullptr : &task.cast<const PyTask&>();
  const int units = static_cast<int>(optionalInteger(
      "units", units_arg, given ? given->units : Lattice::kDefaultUnits, 4, 1 << 16));
  if (units % 2 != 0) throw py::value_error("units: " + std::to_string(units) + " is not even");
  const int checks = static_cast<int>(integerIn("checks_per_step", checks_per_step, 1, 1024));
  if (cost_name == "unit" && !smoothness_arg.is_none()) {
    throw py::value_error("smoothness applies to cost='smooth' only");
  }
  const double smoothness =
      smoothness_arg.is_none() ? 1.0 : numberArg("smoothness", smoothness_arg, 0.0, 1e9);
  CostModel cost = CostModel::unit();
  try {
    cost = CostModel::fromName(cost_name, smoothness);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("cost: ") + e.what());
  }
  if (heuristic != "prefix" && heuristic != "l1") {
    throw py::value_error("heuristic: '" + heuristic + "' is not prefix or l1");
  }
  const long expansions = optionalInteger("max_expansions", max_expansions, -1, 1, 1L << 62);
  const double memory_mb =
      memory_limit.is_none() ? 0.0 : numberArg("memory_limit", memory_limit, 1.0, 1e9);
  integerIn("escalate_after", escalate_after, 0, 1L << 62);
  const double time_limit_s =  // < 0: none
      time_limit.is_none() ? -1.0 : numberArg("time_limit", time_limit, 0.0, 1e7);
  const mujoco::CheckerKind checker_kind = checkerKind(checker);

  std::optional<Lattice> lattice_or;
  try {
    lattice_or.emplace(units, scene.jointRanges());
  } catch (const std::invalid_argument& e) {
    throw py::value_error("units: " + std::to_string(units) + ": " + e.what());
  }
  const Lattice& lattice = *lattice_or;
  const std::vector<JointRange> joints = scene.jointRanges();

  LatticeTask lattice_task;
  const int goals =
      !goal.is_none() + !goal_xy.is_none() + !goal_xyz.is_none() + !goal_pose.is_none();
  if (given) {
    if (!start.is_none() || goals > 0 || !goal_tolerance.is_none() ||
        !orientation_tolerance.is_none()) {
      throw py::value_error(
          "give task, or start with goal, goal_xy, goal_xyz or goal_pose, not both");
    }
    if (given->units != units) {
      throw py::value_error("units: " + std::to_string(units) + ", but the task's values are at " +
                            std::to_string(given->units) + " units per turn");
    }
    lattice_task = given->record.task;
  } else {
    if (start.is_none()) throw py::value_error("start is required");
    if (goals != 1) {
      throw py::value_error("give exactly one of goal, goal_xy, goal_xyz and goal_pose");
    }
    if (!goal_tolerance.is_none() && !goal.is_none()) {
      throw py::value_error("goal_tolerance applies to goal_xy, goal_xyz and goal_pose only");
    }
    if (!orientation_tolerance.is_none() && goal_pose.is_none()) {
      throw py::value_error("orientation_tolerance applies to goal_pose only");
    }
    lattice_task.start = snapped(lattice, configuration(start, joints, "start"), "start");
    if (!goal.is_none()) {
      lattice_task.goal =
          ConfigurationGoal{snapped(lattice, configuration(goal, joints, "goal"), "goal")};
    } else if (!goal_xy.is_none()) {
      lattice_task.goal = goalXyArg(goal_xy, goal_tolerance);
    } else {
      lattice_task.goal =
          spatialGoalArg(goal_xyz, goal_pose, goal_tolerance, orientation_tolerance);
    }
  }

  LatticePlannerOptions options;
  options.problem.checks_per_step = checks;
  options.problem.cost = cost;
  options.problem.prefix_heuristic = heuristic == "prefix";
  options.escalation.after = static_cast<std::uint64_t>(escalate_after);
  options.escalation.both_directions = !one_way;
  options.shortcut = shortcut;
  options.search.weight = planner.anytime ? 1.0 : planner.weight;
  options.search.lazy = planner.lazy;
  options.anytime.enabled = planner.anytime;
  options.anytime.initial_weight = planner.weight;
  options.anytime.weight_step = planner.weight_step;
  if (expansions > 0) options.search.max_expansions = static_cast<std::uint64_t>(expansions);
  if (time_limit_s >= 0.0) options.search.deadline = deadlineIn(time_limit_s);
  SignalWatch signals;
  options.search.stop = [&signals] { return signals.poll(); };

  mujoco::CheckerPool& pool = self.pool(checker_kind);
  LatticePlan result;
  {
    py::gil_scoped_release release;
    // As `mpm plan --memory-limit`: what the process holds now leaves the rest to the search.
    if (memory_mb > 0) {
      const auto limit = static_cast<std::uint64_t>(memory_mb * 1048576.0);
      const std::uint64_t resident = cli::residentBytes();
      options.search.max_memory_bytes = limit > resident ? limit - resident : 0;
    }
    const mujoco::CheckerPool::Lease checker_lease = pool.lease();
    result = planOnLattice(lattice, *checker_lease, scene.reach(), lattice_task, options);
  }
  signals.raiseIfInterrupted();

  nlohmann::ordered_json request =
      apps::requestToJson(scene.source().describe(), planner.name, lattice,
                          pool.choice().describe(), options, lattice_task);
  if (given) request["task_id"] = given->record.id;

  PyPlan p;
  p.status = toString(result.search.status);
  p.cost = result.search.status == SearchStatus::kSolved
               ? py::object(py::float_(result.search.cost))
               : py::object(py::none());
  std::vector<std::vector<double>> radians;
  for (const LatticeConfig& c : result.path) radians.push_back(lattice.toRadians(c));
  p.path = matrix<double>(radians, lattice.dof());
  p.path_units = matrix<std::int64_t>(result.path, lattice.dof());
  p.stats = fromJson(apps::planStatsToJson(result).dump());
  p.request = fromJson(request.dump());
  p.solutions =
      result.solutions.empty() ? py::list() : fromJson(apps::solutionsToJson(result).dump());
  p.proven_optimal = result.proven_optimal;
  p.message = result.message;
  p.record = std::make_shared<const PyPlan::Record>(
      PyPlan::Record{lattice, std::move(result), std::move(request)});
  return p;
}

}  // namespace

void definePlan(py::module_& m) {
  py::class_<PyPlan>(m, "Plan", R"doc(
The outcome of mpm.plan: the fields of `mpm plan --json`.

status: 'solved', 'no_path', 'timeout', 'expansion_limit', 'memory_limit',
'invalid_start' or 'invalid_goal'; cost: the path's cost (lattice units; None unless
solved); path: M x dof float64 radians, start first (0 x dof unless solved); path_units:
the same as int64 lattice values; stats: the search's statistics (dict, the JSON's
"stats"); request: what was asked (dict); message: why, for every status but 'solved';
solutions: ARA*'s solutions in order, dicts of weight, cost, expansions, time and whether
proven optimal (empty for the other planners); proven_optimal: the cost is the lattice
optimum, proven (A*, Lazy A*, and ARA* that reached weight 1).)doc")
      .def_readonly("status", &PyPlan::status)
      .def_readonly("cost", &PyPlan::cost)
      .def_readonly("path", &PyPlan::path)
      .def_readonly("path_units", &PyPlan::path_units)
      .def_readonly("stats", &PyPlan::stats)
      .def_readonly("request", &PyPlan::request)
      .def_readonly("solutions", &PyPlan::solutions)
      .def_readonly("proven_optimal", &PyPlan::proven_optimal)
      .def_readonly("message", &PyPlan::message)
      .def_property_readonly("solved", [](const PyPlan& p) { return p.status == "solved"; })
      .def(
          "to_json",
          [](const PyPlan& p) {
            nlohmann::ordered_json j = apps::planToJson(p.record->lattice, p.record->plan);
            j["request"] = p.record->request;
            return apps::formatJson(j);
          },
          "The JSON text `mpm plan --json` prints for the same request (`mpm render --path` "
          "reads it).")
      .def("__repr__", [](const PyPlan& p) {
        std::string r = "<mpm.Plan " + p.status;
        if (!p.cost.is_none()) r += ", cost " + std::string(py::str(p.cost));
        return r + ", " + std::to_string(p.path.shape(0)) + " configurations>";
      });

  m.def("plan", &plan, py::arg("scene"), py::arg("start") = py::none(),
        py::arg("goal") = py::none(), py::kw_only(), py::arg("goal_xy") = py::none(),
        py::arg("goal_xyz") = py::none(), py::arg("goal_pose") = py::none(),
        py::arg("goal_tolerance") = py::none(), py::arg("orientation_tolerance") = py::none(),
        py::arg("task") = py::none(), py::arg("planner") = "astar", py::arg("weight") = py::none(),
        py::arg("initial_weight") = py::none(), py::arg("weight_step") = py::none(),
        py::arg("units") = py::none(), py::arg("checks_per_step") = Lattice::kDefaultChecksPerStep,
        py::arg("checker") = "native", py::arg("cost") = "unit", py::arg("smoothness") = py::none(),
        py::arg("heuristic") = "prefix",
        py::arg("escalate_after") = static_cast<long>(PrefixEscalation{}.after),
        py::arg("one_way") = false, py::arg("shortcut") = true, py::arg("time_limit") = 60.0,
        py::arg("max_expansions") = py::none(), py::arg("memory_limit") = py::none(),
        R"doc(Plans one task on the lattice, as `mpm plan` does, and returns an mpm.Plan.

start, goal: radians, snapped to the lattice (RuntimeWarning when a joint moves by more
than 1e-6 rad); or goal_xy=(x, y) metres with goal_tolerance (default 0.05); or
goal_xyz=(x, y, z) with goal_tolerance; or goal_pose=(x, y, z, qw, qx, qy, qz) (the site's
world orientation, normalised; zero or NaN raises ValueError) with goal_tolerance and
orientation_tolerance (radians, default 0.1); or
task=an mpm.Task (its lattice values as they are, units from its set).
planner: 'astar' (w = 1), 'wastar' (weight default 2), 'lazy-astar', 'arastar' or
'lazy-arastar' (ARA*: initial_weight, default 3, lowered by weight_step, default 0.5, down
to the proven optimum; every solution in Plan.solutions); units: steps per
turn (default 256, even); checks_per_step (default 8); checker 'native' or 'mujoco';
cost 'unit' or 'smooth' (smoothness, default 1); heuristic 'prefix' or 'l1';
escalate_after (expansions, 0 never); one_way; shortcut (WA* paths); time_limit
(seconds, default 60, None: none); max_expansions; memory_limit (MB, the process).
The option names, defaults and checks are `mpm plan`'s (docs/CLI.md).

Runs without the GIL. Ctrl-C (SIGINT) during the search, on the main thread, stops it
and raises KeyboardInterrupt. Bad arguments raise ValueError; a start or goal in
collision is a Plan with status 'invalid_start' / 'invalid_goal' and a message.)doc");
}

}  // namespace mpm::python
