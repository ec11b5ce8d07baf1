// mpm cspace: the configuration space of two joints as an image, with the elementary
// solutions of a task set (the source paper's Table 1 measure) and planned paths over it.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/joint_values.h"
#include "cli/output_file.h"
#include "cli/scene_options.h"
#include "cli/task_files.h"
#include "commands.h"
#include "mpm/lattice/lattice.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/render/cspace.h"
#include "mpm/render/cspace_figure.h"
#include "mpm/render/elementary_solution.h"
#include "mpm/render/png_codec.h"
#include "mpm/tasks/task_set.h"
#include "plan_reader.h"

namespace mpm::apps {
namespace {

const char kUsage[] =
    "usage: mpm cspace [scene options] [--units U] [--checks-per-step C] [--tasks FILE]\n"
    "                  [--path PLAN.json | --paths DIR] [--joints i,j] [--slice q1,q2,...]\n"
    "                  [--cell P] --out F.png\n"
    "Draws the configuration space of two joints (for a longer arm, a slice: the others\n"
    "held at --slice): one cell per lattice configuration, the first joint across, the second\n"
    "down (smallest value at the top), free cells light and colliding ones dark, framed, with\n"
    "the joints' names, ticks every pi/2 and a title saying which joints and where the others\n"
    "are; a wrapping joint spans two periods, [-2 pi, 2 pi), with lines at +-pi.\n"
    "Over it: each cfg task's elementary solution (joint 1 turned to its goal the short\n"
    "way, then joint 2, ...) green when free and orange when it collides, and planned paths\n"
    "in blue. With --tasks, prints the share of tasks whose elementary solution collides.\n\n"
    "  --units U          lattice steps per turn (default: the task set's, else 256)\n"
    "  --checks-per-step C  checks per unit move of an elementary solution (default 8)\n"
    "  --tasks FILE       a task set (mpm tasks) or one of the paper's .scen files\n"
    "  --path PLAN.json   a plan `mpm plan --path-out` wrote; --paths DIR: every *.json in DIR\n"
    "  --joints i,j       the two joints drawn, numbered from 1 (default 1,2)\n"
    "  --slice q1,...     radians: where the other joints are (default all zeros)\n"
    "  --cell P           pixels per configuration (default 2)\n"
    "scene options:\n";

std::pair<std::size_t, std::size_t> jointsOption(const cli::Arguments& args, std::size_t dof) {
  const std::vector<double> j = args.numbers("joints").value_or(std::vector<double>{1, 2});
  if (j.size() != 2) throw cli::UsageError("--joints takes two joint numbers: i,j");
  for (double v : j) {
    if (v != std::floor(v) || v < 1 || v > static_cast<double>(dof)) {
      throw cli::UsageError("--joints: '" + args.text("joints").value_or("") +
                            "': joint numbers run from 1 to " + std::to_string(dof));
    }
  }
  if (j[0] == j[1]) throw cli::UsageError("--joints: the two joints must differ");
  return {static_cast<std::size_t>(j[0]) - 1, static_cast<std::size_t>(j[1]) - 1};
}

// "joint 2 elbow"; "joint 2" when the name says no more ("", "joint2", "joint_2").
std::string jointName(const mujoco::Scene& scene, std::size_t joint) {
  const std::string number = std::to_string(joint + 1);
  const std::string& name = scene.joints()[joint].name;
  std::string plain;
  for (char c : name) {
    if (c != '_' && c != ' ' && c != '-') plain += static_cast<char>(std::tolower(c));
  }
  if (plain.empty() || plain == "joint" + number) return "joint " + number;
  return "joint " + number + " " + name;
}

// What the figure says: which two joints, and where a slice holds the others.
render::CspaceLabels figureLabels(const mujoco::Scene& scene, const Lattice& lattice,
                                  const LatticeConfig& through, std::size_t across,
                                  std::size_t down) {
  const std::size_t dof = scene.dof();
  render::CspaceLabels labels;
  labels.across = jointName(scene, across) + " (rad)";
  labels.down = jointName(scene, down) + " (rad)";
  if (dof == 2) {
    labels.title.push_back("configuration space of the 2-joint arm");
    return labels;
  }
  labels.title.push_back("a 2-joint slice of the " + std::to_string(dof) +
                         "-joint arm's configuration space");
  std::string others;
  for (std::size_t i = 0; i < dof; ++i) {
    if (i == across || i == down) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%.3f", lattice.toRadians(i, through[i]));
    others +=
        (others.empty() ? "other joints held at: " : ", ") + jointName(scene, i) + " = " + value;
  }
  labels.title.push_back(others + " rad");
  return labels;
}

std::string percent(std::size_t part, std::size_t whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", whole ? 100.0 * part / whole : 0.0);
  return buf;
}

std::string range(const Lattice& lattice, std::size_t joint) {
  if (lattice.joint(joint).wraps) return "[-2 pi, 2 pi)";
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.4g, %.4g]", lattice.toRadians(joint, lattice.minIndex(joint)),
                lattice.toRadians(joint, lattice.maxIndex(joint)));
  return buf;
}

std::vector<std::string> planFiles(const cli::Arguments& args) {
  if (auto one = args.text("path")) return {*one};
  std::vector<std::string> files;
  if (auto dir = args.text("paths")) {
    std::error_code ec;
    if (!std::filesystem::is_directory(*dir, ec)) {
      throw std::runtime_error("--paths: '" + *dir + "' is not a directory");
    }
    for (const auto& e : std::filesystem::directory_iterator(*dir)) {
      if (e.is_regular_file() && e.path().extension() == ".json")
        files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());  // directory order is not deterministic
    if (files.empty()) throw std::runtime_error("--paths: '" + *dir + "' holds no .json file");
  }
  return files;
}

int runCspace(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"units",  "checks-per-step", "tasks", "path", "paths",
                                  "joints", "slice",           "cell",  "out"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {});
  if (!args.has("out")) throw cli::UsageError("--out is required");
  const std::string out = *args.text("out");
  if (std::filesystem::path(out).extension() != ".png") {
    throw cli::UsageError("--out: '" + out + "' does not end in .png");
  }
  if (args.has("path") && args.has("paths"))
    throw cli::UsageError("give --path or --paths, not both");
  const int checks =
      static_cast<int>(args.integer("checks-per-step", Lattice::kDefaultChecksPerStep, 1, 1024));
  const int cell = static_cast<int>(args.integer("cell", 2, 1, 64));
  cli::requireWritable(out);

  const auto scene = mujoco::Scene::load(cli::sceneSource(args));
  const std::size_t dof = scene->dof();
  if (dof < 2) {
    throw std::runtime_error(scene->source().describe() + " has one joint: a configuration-space " +
                             "picture needs two");
  }
  std::optional<TaskSet> tasks;
  if (auto file = args.text("tasks")) tasks = cli::loadTasks(*file);
  const int units = static_cast<int>(
      args.integer("units", tasks ? tasks->scene.units : Lattice::kDefaultUnits, 4, 1 << 12));
  if (units % 2 != 0) throw cli::UsageError("--units: " + std::to_string(units) + " is not even");
  if (tasks) requireCompatible(*tasks, dof, units, *args.text("tasks"));
  const Lattice lattice = cli::latticeOf(*scene, units);
  if (tasks) cli::requireOnLattice(*tasks, lattice, *args.text("tasks"));
  const auto [across, down] = jointsOption(args, dof);

  LatticeConfig through(dof, 0);
  for (std::size_t i = 0; i < dof; ++i) {
    through[i] = std::clamp(0, lattice.minIndex(i), lattice.maxIndex(i));
  }
  if (auto q = args.numbers("slice")) {
    if (const std::string problem =
            cli::jointValuesProblem(*q, scene->jointRanges(), Lattice::kRangeSlack);
        !problem.empty()) {
      throw cli::UsageError("--slice: " + problem);
    }
    double snap = 0.0;
    through = lattice.nearest(*q, &snap);
    if (snap > cli::kSnapWarning) {
      std::cerr << "mpm cspace: warning: --slice snapped to the lattice by up to " << snap
                << " rad\n";
    }
  }

  mujoco::CollisionChecker checker(scene);
  const render::CspaceSlice slice(lattice, checker, through, across, down);
  LatticeProblemOptions options;
  options.checks_per_step = checks;
  LatticeProblem problem(lattice, checker, ConfigurationGoal{through}, options, 1.0);

  std::vector<render::CspacePath> paths;
  std::size_t cfg_tasks = 0, colliding_tasks = 0, xy_tasks = 0, tasks_off_slice = 0;
  if (tasks) {
    for (const TaskRecord& t : tasks->tasks) {
      const auto* goal = std::get_if<ConfigurationGoal>(&t.task.goal);
      if (!goal) {
        ++xy_tasks;
        continue;
      }
      ++cfg_tasks;
      auto solution = render::elementarySolution(lattice, t.task.start, goal->config);
      const bool free = render::isPathFree(problem, solution);
      if (!free) ++colliding_tasks;
      if (!slice.contains(solution)) {
        ++tasks_off_slice;
        continue;
      }
      paths.push_back({std::move(solution), free ? render::cspace_style::kElementaryFree
                                                 : render::cspace_style::kElementaryColliding});
    }
  }
  std::size_t plans = 0, plans_unsolved = 0, plans_off_slice = 0;
  for (const std::string& file : planFiles(args)) {
    const PlanFile plan = readPlanFile(file);
    requireFits(plan, scene->jointRanges(), scene->source().describe());
    if (const std::string note = otherSceneNote(plan, scene->source().describe()); !note.empty()) {
      std::cerr << "mpm cspace: " << note << "\n";
    }
    if (plan.units != units) {
      throw std::runtime_error("plan file '" + file + "' was planned at " +
                               std::to_string(plan.units) + " units per turn, the picture is at " +
                               std::to_string(units) + " (give --units " +
                               std::to_string(plan.units) + ")");
    }
    ++plans;
    if (plan.path_units.empty()) {
      ++plans_unsolved;
    } else if (!slice.contains(plan.path_units)) {
      ++plans_off_slice;
    } else {
      paths.push_back({plan.path_units, render::cspace_style::kPlan});
    }
  }

  const render::Image image = render::drawCspaceFigure(
      slice, paths, cell, figureLabels(*scene, lattice, through, across, down));
  cli::writeFileAtomically(out, render::encodePng(image));
  std::cout << "wrote " << out << " (" << image.width() << " x " << image.height() << ", " << cell
            << " px a configuration, the cells from pixel (" << render::cspace_style::kMarginLeft
            << ", " << render::cspace_style::kMarginTop << ")): joint " << across + 1 << " across "
            << range(lattice, across) << ", joint " << down + 1 << " down " << range(lattice, down)
            << "\n"
            << slice.collidingCount() << " of " << slice.size() << " configurations collide ("
            << percent(slice.collidingCount(), slice.size()) << ")\n";
  if (tasks) {
    std::cout << "elementary solutions: " << colliding_tasks << " of " << cfg_tasks
              << " cfg tasks collide (" << percent(colliding_tasks, cfg_tasks) << ") at " << checks
              << " checks per step";
    if (xy_tasks) std::cout << "; " << xy_tasks << " xy tasks have none";
    if (tasks_off_slice) std::cout << "; " << tasks_off_slice << " leave the slice (not drawn)";
    std::cout << "\n";
  }
  if (plans) {
    std::cout << "plans: " << plans - plans_unsolved - plans_off_slice << " of " << plans
              << " drawn";
    if (plans_unsolved) std::cout << "; " << plans_unsolved << " have no path";
    if (plans_off_slice) std::cout << "; " << plans_off_slice << " leave the slice";
    std::cout << "\n";
  }
  return cli::kExitSolved;
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kCspaceCommand{"cspace",
                             "draw the configuration space of two joints, tasks and plans (PNG)",
                             &usage, &runCspace};

}  // namespace mpm::apps
