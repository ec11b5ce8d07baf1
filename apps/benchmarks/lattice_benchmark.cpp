// mpm_lattice_benchmark: the lattice planners alone (no OMPL), for docs/PERFORMANCE.md.
// Either draws `--count` random solvable tasks (seeded; "solvable" is decided by A*
// exhausting the lattice, never by a time limit) or reads `--tasks FILE` (a task set or one
// of the paper's .scen files), and times A*, WA* and Lazy A* on them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "cli/task_files.h"
#include "cli/tool_main.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/tasks/task_generator.h"

namespace {

using namespace mpm;

const char kUsage[] =
    "usage: mpm_lattice_benchmark [scene options] [--count N] [--seed S] [--units U]\n"
    "                             [--checks-per-step C] [--kind cfg|xy] [--planners LIST]\n"
    "                             [--tasks FILE [--first N]] [--time-limit S]\n"
    "                             [--heuristic prefix|l1] [--prefix-cells N]\n"
    "                             [--escalate-after N] [--one-way] [--no-shortcut]\n"
    "  --tasks FILE: a task set (.json) or a paper task file (.scen) instead of random tasks\n"
    "  --first N: only the first N tasks of FILE\n"
    "  LIST: comma-separated from astar, wastarW (W >= 1, e.g. wastar2, wastar5), lazy-astar\n"
    "        (default: astar,wastar2,wastar10,lazy-astar)\n"
    "  --heuristic: the heuristic, as mpm plan's (default prefix)\n"
    "  --prefix-cells N: the prefix lattice's largest size (default 2^18: two joints at 256\n"
    "        units; 2^25 covers three, 256 x 257 x 257 cells)\n"
    "  --escalate-after N: start a cfg search over with the prefix over three joints after N\n"
    "        expansions (default 2^18, as mpm plan; 0 never)\n"
    "  --one-way: start over forward only, not from both ends in turns (mpm plan --one-way)\n"
    "  --no-shortcut: keep WA*'s paths as the search found them (mpm plan --no-shortcut)\n";

struct PlannerSpec {
  std::string name;
  double weight;
  bool lazy;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double pos = p * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v.back();
}

int run(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"count", "seed",      "units",        "checks-per-step",
                                  "kind",  "planners",  "tasks",        "time-limit",
                                  "first", "heuristic", "prefix-cells", "escalate-after"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {"no-shortcut", "one-way"});
  const int count = static_cast<int>(args.integer("count", 200, 1, 1000000));
  const auto seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1L << 62));
  const int units = static_cast<int>(args.integer("units", Lattice::kDefaultUnits, 4, 1 << 16));
  const int checks =
      static_cast<int>(args.integer("checks-per-step", Lattice::kDefaultChecksPerStep, 1, 1024));
  const std::string kind = args.text("kind").value_or("cfg");
  const double time_limit = args.number("time-limit", 30.0, 1e-3, 1e6);
  if (kind != "cfg" && kind != "xy") throw cli::UsageError("--kind: expected cfg or xy");

  const bool prefix_heuristic = args.prefixHeuristic();
  const std::string heuristic = prefix_heuristic ? "prefix" : "l1";
  std::vector<PlannerSpec> planners;
  std::stringstream list(args.text("planners").value_or("astar,wastar2,wastar10,lazy-astar"));
  for (std::string name; std::getline(list, name, ',');) {
    if (name == "astar" || name == "lazy-astar") {
      planners.push_back({name, 1.0, name == "lazy-astar"});
      continue;
    }
    const std::string prefix = "wastar";
    double weight = 0.0;
    std::size_t used = 0;
    try {
      if (name.rfind(prefix, 0) == 0) weight = std::stod(name.substr(prefix.size()), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != name.size() - prefix.size() || !std::isfinite(weight) ||
        !(weight >= 1.0)) {
      throw cli::UsageError("--planners: unknown planner '" + name +
                            "' (astar, lazy-astar, or wastarW with a weight W >= 1)");
    }
    planners.push_back({name, weight, false});
  }

  const auto scene = mujoco::Scene::load(cli::sceneSource(args));
  const Lattice lattice(units, scene->jointRanges());
  auto checker = mujoco::makeArmChecker(scene);
  LatticePlannerOptions base;
  base.problem.checks_per_step = checks;
  base.problem.prefix_heuristic = prefix_heuristic;
  base.problem.prefix_cells = static_cast<std::size_t>(
      args.integer("prefix-cells", static_cast<long>(base.problem.prefix_cells), 1, 1L << 31));
  base.escalation.after = static_cast<std::uint64_t>(
      args.integer("escalate-after", static_cast<long>(base.escalation.after), 0, 1L << 62));
  base.escalation.both_directions = !args.flag("one-way");
  base.shortcut = !args.flag("no-shortcut");

  // The tasks, and the optimum of each where known (A* at w = 1 otherwise).
  std::vector<TaskRecord> tasks;
  std::string origin;
  if (auto file = args.text("tasks")) {
    TaskSet set = cli::loadTasks(*file);
    requireCompatible(set, scene->dof(), units, *file);
    tasks = set.tasks;
    origin = *file;
    if (args.text("first")) {
      const auto first = static_cast<std::size_t>(args.integer("first", 1, 1, 1000000));
      if (first < tasks.size()) {
        tasks.resize(first);
        origin += ", the first " + std::to_string(first);
      }
    }
  } else {
    if (args.text("first")) throw cli::UsageError("--first: only with --tasks");
    TaskGeneratorOptions generate;
    generate.kind = kind == "xy" ? GoalKind::kXy : GoalKind::kCfg;
    generate.count = count;
    generate.seed = seed;
    generate.solvable = true;
    generate.checks_per_step = checks;
    tasks = generateTasks(lattice, *checker, scene->reach(), generate);
    origin =
        std::to_string(count) + " random solvable " + kind + " tasks, seed " + std::to_string(seed);
  }
  std::cout << "scene: " << scene->source().describe() << "\ntasks: " << origin << " ("
            << tasks.size() << "), units " << units << ", " << checks
            << " checks per step, time limit " << time_limit << " s, heuristic " << heuristic
            << ", checker: "
            << (dynamic_cast<mujoco::PlanarArmChecker*>(checker.get()) ? "native planar" : "MuJoCo")
            << "\n\n";
  std::cout << std::left << std::setw(12) << "planner" << std::right << std::setw(9) << "solved"
            << std::setw(10) << "median ms" << std::setw(10) << "mean ms" << std::setw(10)
            << "p90 ms" << std::setw(10) << "max ms" << std::setw(12) << "mean exp" << std::setw(12)
            << "exp/s" << std::setw(14) << "checks/s" << std::setw(12) << "cost/opt"
            << "\n";
  for (const PlannerSpec& p : planners) {
    LatticePlannerOptions options = base;
    options.search.weight = p.weight;
    options.search.lazy = p.lazy;
    std::vector<double> ms;
    double expansions = 0, checks_total = 0, check_ms = 0, ratio = 0;
    int solved = 0, with_optimum = 0, invalid = 0;
    // The shortcut's share, over the solved tasks whose path it shortcut.
    std::vector<double> shortcut_ms;
    double raw_ratio = 0, shortcut_ratio = 0, shortcut_edges = 0, shortcut_checks = 0;
    int shortcut_with_optimum = 0;
    for (TaskRecord& r : tasks) {
      const auto begin = std::chrono::steady_clock::now();
      options.search.deadline = deadlineIn(time_limit);
      const LatticePlan plan = planOnLattice(lattice, *checker, scene->reach(), r.task, options);
      const double elapsed =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
              .count();
      const SearchStatus status = plan.search.status;
      if (status == SearchStatus::kInvalidStart || status == SearchStatus::kInvalidGoal) {
        ++invalid;  // e.g. a paper task that collides with our capsule links
        continue;
      }
      ms.push_back(elapsed);
      expansions += plan.search.stats.expansions;
      checks_total += plan.search.stats.collision_checks;
      check_ms += plan.search.stats.time_edge_checks_ms;
      if (status != SearchStatus::kSolved) continue;
      ++solved;
      if (!r.optimal_cost && p.weight == 1.0 && !p.lazy) r.optimal_cost = plan.search.cost;
      if (r.optimal_cost) {
        ratio += plan.search.cost / *r.optimal_cost;
        ++with_optimum;
      }
      if (const auto& sc = plan.shortcut) {
        shortcut_ms.push_back(sc->time_ms);
        shortcut_edges += sc->edges_checked;
        shortcut_checks += sc->collision_checks;
        if (r.optimal_cost) {
          raw_ratio += sc->cost_before / *r.optimal_cost;
          shortcut_ratio += sc->cost_after / *r.optimal_cost;
          ++shortcut_with_optimum;
        }
      }
    }
    if (ms.empty()) {
      std::cout << p.name << ": no valid task\n";
      continue;
    }
    const double total_ms = std::accumulate(ms.begin(), ms.end(), 0.0);
    std::ostringstream solved_text;
    solved_text << solved << "/" << ms.size();
    std::cout << std::left << std::setw(12) << p.name << std::right << std::setw(9)
              << solved_text.str() << std::fixed << std::setprecision(2) << std::setw(10)
              << percentile(ms, 0.5) << std::setw(10) << total_ms / ms.size() << std::setw(10)
              << percentile(ms, 0.9) << std::setw(10) << *std::max_element(ms.begin(), ms.end())
              << std::setprecision(0) << std::setw(12) << expansions / ms.size() << std::setw(12)
              << expansions / (total_ms / 1000) << std::setw(14)
              << (check_ms > 0 ? checks_total / (check_ms / 1000) : 0.0) << std::setprecision(4)
              << std::setw(12) << (with_optimum ? ratio / with_optimum : 0.0);
    if (invalid) std::cout << "  (" << invalid << " tasks with a colliding start or goal skipped)";
    std::cout << "\n";
    if (!shortcut_ms.empty()) {
      const double paths = static_cast<double>(shortcut_ms.size());
      std::cout << "  shortcut of " << shortcut_ms.size() << " paths: cost/opt "
                << (shortcut_with_optimum ? raw_ratio / shortcut_with_optimum : 0.0) << " -> "
                << (shortcut_with_optimum ? shortcut_ratio / shortcut_with_optimum : 0.0)
                << ", median " << std::setprecision(3) << percentile(shortcut_ms, 0.5)
                << " ms, mean " << std::setprecision(0) << shortcut_edges / paths
                << " edges checked, " << shortcut_checks / paths << " collision checks\n";
    }
  }
  std::cout << "times over all valid tasks (an unsolved one counts with the time it ran), the "
               "shortcut included; cost/opt over solved tasks with a known optimum\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return mpm::cli::toolMain("mpm_lattice_benchmark", kUsage, argc, argv, run);
}
