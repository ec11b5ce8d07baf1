#include "plan_reader.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cli/joint_values.h"
#include "mpm/lattice/lattice.h"
#include "mpm/lattice/spatial_goal.h"

namespace mpm::apps {
namespace {

using Json = nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error("plan file '" + name_ + "': field '" + field + "' " + what);
  }
  const Json& field(const Json& j, const std::string& parent, const char* key) const {
    if (!j.contains(key)) fail(parent + key, "is missing");
    return j.at(key);
  }
  template <typename Row, typename Element>
  std::vector<Row> table(const Json& j, const std::string& field_name, Element convert) const {
    if (!j.is_array()) fail(field_name, "is not a list");
    std::vector<Row> rows;
    for (std::size_t r = 0; r < j.size(); ++r) {
      const std::string where = field_name + "[" + std::to_string(r) + "]";
      rows.push_back(row<Row>(j[r], where, convert));
      if (rows.back().size() != rows.front().size()) {
        fail(where, "has " + std::to_string(rows.back().size()) + " values, the rows before " +
                        std::to_string(rows.front().size()));
      }
    }
    return rows;
  }
  template <typename Row, typename Element>
  Row row(const Json& j, const std::string& where, Element convert) const {
    if (!j.is_array() || j.empty()) fail(where, "is not a non-empty list of numbers");
    Row out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(convert(j[i], where));
    return out;
  }
  double number(const Json& v, const std::string& where) const {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(where, "holds a value that is not a finite number");
    return v.get<double>();
  }
  int integer(const Json& v, const std::string& where) const {
    if (!v.is_number_integer()) fail(where, "holds a value that is not an integer");
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= std::numeric_limits<int>::max()
                          : v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                v.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) fail(where, "holds " + v.dump() + ", too large for a lattice value");
    return v.get<int>();
  }

 private:
  std::string name_;
};

// The goal as spatial_goal.h validates it, its errors as the reader's (file and field).
template <class G>
G checkedGoal(const Reader& r, const G& goal, const std::string& where) {
  try {
    return validated(goal, where);
  } catch (const std::invalid_argument& e) {
    r.fail(where, std::string("is not a goal: ") + e.what());
  }
}

}  // namespace

PlanFile readPlanFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error("plan file '" + path + "' is not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error("plan file '" + path + "' cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw std::runtime_error("plan file '" + path + "' is empty");
  Json j;
  try {
    j = Json::parse(text.str());
  } catch (const Json::exception& e) {
    // Not only parse_error: a number no double holds (1e400) is nlohmann's out_of_range.
    throw std::runtime_error("plan file '" + path + "' is not JSON: " + e.what());
  }
  const Reader r(path);
  if (!j.is_object()) throw std::runtime_error("plan file '" + path + "' is not a JSON object");
  PlanFile plan;
  plan.name = path;
  const Json& status = r.field(j, "", "status");
  if (!status.is_string()) r.fail("status", "is not a string");
  plan.status = status.get<std::string>();
  auto number = [&r](const Json& v, const std::string& w) { return r.number(v, w); };
  auto integer = [&r](const Json& v, const std::string& w) { return r.integer(v, w); };
  plan.path = r.table<std::vector<double>>(r.field(j, "", "path"), "path", number);
  plan.path_units = r.table<LatticeConfig>(r.field(j, "", "path_units"), "path_units", integer);
  if (plan.path.size() != plan.path_units.size()) {
    r.fail("path_units", "has " + std::to_string(plan.path_units.size()) +
                             " configurations, 'path' " + std::to_string(plan.path.size()));
  }
  if (!plan.path.empty() && plan.path.front().size() != plan.path_units.front().size()) {
    r.fail("path_units", "rows do not have as many values as the rows of 'path'");
  }
  const Json& request = r.field(j, "", "request");
  if (!request.is_object()) r.fail("request", "is not an object");
  const Json& units = r.field(request, "request.", "units");
  plan.units = r.integer(units, "request.units");
  if (plan.units < 4 || plan.units % 2 != 0) {
    r.fail("request.units", "is " + std::to_string(plan.units) + ", not an even number >= 4");
  }
  const Json& scene = r.field(request, "request.", "scene");
  if (!scene.is_string()) r.fail("request.scene", "is not a string");
  plan.scene = scene.get<std::string>();
  plan.start_units = r.row<LatticeConfig>(r.field(request, "request.", "start_units"),
                                          "request.start_units", integer);
  if (request.contains("goal_units")) {
    plan.goal_units = r.row<LatticeConfig>(request.at("goal_units"), "request.goal_units", integer);
    if (plan.goal_units->size() != plan.start_units.size()) {
      r.fail("request.goal_units", "does not have as many values as 'request.start_units'");
    }
  } else if (request.contains("goal_xy")) {
    const auto xy = r.row<std::vector<double>>(request.at("goal_xy"), "request.goal_xy", number);
    if (xy.size() != 2) r.fail("request.goal_xy", "does not hold two numbers");
    EndEffectorGoal goal{xy[0], xy[1], EndEffectorGoal::kDefaultTolerance};
    if (request.contains("goal_tolerance")) {
      goal.tolerance = r.number(request.at("goal_tolerance"), "request.goal_tolerance");
    }
    plan.goal_xy = goal;
  } else if (request.contains("goal_xyz")) {
    const auto p = r.row<std::vector<double>>(request.at("goal_xyz"), "request.goal_xyz", number);
    if (p.size() != 3) r.fail("request.goal_xyz", "does not hold three numbers");
    PositionGoal goal{p[0], p[1], p[2], PositionGoal::kDefaultTolerance};
    if (request.contains("goal_tolerance")) {
      goal.tolerance = r.number(request.at("goal_tolerance"), "request.goal_tolerance");
    }
    plan.goal_xyz = checkedGoal(r, goal, "request.goal_xyz");
  } else if (request.contains("goal_pose")) {
    const auto p = r.row<std::vector<double>>(request.at("goal_pose"), "request.goal_pose", number);
    if (p.size() != 7) r.fail("request.goal_pose", "does not hold seven numbers x,y,z,qw,qx,qy,qz");
    PoseGoal goal{p[0],
                  p[1],
                  p[2],
                  PoseGoal::kDefaultTolerance,
                  {p[3], p[4], p[5], p[6]},
                  PoseGoal::kDefaultOrientationTolerance};
    if (request.contains("goal_tolerance")) {
      goal.tolerance = r.number(request.at("goal_tolerance"), "request.goal_tolerance");
    }
    if (request.contains("orientation_tolerance")) {
      goal.orientation_tolerance =
          r.number(request.at("orientation_tolerance"), "request.orientation_tolerance");
    }
    plan.goal_pose = checkedGoal(r, goal, "request.goal_pose");
  } else {
    r.fail("request.goal_units",
           "is missing (and so are 'request.goal_xy', 'request.goal_xyz' and 'request.goal_pose')");
  }
  if (!plan.path.empty() && plan.path.front().size() != plan.start_units.size()) {
    r.fail("path", "rows do not have as many values as 'request.start_units'");
  }
  return plan;
}

void requireFits(const PlanFile& plan, const std::vector<JointRange>& joints,
                 const std::string& scene) {
  const std::string file = "plan file '" + plan.name + "'";
  if (plan.start_units.size() != joints.size()) {
    throw std::runtime_error(file + " is for an arm of " + std::to_string(plan.start_units.size()) +
                             " joints, but " + scene + " has " + std::to_string(joints.size()) +
                             " (give the scene options the plan was made with)");
  }
  for (std::size_t r = 0; r < plan.path.size(); ++r) {
    if (const std::string problem =
            cli::jointValuesProblem(plan.path[r], joints, Lattice::kRangeSlack);
        !problem.empty()) {
      throw std::runtime_error(file + ": field 'path[" + std::to_string(r) + "]': " + problem);
    }
  }
  std::optional<Lattice> on;
  try {
    on.emplace(plan.units, joints);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file + ": field 'request.units': " + e.what());
  }
  const Lattice& lattice = *on;
  auto onLattice = [&](const LatticeConfig& c, const std::string& field) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i] < lattice.minIndex(i) || c[i] > lattice.maxIndex(i)) {
        throw std::runtime_error(file + ": field '" + field + "': joint " + std::to_string(i + 1) +
                                 " value " + std::to_string(c[i]) + " is outside [" +
                                 std::to_string(lattice.minIndex(i)) + ", " +
                                 std::to_string(lattice.maxIndex(i)) + "] at " +
                                 std::to_string(plan.units) + " units per turn");
      }
    }
  };
  for (std::size_t r = 0; r < plan.path_units.size(); ++r) {
    onLattice(plan.path_units[r], "path_units[" + std::to_string(r) + "]");
  }
  onLattice(plan.start_units, "request.start_units");
  if (plan.goal_units) onLattice(*plan.goal_units, "request.goal_units");
}

std::string otherSceneNote(const PlanFile& plan, const std::string& scene) {
  if (plan.scene == scene) return {};
  return "note: plan file '" + plan.name + "' was made on " + plan.scene + ", this is " + scene;
}

}  // namespace mpm::apps
