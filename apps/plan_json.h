#pragma once
// The JSON form of a plan, as `mpm plan --json` prints it and `--path-out` writes it, and
// as later commands (render, replay) read it back.

#include <nlohmann/json.hpp>
#include <string>

#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_planner.h"

namespace mpm::apps {

nlohmann::ordered_json statsToJson(const SearchStats& stats);
nlohmann::ordered_json shortcutToJson(const PathShortcutStats& stats);
/// status, cost, path_units, path (radians), stats (the search's, and "shortcut": the
/// shortcut's or null), and message when not solved.
nlohmann::ordered_json planToJson(const Lattice& lattice, const LatticePlan& plan);

/// Pretty but compact: one top-level key a line, lists of lists one inner list a line
/// (a path stays readable and diffable), everything else on one line.
std::string formatJson(const nlohmann::ordered_json& object);

}  // namespace mpm::apps
