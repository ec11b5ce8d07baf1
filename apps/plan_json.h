#pragma once
// The JSON form of a plan, as `mpm plan --json` prints it and `--path-out` writes it, and
// as later commands (render, replay) read it back.

#include <nlohmann/json.hpp>
#include <string>

#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/task.h"

namespace mpm::apps {

nlohmann::ordered_json statsToJson(const SearchStats& stats);
nlohmann::ordered_json shortcutToJson(const PathShortcutStats& stats);
/// The search's statistics with the shortcut's ("shortcut", null if none), "escalated" and
/// "backward": the JSON's "stats".
nlohmann::ordered_json planStatsToJson(const LatticePlan& plan);
/// ARA*'s solutions in order (weight, bound, cost, expansions, proven_optimal, time_ms).
nlohmann::ordered_json solutionsToJson(const LatticePlan& plan);
/// status, cost, path_units, path (radians), stats (the search's, and "shortcut": the
/// shortcut's or null), and message when not solved.
nlohmann::ordered_json planToJson(const Lattice& lattice, const LatticePlan& plan);

/// What a plan was asked for, the "request" object of `mpm plan --json`: the scene, the
/// planner (name and weight), the lattice and checks, the checker that ran, the options'
/// cost model, heuristic, restart and shortcut, and the task (start, goal).
nlohmann::ordered_json requestToJson(const std::string& scene, const std::string& planner,
                                     const Lattice& lattice, const std::string& checker,
                                     const LatticePlannerOptions& options, const LatticeTask& task);

/// Pretty but compact: one top-level key a line, lists of lists one inner list a line
/// (a path stays readable and diffable), everything else on one line.
std::string formatJson(const nlohmann::ordered_json& object);

}  // namespace mpm::apps
