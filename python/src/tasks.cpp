// mpm.TaskSet and mpm.Task: task sets loaded (the versioned JSON, or the paper's .scen
// files), generated from a seed and saved, with the calls `mpm tasks` and the benchmarks
// make (apps/tasks_command.cpp).
#include <pybind11/stl.h>

#include "bindings.h"
#include "cli/output_file.h"
#include "cli/scene_options.h"
#include "cli/task_files.h"
#include "mpm/lattice/spatial_goal.h"
#include "mpm/tasks/task_generator.h"
#include "signals.h"

namespace mpm::python {
namespace {

using TaskSetPtr = std::shared_ptr<TaskSet>;

std::string pathOf(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

TaskSetPtr loadTasks(const py::object& path) {
  const std::string file = pathOf(path);
  py::gil_scoped_release release;
  return std::make_shared<TaskSet>(cli::loadTasks(file));
}

std::vector<PyTask> tasksOf(const TaskSet& set) {
  std::vector<PyTask> tasks;
  for (const TaskRecord& r : set.tasks) tasks.push_back({r, set.scene.units});
  return tasks;
}

py::dict sceneOf(const TaskSet& set) {
  py::dict d;
  d["description"] = set.scene.description;
  d["robot"] = set.scene.robot_file;
  d["map"] = set.scene.map_file;
  d["scene"] = set.scene.scene_file;
  d["joints"] = set.scene.joints;
  d["units"] = set.scene.units;
  return d;
}

py::dict generatorOf(const TaskSet& set) {
  const TaskGeneratorInfo& g = set.generator;
  py::dict d;
  d["kind"] = g.kind;
  d["count"] = g.count;
  d["seed"] = g.seed;
  d["solvable"] = g.solvable;
  d["hardest_of"] = g.hardest_of;
  d["measure"] = g.measure;
  d["checks_per_step"] = g.checks_per_step;
  d["search_weight"] = g.search_weight;
  d["source"] = g.source;
  return d;
}

/// The scene the set was made for, from the files it records ("scenes/..." is a shipped
/// file, found from any working directory), as `mpm bench --tasks` finds it.
std::shared_ptr<PyScene> sceneForSet(const TaskSet& set) {
  mujoco::SceneSource source;
  source.scene_file = cli::resolvePortablePath(set.scene.scene_file);
  source.robot_file = cli::resolvePortablePath(set.scene.robot_file);
  source.map_file = cli::resolvePortablePath(set.scene.map_file);
  if (source.scene_file.empty() && source.robot_file.empty()) {
    throw py::value_error("the task set names no scene file (" + set.scene.description +
                          "): load the scene with mpm.Scene.load");
  }
  std::shared_ptr<const mujoco::Scene> scene;
  {
    py::gil_scoped_release release;
    scene = mujoco::Scene::load(source);
  }
  return std::make_shared<PyScene>(std::move(scene));
}

struct Interrupted {};

TaskSetPtr generate(PyScene& self, const std::string& kind, int count, long seed, bool solvable,
                    int hardest_of, int units, int checks_per_step, double goal_tolerance,
                    double search_weight, const std::string& checker) {
  // `mpm tasks`'s checks, with the arguments' names.
  if (kind != "cfg" && kind != "xy" && kind != "xyz" && kind != "pose") {
    throw py::value_error("kind: expected cfg, xy, xyz or pose, got '" + kind + "'");
  }
  TaskGeneratorOptions options;
  options.kind = parseGoalKind(kind);
  options.count = static_cast<int>(integerIn("count", count, 1, 10000000));
  options.seed = static_cast<std::uint64_t>(integerIn("seed", seed, 0, 1L << 62));
  options.solvable = solvable;
  options.hardest_of = static_cast<int>(integerIn("hardest_of", hardest_of, 0, 100000000));
  if (options.hardest_of > 0 && options.hardest_of < options.count) {
    throw py::value_error("hardest_of " + std::to_string(options.hardest_of) +
                          " is smaller than count " + std::to_string(options.count));
  }
  options.checks_per_step =
      static_cast<int>(integerIn("checks_per_step", checks_per_step, 1, 1024));
  options.tolerance = numberIn("goal_tolerance", goal_tolerance, 0.0, 1e3);
  options.search_weight = numberIn("search_weight", search_weight, 1.0, 1e9);
  if (options.hardest_of > 0 && options.search_weight != 1.0) {
    throw py::value_error("hardest_of ranks by A* expansions: it needs search_weight=1");
  }
  integerIn("units", units, 4, 1 << 16);
  if (units % 2) throw py::value_error("units: " + std::to_string(units) + " is not even");
  if (options.kind != GoalKind::kCfg && options.solvable && options.tolerance == 0.0) {
    throw py::value_error("goal_tolerance: 0 with kind='" + kind +
                          "', solvable=True: no task is solvable");
  }
  const mujoco::Scene& scene = self.scene();
  std::optional<Lattice> lattice;
  try {
    lattice.emplace(units, scene.jointRanges());
  } catch (const std::invalid_argument& e) {
    throw py::value_error("units: " + std::to_string(units) + ": " + e.what());
  }

  auto set = std::make_shared<TaskSet>();
  mujoco::SceneSource recorded = scene.source();
  recorded.robot_file = cli::portablePath(recorded.robot_file);
  recorded.map_file = cli::portablePath(recorded.map_file);
  recorded.scene_file = cli::portablePath(recorded.scene_file);
  set->scene.description = recorded.describe();
  set->scene.robot_file = recorded.robot_file;
  set->scene.map_file = recorded.map_file;
  set->scene.scene_file = recorded.scene_file;
  set->scene.joints = scene.dof();
  set->scene.units = units;
  set->generator.kind = kind;
  set->generator.count = options.count;
  set->generator.seed = options.seed;
  set->generator.solvable = options.solvable || options.hardest_of > 0;
  set->generator.hardest_of = options.hardest_of;
  if (options.hardest_of > 0) set->generator.measure = "astar_expansions";
  set->generator.checks_per_step = options.checks_per_step;
  set->generator.search_weight = options.search_weight;

  // Ctrl-C between two tasks (a task's own search is not interrupted).
  SignalWatch signals;
  options.progress = [&signals](int, int) {
    if (signals.pollNow()) throw Interrupted{};
  };
  mujoco::CheckerPool& pool = self.pool(checkerKind(checker));
  try {
    py::gil_scoped_release release;
    const mujoco::CheckerPool::Lease lease = pool.lease();
    set->tasks = generateTasks(*lattice, *lease, scene.reach(), options);
  } catch (const Interrupted&) {
  }
  signals.raiseIfInterrupted();
  return set;
}

}  // namespace

void defineTasks(py::module_& m) {
  py::class_<PyTask>(m, "Task", R"doc(
One task of a task set: start and goal are lattice values at `units` per turn (int64
arrays); an xy task has goal_xy and tolerance instead of goal, an xyz task goal_xyz and
tolerance, a pose task also goal_quat (w, x, y, z) and orientation_tolerance. Plan it with
mpm.plan(scene, task=t).)doc")
      .def_property_readonly("id", [](const PyTask& t) { return t.record.id; })
      .def_property_readonly("kind", [](const PyTask& t) { return taskKind(t.record.task.goal); })
      .def_property_readonly("units", [](const PyTask& t) { return t.units; })
      .def_property_readonly("start",
                             [](const PyTask& t) {
                               return py::array_t<std::int64_t>(py::cast(std::vector<std::int64_t>(
                                   t.record.task.start.begin(), t.record.task.start.end())));
                             })
      .def_property_readonly("goal",
                             [](const PyTask& t) -> py::object {
                               const auto* g = std::get_if<ConfigurationGoal>(&t.record.task.goal);
                               if (!g) return py::none();
                               return py::array_t<std::int64_t>(py::cast(
                                   std::vector<std::int64_t>(g->config.begin(), g->config.end())));
                             })
      .def_property_readonly("start_radians",
                             [](const PyTask& t) {
                               std::vector<double> q;
                               for (int v : t.record.task.start)
                                 q.push_back(v * 2.0 * M_PI / t.units);
                               return py::array_t<double>(py::cast(q));
                             })
      .def_property_readonly("goal_radians",
                             [](const PyTask& t) -> py::object {
                               const auto* g = std::get_if<ConfigurationGoal>(&t.record.task.goal);
                               if (!g) return py::none();
                               std::vector<double> q;
                               for (int v : g->config) q.push_back(v * 2.0 * M_PI / t.units);
                               return py::array_t<double>(py::cast(q));
                             })
      .def_property_readonly("goal_xy",
                             [](const PyTask& t) -> py::object {
                               const auto* g = std::get_if<EndEffectorGoal>(&t.record.task.goal);
                               if (!g) return py::none();
                               return py::make_tuple(g->x, g->y);
                             })
      .def_property_readonly("goal_xyz",
                             [](const PyTask& t) -> py::object {
                               const auto p = spatialGoalPoint(t.record.task.goal);
                               if (!p) return py::none();
                               return py::make_tuple((*p)[0], (*p)[1], (*p)[2]);
                             })
      .def_property_readonly("goal_quat",
                             [](const PyTask& t) -> py::object {
                               const auto* g = std::get_if<PoseGoal>(&t.record.task.goal);
                               if (!g) return py::none();
                               const auto& q = g->orientation;
                               return py::make_tuple(q[0], q[1], q[2], q[3]);
                             })
      .def_property_readonly("tolerance",
                             [](const PyTask& t) -> py::object {
                               const Goal& goal = t.record.task.goal;
                               if (const auto* g = std::get_if<EndEffectorGoal>(&goal))
                                 return py::float_(g->tolerance);
                               if (const auto* g = std::get_if<PositionGoal>(&goal))
                                 return py::float_(g->tolerance);
                               if (const auto* g = std::get_if<PoseGoal>(&goal))
                                 return py::float_(g->tolerance);
                               return py::none();
                             })
      .def_property_readonly("orientation_tolerance",
                             [](const PyTask& t) -> py::object {
                               const auto* g = std::get_if<PoseGoal>(&t.record.task.goal);
                               if (!g) return py::none();
                               return py::float_(g->orientation_tolerance);
                             })
      .def_property_readonly("optimal_cost", [](const PyTask& t) { return t.record.optimal_cost; })
      .def_property_readonly("astar_expansions",
                             [](const PyTask& t) { return t.record.astar_expansions; })
      .def("__repr__", [](const PyTask& t) {
        return "<mpm.Task " + std::to_string(t.record.id) + " " + taskKind(t.record.task.goal) +
               " from " + formatConfig(t.record.task.start) + ">";
      });

  py::class_<TaskSet, TaskSetPtr>(m, "TaskSet", R"doc(
A task set (docs/TASKS.md): TaskSet.load(path) reads the versioned JSON or the paper's
.scen files; mpm.generate_tasks makes one from a seed; save(path) writes it (the same set
is the same bytes). Errors in the file raise mpm.TaskFileError naming file, field and
value.)doc")
      .def_static("load", &loadTasks, py::arg("path"))
      .def_static(
          "from_string",
          [](const std::string& text, const std::string& name) {
            return std::make_shared<TaskSet>(parseTaskSet(text, name));
          },
          py::arg("text"), py::arg("name") = "<string>")
      .def("to_json", [](const TaskSet& s) { return toJson(s); })
      .def(
          "save",
          [](const TaskSet& s, const py::object& path) {
            const std::string file = pathOf(path);
            const std::string text = toJson(s);
            py::gil_scoped_release release;
            cli::writeFileAtomically(file, text);
          },
          py::arg("path"), "Writes the set's JSON, atomically (a reader never sees half a file).")
      .def_property_readonly("tasks", &tasksOf)
      .def_property_readonly("scene", &sceneOf, "What the set records of its scene (dict).")
      .def_property_readonly("generator", &generatorOf, "How the set was made (dict).")
      .def_property_readonly("units", [](const TaskSet& s) { return s.scene.units; })
      .def_property_readonly("joints", [](const TaskSet& s) { return s.scene.joints; })
      .def("load_scene", &sceneForSet,
           "The mpm.Scene the set records (shipped 'scenes/...' files found from anywhere).")
      .def(
          "require_compatible",
          [](const TaskSet& s, const PyScene& scene, const std::string& name) {
            requireCompatible(s, scene.scene().dof(), s.scene.units, name);
            cli::requireOnLattice(s, Lattice(s.scene.units, scene.scene().jointRanges()), name);
          },
          py::arg("scene"), py::arg("name") = "task set",
          "Raises TaskFileError unless every task fits the scene's arm.")
      .def("__len__", [](const TaskSet& s) { return s.tasks.size(); })
      .def("__getitem__",
           [](const TaskSet& s, py::ssize_t i) {
             const auto n = static_cast<py::ssize_t>(s.tasks.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("task index out of range");
             return PyTask{s.tasks[static_cast<std::size_t>(i)], s.scene.units};
           })
      .def("__getitem__",
           [](const TaskSet& s, const py::slice& slice) {
             std::size_t start = 0, stop = 0, step = 0, length = 0;
             if (!slice.compute(s.tasks.size(), &start, &stop, &step, &length)) {
               throw py::error_already_set();
             }
             std::vector<PyTask> tasks;
             for (std::size_t i = 0; i < length; ++i, start += step) {
               tasks.push_back({s.tasks[start], s.scene.units});
             }
             return tasks;
           })
      .def("__iter__", [](const TaskSet& s) { return py::iter(py::cast(tasksOf(s))); })
      .def("__repr__", [](const TaskSet& s) {
        return "<mpm.TaskSet " + std::to_string(s.tasks.size()) + " tasks, " + s.scene.description +
               ">";
      });

  m.def("generate_tasks", &generate, py::arg("scene"), py::kw_only(), py::arg("kind") = "cfg",
        py::arg("count") = 100, py::arg("seed") = 1, py::arg("solvable") = false,
        py::arg("hardest_of") = 0, py::arg("units") = Lattice::kDefaultUnits,
        py::arg("checks_per_step") = Lattice::kDefaultChecksPerStep,
        py::arg("goal_tolerance") = EndEffectorGoal::kDefaultTolerance,
        py::arg("search_weight") = 1.0, py::arg("checker") = "native",
        R"doc(A reproducible task set for `scene`, as `mpm tasks` makes it: random free
starts and goals (kind 'cfg': goal configurations; 'xy': goal points), the same seed
giving the same set on any machine; solvable keeps tasks A* solves; hardest_of=M keeps the
`count` of M solvable tasks that took A* most expansions. Runs without the GIL; Ctrl-C
stops it after the next task it keeps (KeyboardInterrupt).)doc");
}

}  // namespace mpm::python
