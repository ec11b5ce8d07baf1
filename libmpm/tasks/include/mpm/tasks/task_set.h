#pragma once
// Task sets: a versioned, human-readable JSON file of planning tasks for one robot, so that
// benchmarks run the very same tasks on any machine. Format (version 2; version 1 is the
// same without the "xyz" and "pose" kinds):
//
//   {
//     "format": "mpm-task-set", "version": 2,
//     "scene": {"description": "robot 'scenes/robots/arm2.xml' + map '...'",
//               "robot": "...", "map": "...", "scene": "...", "joints": 2, "units": 256},
//     "generator": {"kind": "cfg", "count": 200, "seed": 1, "solvable": true,
//                   "hardest_of": 5000, "measure": "astar_expansions", "checks_per_step": 8},
//     "tasks": [
//       {"id": 0, "kind": "cfg", "start": [0, 0], "goal": [-57, 21],
//        "optimal_cost": 570, "astar_expansions": 31532},
//       {"id": 1, "kind": "xy", "start": [27, 102], "goal_xy": [-1.45, -1.03],
//        "tolerance": 0.05},
//       {"id": 2, "kind": "xyz", "start": [0, 30, -12], "goal_xyz": [0.3, -0.1, 0.4],
//        "tolerance": 0.05},
//       {"id": 3, "kind": "pose", "start": [0, 30, -12], "goal_xyz": [0.3, -0.1, 0.4],
//        "goal_quat": [1, 0, 0, 0], "tolerance": 0.05, "orientation_tolerance": 0.1}
//     ]
//   }
//
// Configurations are lattice values at `units` per turn. "optimal_cost" and
// "goal_quat" is the site's world orientation (w, x, y, z; normalised when read), and
// "orientation_tolerance" the largest angle (radians) from it. "optimal_cost" and
// "astar_expansions" are present where known (A* at w = 1 on that scene at that resolution).
// A task whose start or goal lies off the lattice (OMPL's horn benchmark starts at pi / n)
// also gives it exactly, "start_radians" and "goal_radians" (cfg only), next to the nearest
// lattice values: tools that plan from those exact states (mpm bench) use them, tools that
// work on the lattice alone use the lattice values.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpm/lattice/task.h"

namespace mpm {

/// The "kind" of a task with this goal: "cfg", "xy", "xyz" or "pose".
const char* taskKind(const Goal& goal);

/// A task file that cannot be read, does not parse, or does not fit the robot. The message
/// names the file, the field and the value.
class TaskFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TaskRecord {
  int id = 0;
  LatticeTask task;
  /// The exact start and (cfg) goal in radians where they are off the lattice; each joint
  /// within half a unit of the lattice value in `task`.
  std::optional<std::vector<double>> start_radians, goal_radians;
  std::optional<double> optimal_cost;
  std::optional<std::uint64_t> astar_expansions;
};

struct TaskSetScene {
  std::string description;
  std::string robot_file, map_file, scene_file;  ///< as given when the set was made
  std::size_t joints = 0;
  int units = 256;
};

struct TaskGeneratorInfo {
  std::string kind;  ///< "cfg" or "xy"
  int count = 0;
  std::uint64_t seed = 0;
  bool solvable = false;
  int hardest_of = 0;  ///< 0: not a hardest-of selection
  std::string measure;
  int checks_per_step = 0;
  double search_weight = 1.0;  ///< weight of the search that decided solvability
  std::string source;          ///< for imported sets: the file they came from
};

struct TaskSet {
  /// Version 2 adds the "xyz" and "pose" task kinds; sets of cfg and xy tasks alone are
  /// written as version 1, which is version 2 without them. Both are read.
  static constexpr int kFormatVersion = 2;
  static constexpr int kPlanarFormatVersion = 1;
  TaskSetScene scene;
  TaskGeneratorInfo generator;
  std::vector<TaskRecord> tasks;
};

/// The JSON text of a task set: one task a line, stable key order, so the same set is the
/// same bytes.
std::string toJson(const TaskSet& set);
/// Parses a task set; `name` (the file) appears in every error message.
TaskSet parseTaskSet(const std::string& text, const std::string& name);
TaskSet loadTaskSet(const std::string& path);

/// Throws TaskFileError unless the set was made for an arm of `joints` joints at `units`.
void requireCompatible(const TaskSet& set, std::size_t joints, int units, const std::string& name);

/// Reads a task file of the source paper's implementation (`.scen`: first line the joint
/// count, then one task a line: start and goal in units at 256 per turn and a cost; or, for
/// xy files, the start, the goal x and y, and a cost). The cost is kept as optimal_cost
/// only when `costs_are_optimal` (true for the paper's 2-link files).
TaskSet importPaperTasks(const std::string& path, bool costs_are_optimal);

}  // namespace mpm
