// mpm bench: lattice and sampling planners on the same tasks, the same space, the same
// MuJoCo validity checker and motion validator, through ompl::tools::Benchmark. One OMPL
// experiment (and one .log) per task; then one SQLite database of all logs by OMPL's own
// ompl_benchmark_statistics, and our summary table and plots.
#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>  // malloc_trim
#endif

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "bench/planner_specs.h"
#include "bench/report.h"
#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "cli/task_files.h"
#include "commands.h"
#include "mpm/bridge/lattice_path_cost.h"
#include "mpm/bridge/spatial_goal_region.h"
#include "mpm/bridge/state_space.h"
#include "mpm/bridge/state_validity_checker.h"
#include "mpm/lattice/lattice.h"

namespace mpm::apps {
namespace {

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;

const char kUsage[] =
    "usage: mpm bench [scene options] --tasks FILE --planners LIST --time-limit S [--runs R]\n"
    "                 [--memory-limit MB] [--shard i/N] [--checks-per-step C] [--seed S]\n"
    "                 [--first N] [--checker native|mujoco] [--motion-check certified|sampled]\n"
    "                 [--progress-period S] [--no-report] --out DIR\n"
    "Runs every planner of LIST on every task of FILE (a task set, or one of the paper's\n"
    ".scen files) with ompl::tools::Benchmark, one OMPL experiment and one log per task, then\n"
    "merges the logs into DIR/results.db with ompl_benchmark_statistics and prints a summary.\n\n"
    "  --planners LIST     comma-separated planners with optional :key=value parameters, e.g.\n"
    "                      lattice-astar,lattice-wastar:weight=2,rrtconnect:range=0.5,prm\n"
    "  --time-limit S      seconds per run (> 0)\n"
    "  --runs R            runs per planner and task (default 1)\n"
    "  --memory-limit MB   per run (default 8192)\n"
    "  --shard i/N         run only the tasks whose index is i modulo N (0 <= i < N)\n"
    "  --checks-per-step C collision checks per lattice step for every planner (default 8)\n"
    "  --checker K         every planner's collision checker: native (default: the native\n"
    "                      planar checker where the model fits it, its answers MuJoCo's;\n"
    "                      else MuJoCo's) or mujoco\n"
    "  --motion-check M    certified (default: motions skip states their clearance proves\n"
    "                      free, the same answers) or sampled (every state checked)\n"
    "  --seed S            OMPL's random seed (default 1)\n"
    "  --first N           only the first N tasks of the set\n"
    "  --progress-period S seconds between the samples of every planner's progress\n"
    "                      properties (best cost over time; default 0.05, OMPL's)\n"
    "  --no-report         write the logs only (for shards: merge and report afterwards)\n"
    "The scene defaults to the one the task set was made for. A task's start_radians and\n"
    "goal_radians, where given, are its exact start and goal. Where the lattice cannot hold\n"
    "the scene, the lattice planners are skipped, each with the lattice's reason.\n"
    "scene options:\n";

struct Shard {
  int index = 0, count = 1;
};

Shard parseShard(const std::optional<std::string>& text) {
  Shard s;
  if (!text) return s;
  const auto slash = text->find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    s.index = std::stoi(text->substr(0, slash), &a);
    s.count = std::stoi(text->substr(slash + 1), &b);
    if (a != slash || b != text->size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw cli::UsageError("--shard: '" + *text + "' is not i/N");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw cli::UsageError("--shard: '" + *text + "' needs 0 <= i < N");
  }
  return s;
}

mujoco::SceneSource benchScene(const cli::Arguments& args, const TaskSet& set) {
  for (const auto& name : cli::sceneOptionNames()) {
    if (name != "site" && args.has(name)) return cli::sceneSource(args);
  }
  mujoco::SceneSource source = cli::sceneSource(args);  // the default scene
  if (!set.scene.scene_file.empty() || !set.scene.robot_file.empty()) {
    source.scene_file = cli::resolvePortablePath(set.scene.scene_file);
    source.robot_file = cli::resolvePortablePath(set.scene.robot_file);
    source.map_file = cli::resolvePortablePath(set.scene.map_file);
  }
  return source;
}

std::string formatDuration(double seconds) {
  std::ostringstream out;
  const int s = static_cast<int>(seconds + 0.5);
  out << s / 3600 << ":" << std::setw(2) << std::setfill('0') << (s / 60) % 60 << ":"
      << std::setw(2) << s % 60;
  return out.str();
}

void saveLog(const ompl::tools::Benchmark& benchmark, const fs::path& path) {
  const fs::path tmp = path.string() + ".tmp";
  if (!benchmark.saveResultsToFile(tmp.c_str())) {
    throw std::runtime_error("cannot write '" + path.string() + "'");
  }
  fs::rename(tmp, path);
}

int runBench(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"tasks",          "planners", "time-limit", "runs",
                                  "memory-limit",   "shard",    "out",        "checks-per-step",
                                  "seed",           "first",    "checker",    "motion-check",
                                  "progress-period"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {"no-report"});
  for (const char* required : {"tasks", "planners", "time-limit", "out"}) {
    if (!args.has(required)) throw cli::UsageError(std::string("--") + required + " is required");
  }
  const double time_limit = args.number("time-limit", 0.0, 0.0, 1e7);
  if (!(time_limit > 0.0)) {
    throw cli::UsageError("--time-limit: " + *args.text("time-limit") + " is not > 0");
  }
  const int runs = static_cast<int>(args.integer("runs", 1, 1, 1000000));
  const double memory_mb = args.number("memory-limit", 8192.0, 1.0, 1e9);
  // Benchmark's sampling thread wakes this often; below a millisecond it would compete
  // with the planner for a core.
  const double progress_period = args.number("progress-period", 0.05, 0.001, 1e7);
  bridge::SpaceOptions space;
  space.checks_per_step =
      static_cast<int>(args.integer("checks-per-step", Lattice::kDefaultChecksPerStep, 1, 1024));
  const int checks = space.checks_per_step;
  space.checker = cli::checkerKind(args);
  try {
    space.motion_check =
        bridge::motionCheckFromName(args.text("motion-check").value_or("certified"));
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("--motion-check: ") + e.what());
  }
  const auto seed = static_cast<std::uint_fast32_t>(args.integer("seed", 1, 1, 4294967295L));
  const Shard shard = parseShard(args.text("shard"));
  const long first = args.integer("first", -1, 1, 1L << 40);
  std::vector<PlannerSpec> specs = parsePlannerList(*args.text("planners"));
  for (const PlannerSpec& spec : specs) {
    for (const char* fixed : {"units", "checks_per_step"}) {
      if (spec.params.count(fixed)) {
        throw cli::UsageError("--planners: " + spec.text + ": " + fixed +
                              " is set for every planner at once (the task set's units, "
                              "--checks-per-step)");
      }
    }
  }
  // Before anything draws a random number, so the logs' seed is the seed used.
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  const std::string tasks_file = *args.text("tasks");
  const TaskSet set = cli::loadTasks(tasks_file);
  const auto scene = mujoco::Scene::load(benchScene(args, set));
  requireCompatible(set, scene->dof(), set.scene.units, tasks_file);
  const int units = set.scene.units;
  const double delta = 2.0 * M_PI / units;
  space.units = units;
  const ob::SpaceInformationPtr si = bridge::makeSpaceInformation(scene, space);
  const std::string checker =
      std::static_pointer_cast<bridge::MujocoStateValidityChecker>(si->getStateValidityChecker())
          ->checker()
          .describe();
  // A scene the lattice cannot hold (too many joints for its key, say) still runs the
  // sampling planners; the lattice planners are left out, each with the lattice's reason.
  std::optional<Lattice> lattice;
  std::string no_lattice;
  try {
    lattice.emplace(units, scene->jointRanges());
  } catch (const std::invalid_argument& e) {
    no_lattice = e.what();
  }
  std::string skipped;
  if (!lattice) {
    std::vector<PlannerSpec> kept;
    for (const PlannerSpec& spec : specs) {
      if (!isLatticePlanner(spec)) {
        kept.push_back(spec);
        continue;
      }
      std::cerr << "mpm bench: skipped " << spec.text << ": " << no_lattice << std::endl;
      skipped += (skipped.empty() ? "" : "; ") + spec.text;
    }
    if (kept.empty()) {
      throw cli::UsageError(
          "--planners: every planner is a lattice planner, and the lattice "
          "cannot hold this scene: " +
          no_lattice);
    }
    specs = kept;
    skipped += ": " + no_lattice;
  }
  if (lattice) cli::requireOnLattice(set, *lattice, tasks_file);
  // The exact start and goal: as the task gives them in radians, else its lattice values.
  auto exact = [&](const std::optional<std::vector<double>>& radians, const LatticeConfig& config,
                   std::size_t index, const char* field) {
    if (radians) return *radians;
    if (!lattice) {
      throw TaskFileError(tasks_file + ": tasks[" + std::to_string(index) + "]." + field +
                          "_radians: missing, and without a lattice (" + no_lattice +
                          ") the lattice values cannot be read");
    }
    return lattice->toRadians(config);
  };
  std::vector<std::vector<double>> starts, goals;
  for (std::size_t i = 0; i < set.tasks.size(); ++i) {
    const TaskRecord& r = set.tasks[i];
    starts.push_back(exact(r.start_radians, r.task.start, i, "start"));
    const auto* cfg = std::get_if<ConfigurationGoal>(&r.task.goal);
    goals.push_back(cfg ? exact(r.goal_radians, cfg->config, i, "goal") : std::vector<double>{});
  }
  // Planners are made once here so that a bad parameter fails before any run.
  for (const PlannerSpec& spec : specs) makePlanner(spec, si);

  const fs::path out = *args.text("out");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw std::runtime_error("cannot create the output folder '" + out.string() +
                             "': " + ec.message());
  }
  std::vector<std::size_t> mine;
  const std::size_t count =
      first > 0 ? std::min<std::size_t>(set.tasks.size(), first) : set.tasks.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (static_cast<int>(i % shard.count) == shard.index) mine.push_back(i);
  }

  const bool show = ::isatty(STDERR_FILENO);
  const auto begin = std::chrono::steady_clock::now();
  std::vector<fs::path> logs;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const TaskRecord& task = set.tasks[mine[k]];
    auto ss = std::make_shared<og::SimpleSetup>(si);
    ob::ScopedState<> start(si->getStateSpace());
    bridge::copyFromJoints(*si->getStateSpace(), starts[mine[k]], start.get());
    std::string kind;
    if (std::holds_alternative<ConfigurationGoal>(task.task.goal)) {
      ob::ScopedState<> goal(si->getStateSpace());
      bridge::copyFromJoints(*si->getStateSpace(), goals[mine[k]], goal.get());
      ss->setStartAndGoalStates(start, goal);
      kind = "cfg";
    } else {
      ss->setStartState(start);
      ss->setGoal(bridge::makeEndEffectorGoal(si, scene, task.task.goal));
      kind = taskKind(task.task.goal);
    }
    ompl::tools::Benchmark benchmark(*ss, "task " + std::to_string(task.id));
    benchmark.addExperimentParameter("task_id", "INTEGER", std::to_string(task.id));
    benchmark.addExperimentParameter("task_kind", "VARCHAR", kind);
    benchmark.addExperimentParameter("tasks_file", "VARCHAR", tasks_file);
    benchmark.addExperimentParameter("scene", "VARCHAR", scene->source().describe());
    benchmark.addExperimentParameter("units", "INTEGER", std::to_string(units));
    benchmark.addExperimentParameter("checks_per_step", "INTEGER", std::to_string(checks));
    benchmark.addExperimentParameter("checker", "VARCHAR", checker);
    benchmark.addExperimentParameter("motion_check", "VARCHAR",
                                     bridge::toString(space.motion_check));
    if (!skipped.empty()) {
      benchmark.addExperimentParameter("skipped_planners", "VARCHAR", skipped);
    }
    if (task.optimal_cost) {
      benchmark.addExperimentParameter("optimal_cost", "REAL", ompl::toString(*task.optimal_cost));
    }
    for (const PlannerSpec& spec : specs) {
      ompl::base::PlannerPtr planner = makePlanner(spec, si);
      // The lattice planners keep the limit themselves, to the millisecond (OMPL's
      // Benchmark polls its own clock every 0.1 s).
      if (isLatticePlanner(spec) && !spec.params.count("time_limit")) {
        planner->params().setParam("time_limit", ompl::toString(time_limit));
      }
      benchmark.addPlanner(planner);
    }
    // Path costs in lattice units, the same measure for every planner: the L1 joint travel
    // of the path. The lattice planners report their raw cost themselves ("lattice_cost");
    // for the others it is OMPL's raw "solution length" (L1 travel in radians, as the
    // compound of SO2 and real joints sums its joints' distances, logged to 6 decimals) over
    // delta. The simplified path is still in the SimpleSetup when this event runs.
    auto last_graph_states = std::make_shared<long long>(0);  // of the run before
    benchmark.setPostRunEvent(
        [delta, units, checks, checker, ss, last_graph_states](
            const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
          // Every run says which checker and resolution it had (the lattice planners say it
          // themselves, from what they planned with).
          run.emplace("checker VARCHAR", checker);
          run.emplace("checks_per_step INTEGER", std::to_string(checks));
          auto states = run.find("graph states INTEGER");
          *last_graph_states = states == run.end() ? 0 : std::stoll(states->second);
          auto length = run.find("solution length REAL");
          if (length == run.end()) return;
          if (!run.count("lattice_cost REAL")) {
            run["lattice_cost REAL"] = ompl::toString(std::stod(length->second) / delta);
          }
          if (run.count("simplified solution length REAL")) {
            run["simplified_lattice_cost REAL"] =
                ompl::toString(bridge::latticePathCost(ss->getSolutionPath(), units));
          }
        });
    // Before a run that follows a large one, outside its timing: consolidate the previous
    // run's garbage. Benchmark frees each run's PlannerData (a state per vertex, in glibc's
    // fastbins) only after the run; the next run's first large malloc then consolidated them
    // inside solve(), which Benchmark charged to that run: 20-130 ms too long in every other
    // run of arm4_cfg task 19 at --time-limit 0.2 (docs/RELIABILITY.md, "Limits").
    // malloc_trim(0) consolidates every arena (the runs' threads have their own), but it
    // also hands the memory back to the kernel, and a run then faults it in again: after
    // every run, the 2-link hard set's lattice A* median went from 12 to 30 ms. Hence only
    // after a run whose graph had at least 10^5 states.
    benchmark.setPreRunEvent([last_graph_states](const ob::PlannerPtr&) {
#if defined(__GLIBC__)
      if (*last_graph_states >= 100000) malloc_trim(0);
#endif
    });
    ompl::tools::Benchmark::Request request(time_limit, memory_mb, runs, progress_period, false,
                                            false, true);
    benchmark.benchmark(request);
    const fs::path log = out / ("task_" + std::to_string(task.id) + ".log");
    saveLog(benchmark, log);
    logs.push_back(log);
    if (show) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
      std::cerr << "\rmpm bench: task " << k + 1 << " / " << mine.size() << ", elapsed "
                << formatDuration(elapsed) << ", remaining ~"
                << formatDuration(elapsed / (k + 1) * (mine.size() - k - 1)) << "   " << std::flush;
    }
  }
  if (show) std::cerr << "\n";
  std::cout << "wrote " << logs.size() << " logs to " << out.string() << std::endl;
  if (args.flag("no-report")) return cli::kExitSolved;
  return runReport(out);
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kBenchCommand{"bench", "benchmark lattice and OMPL planners on a task set", &usage,
                            &runBench};

}  // namespace mpm::apps
