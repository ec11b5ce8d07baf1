#include "cli/task_files.h"

#include <filesystem>

namespace mpm::cli {

TaskSet loadTasks(const std::string& path) {
  // The parsers would call a folder or an empty file "not valid JSON" or "no tasks".
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    if (!std::filesystem::is_regular_file(path, ec)) {
      throw TaskFileError("task file '" + path + "' is not a regular file");
    }
    if (std::filesystem::file_size(path, ec) == 0 && !ec) {
      throw TaskFileError("task file '" + path + "' is empty");
    }
  }
  const std::string ext = ".scen";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    TaskSet set = importPaperTasks(path, true);
    if (set.scene.joints != 2) {
      for (TaskRecord& r : set.tasks) r.optimal_cost.reset();
    }
    return set;
  }
  return loadTaskSet(path);
}

void requireOnLattice(const TaskSet& set, const Lattice& lattice, const std::string& name) {
  auto check = [&](std::size_t index, const TaskRecord& r, const LatticeConfig& c,
                   const char* field) {
    for (std::size_t i = 0; i < c.size() && i < lattice.dof(); ++i) {
      if (c[i] < lattice.minIndex(i) || c[i] > lattice.maxIndex(i)) {
        throw TaskFileError(name + ": tasks[" + std::to_string(index) + "]." + field + " (task " +
                            std::to_string(r.id) + "): joint " + std::to_string(i + 1) + " value " +
                            std::to_string(c[i]) + " is outside [" +
                            std::to_string(lattice.minIndex(i)) + ", " +
                            std::to_string(lattice.maxIndex(i)) + "] at " +
                            std::to_string(lattice.units()) + " units per turn");
      }
    }
  };
  for (std::size_t k = 0; k < set.tasks.size(); ++k) {
    const TaskRecord& r = set.tasks[k];
    check(k, r, r.task.start, "start");
    if (const auto* cfg = std::get_if<ConfigurationGoal>(&r.task.goal)) {
      check(k, r, cfg->config, "goal");
    }
  }
}

}  // namespace mpm::cli
