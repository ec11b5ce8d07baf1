#include "plan_json.h"

namespace mpm::apps {

nlohmann::ordered_json statsToJson(const SearchStats& s) {
  return {{"expansions", s.expansions},
          {"generated", s.generated},
          {"edge_evaluations", s.edge_evaluations},
          {"collision_checks", s.collision_checks},
          {"max_open", s.max_open},
          {"max_closed", s.max_closed},
          {"memory_bytes", s.memory_bytes},
          {"time_ms", s.time_total_ms},
          {"time_collision_ms", s.time_edge_checks_ms},
          {"time_other_ms", s.time_total_ms - s.time_edge_checks_ms}};
}

// time_ms last: tests strip the timing fields together with the comma before them.
nlohmann::ordered_json shortcutToJson(const PathShortcutStats& s) {
  return {{"cost_before", s.cost_before},
          {"cost_after", s.cost_after},
          {"shortcuts", s.shortcuts},
          {"candidates", s.candidates},
          {"edges_checked", s.edges_checked},
          {"collision_checks", s.collision_checks},
          {"passes", s.passes},
          {"stopped", s.stopped},
          {"time_ms", s.time_ms}};
}

nlohmann::ordered_json planStatsToJson(const LatticePlan& plan) {
  nlohmann::ordered_json stats = statsToJson(plan.search.stats);
  stats["shortcut"] = plan.shortcut ? shortcutToJson(*plan.shortcut) : nullptr;
  stats["escalated"] = plan.escalated;
  stats["backward"] = plan.backward;
  return stats;
}

// time_ms last: a timing field, as in stats.
nlohmann::ordered_json solutionsToJson(const LatticePlan& plan) {
  nlohmann::ordered_json solutions = nlohmann::ordered_json::array();
  for (const AnytimeSolution& s : plan.solutions) {
    solutions.push_back({{"weight", s.weight},
                         {"bound", s.bound},
                         {"cost", s.cost},
                         {"expansions", s.expansions},
                         {"proven_optimal", s.proven_optimal},
                         {"time_ms", s.time_ms}});
  }
  return solutions;
}

nlohmann::ordered_json planToJson(const Lattice& lattice, const LatticePlan& plan) {
  nlohmann::ordered_json j;
  j["status"] = toString(plan.search.status);
  if (plan.search.status == SearchStatus::kSolved) {
    j["cost"] = plan.search.cost;
  } else {
    j["cost"] = nullptr;
    j["message"] = plan.message;
  }
  nlohmann::ordered_json units = nlohmann::ordered_json::array(),
                         radians = nlohmann::ordered_json::array();
  for (const LatticeConfig& c : plan.path) {
    units.push_back(c);
    radians.push_back(lattice.toRadians(c));
  }
  j["path_units"] = units;
  j["path"] = radians;
  j["stats"] = planStatsToJson(plan);
  j["proven_optimal"] = plan.proven_optimal;
  j["weight"] = plan.weight;
  if (!plan.solutions.empty()) j["solutions"] = solutionsToJson(plan);
  return j;
}

nlohmann::ordered_json requestToJson(const std::string& scene, const std::string& planner,
                                     const Lattice& lattice, const std::string& checker,
                                     const LatticePlannerOptions& options,
                                     const LatticeTask& task) {
  const CostModel& cost = options.problem.cost;
  nlohmann::ordered_json request = {
      {"scene", scene},
      {"planner", planner},
      {options.anytime.enabled ? "initial_weight" : "weight",
       options.anytime.enabled ? options.anytime.initial_weight : options.search.weight},
      {"units", lattice.units()},
      {"checks_per_step", options.problem.checks_per_step},
      {"checker", checker},
      {"cost_model", cost.name()},
      {"heuristic", options.problem.prefix_heuristic ? "prefix" : "l1"},
      {"escalate_after", options.escalation.after},
      {"both_ways", options.escalation.both_directions},
      {"shortcut", options.shortcut},
      {"start_units", task.start}};
  if (options.anytime.enabled) request["weight_step"] = options.anytime.weight_step;
  if (cost.kind() == CostModel::Kind::kSmooth) request["smoothness"] = cost.smoothness();
  if (const auto* g = std::get_if<ConfigurationGoal>(&task.goal)) {
    request["goal_units"] = g->config;
  } else if (const auto* xy = std::get_if<EndEffectorGoal>(&task.goal)) {
    request["goal_xy"] = {xy->x, xy->y};
    request["goal_tolerance"] = xy->tolerance;
  } else if (const auto* xyz = std::get_if<PositionGoal>(&task.goal)) {
    request["goal_xyz"] = {xyz->x, xyz->y, xyz->z};
    request["goal_tolerance"] = xyz->tolerance;
  } else {
    const auto& pose = std::get<PoseGoal>(task.goal);
    const auto& q = pose.orientation;
    request["goal_pose"] = {pose.x, pose.y, pose.z, q[0], q[1], q[2], q[3]};
    request["goal_tolerance"] = pose.tolerance;
    request["orientation_tolerance"] = pose.orientation_tolerance;
  }
  return request;
}

std::string formatJson(const nlohmann::ordered_json& object) {
  std::string out = "{";
  bool first = true;
  for (auto it = object.begin(); it != object.end(); ++it) {
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += nlohmann::ordered_json(it.key()).dump() + ": ";
    const nlohmann::ordered_json& v = it.value();
    if (v.is_array() && !v.empty() && v.front().is_array()) {
      out += "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ",\n    " : "\n    ") + v[i].dump();
      out += "\n  ]";
    } else {
      out += v.dump();
    }
  }
  return out + "\n}\n";
}

}  // namespace mpm::apps
