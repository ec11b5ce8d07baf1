#include "mpm/tasks/task_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mpm/lattice/spatial_goal.h"

namespace mpm {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& name, const std::string& field, const std::string& what) {
  throw TaskFileError(name + ": " + field + ": " + what);
}

std::string shown(const Json& value) {
  std::string s = value.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

const Json& member(const Json& object, const char* key, const std::string& name,
                   const std::string& where) {
  if (!object.is_object()) fail(name, where, "expected an object, got " + shown(object));
  auto it = object.find(key);
  if (it == object.end()) fail(name, where.empty() ? key : where + "." + key, "missing");
  return *it;
}

// An integer JSON value that an int holds: nlohmann's get<int>() would wrap a larger one
// (units 4294967552 read as 256).
bool isInt(const Json& v) {
  constexpr auto kMax = std::numeric_limits<int>::max();
  constexpr auto kMin = std::numeric_limits<int>::min();
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax);
  return v.is_number_integer() && v.get<std::int64_t>() >= kMin && v.get<std::int64_t>() <= kMax;
}

std::vector<int> integers(const Json& value, std::size_t count, const std::string& name,
                          const std::string& field) {
  if (!value.is_array() || value.size() != count) {
    fail(name, field, "expected " + std::to_string(count) + " integers, got " + shown(value));
  }
  std::vector<int> out;
  for (const Json& v : value) {
    if (!isInt(v)) {
      fail(name, field, "expected integers, got " + shown(value));
    }
    out.push_back(v.get<int>());
  }
  return out;
}

double finite(const Json& value, const std::string& name, const std::string& field) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    fail(name, field, "expected a finite number, got " + shown(value));
  }
  return value.get<double>();
}

// Exact joint values in radians, each within half a lattice unit of the task's lattice value
// (the short way round: the file does not know which joints wrap, and for a limited joint
// the two agree within its range).
std::vector<double> radiansNear(const Json& value, const LatticeConfig& lattice, int units,
                                const std::string& name, const std::string& field,
                                const std::string& lattice_field) {
  if (!value.is_array() || value.size() != lattice.size()) {
    fail(name, field,
         "expected " + std::to_string(lattice.size()) + " numbers, got " + shown(value));
  }
  const double delta = 2.0 * M_PI / units;
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const double q = finite(value[i], name, field);
    const double gap = std::abs(std::remainder(q - lattice[i] * delta, 2.0 * M_PI));
    if (!(gap <= 0.5 * delta * (1.0 + 1e-9))) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "joint " << i + 1 << " value " << q << " rad is " << gap / delta << " units from "
          << lattice_field << "'s " << lattice[i] << ", not within half a unit";
      fail(name, field, msg.str());
    }
    out.push_back(q);
  }
  return out;
}

std::string text(const Json& value, const std::string& name, const std::string& field) {
  if (!value.is_string()) fail(name, field, "expected a string, got " + shown(value));
  return value.get<std::string>();
}

Json taskToJson(const TaskRecord& r) {
  Json t;
  t["id"] = r.id;
  if (const auto* cfg = std::get_if<ConfigurationGoal>(&r.task.goal)) {
    t["kind"] = "cfg";
    t["start"] = r.task.start;
    t["goal"] = cfg->config;
  } else if (const auto* xy = std::get_if<EndEffectorGoal>(&r.task.goal)) {
    t["kind"] = "xy";
    t["start"] = r.task.start;
    t["goal_xy"] = {xy->x, xy->y};
    t["tolerance"] = xy->tolerance;
  } else if (const auto* xyz = std::get_if<PositionGoal>(&r.task.goal)) {
    t["kind"] = "xyz";
    t["start"] = r.task.start;
    t["goal_xyz"] = {xyz->x, xyz->y, xyz->z};
    t["tolerance"] = xyz->tolerance;
  } else {
    const auto& pose = std::get<PoseGoal>(r.task.goal);
    t["kind"] = "pose";
    t["start"] = r.task.start;
    t["goal_xyz"] = {pose.x, pose.y, pose.z};
    t["goal_quat"] = pose.orientation;
    t["tolerance"] = pose.tolerance;
    t["orientation_tolerance"] = pose.orientation_tolerance;
  }
  if (r.start_radians) t["start_radians"] = *r.start_radians;
  if (r.goal_radians) t["goal_radians"] = *r.goal_radians;
  if (r.optimal_cost) t["optimal_cost"] = *r.optimal_cost;
  if (r.astar_expansions) t["astar_expansions"] = *r.astar_expansions;
  return t;
}

double tolerance(const Json& t, const char* key, double fallback, const std::string& name,
                 const std::string& field) {
  if (!t.contains(key)) return fallback;
  const double v = finite(t[key], name, field);
  if (v < 0) fail(name, field, "must be >= 0, got " + shown(t[key]));
  return v;
}

// An "xyz" task's goal, or a "pose" task's (with goal_quat and orientation_tolerance).
Goal spatialGoal(const Json& t, bool pose, const std::string& name, const std::string& where) {
  const Json& p = member(t, "goal_xyz", name, where);
  if (!p.is_array() || p.size() != 3) {
    fail(name, where + ".goal_xyz", "expected [x, y, z], got " + shown(p));
  }
  const std::string field = where + ".goal_xyz";
  const double x = finite(p[0], name, field), y = finite(p[1], name, field),
               z = finite(p[2], name, field);
  const double tol =
      tolerance(t, "tolerance", PositionGoal::kDefaultTolerance, name, where + ".tolerance");
  if (!pose) return PositionGoal{x, y, z, tol};
  const Json& q = member(t, "goal_quat", name, where);
  if (!q.is_array() || q.size() != 4) {
    fail(name, where + ".goal_quat", "expected [qw, qx, qy, qz], got " + shown(q));
  }
  std::array<double, 4> quat{};
  for (std::size_t k = 0; k < 4; ++k) quat[k] = finite(q[k], name, where + ".goal_quat");
  PoseGoal goal{x,
                y,
                z,
                tol,
                quat,
                tolerance(t, "orientation_tolerance", PoseGoal::kDefaultOrientationTolerance, name,
                          where + ".orientation_tolerance")};
  try {
    return validated(goal, where);
  } catch (const std::invalid_argument&) {
    fail(name, where + ".goal_quat", "is zero, not an orientation: " + shown(q));
  }
}

}  // namespace

const char* taskKind(const Goal& goal) {
  if (std::holds_alternative<ConfigurationGoal>(goal)) return "cfg";
  if (std::holds_alternative<EndEffectorGoal>(goal)) return "xy";
  if (std::holds_alternative<PositionGoal>(goal)) return "xyz";
  return "pose";
}

std::string toJson(const TaskSet& set) {
  Json scene;
  scene["description"] = set.scene.description;
  if (!set.scene.robot_file.empty()) scene["robot"] = set.scene.robot_file;
  if (!set.scene.map_file.empty()) scene["map"] = set.scene.map_file;
  if (!set.scene.scene_file.empty()) scene["scene"] = set.scene.scene_file;
  scene["joints"] = set.scene.joints;
  scene["units"] = set.scene.units;
  Json gen;
  const TaskGeneratorInfo& g = set.generator;
  if (!g.source.empty()) gen["source"] = g.source;
  if (!g.kind.empty()) gen["kind"] = g.kind;
  gen["count"] = g.count;
  if (g.source.empty()) {
    gen["seed"] = g.seed;
    gen["solvable"] = g.solvable;
    if (g.hardest_of > 0) gen["hardest_of"] = g.hardest_of;
    if (!g.measure.empty()) gen["measure"] = g.measure;
    gen["checks_per_step"] = g.checks_per_step;
    if (g.search_weight != 1.0) gen["search_weight"] = g.search_weight;
  }
  // Version 1 where it suffices, so that an mpm that reads version 1 only still reads
  // every set of cfg and xy tasks.
  const bool spatial = std::any_of(set.tasks.begin(), set.tasks.end(), [](const TaskRecord& r) {
    return std::holds_alternative<PositionGoal>(r.task.goal) ||
           std::holds_alternative<PoseGoal>(r.task.goal);
  });
  const int version = spatial ? TaskSet::kFormatVersion : TaskSet::kPlanarFormatVersion;
  std::string out =
      "{\n  \"format\": \"mpm-task-set\",\n  \"version\": " + std::to_string(version) +
      ",\n  \"scene\": " + scene.dump() + ",\n  \"generator\": " + gen.dump() + ",\n  \"tasks\": [";
  for (std::size_t i = 0; i < set.tasks.size(); ++i) {
    out += (i ? ",\n    " : "\n    ") + taskToJson(set.tasks[i]).dump();
  }
  return out + (set.tasks.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

TaskSet parseTaskSet(const std::string& content, const std::string& name) {
  Json j;
  try {
    j = Json::parse(content);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw TaskFileError(name + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) fail(name, "top level", "expected an object");
  if (text(member(j, "format", name, ""), name, "format") != "mpm-task-set") {
    fail(name, "format", "expected \"mpm-task-set\", got " + shown(j["format"]));
  }
  const Json& version = member(j, "version", name, "");
  if (!isInt(version) || version.get<int>() < TaskSet::kPlanarFormatVersion ||
      version.get<int>() > TaskSet::kFormatVersion) {
    fail(name, "version",
         "this mpm reads versions " + std::to_string(TaskSet::kPlanarFormatVersion) + " to " +
             std::to_string(TaskSet::kFormatVersion) + ", got " + shown(version));
  }
  const int file_version = version.get<int>();
  TaskSet set;
  const Json& scene = member(j, "scene", name, "");
  const Json& joints = member(scene, "joints", name, "scene");
  if (!isInt(joints) || joints.get<int>() < 1) {
    fail(name, "scene.joints", "expected a positive integer, got " + shown(joints));
  }
  set.scene.joints = joints.get<std::size_t>();
  const Json& units = member(scene, "units", name, "scene");
  if (!isInt(units) || units.get<int>() < 4 || units.get<int>() % 2) {
    fail(name, "scene.units", "expected an even integer >= 4, got " + shown(units));
  }
  set.scene.units = units.get<int>();
  if (scene.contains("description"))
    set.scene.description = text(scene["description"], name, "scene.description");
  if (scene.contains("robot")) set.scene.robot_file = text(scene["robot"], name, "scene.robot");
  if (scene.contains("map")) set.scene.map_file = text(scene["map"], name, "scene.map");
  if (scene.contains("scene")) set.scene.scene_file = text(scene["scene"], name, "scene.scene");
  if (j.contains("generator") && j["generator"].is_object()) {
    const Json& g = j["generator"];
    if (g.contains("kind") && g["kind"].is_string()) set.generator.kind = g["kind"];
    if (g.contains("count") && isInt(g["count"])) set.generator.count = g["count"];
    if (g.contains("seed") && g["seed"].is_number_unsigned()) set.generator.seed = g["seed"];
    if (g.contains("solvable") && g["solvable"].is_boolean())
      set.generator.solvable = g["solvable"];
    if (g.contains("hardest_of") && isInt(g["hardest_of"]))
      set.generator.hardest_of = g["hardest_of"];
    if (g.contains("measure") && g["measure"].is_string()) set.generator.measure = g["measure"];
    if (g.contains("checks_per_step") && isInt(g["checks_per_step"]))
      set.generator.checks_per_step = g["checks_per_step"];
    if (g.contains("source") && g["source"].is_string()) set.generator.source = g["source"];
    if (g.contains("search_weight") && g["search_weight"].is_number()) {
      set.generator.search_weight = g["search_weight"];
    }
  }
  const Json& tasks = member(j, "tasks", name, "");
  if (!tasks.is_array()) fail(name, "tasks", "expected an array, got " + shown(tasks));
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string where = "tasks[" + std::to_string(i) + "]";
    const Json& t = tasks[i];
    TaskRecord r;
    const Json& id = member(t, "id", name, where);
    if (!isInt(id)) fail(name, where + ".id", "expected an integer, got " + shown(id));
    r.id = id.get<int>();
    r.task.start =
        integers(member(t, "start", name, where), set.scene.joints, name, where + ".start");
    const std::string kind = text(member(t, "kind", name, where), name, where + ".kind");
    if (kind == "cfg") {
      r.task.goal = ConfigurationGoal{
          integers(member(t, "goal", name, where), set.scene.joints, name, where + ".goal")};
    } else if (kind == "xy") {
      const Json& p = member(t, "goal_xy", name, where);
      if (!p.is_array() || p.size() != 2) {
        fail(name, where + ".goal_xy", "expected [x, y], got " + shown(p));
      }
      EndEffectorGoal g{finite(p[0], name, where + ".goal_xy"),
                        finite(p[1], name, where + ".goal_xy"), EndEffectorGoal::kDefaultTolerance};
      if (t.contains("tolerance")) {
        g.tolerance = finite(t["tolerance"], name, where + ".tolerance");
        if (g.tolerance < 0)
          fail(name, where + ".tolerance", "must be >= 0, got " + shown(t["tolerance"]));
      }
      r.task.goal = g;
    } else if ((kind == "xyz" || kind == "pose") && file_version >= 2) {
      r.task.goal = spatialGoal(t, kind == "pose", name, where);
    } else if (kind == "xyz" || kind == "pose") {
      fail(name, where + ".kind",
           "\"" + kind + "\" tasks need version 2 of the format, the file is version " +
               std::to_string(file_version));
    } else {
      fail(name, where + ".kind",
           "expected \"cfg\", \"xy\", \"xyz\" or \"pose\", got " + shown(t["kind"]));
    }
    if (t.contains("start_radians")) {
      r.start_radians = radiansNear(t["start_radians"], r.task.start, set.scene.units, name,
                                    where + ".start_radians", "start");
    }
    if (t.contains("goal_radians")) {
      const auto* cfg = std::get_if<ConfigurationGoal>(&r.task.goal);
      if (cfg == nullptr) {
        fail(name, where + ".goal_radians", "only a cfg task has a goal configuration");
      }
      r.goal_radians = radiansNear(t["goal_radians"], cfg->config, set.scene.units, name,
                                   where + ".goal_radians", "goal");
    }
    if (t.contains("optimal_cost"))
      r.optimal_cost = finite(t["optimal_cost"], name, where + ".optimal_cost");
    if (t.contains("astar_expansions")) {
      if (!t["astar_expansions"].is_number_unsigned()) {
        fail(name, where + ".astar_expansions",
             "expected a count, got " + shown(t["astar_expansions"]));
      }
      r.astar_expansions = t["astar_expansions"].get<std::uint64_t>();
    }
    set.tasks.push_back(std::move(r));
  }
  return set;
}

namespace {

std::string readFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TaskFileError(std::string(what) + " '" + path + "' cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw TaskFileError(std::string(what) + " '" + path + "' cannot be read");
  return ss.str();
}

}  // namespace

TaskSet loadTaskSet(const std::string& path) {
  return parseTaskSet(readFile(path, "task file"), path);
}

void requireCompatible(const TaskSet& set, std::size_t joints, int units, const std::string& name) {
  if (set.scene.joints != joints) {
    throw TaskFileError(name + ": scene.joints: the tasks are for an arm of " +
                        std::to_string(set.scene.joints) + " joints (" + set.scene.description +
                        "), this scene's arm has " + std::to_string(joints));
  }
  if (set.scene.units != units) {
    throw TaskFileError(name + ": scene.units: the tasks are at " +
                        std::to_string(set.scene.units) + " units per turn, not " +
                        std::to_string(units));
  }
}

TaskSet importPaperTasks(const std::string& path, bool costs_are_optimal) {
  std::istringstream in(readFile(path, "paper task file"));
  TaskSet set;
  set.scene.units = 256;
  set.generator.source = path;
  std::string line;
  int n = 0;
  if (!std::getline(in, line) || !(std::istringstream(line) >> n) || n < 1 || n > 16) {
    throw TaskFileError(path + ": line 1: expected the joint count, got '" + line + "'");
  }
  set.scene.joints = static_cast<std::size_t>(n);
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream fields(line);
    std::vector<std::string> words;
    for (std::string w; fields >> w;) words.push_back(w);
    if (words.empty()) continue;
    const std::string where = path + ": line " + std::to_string(line_number);
    auto number = [&](std::size_t i) {
      try {
        std::size_t used = 0;
        const double v = std::stod(words[i], &used);
        if (used != words[i].size() || !std::isfinite(v)) throw std::invalid_argument("");
        return v;
      } catch (const std::exception&) {
        throw TaskFileError(where + ": field " + std::to_string(i + 1) + ": '" + words[i] +
                            "' is not a number");
      }
    };
    auto integer = [&](std::size_t i) {
      const double v = number(i);
      if (v != std::floor(v)) {
        throw TaskFileError(where + ": field " + std::to_string(i + 1) + ": '" + words[i] +
                            "' is not an integer");
      }
      // Converting a double outside int's range is undefined behaviour.
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
        throw TaskFileError(where + ": field " + std::to_string(i + 1) + ": '" + words[i] +
                            "' is out of range");
      }
      return static_cast<int>(v);
    };
    TaskRecord r;
    r.id = static_cast<int>(set.tasks.size());
    for (int i = 0; i < n; ++i) {
      if (words.size() < static_cast<std::size_t>(n)) break;
      r.task.start.push_back(integer(i));
    }
    double cost = 0;
    // For 2 joints both kinds have 5 fields: the goal of an xy task is written with a
    // decimal point, that of a cfg task as integers.
    auto looksIntegral = [&](std::size_t i) {
      return words[i].find_first_of(".eE") == std::string::npos;
    };
    const bool cfg_shape = words.size() == static_cast<std::size_t>(2 * n + 1) &&
                           (n != 2 || (looksIntegral(2) && looksIntegral(3)));
    if (cfg_shape) {
      LatticeConfig goal;
      for (int i = 0; i < n; ++i) goal.push_back(integer(n + i));
      r.task.goal = ConfigurationGoal{goal};
      cost = number(2 * n);
      set.generator.kind = "cfg";
    } else if (words.size() == static_cast<std::size_t>(n + 3)) {
      r.task.goal = EndEffectorGoal{number(n), number(n + 1), EndEffectorGoal::kDefaultTolerance};
      cost = number(n + 2);
      set.generator.kind = "xy";
    } else {
      throw TaskFileError(where + ": expected " + std::to_string(2 * n + 1) + " (cfg) or " +
                          std::to_string(n + 3) + " (xy) fields, got " +
                          std::to_string(words.size()));
    }
    if (costs_are_optimal && cost > 0) r.optimal_cost = cost;
    set.tasks.push_back(std::move(r));
  }
  if (set.tasks.empty()) throw TaskFileError(path + ": no tasks");
  set.generator.count = static_cast<int>(set.tasks.size());
  set.scene.description = "the source paper's task file " + path;
  return set;
}

}  // namespace mpm
