// mpm plan: one task on one scene with the lattice planner.
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/joint_values.h"
#include "cli/output_file.h"
#include "cli/resident_memory.h"
#include "cli/scene_options.h"
#include "commands.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/spatial_goal.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "plan_json.h"

namespace mpm::apps {
namespace {

const char kUsage[] =
    "usage: mpm plan [scene options] --start a,b,... (--goal c,d,... | --goal-xy x,y\n"
    "                [--goal-tolerance E] | --goal-xyz x,y,z [--goal-tolerance E] |\n"
    "                --goal-pose x,y,z,qw,qx,qy,qz [--goal-tolerance E]\n"
    "                [--orientation-tolerance R]) [--planner astar|wastar|lazy-astar|arastar|\n"
    "                lazy-arastar] [--weight W] [--initial-weight W] [--weight-step D]\n"
    "                [--units U] [--checks-per-step C] [--cost unit|smooth] [--smoothness c]\n"
    "                [--heuristic prefix|l1] [--escalate-after N] [--one-way] [--no-shortcut]\n"
    "                [--time-limit S] [--max-expansions N] [--memory-limit MB] [--json]\n"
    "                [--checker native|mujoco] [--path-out FILE]\n"
    "Plans on the lattice of joint angles (U steps per turn) from --start to a goal\n"
    "configuration (--goal, radians), an end-effector point in the plane (--goal-xy,\n"
    "metres) or in space (--goal-xyz), or a point and an orientation (--goal-pose: the\n"
    "site's world quaternion w,x,y,z, normalised if not unit; zero or NaN is an error).\n"
    "Angles are snapped to the nearest lattice value.\n\n"
    "  --planner P           astar (default, w = 1), wastar (default w = 2), lazy-astar,\n"
    "                        arastar (ARA*: a first path at --initial-weight, then better\n"
    "                        ones at weights --weight-step lower, down to the optimum at\n"
    "                        w = 1 or the time limit; every one in the JSON's solutions),\n"
    "                        lazy-arastar (ARA*, edges checked when popped)\n"
    "  --weight W            heuristic weight >= 1\n"
    "  --initial-weight W    ARA*'s first weight >= 1 (default 3)\n"
    "  --weight-step D       how much ARA*'s weight falls per iteration, > 0 (default 0.5)\n"
    "  --units U             lattice steps per full turn, even, >= 4 (default 256)\n"
    "  --checks-per-step C   collision checks per unit move (default 8)\n"
    "  --checker K           native (default: the native planar checker where the model\n"
    "                        fits it, its answers MuJoCo's; else MuJoCo's) or mujoco\n"
    "  --cost M              unit (default) or smooth: 1 + c |a - previous a|_1\n"
    "  --smoothness c        c >= 0 for --cost smooth (default 1)\n"
    "  --heuristic H         prefix (default: cfg goals, the joint distance around where\n"
    "                        the links nearest the base collide; xy goals on lattices of\n"
    "                        up to 2^18 configurations, the moves to the nearest goal\n"
    "                        configuration around the same) or l1 (the joint distance;\n"
    "                        xy: the end effector's straight distance); the same optimal\n"
    "                        cost either way\n"
    "  --escalate-after N    cfg goals on arms of 4+ joints: start over with the prefix\n"
    "                        over three joints after N expansions (default 262144; 0\n"
    "                        never); its set-up costs up to a second, and it cuts the\n"
    "                        expansions of hard tasks several times; the second search\n"
    "                        runs from both ends in turns, the first to end answering\n"
    "  --one-way             start over forward only (at w = 1 the same cost; the other\n"
    "                        way's turns saved where the forward search is the faster)\n"
    "  --no-shortcut         keep a WA* path as the search found it (default: shortcut it\n"
    "                        on the lattice, every move checked as the search checks them;\n"
    "                        A* paths are optimal and never shortcut)\n"
    "  --goal-tolerance E    xy, xyz or pose goal radius in metres (default 0.05)\n"
    "  --orientation-tolerance R  pose goal: the largest angle in radians of the rotation\n"
    "                        from the site's orientation to the goal's (default 0.1)\n"
    "  --time-limit S        wall-clock seconds (default 60)\n"
    "  --max-expansions N    stop after N expansions\n"
    "  --memory-limit MB     stop the search (memory_limit) before the process would hold\n"
    "                        more than MB megabytes\n"
    "  --json                print one JSON object instead of a summary\n"
    "  --path-out FILE       also write that JSON object to FILE\n"
    "scene options:\n";

struct PlannerChoice {
  bool lazy;
  double weight;  ///< ARA*: its initial weight
  std::string name;
  bool anytime = false;
  double weight_step = AnytimeOptions::kDefaultWeightStep;
};

PlannerChoice choosePlanner(const cli::Arguments& args) {
  const std::string name = args.text("planner").value_or("astar");
  PlannerChoice p{false, 1.0, name};
  if (name == "astar") {
    if (args.has("weight")) {
      throw cli::UsageError("--planner astar is w = 1: use --planner wastar for --weight");
    }
  } else if (name == "wastar") {
    p.weight = args.number("weight", 2.0, 1.0, 1e9);
  } else if (name == "lazy-astar") {
    p.lazy = true;
    p.weight = args.number("weight", 1.0, 1.0, 1e9);
  } else if (name == "arastar" || name == "lazy-arastar") {
    if (args.has("weight")) {
      throw cli::UsageError("--planner " + name + " lowers its weight: use --initial-weight");
    }
    p.lazy = name == "lazy-arastar";
    p.anytime = true;
    p.weight = args.number("initial-weight", AnytimeOptions::kDefaultInitialWeight, 1.0, 1e9);
    p.weight_step = args.number("weight-step", AnytimeOptions::kDefaultWeightStep, 1e-9, 1e9);
  } else {
    throw cli::UsageError("--planner: unknown planner '" + name +
                          "' (expected astar, wastar, lazy-astar, arastar or lazy-arastar)");
  }
  if (!p.anytime && (args.has("initial-weight") || args.has("weight-step"))) {
    throw cli::UsageError("--initial-weight and --weight-step apply to --planner arastar only");
  }
  return p;
}

LatticeConfig snapped(const Lattice& lattice, const std::vector<double>& q, const char* what) {
  std::vector<JointRange> joints;
  for (std::size_t i = 0; i < lattice.dof(); ++i) joints.push_back(lattice.joint(i));
  if (const std::string problem = cli::jointValuesProblem(q, joints, Lattice::kRangeSlack);
      !problem.empty()) {
    throw cli::UsageError(std::string("--") + what + ": " + problem);
  }
  std::vector<cli::Snap> moved;
  LatticeConfig c;
  try {
    c = cli::snapToLattice(lattice, q, moved);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--") + what + ": " + e.what());
  }
  for (const cli::Snap& m : moved) {
    std::cerr << "mpm plan: warning: --" << what << " joint " << m.joint << " snapped from "
              << m.from << " to " << m.to << " rad (lattice step " << lattice.delta() << ")\n";
  }
  return c;
}

void printSummary(std::ostream& out, const LatticePlan& plan, const PlannerChoice& planner,
                  int checks) {
  const SearchStats& s = plan.search.stats;
  out << toString(plan.search.status);
  if (plan.search.status == SearchStatus::kSolved) {
    out << ": cost " << plan.search.cost << " in " << plan.path.size() - 1 << " moves";
  } else {
    out << ": " << plan.message;
  }
  out << "\nplanner " << planner.name;
  if (planner.anytime) {
    out << " (w = " << planner.weight << " down by " << planner.weight_step << ", last "
        << plan.weight << (plan.proven_optimal ? ", proven optimal" : ", not proven optimal")
        << "), ";
  } else {
    out << " (w = " << planner.weight << "), ";
  }
  out << checks << " checks per step\n";
  for (const AnytimeSolution& a : plan.solutions) {
    out << "  solution at w = " << a.weight << ": cost " << a.cost << " (bound " << a.bound << "), "
        << a.expansions << " expansions, " << a.time_ms << " ms\n";
  }
  out << "expansions " << s.expansions << ", generated " << s.generated << ", edge evaluations "
      << s.edge_evaluations << ", collision checks " << s.collision_checks << "\n"
      << "time " << s.time_total_ms << " ms (collision checking " << s.time_edge_checks_ms
      << " ms), search memory " << s.memory_bytes / 1024 << " KiB\n";
  if (plan.escalated) {
    out << "started over with the prefix heuristic over more joints (--escalate-after); the "
           "counts add up all runs\n";
  }
  if (plan.backward) out << "found by the search from the goal (--one-way: forward only)\n";
  if (const auto& sc = plan.shortcut) {
    out << "shortcut: cost " << sc->cost_before << " -> " << sc->cost_after << " (" << sc->shortcuts
        << " sub-paths replaced), " << sc->edges_checked << " edges checked, "
        << sc->collision_checks << " collision checks, " << sc->time_ms << " ms\n";
  }
}

// The one goal option given; a usage error if none or several are.
const char* goalOption(const cli::Arguments& args) {
  const char* given = nullptr;
  int count = 0;
  for (const char* option : {"goal", "goal-xy", "goal-xyz", "goal-pose"}) {
    if (args.has(option)) {
      given = option;
      ++count;
    }
  }
  if (count != 1) {
    throw cli::UsageError("give exactly one of --goal, --goal-xy, --goal-xyz and --goal-pose");
  }
  return given;
}

Goal goalOf(const cli::Arguments& args, const std::string& option, const Lattice& lattice) {
  if (option == "goal") return ConfigurationGoal{snapped(lattice, *args.numbers("goal"), "goal")};
  const std::vector<double> v = *args.numbers(option);
  const double tolerance =
      args.number("goal-tolerance", EndEffectorGoal::kDefaultTolerance, 0.0, 1e3);
  if (option == "goal-xy") {
    if (v.size() != 2) throw cli::UsageError("--goal-xy takes two numbers: x,y");
    return EndEffectorGoal{v[0], v[1], tolerance};
  }
  if (option == "goal-xyz") {
    if (v.size() != 3) throw cli::UsageError("--goal-xyz takes three numbers: x,y,z");
    return PositionGoal{v[0], v[1], v[2], tolerance};
  }
  if (v.size() != 7) throw cli::UsageError("--goal-pose takes seven numbers: x,y,z,qw,qx,qy,qz");
  PoseGoal pose{
      v[0],
      v[1],
      v[2],
      tolerance,
      {v[3], v[4], v[5], v[6]},
      args.number("orientation-tolerance", PoseGoal::kDefaultOrientationTolerance, 0.0, M_PI)};
  try {
    return validated(pose, "--goal-pose " + *args.text("goal-pose"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
}

int runPlan(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"start",
                                  "goal",
                                  "goal-xy",
                                  "goal-tolerance",
                                  "goal-xyz",
                                  "goal-pose",
                                  "orientation-tolerance",
                                  "planner",
                                  "weight",
                                  "units",
                                  "checks-per-step",
                                  "cost",
                                  "smoothness",
                                  "time-limit",
                                  "max-expansions",
                                  "memory-limit",
                                  "path-out",
                                  "heuristic",
                                  "escalate-after",
                                  "checker",
                                  "initial-weight",
                                  "weight-step"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {"json", "no-shortcut", "one-way"});

  const PlannerChoice planner = choosePlanner(args);
  const int units = static_cast<int>(args.integer("units", Lattice::kDefaultUnits, 4, 1 << 16));
  if (units % 2 != 0) throw cli::UsageError("--units: " + std::to_string(units) + " is not even");
  const int checks =
      static_cast<int>(args.integer("checks-per-step", Lattice::kDefaultChecksPerStep, 1, 1024));
  const std::string cost_name = args.text("cost").value_or("unit");
  if (cost_name == "unit" && args.has("smoothness")) {
    throw cli::UsageError("--smoothness applies to --cost smooth only");
  }
  const double smoothness = args.number("smoothness", 1.0, 0.0, 1e9);
  CostModel cost = CostModel::unit();
  try {
    cost = CostModel::fromName(cost_name, smoothness);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--cost: ") + e.what());
  }
  const bool prefix_heuristic = args.prefixHeuristic();
  const std::string heuristic = prefix_heuristic ? "prefix" : "l1";
  const double time_limit = args.number("time-limit", 60.0, 0.0, 1e7);
  const long max_expansions = args.integer("max-expansions", -1, 1, 1L << 62);
  const double memory_mb = args.number("memory-limit", 0.0, 1.0, 1e9);
  const long escalate_after =
      args.integer("escalate-after", static_cast<long>(PrefixEscalation{}.after), 0, 1L << 62);
  if (!args.has("start")) throw cli::UsageError("--start is required");
  const char* goal_option = goalOption(args);
  if (args.has("goal-tolerance") && std::string(goal_option) == "goal") {
    throw cli::UsageError("--goal-tolerance applies to --goal-xy, --goal-xyz and --goal-pose only");
  }
  if (args.has("orientation-tolerance") && std::string(goal_option) != "goal-pose") {
    throw cli::UsageError("--orientation-tolerance applies to --goal-pose only");
  }

  const mujoco::CheckerKind checker_kind = cli::checkerKind(args);
  if (auto out = args.text("path-out")) cli::requireWritable(*out);

  const auto scene = mujoco::Scene::load(cli::sceneSource(args));
  const Lattice lattice = cli::latticeOf(*scene, units);
  LatticeTask task;
  task.start = snapped(lattice, *args.numbers("start"), "start");
  task.goal = goalOf(args, goal_option, lattice);

  LatticePlannerOptions options;
  options.problem.checks_per_step = checks;
  options.problem.cost = cost;
  options.problem.prefix_heuristic = prefix_heuristic;
  options.escalation.after = static_cast<std::uint64_t>(escalate_after);
  options.escalation.both_directions = !args.flag("one-way");
  options.shortcut = !args.flag("no-shortcut");
  options.search.weight = planner.anytime ? 1.0 : planner.weight;
  options.search.lazy = planner.lazy;
  options.anytime.enabled = planner.anytime;
  options.anytime.initial_weight = planner.weight;
  options.anytime.weight_step = planner.weight_step;
  if (max_expansions > 0)
    options.search.max_expansions = static_cast<std::uint64_t>(max_expansions);
  options.search.deadline = deadlineIn(time_limit);

  const mujoco::CheckerChoice checker_choice = mujoco::chooseChecker(*scene, checker_kind);
  const std::unique_ptr<ArmChecker> checker = mujoco::makeArmChecker(scene, checker_choice.used);
  // --memory-limit bounds the process: what it holds now (MuJoCo's model and data, the
  // libraries) leaves the rest to the search, which never passes its share.
  if (memory_mb > 0) {
    const auto limit = static_cast<std::uint64_t>(memory_mb * 1048576.0);
    const std::uint64_t resident = cli::residentBytes();
    options.search.max_memory_bytes = limit > resident ? limit - resident : 0;
  }
  const LatticePlan plan = planOnLattice(lattice, *checker, scene->reach(), task, options);

  nlohmann::ordered_json j = planToJson(lattice, plan);
  const nlohmann::ordered_json request = requestToJson(
      scene->source().describe(), planner.name, lattice, checker_choice.describe(), options, task);
  j["request"] = request;
  const std::string text = formatJson(j);
  if (auto out = args.text("path-out")) cli::writeFileAtomically(*out, text);
  // A start or goal in collision or out of reach is bad input as well as an outcome: say
  // which option on stderr too, where the other bad inputs are reported.
  if (plan.search.status == SearchStatus::kInvalidStart) {
    std::cerr << "mpm plan: --start " << *args.text("start") << ": " << plan.message << "\n";
  } else if (plan.search.status == SearchStatus::kInvalidGoal) {
    std::cerr << "mpm plan: --" << goal_option << " " << *args.text(goal_option) << ": "
              << plan.message << "\n";
  }
  if (args.flag("json")) {
    std::cout << text;
  } else {
    printSummary(std::cout, plan, planner, checks);
  }
  return cli::exitCodeOf(plan.search.status);
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kPlanCommand{"plan", "plan one task with the lattice planner", &usage, &runPlan};

}  // namespace mpm::apps
