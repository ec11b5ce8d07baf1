// mpm tasks: generate a reproducible task set for a scene.
#include <unistd.h>

#include <cmath>
#include <iostream>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/output_file.h"
#include "cli/scene_options.h"
#include "commands.h"
#include "mpm/lattice/lattice.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/tasks/task_generator.h"

namespace mpm::apps {
namespace {

const char kUsage[] =
    "usage: mpm tasks [scene options] --kind cfg|xy|xyz|pose --count N --seed S [--solvable]\n"
    "                 [--hardest-of M] [--units U] [--checks-per-step C]\n"
    "                 [--goal-tolerance E] [--orientation-tolerance R] [--search-weight W]\n"
    "                 --out FILE\n"
    "Draws random collision-free starts and goals (cfg: goal configurations; xy: goal points\n"
    "uniform in the disc the arm reaches; xyz and pose: the site's position, or position and\n"
    "orientation, at a random collision-free configuration of the continuous joint space)\n"
    "and writes them as a task set (JSON, see docs/TASKS.md). The same seed gives the same\n"
    "file on any machine.\n\n"
    "  --solvable        keep only tasks A* (w = 1) solves, found by exhausting the lattice\n"
    "  --hardest-of M    draw M solvable tasks, keep the N that took A* most expansions\n"
    "  --units U         lattice steps per turn (default 256)\n"
    "  --checks-per-step C  collision checks per move when deciding solvability (default 8)\n"
    "  --goal-tolerance E   xy, xyz and pose goal radius (default 0.05)\n"
    "  --orientation-tolerance R  pose goals: largest angle to the orientation, radians\n"
    "                       (default 0.1)\n"
    "  --search-weight W    decide solvability with WA* at W (default 1 = A*, which also\n"
    "                       records each task's optimal cost; W > 1 is faster for 4 links)\n"
    "scene options:\n";

int runTasks(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"kind",           "count",
                                  "seed",           "hardest-of",
                                  "units",          "checks-per-step",
                                  "goal-tolerance", "out",
                                  "search-weight",  "orientation-tolerance"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {"solvable"});
  const std::string kind = args.text("kind").value_or("");
  if (kind != "cfg" && kind != "xy" && kind != "xyz" && kind != "pose") {
    throw cli::UsageError("--kind: expected cfg, xy, xyz or pose, got '" + kind + "'");
  }
  if (args.has("orientation-tolerance") && kind != "pose") {
    throw cli::UsageError("--orientation-tolerance applies to --kind pose only");
  }
  if (!args.has("count")) throw cli::UsageError("--count is required");
  if (!args.has("out")) throw cli::UsageError("--out is required");
  TaskGeneratorOptions options;
  options.kind = parseGoalKind(kind);
  options.count = static_cast<int>(args.integer("count", 0, 1, 10000000));
  options.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1L << 62));
  options.solvable = args.flag("solvable");
  options.hardest_of = static_cast<int>(args.integer("hardest-of", 0, 1, 100000000));
  if (options.hardest_of > 0 && options.hardest_of < options.count) {
    throw cli::UsageError("--hardest-of " + std::to_string(options.hardest_of) +
                          " is smaller than --count " + std::to_string(options.count));
  }
  options.checks_per_step =
      static_cast<int>(args.integer("checks-per-step", Lattice::kDefaultChecksPerStep, 1, 1024));
  options.tolerance = args.number("goal-tolerance", EndEffectorGoal::kDefaultTolerance, 0.0, 1e3);
  options.orientation_tolerance =
      args.number("orientation-tolerance", PoseGoal::kDefaultOrientationTolerance, 0.0, M_PI);
  options.search_weight = args.number("search-weight", 1.0, 1.0, 1e9);
  if (options.hardest_of > 0 && options.search_weight != 1.0) {
    throw cli::UsageError("--hardest-of ranks by A* expansions: it needs --search-weight 1");
  }
  const int units = static_cast<int>(args.integer("units", Lattice::kDefaultUnits, 4, 1 << 16));
  if (units % 2) throw cli::UsageError("--units: " + std::to_string(units) + " is not even");
  // No lattice configuration puts the end effector exactly on a random point: the generator
  // would search for a solvable task forever.
  if (options.kind != GoalKind::kCfg && options.solvable && options.tolerance == 0.0) {
    throw cli::UsageError("--goal-tolerance: 0 with --kind " + kind +
                          " --solvable: no task is solvable");
  }
  cli::requireWritable(*args.text("out"));

  const mujoco::SceneSource source = cli::sceneSource(args);
  const auto scene = mujoco::Scene::load(source);
  const Lattice lattice = cli::latticeOf(*scene, units);
  const auto checker = mujoco::makeArmChecker(scene);
  const bool show = ::isatty(STDERR_FILENO);
  if (show) {
    options.progress = [](int done, int wanted) {
      std::cerr << "\rmpm tasks: " << done << " / " << wanted << std::flush;
    };
  }

  TaskSet set;
  mujoco::SceneSource recorded = source;
  recorded.robot_file = cli::portablePath(source.robot_file);
  recorded.map_file = cli::portablePath(source.map_file);
  recorded.scene_file = cli::portablePath(source.scene_file);
  set.scene.description = recorded.describe();
  set.scene.robot_file = recorded.robot_file;
  set.scene.map_file = recorded.map_file;
  set.scene.scene_file = recorded.scene_file;
  set.scene.joints = scene->dof();
  set.scene.units = units;
  set.generator.kind = kind;
  set.generator.count = options.count;
  set.generator.seed = options.seed;
  set.generator.solvable = options.solvable || options.hardest_of > 0;
  set.generator.hardest_of = options.hardest_of;
  if (options.hardest_of > 0) set.generator.measure = "astar_expansions";
  set.generator.checks_per_step = options.checks_per_step;
  set.generator.search_weight = options.search_weight;
  set.tasks = generateTasks(lattice, *checker, scene->reach(), options);
  if (show) std::cerr << "\n";
  cli::writeFileAtomically(*args.text("out"), toJson(set));
  std::cout << "wrote " << set.tasks.size() << " " << kind << " tasks to " << *args.text("out")
            << "\n";
  return cli::kExitSolved;
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kTasksCommand{"tasks", "generate a reproducible task set", &usage, &runTasks};

}  // namespace mpm::apps
