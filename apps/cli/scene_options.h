#pragma once
// The scene options every command takes: --scene F.xml, or --robot R.xml --map M.xml, and
// --site NAME. Without them, the default scene (2-link arm on the experiment map).

#include <set>
#include <string>

#include "cli/arguments.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/scene.h"

namespace mpm::cli {

/// The option names, to declare in a command's parser.
std::set<std::string> sceneOptionNames();
/// Usage text of those options.
const char* sceneOptionsUsage();
/// The default scene file shipped with mpm.
std::string defaultSceneFile();
mujoco::SceneSource sceneSource(const Arguments& args);
/// The lattice of the scene's joints at `units` per turn (the value of --units); one that does
/// not fit a state key is a UsageError naming --units.
Lattice latticeOf(const mujoco::Scene& scene, int units);
/// --checker native|mujoco (default native): the collision checker of every planner of the
/// command (mujoco::CheckerKind); another value is a UsageError naming it.
mujoco::CheckerKind checkerKind(const Arguments& args);
/// A path to a shipped scene file as "scenes/..." (the same on every machine and checkout),
/// any other path as given: how task sets and logs record where a scene came from.
std::string portablePath(const std::string& path);
/// The inverse of portablePath: "scenes/..." resolves to the shipped file.
std::string resolvePortablePath(const std::string& path);

}  // namespace mpm::cli
