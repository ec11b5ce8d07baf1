#include "cli/scene_options.h"

#include <filesystem>

namespace mpm::cli {

std::set<std::string> sceneOptionNames() { return {"scene", "robot", "map", "site"}; }

const char* sceneOptionsUsage() {
  return "  --scene F.xml              a complete MJCF scene (default: the 2-link arm on the\n"
         "                             experiment map, scenes/default.xml)\n"
         "  --robot R.xml --map M.xml  a robot and a map, composed at load time\n"
         "  --site NAME                end-effector site (default: 'ee', or the only site)\n";
}

std::string defaultSceneFile() { return std::string(MPM_SCENES_DIR) + "/default.xml"; }

mujoco::SceneSource sceneSource(const Arguments& args) {
  mujoco::SceneSource source;
  if (args.has("scene") && (args.has("robot") || args.has("map"))) {
    throw UsageError("give --scene, or --robot with --map, not both");
  }
  if (args.has("map") && !args.has("robot")) throw UsageError("--map needs --robot");
  source.scene_file = args.text("scene").value_or("");
  source.robot_file = args.text("robot").value_or("");
  source.map_file = args.text("map").value_or("");
  if (source.scene_file.empty() && source.robot_file.empty()) {
    source.scene_file = defaultSceneFile();
  }
  source.site = args.text("site").value_or("");
  return source;
}

Lattice latticeOf(const mujoco::Scene& scene, int units) {
  try {
    return Lattice(units, scene.jointRanges());
  } catch (const std::invalid_argument& e) {
    throw UsageError("--units: " + std::to_string(units) + ": " + e.what());
  }
}

mujoco::CheckerKind checkerKind(const Arguments& args) {
  const std::string name = args.text("checker").value_or("native");
  try {
    return mujoco::checkerKindFromName(name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--checker: ") + e.what());
  }
}

std::string portablePath(const std::string& path) {
  if (path.empty()) return path;
  std::error_code ec;
  const auto scenes = std::filesystem::weakly_canonical(MPM_SCENES_DIR, ec);
  const auto full = std::filesystem::weakly_canonical(path, ec);
  const auto rel = full.lexically_relative(scenes);
  if (!ec && !rel.empty() && *rel.begin() != "..")
    return (std::filesystem::path("scenes") / rel).string();
  return path;
}

std::string resolvePortablePath(const std::string& path) {
  if (path.rfind("scenes/", 0) == 0 && !std::filesystem::exists(path)) {
    return (std::filesystem::path(MPM_SCENES_DIR) / path.substr(7)).string();
  }
  return path;
}

}  // namespace mpm::cli
